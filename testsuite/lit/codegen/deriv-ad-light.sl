// --deriv=ad: L, Cl and Ol are set per light inside illuminance, and the host
// supplies no derivatives of them, so their derivatives are the conservative
// fallback with a warning: the whole line in the range modes, NaN in point mode.
// RUN: %slc --mode=point --deriv=ad %s -o %t.c 2>&1 | FileCheck %s --check-prefix=WARN
// RUN: FileCheck %s --check-prefix=POINT < %t.c
// RUN: %cc -c %t.c -o %t.o
// RUN: %slc --mode=ia --deriv=ad %s 2>/dev/null | FileCheck %s --check-prefix=IA
// WARN: warning: derivative-expansion (ad): deriv-ad-light.sl:[[@LINE+9]]:17: in @lightderiv: no derivative rule for the light global 'L'; its derivative is unbounded
// WARN: warning: derivative-expansion (ad): deriv-ad-light.sl:[[@LINE+8]]:34: in @lightderiv: no derivative rule for the light global 'Cl'; its derivative is unbounded
// POINT: = slrt_v3_splat(NAN);
// POINT-NOT: st->at_du->L
// IA: = slrt_ia_entire_v3();
surface lightderiv()
{
    float a = 0;
    illuminance(P) {
        a += Du(L . N) + Dv(comp(Cl, 0));
    }
    Ci = a;
}
