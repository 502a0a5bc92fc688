// Divided differences in range builds (passes/DerivativeExpansion.h,
// "Differences"): the step of Du(PP) is built from the operands' steps by
// difference identities -- d(P + h n) = dP + dh n.u + h dn, d sin x = 2 cos(x +
// dx/2) sin(dx/2), d normalize -- down to the globals, whose steps the emitter
// reads from the host's delta_du when given (slrt/abi.h). Point builds keep the
// difference of the streams.
// RUN: %slc --mode=aa -emit-ir %s | FileCheck %s --check-prefix=AA
// RUN: %slc --mode=ia -emit-ir %s | FileCheck %s --check-prefix=AA
// RUN: %slc --mode=point -emit-ir %s | FileCheck %s --check-prefix=POINT
// RUN: %slc --mode=aa %s -o - | FileCheck %s --check-prefix=C
// RUN: %slc --mode=point %s -o - | FileCheck %s --check-prefix=CPOINT
// RUN: %slc --mode=aa -deriv-stats %s -o /dev/null 2>&1 | FileCheck %s --check-prefix=STATS
// RUN: %slc --mode=point -deriv-stats %s -o /dev/null 2>&1 | FileCheck %s --check-prefix=NOSTATS
surface differences()
{
    float h = sin(s * 10);
    point PP = P + h * normalize(N);
    Ci = color(Du(PP));
    Oi = 1;
}
// AA-DAG: [[DS:%[0-9]+]] = sub %s.u, %s : varying float
// AA-DAG: [[DN:%[0-9]+]] = sub %N.u, %N : varying normal
// AA-DAG: [[DP:%[0-9]+]] = sub %P.u, %P : varying point
// AA-DAG: call @sin.ff(
// AA-DAG: call @cos.ff(
// AA-DAG: call @length.fv(
// AA:     [[STEP:%[0-9]+]] = add [[DP]], %{{[0-9]+}} : varying point
// AA-NEXT: div [[STEP]], %du : varying point
// AA-NOT: sub %{{[0-9]+}}.u
// POINT: [[PPU:%[0-9]+]] = add %P.u, %{{[0-9]+}} : varying point
// POINT: sub [[PPU]], %{{[0-9]+}} : varying point
// C-DAG: (st->delta_du ? st->delta_du->s : slrt_aa_sub(
// C-DAG: (st->delta_du ? st->delta_du->N : slrt_aa3_sub(
// C-DAG: (st->delta_du ? st->delta_du->P : slrt_aa3_sub(
// CPOINT-NOT: delta_du
// STATS: deriv-stats @differences: dd steps: {{[1-9][0-9]*}} by difference rules, 3 of globals (the host's differences when given), 0 as the streams' difference
// NOSTATS-NOT: dd steps
