// The schedule pass (passes/Schedule.h) emits a straight-line stretch latency-first:
// the sin of the benchmark expression x*x - x + sin(y)*x (bench/runtime/ExprKernels.c
// runs exactly this order) starts first, the square and the difference, which do not
// wait for it, follow, and only then the product that needs it. Point mode keeps the
// source order. (Barriers and regions: range-passes/schedule.slir.)
// RUN: %slc --mode=aa --aa-policy=bounded --aa-symbols=2 %s -o - | FileCheck %s --check-prefix=AA
// RUN: %slc --mode=ia %s -o - | FileCheck %s --check-prefix=IA
// RUN: %slc --mode=point %s -o - | FileCheck %s --check-prefix=POINT
// RUN: %slc --mode=aa %s -emit-ir | FileCheck %s --check-prefix=IR
surface expr()
{
    float x = s;
    float y = t;
    Ci = x * x - x + sin(y) * x;
}
// AA: slrt_aa [[S:v[0-9]+]] = slrt_aa_sin([[Y:v[0-9]+_t]]);
// AA-NEXT: slrt_aa [[Q:v[0-9]+]] = slrt_aa_sqr([[X:v[0-9]+_s]]);
// AA-NEXT: slrt_aa [[D:v[0-9]+]] = slrt_aa_sub([[Q]], [[X]]);
// AA-NEXT: slrt_aa [[P:v[0-9]+]] = slrt_aa_mul([[S]], [[X]]);
// AA-NEXT: slrt_aa [[R:v[0-9]+]] = slrt_aa_add([[D]], [[P]]);
// AA: st->g.Ci =
// IA: slrt_ia_sin(
// IA-NEXT: slrt_ia_sqr(
// IA-NEXT: slrt_ia_sub(
// IA-NEXT: slrt_ia_mul(
// IA-NEXT: slrt_ia_add(
// POINT: double [[Q:v[0-9]+]] = ([[X:v[0-9]+_s]] * [[X]]);
// POINT-NEXT: double {{v[0-9]+}} = ([[Q]] - [[X]]);
// POINT-NEXT: double {{v[0-9]+}} = sin(
// IR: call @sin.ff
// IR-NEXT: mul
// IR-NEXT: sub
// IR-NEXT: mul
// IR-NEXT: add
