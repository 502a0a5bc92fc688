// Bounded AA: slots 0 and 1 are e_u and e_v (the host's); the emitter starts fresh
// noise symbols in slots 2..K-1 for the varying nonaffine floats with the largest
// fan-out that run once per evaluation -- never for values computed in a loop
// (DESIGN 11). --aa-slots=none and K = 2 give no slot; the full policy draws
// fresh symbols at run time and needs none.
// RUN: %slc --mode=aa %s -o - | FileCheck %s --check-prefix=K4
// RUN: %slc --mode=aa --aa-symbols=8 %s -o - | FileCheck %s --check-prefix=K8
// RUN: %slc --mode=aa --aa-symbols=2 %s -o - | FileCheck %s --check-prefix=NONE
// RUN: %slc --mode=aa --aa-slots=none %s -o - | FileCheck %s --check-prefix=NONE
// RUN: %slc --mode=aa --aa-policy=full %s -o - | FileCheck %s --check-prefix=NONE
// RUN: %slc --mode=aa --aa-symbols=8 %s -o %t.c && %cc -c %t.c -o %t.o
// RUN: not %slc --mode=aa --aa-symbols=3 %s -o %t.c 2>&1 | FileCheck %s --check-prefix=BADK
// RUN: not %slc --mode=aa --aa-policy=lots %s -o %t.c 2>&1 | FileCheck %s --check-prefix=BADP
// RUN: %slc --mode=aa %s -o - | FileCheck %s --check-prefix=MIXED
// RUN: %slc --mode=aa --aa-policy=mixed --aa-symbols=8 %s -o - | FileCheck %s --check-prefix=MIXED8
// RUN: %slc --mode=aa --aa-policy=bounded %s -o - | FileCheck %s --check-prefix=BOUNDED
// RUN: %slc --mode=aa --aa-policy=mixed --aa-symbols=2 %s -o %t.m2.c && %cc -c %t.m2.c -o %t.m2.o
surface syms(float n = 4)
{
    float a = sin(s * 10);
    float b = a * a + a;
    float c = b * b;
    float i, acc = 0;
    for (i = 0; i < n; i += 1)
        acc += sin(c * i) * sin(c * i + 1);
    Ci = color(a + b, b + c, c + acc);
}
// K4: Noise-symbol slots (docs/codegen.md): 0 = e_u, 1 = e_v, 2 = [[A:v[0-9]+]], 3 = [[B:v[0-9]+]].
// K4: slrt_aa [[A]] = slrt_aa_sin(
// K4-NEXT: [[A]] = slrt_aa_fresh([[A]], 2);
// (b * b of one value is emitted as its square)
// K4: slrt_aa [[B]] = slrt_aa_sqr(
// K4-NEXT: [[B]] = slrt_aa_fresh([[B]], 3);
// K4: for (;;) {
// K4-NOT: slrt_aa_fresh
// K4: st->g.Ci =
// K8: 0 = e_u, 1 = e_v, 2 = {{v[0-9]+}}, 3 = {{v[0-9]+}}
// K8: for (;;) {
// K8-NOT: slrt_aa_fresh
// K8: st->g.Ci =
// NONE-NOT: slrt_aa_fresh
// BADK: error: --aa-symbols must be 2, 4 or 8 (got 3)
// BADP: error: unknown --aa-policy 'lots' (expected mixed, bounded or full)
// The mixed policy (the default): the bounded type of K plus an interval hull.
// MIXED: --aa-policy=mixed --aa-symbols=4
// MIXED: #define SLRT_AA_K 4
// MIXED-NEXT: #define SLRT_AA_MIXED 1
// MIXED: 4, /* aa_symbols */
// MIXED: 1, /* aa_mixed */
// MIXED8: #define SLRT_AA_K 8
// MIXED8-NEXT: #define SLRT_AA_MIXED 1
// MIXED8: 1, /* aa_mixed */
// BOUNDED: --aa-policy=bounded --aa-symbols=4
// BOUNDED-NOT: SLRT_AA_MIXED
// BOUNDED: 0, /* aa_mixed */
