//===- Schedule.h - Latency-first order of straight-line ops ----*- C++ -*-===//
//
// Requires: a verified module.
// Preserves: every value, every effect and its order; the set of ops; region
//   structure. Only the order of pure, region-free ops between two barriers
//   changes (a barrier is an op with effects, a region op or a terminator, and
//   stays where it is).
// Why: the range modes evaluate every op as a runtime function of tens of
//   instructions, and the emitted C is compiled with the ops in IR order. A long
//   chain that starts late (a sin, a noise call) keeps the processor's window full
//   of instructions that wait for it, so independent work behind it cannot start.
//   Starting the long chains first, and filling the wait for their results with
//   independent ops, shortens the evaluation (docs/passes.md, "schedule").
// Algorithm: per segment between barriers, a list scheduler over the segment's
//   dependence graph (operands defined in the segment). Each op has an estimated
//   latency (calls of transcendental builtins and noise 40, products 8, quotients
//   12, everything else 4, constants 0) and a height: its latency plus the largest
//   height of its users in the segment. A simulated clock issues one op per step:
//   among the ops whose operands are issued, those whose operands have finished
//   come first, by largest height, then original position; when none has, the one
//   that can start soonest. Operands from outside the segment are ready at once.
// Why sound: ops are pure and region-free, each is placed after the ops defining
//   its operands, and barriers keep their positions, so every value is computed
//   from the same operands and every effect sees the same values in the same order.
// Example: `%1 = mul %x, %x; %2 = sub %1, %x; %3 = call sin.ff %y;
//   %4 = mul %3, %x; %5 = add %2, %4` becomes `%3, %1, %2, %4, %5`: the sin first,
//   the independent product and difference while it runs.
//
//===----------------------------------------------------------------------===//

#ifndef SLC_PASSES_SCHEDULE_H
#define SLC_PASSES_SCHEDULE_H

#include "ir/IR.h"

namespace slc {
namespace passes {

/// Reorders the pure ops of every region latency-first; returns whether any
/// order changed.
bool scheduleOps(ir::Module &M);

} // namespace passes
} // namespace slc

#endif // SLC_PASSES_SCHEDULE_H
