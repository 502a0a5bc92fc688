// --deriv=ad: the derivatives are forward-mode companions; the emitted code reads
// the partial derivatives of the globals from st->at_du / st->at_dv (descriptor
// deriv_mode 1), P's from dPdu / dPdv, and a parameter's derivative is 0 (one value
// per evaluation, varying or not). In every mode; --deriv=dd (the default) still
// reads the globals at the shifted points and says deriv_mode 0. The host checks
// the point build's values against the derivatives worked out by hand.
// RUN: %slc --mode=point --deriv=ad %s -o %t.point.c
// RUN: FileCheck %s --check-prefixes=AD,POINT < %t.point.c
// RUN: %cc %t.point.c %S/Inputs/deriv_ad_main.c %slrt -lm -o %t.exe
// RUN: %t.exe | FileCheck %s --check-prefix=HOST
// RUN: %slc --mode=ia --deriv=ad %s -o %t.ia.c
// RUN: FileCheck %s --check-prefixes=AD,IA < %t.ia.c
// RUN: %cc -c %t.ia.c -o %t.ia.o
// RUN: for m in "--aa-symbols=2" "--aa-symbols=4" "--aa-symbols=8" "--aa-policy=full"; do \
// RUN:   %slc --mode=aa $m --deriv=ad %s -o %t.aa.c && %cc -c %t.aa.c -o %t.aa.o && \
// RUN:   FileCheck %s --check-prefix=AD < %t.aa.c && echo "ok $m"; \
// RUN: done | FileCheck %s --check-prefix=AA
// RUN: %slc --mode=ia %s | FileCheck %s --check-prefix=DD
// RUN: %slc --mode=point --deriv=dd %s | FileCheck %s --check-prefix=DD
// AD: _wdu = {{.*}}0
// AD: _dPdu = st->g.dPdu;
// AD: _sdu = st->at_du->s;
// AD: _sdv = st->at_dv->s;
// AD: _tdu = st->at_du->t;
// AD: _tdv = st->at_dv->t;
// AD-NOT: st->at_du->P
// AD: 1, /* needs_derivs */
// POINT: -1, /* aa_symbols */
// IA: -1, /* aa_symbols */
// AD: 96ul, /* globals_shifted */
// AD: 1 /* deriv_mode */
// AA: ok --aa-symbols=2
// AA: ok --aa-symbols=4
// AA: ok --aa-symbols=8
// AA: ok --aa-policy=full
// DD: st->at_du->s
// DD: 1, /* needs_derivs */
// DD: 0 /* deriv_mode */
// HOST: Ci = 1.8 0.229453 0.02
// HOST: Oi = 0 0.644218 0
surface derivad(float k = 3; varying float w = 2)
{
    float f = s * s * k + w;
    float g = sin(t) * s;
    Ci = color(Du(f), Dv(g), area(P));
    Oi = color(Dv(f), Du(g), 0);
}
