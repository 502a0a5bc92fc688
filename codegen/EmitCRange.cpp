//===- codegen/EmitCRange.cpp - What only the range modes emit --------------===//
//
// The interval and affine modes (docs/codegen.md, "Range modes") differ from
// point mode in four places the emitter handles here:
//   - uniform values stay double / slrt_vec3 and become ranges only where a range
//     operation reads them (convert, lift);
//   - the weighted `if` (an `if` on a varying float weight, paper 3.1):
//       slrt_interval w = range(c);
//       if (w.lo > 0.5) { then only } else if (w.hi < 0.5) { else only }
//       else { then into t, else into e; results = blend(c, t, e) }
//     or, when a region holds another weighted if (so that code size stays linear
//     in the source), the same decision through two run flags. The thresholds are
//     the paper's `min >= 1` / `max <= 0` made robust to outward rounding: at
//     every single point a weight is exactly 0 or 1 (comparisons are steps, and /
//     or / not are exact on {0, 1}), so a range whose low end is above 1/2 holds
//     only points of weight 1 and one whose high end is below 1/2 only points of
//     weight 0 -- whereas an interval product of 0 and 1 may come out as
//     [0, 2^-1022] and would never be "<= 0";
//   - globals whose state field has another type than the IR value (du, dv are
//     doubles in the range state; E is a range that must be a point);
//   - bounded affine forms: the slots after e_u and e_v start fresh noise symbols
//     for the values assignSlots chooses.
//
//===----------------------------------------------------------------------===//

#include "codegen/EmitCInternal.h"

#include <algorithm>

