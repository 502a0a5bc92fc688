// Derivatives in and of lights (docs/sampler.md, "Derivatives in and of lights").
// In a light, the shifted L inside illuminate(pos) is Ps at the shifted point minus
// pos (dd), and dL/du is dPs/du (ad); a surface's divided differences of L and Cl
// inside illuminance read the light at the shifted points (lt->at_du_L, ...).
// RUN: %slc --mode=point %s -o - | FileCheck %s --check-prefixes=LIGHT,PT
// RUN: %slc --mode=ia %s -o - | FileCheck %s --check-prefixes=LIGHT,IA
// RUN: %slc --mode=aa --deriv=ad %s -o - | FileCheck %s --check-prefix=AD
// RUN: %slc --mode=aa %s -o %t.c && %cc -c %t.c -o %t.o
// RUN: %slc --mode=ia %S/../slsample/Inputs/derivsurf.sl -o - | FileCheck %s --check-prefix=SURF
// RUN: %slc --mode=point %S/../slsample/Inputs/derivsurf.sl -o - | FileCheck %s --check-prefix=SURF
// RUN: not %slc --mode=ia %S/Inputs/light-under-varying-if.sl -o %t.bad.c 2>&1 | FileCheck %s --check-prefix=VIF
// RUN: %slc --mode=point %S/Inputs/light-under-varying-if.sl -o %t.ok.c
light dlight(float intensity = 25; point from = point(-4, -4, 2))
{
    illuminate(from) {
        float d = length(L);
        Cl = intensity / (d * d) * (1 + 0.1 * Du(d));
    }
}
// PT: slrt_v3_sub(st->at_du->Ps, v{{[0-9]+}}_from)
// IA: slrt_ia3_sub(st->at_du->Ps, slrt_ia3_const((v{{[0-9]+}}_from).x
// LIGHT: needs_derivs
// AD: = st->at_du->Ps;
// AD-NOT: NAN
// SURF-DAG: = lt->at_du_L;
// SURF-DAG: = lt->at_dv_L;
// SURF-DAG: = lt->at_du_Cl;
// VIF: error: illuminate under a condition that varies over the area (a varying if or loop) is not supported in ia mode
