//===- DerivativeExpansion.h - Derivatives made explicit --------*- C++ -*-===//
//
// RenderMan defines derivatives as divided differences over the shading step:
//   Du(f) = (f(u+du, v) - f(u, v)) / du,   Dv(f) = (f(u, v+dv) - f(u, v)) / dv.
// The `dd` expansion (the default) evaluates every value marked by
// DerivativeAnalysis.h as three streams -- at (u,v), (u+du,v) and (u,v+dv) -- written
// out in the IR, so the emitter needs no special case: the shifted streams are copies
// of the marked slice whose inputs are `stream.u %x` / `stream.v %x` (the same global
// or parameter at the shifted point, supplied by the host; the emitted descriptor
// lists them), and Du/Dv/Deriv/area/calculatenormal become arithmetic on the streams:
//   Du(f)             = (f.u - f) / du          Dv(f) = (f.v - f) / dv
//   Deriv(f, g)       = Du(f)/Du(g) + Dv(f)/Dv(g)            (paper, section 3.3)
//   area(P)           = length(Du(P)*du ^ Dv(P)*dv) = length((P.u - P) ^ (P.v - P))
//   calculatenormal(P)= Du(P) ^ Dv(P), cast to normal (RenderMan's orientation for a
//                       right-handed surface; no orientation flip: slc has no
//                       "inside" attribute)
// where `du`, `dv` are the globals. Uniform values are the same in all streams and
// are never copied.
//
// Differences (IA and AA builds). f.u - f is not taken as the difference of the two
// streams' enclosures, whose independent errors add (both widths in IA, both error
// radii in bounded AA) and are then divided by du: it is built from the
// differences of f's operands by identities exact for real numbers,
//   d(a + b) = da + db,  d(a * b) = da * b.u + a * db (also dot, cross),
//   d(a / b) = (da - f db) / b.u,  d sin a = 2 cos(a + da/2) sin(da/2),
//   d cos a = -2 sin(a + da/2) sin(da/2),  d length a = da . (a.u + a) / (|a.u| + |a|),
//   d normalize a = (da - f d|a|) / |a.u|,  casts, components and triples of the
//   differences, transforms between named spaces (affine) of them as vectors,
// down to the inputs, where d(global) = `sub (stream.u %G), %G`, which the emitter
// turns into the host's difference of the global when the host gives one
// (slrt/abi.h delta_du / delta_dv; the sampler's comes from the surfaces' exact
// sum-to-product identity, sampler/Surface.h differenceFactor). Anything else (an
// op with regions, any other builtin, noise) is f.u - f. Point builds keep f.u - f
// (the reference values, bit for bit as before). Sound: each identity holds for the
// reals each enclosure contains, and every value keeps its own stream.
//
// Requires: details computed; inlined; runs before loop- and if-conversion (which
//   then convert the streams' loops and ifs like any other).
// Preserves: the main stream's values (the original ops stay; derivative calls are
//   replaced by the formulas above, which RenderMan defines them to be).
// Algorithm (per function, one walk in program order, region by region):
//   1. Marked varying parameters get `stream.u %p`, `stream.v %p` at entry; a marked
//      `global X` gets `stream.u`, `stream.v` of itself.
//   2. A marked op without regions is cloned twice right after itself, once with the
//      operands mapped to their u-streams and once to their v-streams.
//   3. An `if`/loop/light op with marked results and no derivative builtin inside is
//      cloned whole for each stream (three independent loops, as the paper suggests;
//      stores are dropped from the clones). One that contains a derivative builtin is
//      expanded in place: its regions are expanded recursively, each marked result
//      and iteration argument gets a u- and a v- companion (extra results, extra
//      iteration arguments with mapped inits, extra yielded values). A loop on a
//      varying condition then runs while any stream's condition holds, and each
//      stream's state advances only under its own condition (at a point: three
//      independent loops); a shifted stream's new state is selected where the body
//      computes it, so the body's later derivatives see the neighbour's state as it
//      left the loop (a SIMD renderer's inactive point). An in-place `if` passes its streams through the branch the
//      main stream takes (see "Not conservative" below).
//   4. A derivative builtin call is replaced by its formula; its result is the same
//      in all streams (second differences are taken as zero). In IA and AA builds
//      the steps f.u - f of the formulas are the differences below.
// Why sound (in RenderMan's sense): each shifted stream evaluates exactly the ops the
//   main stream evaluates, on the shifted inputs, so f.u is f at (u+du, v) for every
//   marked f; the analysis guarantees every varying input of a marked value is marked
//   and so has streams.
//   5. filterstep(edge, s[, "width", w]) over s's own width (the lowering's
//      `filterstep.fff_`) becomes filterstep.ffff_(edge, s - W/2, s + W/2) with
//      W = (|s.u - s| + |s.v - s|) * w (expandFilterstep, shared with ad).
// Not conservative / not done: a derivative taken inside a varying `if` whose
//   shifted point takes the other branch uses the main point's branch;
//   texture/environment/shadow/bump keep their calls (their filter widths are not
//   yet rewritten to explicit streams; a warning says so).
//
// The `ad` expansion (-deriv=ad, DerivativeExpansionAD.cpp) computes true partial
// derivatives by forward-mode automatic differentiation over the same marked values:
// each gets companions x.du = dx/du and x.dv = dx/dv, by the chain rule per op
// (add/sub/neg linear; mul, dot, cross product rule; div quotient rule; mod;
// extract/insert/triple/cast; transform of a point's derivative as a vector;
// blend/select pass the chosen companion; comparisons and weights have derivative 0
// almost everywhere) and per builtin (sin cos tan asin acos atan exp log sqrt
// inversesqrt abs radians degrees pow min max clamp mix length distance
// normalize, noise of a float or a point through the runtime's gradient (the internal
// calls noisegrad.ff / noisegrad.vp); floor ceil round step sign cellnoise: 0). Inputs: u, v seed 1/0, P seeds dPdu/dPdv, other
// globals and parameters `input.du %x` / `input.dv %x` (supplied by the host; L,
// Cl, Ol, set per light inside illuminance, have none: the fallback). A
// builtin without a rule (vector-valued and periodic noise, and any other) is
// the conservative fallback: its derivative is `unbounded` (the whole real line over
// an area), with a warning naming it. Control flow: companions of if results and
// loop-carried values are extra results / iteration arguments; the derivative is
// that of the path the point takes. Du(f) = f.du, Dv(f) = f.dv, Deriv as above,
// area(P) = length(P.du*du ^ P.dv*dv), calculatenormal(P) = P.du ^ P.dv, and
// filterstep's width (|s.du du| + |s.dv dv|) * w.
// The lowering leaves the derivative builtins as calls in every mode and every
// mode's pipeline runs this pass (passes/Pipeline.cpp): it is the only expansion.
// Example:
//   %P = global P : varying point               %P  = global P : varying point
//   %a = call @area(%P) : varying float   ==>   %Pu = stream.u %P : varying point
//                                               %Pv = stream.v %P : varying point
//                                               %eu = sub %Pu, %P ; %ev = sub %Pv, %P
//                                               %c  = cross %eu, %ev
//                                               %a  = call @length(%c) : varying float
//
//===----------------------------------------------------------------------===//

