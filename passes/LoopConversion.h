//===- LoopConversion.h - Loops on varying conditions -----------*- C++ -*-===//
//
// A loop whose condition is varying runs a different number of iterations at each
// point. Over an area it must iterate while the condition *may* hold for some point,
// keep the state of the points whose condition failed, and stop when it surely fails
// everywhere -- or, since a range condition need never become surely false, at a cap.
// This pass makes that explicit in point-semantics IR (bools and selects), so that
// if-conversion then turns every choice into a weight and blend.
//
// Requires: details computed (passes/Uniformity); runs BEFORE if-conversion.
// Preserves: the value of every loop result at every point, provided the point's
//   loop finishes within the cap (it is then exactly the original loop); loops on
//   uniform conditions are untouched.
// Algorithm, for each loop whose `condition %c` is varying, innermost first:
//   1. Add iteration arguments: %active (bool, init true: "this point still
//      iterates"), %iters (float, init 0: iterations done, the same for the whole
//      area), %exited (bool, init false: "some point has left"), and for every
//      carried value x its exit value x.done (init: x's init).
//   2. Condition region: `condition (%active && %c && %iters < cap)`.
//   3. Body: recompute %c' by a copy of the condition region's ops (a region cannot
//      see another's values); %e = %active && !%c' (points leaving now, with their
//      current x); x.done' = select(%exited, select(%e, x, x.done), x);
//      %exited' = %exited || %e; %active' = %active && %c'; %iters' = %iters + 1.
//      The carried values x advance as in the original body, NOT blended.
//   4. After the loop: the same exit rule on the results, r = select(%exited,
//      select(%e, x, x.done), x), then, with %hit = %active && %c && %iters >= cap
//      (some point would iterate further), `if %hit { loopcap.hit; yield unbounded r }
//      else { yield r }`.
//   if-conversion then makes the flags weights, the selects blends and the final
//   `if` a weighted if.
// Why this shape (and not "blend each new state with the old by the condition"):
//   blending x with its old value keeps, in the state's range, the frozen values of
//   the points that have left, so the condition on that range stays undecided and
//   the loop never stops before the cap (blue marble: scale's range would stay
//   [2^-k, 1] > twice). Here x follows every point's trajectory as if it kept
//   iterating, so its range stays as tight as the original's, the condition becomes
//   surely false after the longest trip count, and the exits are collected apart.
// Why sound: at a point %e is false in every body that runs (the body runs only when
//   %c holds), %exited stays false and r is the final x: the original loop. Over an
//   area: a point p that leaves after k iterations has %e's weight 1 at that
//   iteration (or at the exit), so x_k(p) enters x.done (a blend whose weight range
//   contains 1 encloses that arm; one containing 0 keeps the other); every later
//   blend keeps x.done or adds to it; the loop runs while some point may iterate,
//   i.e. until the condition surely fails for every trajectory, or to the cap, past
//   which the results are the whole real line (and loopcap.hit records it). Points
//   that left keep being advanced by the body ("phantom" iterations); their values
//   never reach the result (their %e stays 0 at a point), they can only widen ranges.
// Noise symbols: an AA emitter must not reuse the symbol of a nonaffine op of the
//   body in the next iteration while a value that holds the old one is live
//   (docs/range-passes.md: fresh symbols per iteration, or condense the carried
//   forms at the back edge).
// The cap is the module's ArithConfig::LoopCap (slc, slc-opt and slsample
// `-loop-cap=N`, default 64).
// Example (blue marble's octave loop, `scale > twice`), over an area where twice is
//   in [0.1, 0.2]: scale is exactly 1, 0.5, 0.25, 0.125, 0.0625; the condition is
//   surely true three times, undecided at 0.125 (turb_3 enters turb.done, %exited
//   becomes [0, 1]), surely false at 0.0625: the loop stops after 4 iterations and
//   the result is the blend of turb_3 and turb_4 -- both possible octave counts.
//
//===----------------------------------------------------------------------===//

#ifndef SLC_PASSES_LOOPCONVERSION_H
#define SLC_PASSES_LOOPCONVERSION_H

#include "ir/IR.h"

namespace slc {
namespace passes {

/// Converts every loop of \p M on a varying condition; returns whether any changed.
bool convertLoops(ir::Module &M);

} // namespace passes
} // namespace slc

#endif // SLC_PASSES_LOOPCONVERSION_H
