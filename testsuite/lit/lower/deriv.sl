// The lowering leaves the derivative builtins as calls, filterstep over its
// argument's own width as filterstep.fff_ (with the "width" pair when given);
// derivative-expansion alone expands them (passes/DerivativeExpansion.h): under dd
// Du(x) is x's slice re-evaluated on the neighbour globals (stream.u), minus x, over
// du; filterstep's width is |x.u - x| + |x.v - x|, times the width option.
// RUN: %slc -emit-ir-unopt %s | FileCheck %s --check-prefix=LOWER
// RUN: %slc --mode=point -print-after=derivative-expansion %s -o /dev/null 2>&1 | FileCheck %s
// LOWER-LABEL: func surface @deriv(
// LOWER-NOT: stream.u
// LOWER: [[SS:%[0-9]+]] = mul %s,
// LOWER: call @filterstep.fff_({{%[0-9]+}}, [[SS]], {{%[0-9]+}}, %w)
// LOWER: call @filterstep.fff_({{%[0-9]+}}, [[SS]])
// LOWER: call @Du.ff([[SS]])
// LOWER-NOT: stream.u
// CHECK-LABEL: func surface @deriv(
// CHECK: [[SU:%s.u]] = stream.u %s : varying float
// CHECK: [[SV:%s.v]] = stream.v %s : varying float
// CHECK: [[TEN:%[0-9]+]] = constant 10
// CHECK: [[SS:%[0-9]+]] = mul %s, [[TEN]]
// CHECK-NEXT: [[SSU:%[0-9]+]] = mul [[SU]], [[TEN]]
// CHECK-NEXT: [[SSV:%[0-9]+]] = mul [[SV]], [[TEN]]
// CHECK: [[WU:%[0-9]+]] = sub [[SSU]], [[SS]]
// CHECK-NEXT: [[AU:%[0-9]+]] = call @abs.ff([[WU]])
// CHECK-NEXT: [[WV:%[0-9]+]] = sub [[SSV]], [[SS]]
// CHECK-NEXT: [[AV:%[0-9]+]] = call @abs.ff([[WV]])
// CHECK-NEXT: [[W:%[0-9]+]] = add [[AU]], [[AV]]
// CHECK-NEXT: [[WW:%[0-9]+]] = mul [[W]], %w
// CHECK: [[H:%[0-9]+]] = mul [[WW]],
// CHECK-NEXT: [[LO:%[0-9]+]] = sub [[SS]], [[H]]
// CHECK-NEXT: [[HI:%[0-9]+]] = add [[SS]], [[H]]
// CHECK-NEXT: call @filterstep.ffff_({{%[0-9]+}}, [[LO]], [[HI]])
// CHECK: call @filterstep.ffff_(
// CHECK: [[DU:%du[.0-9]*]] = global du
// CHECK-NEXT: [[D:%[0-9]+]] = sub [[SSU]], [[SS]]
// CHECK-NEXT: div [[D]], [[DU]]
// CHECK-NOT: call @Du
// CHECK-NOT: call @filterstep.fff_

surface deriv(float w = 2) {
    float ss = s * 10;
    float f = filterstep(0.5, ss, "width", w);
    float g = filterstep(0.5, ss);
    Ci = Du(ss) * du + f + g;
}