#ifndef SLC_PASSES_DERIVATIVEEXPANSION_H
#define SLC_PASSES_DERIVATIVEEXPANSION_H

#include "ir/IR.h"
#include "passes/PassManager.h"

#include "llvm/ADT/STLFunctionalExtras.h"

namespace slc {
namespace ir {
class IRBuilder;
}
namespace passes {

/// Expands the derivatives of \p M (dd, or ad when M.config().ad()), of every
/// varying value under \p Opts.ForceDerivs; returns whether anything changed.
bool expandDerivatives(ir::Module &M, const PassOptions &Opts = {});

/// The `ad` expansion alone (DerivativeExpansionAD.cpp).
bool expandDerivativesAD(ir::Module &M, const PassOptions &Opts = {});

/// Is \p O the call the lowering leaves for filterstep over its argument's own
/// width, `filterstep.fff_(edge, s)` or `filterstep.fff_(edge, s, "width", w)`?
bool isImplicitFilterstep(const ir::Op &O);

/// Both expansions' formula for such a call, built at \p B:
///   filterstep(edge, s - W/2, s + W/2),  W = (|Step(u)| + |Step(v)|) * w
/// where Step(u) is s's change over the step du (dd: s.u - s; ad: ds/du * du) and
/// w is 1 when no "width" is given. Returns the new `filterstep.ffff_` value.
ir::Value *expandFilterstep(ir::IRBuilder &B, const ir::Op &Call,
                            llvm::function_ref<ir::Value *(bool InU)> Step);

} // namespace passes
} // namespace slc

#endif // SLC_PASSES_DERIVATIVEEXPANSION_H
