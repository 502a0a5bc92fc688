// A varying condition becomes a weight and the paper's three-way if (section 3.1):
// then only when the weight is surely 1, else only when surely 0, else both paths
// into temporaries and their blend. The uniform values stay double.
// RUN: %slc --mode=ia %s -o - | FileCheck %s --check-prefixes=CHECK,IA
// RUN: %slc --mode=aa %s -o - | FileCheck %s --check-prefixes=CHECK,AA
// RUN: %slc --mode=aa %s -o %t.c && %cc -c %t.c -o %t.o
surface wif(float density = 0.25)
{
    float o;
    if (mod(s * 20, 1) < density || t < density)
        o = 1;
    else
        o = 0;
    Oi = o;
}
// AA: #define SLRT_AA_K 4
// CHECK: static void wif_eval(void *state, void *params) {
// IA: slrt_ia_state *st = (slrt_ia_state *)state;
// AA: slrt_aa_state *st = (slrt_aa_state *)state;
// CHECK: double v0_density = p->density;
// IA: slrt_interval [[S:v[0-9]+_s]] = st->g.s;
// AA: slrt_aa [[S:v[0-9]+_s]] = st->g.s;
// (the two comparisons in either order: the schedule pass may swap them)
// IA: slrt_ia_lt({{.*}}, slrt_ia_const(v0_density));
// AA: slrt_aa_lt({{.*}}, slrt_aa_const(v0_density));
// IA: [[W:v[0-9]+]] = slrt_ia_or(v{{[0-9]+}}, v{{[0-9]+}});
// AA: [[W:v[0-9]+]] = slrt_aa_or(v{{[0-9]+}}, v{{[0-9]+}});
// CHECK: slrt_interval [[R:w[0-9]+]] = slrt_{{ia|aa}}_range([[W]]);
// CHECK-NEXT: if ([[R]].lo > 0.5) {
// CHECK-NEXT: = slrt_{{ia|aa}}_const({{v[0-9]+}});
// CHECK: } else if ([[R]].hi < 0.5) {
// CHECK: } else {
// CHECK: [[O:v[0-9]+]]_then;
// CHECK: [[O]]_else;
// CHECK: [[O]] = slrt_{{ia|aa}}_blend([[W]], [[O]]_then, [[O]]_else);
// CHECK: st->g.Oi =
// CHECK: SLRT_MODE_{{IA|AA}},
// CHECK: NULL, /* eval (point mode) */
// CHECK-NEXT: wif_eval, /* eval_range */
// IA-NEXT: -1, /* aa_symbols */
// AA-NEXT: 4, /* aa_symbols */
