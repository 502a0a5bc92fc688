// x * x of one varying value is emitted as the square in the range modes: interval
// arithmetic then bounds it below by 0 (over [-1, 1]: [0, 1], where the product of
// the interval with itself gives [-1, 1]), and the bounded affine types compute it
// with the shared terms formed once (slrt_aaK_sqr_form). Products of two different
// values, and point mode, keep the multiplication.
// RUN: %slc --mode=ia %s -o - | FileCheck %s --check-prefix=IA
// RUN: %slc --mode=aa %s -o - | FileCheck %s --check-prefix=AA
// RUN: %slc --mode=aa --aa-policy=full %s -o - | FileCheck %s --check-prefix=AA
// RUN: %slc --mode=point %s -o - | FileCheck %s --check-prefix=POINT
// RUN: %slc --mode=aa %s -o %t.c && %cc -c %t.c -o %t.o
surface square()
{
    float x = 2 * s - 1;
    float y = t;
    Ci = color(x * x, x * y, y * y);
}
// (in any order: the schedule pass orders independent ops by latency)
// IA-DAG: slrt_ia_sqr(v{{[0-9]+}});
// IA-DAG: slrt_ia_mul(v{{[0-9]+}}, v{{[0-9]+}}_t);
// IA-DAG: slrt_ia_sqr(v{{[0-9]+}}_t);
// AA-DAG: slrt_aa_sqr(v{{[0-9]+}});
// AA-DAG: slrt_aa_mul(v{{[0-9]+}}, v{{[0-9]+}}_t);
// AA-DAG: slrt_aa_sqr(v{{[0-9]+}}_t);
// POINT-NOT: sqr