namespace slc {
namespace codegen {

using ir::OpCode;

std::string Emitter::convert(const std::string &Expr, const ir::Type &From,
                             const ir::Type &To) {
  if (!range() || From.isVarying() || !To.isVarying() || To.isString())
    return Expr;
  std::string P = Mode.Prefix, P3 = Mode.TriplePrefix;
  if (From.isArray() || To.isArray()) {
    fail(std::string("a uniform array used as a varying one is not supported in ") +
         Mode.Name + " mode");
    return Expr;
  }
  switch (To.Kind) {
  case ir::TypeKind::Float:
  case ir::TypeKind::Bool:
    return P + "const(" + Expr + ")";
  case ir::TypeKind::Matrix:
    fail(std::string("varying matrices are not supported in ") + Mode.Name + " mode");
    return Expr;
  default:
    return P3 + "const((" + Expr + ").x, (" + Expr + ").y, (" + Expr + ").z)";
  }
}

std::string Emitter::lift(const ir::Value *V) {
  return convert(name(V), V->type(), V->type().withDetail(ir::Detail::Varying));
}

std::string Emitter::rangeOf(const std::string &Expr) {
  return std::string(Mode.Prefix) + "range(" + Expr + ")";
}

std::string Emitter::blendExpr(const std::string &W, const ir::Type &T,
                               const std::string &A, const std::string &B) {
  if (T.isFloat())
    return std::string(Mode.Prefix) + "blend(" + W + ", " + A + ", " + B + ")";
  if (T.isTriple())
    return std::string(Mode.Prefix) + "v3_blend(" + W + ", " + A + ", " + B + ")";
  fail(std::string("a weighted if yielding a ") + ir::kindName(T.Kind) +
       (T.isArray() ? " array" : "") + " is not supported in " + Mode.Name + " mode");
  return A;
}

/// Range-state fields that are plain doubles (ir/Globals.def, slrt/abi.h).
static bool isDoubleField(const std::string &Sym) {
  const ir::GlobalInfo *G = ir::lookupGlobal(Sym);
  return G && G->RangeDouble;
}

std::string Emitter::globalRead(const std::string &Field, const std::string &Sym,
                                const ir::Type &T) {
  if (!range())
    return Field;
  if (isDoubleField(Sym))
    return convert(Field, T.withDetail(ir::Detail::Uniform), T);
  if (T.isVarying())
    return Field;
  // A uniform global in a range field (E): the host guarantees a single point.
  if (T.isTriple())
    return std::string(Mode.Prefix) + "v3_centre(" + Field + ")";
  return "slrt_ia_mid(" + rangeOf(Field) + ")";
}

std::string Emitter::entireOf(const ir::Type &T) {
  if (!range() && T.isVarying() && (T.isFloat() || T.isTriple())) {
    // Point mode (-deriv=ad's fallback derivative): the value is unknown at the
    // point, so it is NaN, which propagates to the outputs (the soundness test
    // counts NaN point values apart: they assert nothing).
    if (T.isFloat())
      return "NAN";
    return "slrt_v3_splat(NAN)";
  }
  if (!range() || !T.isVarying()) {
    fail("'unbounded' of a uniform value cannot be emitted");
    return "0";
  }
  if (T.isFloat())
    return std::string(Mode.Prefix) + "entire_f()";
  if (T.isTriple())
    return std::string(Mode.Prefix) + "entire_v3()";
  fail(std::string("'unbounded' of a ") + ir::kindName(T.Kind) + " is not supported");
  return "0";
}

/// True when \p R (or a region nested in it) holds an `if` on a varying weight.
static bool holdsWeightedIf(const ir::Region &R) {
  for (const auto &O : R.ops()) {
    if (O->code() == OpCode::If && O->operand(0)->isVarying())
      return true;
    for (unsigned I = 0; I < O->numRegions(); ++I)
      if (holdsWeightedIf(O->region(I)))
        return true;
  }
  return false;
}

/// Temporaries for one path's yields of a weighted if.
static std::vector<Target> pathTargets(Emitter &E, const ir::Op &O, const char *Tag) {
  std::vector<Target> T;
  for (unsigned I = 0; I < O.numResults(); ++I) {
    std::string N = E.name(O.result(I)) + "_" + Tag;
    E.declareVar(N, O.result(I)->type());
    T.push_back({N, O.result(I)->type()});
  }
  return T;
}

void Emitter::emitWeightedIf(const ir::Op &O) {
  std::vector<Target> Results = declareResults(O);
  std::string C = name(O.operand(0));
  std::string W = "w" + std::to_string(TmpCounter++);
  line("{");
  ++Indent;
  line("slrt_interval " + W + " = " + rangeOf(C) + ";");
  ++VaryingControl;
  if (holdsWeightedIf(O.region(0)) || holdsWeightedIf(O.region(1))) {
    emitWeightedIfFlags(O, W);
  } else {
    line("if (" + W + ".lo > 0.5) {");
    ++Indent;
    emitRegion(O.region(0), &Results);
    --Indent;
    line("} else if (" + W + ".hi < 0.5) {");
    ++Indent;
    emitRegion(O.region(1), &Results);
    --Indent;
    line("} else {");
    ++Indent;
    std::vector<Target> Then = pathTargets(*this, O, "then");
    std::vector<Target> Else = pathTargets(*this, O, "else");
    emitRegion(O.region(0), &Then);
    emitRegion(O.region(1), &Else);
    for (unsigned I = 0; I < Results.size(); ++I)
      line(Results[I].Name + " = " +
           blendExpr(C, Results[I].Ty, Then[I].Name, Else[I].Name) + ";");
    --Indent;
    line("}");
  }
  --VaryingControl;
  --Indent;
  line("}");
  markUnusedResults(O);
}

/// The same decision without emitting a region twice: `then` runs unless the
/// weight is surely 0, `else` unless it is surely 1, and the results are the one
/// path's yields or their blend.
void Emitter::emitWeightedIfFlags(const ir::Op &O, const std::string &W) {
  line("int " + W + "_then = !(" + W + ".hi < 0.5), " + W + "_else = !(" + W +
       ".lo > 0.5);");
  std::vector<Target> Then = pathTargets(*this, O, "then");
  std::vector<Target> Else = pathTargets(*this, O, "else");
  line("if (" + W + "_then) {");
  ++Indent;
  emitRegion(O.region(0), &Then);
  --Indent;
  line("}");
  line("if (" + W + "_else) {");
  ++Indent;
  emitRegion(O.region(1), &Else);
  --Indent;
  line("}");
  std::string C = name(O.operand(0));
  std::vector<Target> Results;
  for (unsigned I = 0; I < O.numResults(); ++I)
    Results.push_back({name(O.result(I)), O.result(I)->type()});
  line("if (" + W + "_then && " + W + "_else) {");
  ++Indent;
  for (unsigned I = 0; I < Results.size(); ++I)
    line(Results[I].Name + " = " +
         blendExpr(C, Results[I].Ty, Then[I].Name, Else[I].Name) + ";");
  --Indent;
  line("} else if (" + W + "_then) {");
  ++Indent;
  assignAll(Results, Then);
  --Indent;
  line("} else {");
  ++Indent;
  assignAll(Results, Else);
  --Indent;
  line("}");
}

/// Candidate values for a fresh symbol: varying nonaffine floats whose op runs at
/// most once per evaluation (not inside a loop or light loop: DESIGN 11, a slot
/// restarted in iteration k+1 while iteration k's value is live would identify
/// two independent errors).
static void collectCandidates(const ir::Region &R,
                              std::vector<std::pair<unsigned, const ir::Value *>> &Out,
                              const llvm::DenseMap<const ir::Value *, unsigned> &Uses) {
  for (const auto &O : R.ops()) {
    if (ir::isIterating(O->code()))
      continue;
    for (unsigned I = 0; I < O->numRegions(); ++I)
      collectCandidates(O->region(I), Out, Uses);
    if (O->info().Affine != ir::AffineClass::N || O->numResults() != 1)
      continue;
    const ir::Value *V = O->result();
    if (!V->isVarying() || !V->type().isFloat() || V->type().isArray())
      continue;
    auto It = Uses.find(V);
    unsigned N = It == Uses.end() ? 0 : It->second;
    if (N > 1)
      Out.push_back({N, V});
  }
}

static void countAllUses(const ir::Region &R,
                         llvm::DenseMap<const ir::Value *, unsigned> &Uses) {
  for (const auto &O : R.ops()) {
    for (ir::Value *V : O->operands())
      ++Uses[V];
    for (unsigned I = 0; I < O->numRegions(); ++I)
      countAllUses(O->region(I), Uses);
  }
}

void Emitter::assignSlots() {
  if (Mode.AASymbols <= 2 || Opts.Arith.Slots == SlotPolicy::None)
    return;
  llvm::DenseMap<const ir::Value *, unsigned> Uses;
  countAllUses(F.body(), Uses);
  std::vector<std::pair<unsigned, const ir::Value *>> Cands;
  collectCandidates(F.body(), Cands, Uses);
  // Largest fan-out first; ties in program order.
  std::vector<unsigned> Order(Cands.size());
  for (unsigned I = 0; I < Order.size(); ++I)
    Order[I] = I;
  std::sort(Order.begin(), Order.end(), [&](unsigned A, unsigned B) {
    return Cands[A].first != Cands[B].first ? Cands[A].first > Cands[B].first : A < B;
  });
  unsigned Slot = 2;
  for (unsigned I : Order) {
    if (Slot >= unsigned(Mode.AASymbols))
      break;
    FreshSlot[Cands[I].second] = Slot++;
  }
}

void Emitter::emitFresh(const ir::Value *V) {
  auto It = FreshSlot.find(V);
  if (It == FreshSlot.end())
    return;
  line(name(V) + " = slrt_aa_fresh(" + name(V) + ", " + std::to_string(It->second) + ");");
}

} // namespace codegen
} // namespace slc
