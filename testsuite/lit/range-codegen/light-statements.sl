// Several illuminate / solar statements in a range build: each statement's L is
// set where it may admit and, where its admission is undecided, blended with the L
// before it (the previous statements' L, or the host's 0), as Cl is; so over the
// area L contains, at every point, the L of the last statement that admits it.
// RUN: %slc --mode=ia %s -o - | FileCheck %s --check-prefixes=CHECK,IA
// RUN: %slc --mode=aa %s -o - | FileCheck %s --check-prefixes=CHECK,AA
// RUN: %slc --mode=aa --aa-policy=full %s -o %t.c && %cc -c %t.c -o %t.o
light twocones(float intensity = 25; point from = point(-4, -4, 2);
               point from2 = point(4, -4, -2))
{
    illuminate(from, point(0, 0, 0) - from, 0.15) { Cl = intensity / (L . L); }
    solar(vector(0, 0, 1), 0.1) { Cl += 1; }
    illuminate(from2) { Cl = color(0, 0, 1) * intensity / (L . L); }
}
// CHECK: lightL_before = st->g.L;
// CHECK: [[W1:lw[0-9]+]] = slrt_{{ia|aa}}_illuminate_admit(st->g.Ps,
// CHECK: st->light_admit = slrt_{{ia|aa}}_or(st->light_admit, [[W1]]);
// CHECK: if (slrt_{{ia|aa}}_range([[W1]]).hi >= 0.5) {
// CHECK-NEXT: st->g.L = lightL;
// CHECK: if (!(slrt_{{ia|aa}}_range([[W1]]).lo > 0.5)) {
// CHECK: st->g.L = slrt_{{ia|aa}}_v3_blend([[W1]], st->g.L, lightL_before);
// CHECK: lightL_before = st->g.L;
// CHECK: [[W2:lw[0-9]+]] = slrt_{{ia|aa}}_solar_admit(
// CHECK: st->g.L = slrt_{{ia|aa}}_v3_blend([[W2]], st->g.L, lightL_before);
// CHECK: lightL_before = st->g.L;
// CHECK: [[W3:lw[0-9]+]] = slrt_{{ia|aa}}_illuminate_admit(st->g.Ps,
// CHECK: st->g.L = slrt_{{ia|aa}}_v3_blend([[W3]], st->g.L, lightL_before);
// IA-NOT: slrt_aa
// AA-NOT: slrt_ia_v3
