//===- DerivativeExpansion.cpp - Divided-difference streams ----------------===//
//
// The `dd` expansion of DerivativeExpansion.h. Two value maps (u-stream, v-stream)
// are filled in program order; cloneOp() both copies an op and extends the map with
// the copy's results, which is exactly "the same op on the shifted stream".
//
//===----------------------------------------------------------------------===//

#include "passes/DerivativeExpansion.h"

#include "passes/DerivativeAnalysis.h"
#include "passes/PassManager.h"

#include "ir/IRBuilder.h"

#include "llvm/Support/raw_ostream.h"

namespace slc {
namespace passes {

using namespace ir;

namespace {

enum class Stream { U, V };

/// Derivative builtins whose calls this pass rewrites.
enum class DerivBuiltin { None, Du, Dv, Deriv, Area, CalculateNormal, Filterstep };

DerivBuiltin classify(const Op &O) {
  if (O.code() != OpCode::Call)
    return DerivBuiltin::None;
  llvm::StringRef N = builtinBaseName(O.symbol());
  if (N == "Du" && O.numOperands() == 1)
    return DerivBuiltin::Du;
  if (N == "Dv" && O.numOperands() == 1)
    return DerivBuiltin::Dv;
  if (N == "Deriv" && O.numOperands() == 2)
    return DerivBuiltin::Deriv;
  if (N == "area" && O.numOperands() == 1)
    return DerivBuiltin::Area;
  if (N == "calculatenormal" && O.numOperands() == 1)
    return DerivBuiltin::CalculateNormal;
  if (isImplicitFilterstep(O))
    return DerivBuiltin::Filterstep;
  return DerivBuiltin::None;
}

bool containsDerivativeCall(Op &Root) {
  bool Found = false;
  Root.walk([&](Op &O) {
    Found |= O.code() == OpCode::Call && derivativeUseOfCall(O).any();
  });
  return Found;
}

/// Removes stores (and loop-cap notes) from a stream copy: only the main stream
/// writes outputs.
void stripStores(Region &R) {
  for (auto It = R.ops().begin(); It != R.ops().end();) {
    Op &O = **It++;
    if (O.code() == OpCode::StoreGlobal || O.code() == OpCode::StoreOutput ||
        O.code() == OpCode::LoopCapHit) {
      R.remove(&O);
      continue;
    }
    for (unsigned I = 0; I < O.numRegions(); ++I)
      stripStores(O.region(I));
  }
}

class FuncExpander {
public:
  FuncExpander(Func &F, DerivativeInfo Info) : F(F), Info(std::move(Info)) {}

  bool run() {
    streamParams();
    expandRegion(F.body());
    for (const std::string &G : this->Info.ImplicitGlobals)
      warn(nullptr, "the implicit derivatives of global '" + G +
                        "' (texture/bump without coordinates) are not expanded");
    return Changed;
  }

private:
  ValueMap &map(Stream S) { return S == Stream::U ? MapU : MapV; }

  Value *streamOf(Value *V, Stream S) {
    ValueMap &M = map(S);
    auto It = M.find(V);
    return It == M.end() ? V : It->second;
  }

  bool needsStreams(const Value *V) const { return V->isVarying() && Info.isMarked(V); }

  void streamParams() {
    IRBuilder B(F.body(), F.body().ops().begin());
    for (unsigned I = 0; I < F.numParams(); ++I) {
      Value *P = F.paramValue(I);
      if (!needsStreams(P) || F.param(I).IsOutput)
        continue;
      MapU[P] = named(B.op(OpCode::StreamU, {P}), P, ".u");
      MapV[P] = named(B.op(OpCode::StreamV, {P}), P, ".v");
      Changed = true;
    }
  }

  static Value *named(Value *New, const Value *Old, const char *Suffix) {
    if (!Old->name().empty())
      New->setName(Old->name() + Suffix);
    return New;
  }

  void expandRegion(Region &R) {
    std::vector<Op *> Ops;
    for (auto &O : R.ops())
      Ops.push_back(O.get());
    for (Op *O : Ops)
      expandOp(*O);
  }

  bool anyResultMarked(const Op &O) const {
    for (unsigned I = 0; I < O.numResults(); ++I)
      if (needsStreams(O.result(I)))
        return true;
    return false;
  }

  void expandOp(Op &O) {
    if (DerivBuiltin D = classify(O); D != DerivBuiltin::None)
      return replaceDerivativeCall(O, D);
    if (O.code() == OpCode::Call && derivativeUseOfCall(O).any())
      warn(&O, "the derivatives '" + O.symbol() + "' consumes are not expanded");
    if (O.numRegions() && containsDerivativeCall(O))
      return expandInPlace(O);
    if (!anyResultMarked(O))
      return;
    if (O.code() == OpCode::Global)
      return streamGlobal(O);
    if (O.code() == OpCode::StreamU || O.code() == OpCode::StreamV ||
        O.code() == OpCode::InputDu || O.code() == OpCode::InputDv)
      return; // already a shifted input: its own streams are itself (as Du's result)
    cloneForStreams(O);
  }

  void streamGlobal(Op &O) {
    Region &R = *O.parent();
    IRBuilder B(R, std::next(R.find(&O)));
    B.setLoc(O.loc());
    MapU[O.result()] = named(B.op(OpCode::StreamU, {O.result()}), O.result(), ".u");
    MapV[O.result()] = named(B.op(OpCode::StreamV, {O.result()}), O.result(), ".v");
    Changed = true;
  }

  /// Steps 2 and 3 (whole copies): cloneOp maps operands through the stream's map
  /// and adds the copy's results to it.
  void cloneForStreams(Op &O) {
    Region &R = *O.parent();
    auto After = std::next(R.find(&O));
    for (Stream S : {Stream::U, Stream::V}) {
      std::unique_ptr<Op> Copy = cloneOp(O, &F, map(S));
      for (unsigned I = 0; I < Copy->numRegions(); ++I)
        stripStores(Copy->region(I));
      for (unsigned I = 0; I < Copy->numResults(); ++I)
        named(Copy->result(I), O.result(I), S == Stream::U ? ".u" : ".v");
      R.insert(After, std::move(Copy));
    }
    Changed = true;
  }

  //===-- in-place expansion of region ops --------------------------------===//

  void expandInPlace(Op &O) {
    if (O.code() == OpCode::If)
      return expandIfInPlace(O);
    expandIteratingInPlace(O);
  }

  void expandIfInPlace(Op &O) {
    expandRegion(O.region(0));
    expandRegion(O.region(1));
    unsigned N = O.numResults();
    for (unsigned I = 0; I < N; ++I) {
      if (!needsStreams(O.result(I)))
        continue;
      for (Stream S : {Stream::U, Stream::V}) {
        Value *R = named(O.addResult(O.result(I)->type()), O.result(I),
                         S == Stream::U ? ".u" : ".v");
        map(S)[O.result(I)] = R;
        for (unsigned Reg = 0; Reg < 2; ++Reg) {
          Op *Y = O.region(Reg).terminator();
          Y->addOperand(streamOf(Y->operand(I), S));
        }
      }
    }
    Changed = true;
  }

  /// Loops and light ops: companions for the marked iteration arguments first (so
  /// the regions see them), then the regions, then the extra yielded values.
  void expandIteratingInPlace(Op &O) {
    unsigned N = O.numIterArgs();
    std::vector<std::pair<unsigned, Stream>> Added;
    for (unsigned I = 0; I < N; ++I) {
      if (!needsStreams(O.iterArg(I)))
        continue;
      for (Stream S : {Stream::U, Stream::V}) {
        const char *Suffix = S == Stream::U ? ".u" : ".v";
        O.addOperand(streamOf(O.operand(O.numFixedOperands() + I), S));
        Value *Arg = O.addIterArg(O.iterArg(I)->type());
        Value *Res = O.addResult(O.result(I)->type());
        map(S)[O.iterArg(I)] = named(Arg, O.iterArg(I), Suffix);
        map(S)[O.result(I)] = named(Res, O.result(I), Suffix);
        Added.push_back({I, S});
      }
    }
    for (unsigned R = 0; R < O.numRegions(); ++R)
      expandRegion(O.region(R));
    Op *Y = O.region(O.numRegions() - 1).terminator();
    for (auto [I, S] : Added)
      Y->addOperand(streamOf(Y->operand(I), S));
    if (O.code() == OpCode::Loop && !Added.empty())
      giveStreamsTheirTripCounts(O, N, Added);
    Changed = true;
  }

  /// Each stream of an in-place loop iterates as often as its own loop would: the
  /// loop runs while any stream's condition holds, and each stream's state (the
  /// main one: all original arguments) advances only while its own condition does:
  ///   condition (c || c.u || c.v);  body: x' -> select c_s, x', x
  /// At a point this is exactly three independent loops.
  void giveStreamsTheirTripCounts(Op &L, unsigned NumOrig,
                                  const std::vector<std::pair<unsigned, Stream>> &Added) {
    Op *Cond = L.region(0).terminator();
    Value *C = Cond->operand(0);
    if (!C->isVarying())
      return; // the same trip count everywhere
    // The body cannot see the condition region's values: recompute them first.
    Region &Body = L.region(1);
    ValueMap Copy;
    auto First = Body.ops().begin();
    for (auto &CondOp : L.region(0).ops())
      if (!CondOp->isTerminator())
        Body.insert(First, cloneOp(*CondOp, &F, Copy));
    auto Mapped = [&](Value *V) {
      auto It = Copy.find(V);
      return It == Copy.end() ? V : It->second;
    };
    Value *Own[3] = {Mapped(C), Mapped(streamOf(C, Stream::U)),
                     Mapped(streamOf(C, Stream::V))};
    IRBuilder CB(L.region(0), L.region(0).find(Cond));
    CB.setLoc(Cond->loc());
    Value *Any = CB.cmp(OpCode::BoolOr, CB.cmp(OpCode::BoolOr, C, streamOf(C, Stream::U)),
                        streamOf(C, Stream::V));
    Cond->setOperand(0, Any);
    Op *Y = Body.terminator();
    IRBuilder BB(Body, Body.find(Y));
    BB.setLoc(L.loc());
    std::vector<Value *> MainNext;
    for (unsigned I = 0; I < NumOrig; ++I) {
      MainNext.push_back(Y->operand(I));
      Y->setOperand(I, BB.select(Own[0], Y->operand(I), L.iterArg(I)));
    }
    // A shifted stream's new state is selected right where the body computes it,
    // so that the body's later uses (a derivative after the assignment) see what
    // the neighbour holds: once its own condition fails, its state as it left
    // the loop (a SIMD renderer's inactive point), not one step more.
    for (unsigned K = 0; K < Added.size(); ++K) {
      unsigned Pos = NumOrig + K;
      Value *Mine = Own[Added[K].second == Stream::U ? 1 : 2];
      Value *Next = Y->operand(Pos);
      Op *Def = Next->owner();
      // (A state that has no stream of its own is the main value: left alone.)
      if (!Def || Def->parent() != &Body || Next == MainNext[Added[K].first] ||
          !usedBesides(Body, Next, Y)) {
        Y->setOperand(Pos, BB.select(Mine, Next, L.iterArg(Pos)));
        continue;
      }
      IRBuilder SB(Body, std::next(Body.find(Def)));
      SB.setLoc(L.loc());
      Value *Sel = SB.select(Mine, Next, L.iterArg(Pos));
      replaceAllUsesWith(F, Next, Sel);
      Sel->owner()->setOperand(1, Next);
    }
  }

  /// Does an op of \p R (or nested in it) other than \p Except use \p V?
  static bool usedBesides(Region &R, const Value *V, const Op *Except) {
    bool Used = false;
    auto Visit = [&](Op &X) {
      if (&X != Except)
        for (Value *Operand : X.operands())
          Used |= Operand == V;
    };
    for (auto &O : R.ops()) {
      Visit(*O);
      O->walk(Visit);
    }
    return Used;
  }

  //===-- derivative builtins ---------------------------------------------===//

  /// (f.s - f) / d, where d is du or dv; zero for a uniform f.
  Value *divided(IRBuilder &B, Value *Fv, Stream S) {
    Value *Step = B.global(S == Stream::U ? "du" : "dv");
    return B.div(B.sub(streamOf(Fv, S), Fv), Step);
  }

  Value *difference(IRBuilder &B, Value *Fv, Stream S) {
    return B.sub(streamOf(Fv, S), Fv);
  }

  Value *zeroOf(IRBuilder &B, const Type &T) {
    if (T.isTriple())
      return B.constantTriple(T.Kind, 0, 0, 0);
    return B.constant(0.0);
  }

  Value *castTo(IRBuilder &B, Value *V, const Type &T) {
    if (V->type().sameShape(T))
      return V;
    return B.cast(V, T.Kind);
  }

  Value *formula(IRBuilder &B, Op &O, DerivBuiltin D) {
    if (D == DerivBuiltin::Filterstep)
      return expandFilterstep(
          B, O, [&](bool InU) { return difference(B, O.operand(1), InU ? Stream::U : Stream::V); });
    const Type &T = O.result()->type();
    Value *X = O.operand(0);
    bool Uniform =
        !X->isVarying() && (D != DerivBuiltin::Deriv || !O.operand(1)->isVarying());
    if (Uniform)
      return zeroOf(B, T);
    switch (D) {
    case DerivBuiltin::Du:
      return castTo(B, divided(B, X, Stream::U), T);
    case DerivBuiltin::Dv:
      return castTo(B, divided(B, X, Stream::V), T);
    case DerivBuiltin::Deriv: {
      Value *G = O.operand(1);
      Value *A = B.div(divided(B, X, Stream::U), divided(B, G, Stream::U));
      Value *C = B.div(divided(B, X, Stream::V), divided(B, G, Stream::V));
      return castTo(B, B.add(A, C), T);
    }
    case DerivBuiltin::Area: {
      Value *N = B.cross(difference(B, X, Stream::U), difference(B, X, Stream::V));
      return B.call("length.fv", {castTo(B, N, Type(TypeKind::Vector))},
                    Type(TypeKind::Float));
    }
    case DerivBuiltin::CalculateNormal:
      return castTo(B, B.cross(divided(B, X, Stream::U), divided(B, X, Stream::V)), T);
    case DerivBuiltin::None:
    case DerivBuiltin::Filterstep:
      break;
    }
    return nullptr;
  }

  void replaceDerivativeCall(Op &O, DerivBuiltin D) {
    Region &R = *O.parent();
    IRBuilder B(R, R.find(&O));
    B.setLoc(O.loc());
    Value *New = formula(B, O, D);
    if (!O.result()->name().empty())
      New->setName(O.result()->name());
    replaceAllUsesWith(F, O.result(), New);
    R.remove(&O);
    Changed = true;
  }

  void warn(const Op *O, const std::string &Msg) {
    passWarning("derivative-expansion", F, O, Msg);
  }

  Func &F;
  DerivativeInfo Info;
  ValueMap MapU, MapV;
  bool Changed = false;
};

} // namespace

bool isImplicitFilterstep(const Op &O) {
  return O.code() == OpCode::Call && O.symbol() == "filterstep.fff_" &&
         (O.numOperands() == 2 || O.numOperands() == 4);
}

Value *expandFilterstep(IRBuilder &B, const Op &Call,
                        llvm::function_ref<Value *(bool InU)> Step) {
  Type FT(TypeKind::Float);
  Value *S = Call.operand(1);
  Value *Wu = B.call("abs.ff", {Step(true)}, FT);
  Value *Wv = B.call("abs.ff", {Step(false)}, FT);
  Value *W = B.add(Wu, Wv);
  if (Call.numOperands() == 4)
    W = B.mul(W, Call.operand(3));
  Value *Half = B.mul(W, B.constant(0.5));
  return B.call("filterstep.ffff_", {Call.operand(0), B.sub(S, Half), B.add(S, Half)}, FT);
}

bool expandDerivatives(Module &M, const PassOptions &Opts) {
  if (M.config().ad())
    return expandDerivativesAD(M, Opts);
  bool Changed = false;
  for (auto &F : M.funcs())
    Changed |= FuncExpander(*F, analyzeDerivatives(*F, Opts.ForceDerivs))
                   .run();
  return Changed;
}

} // namespace passes
} // namespace slc
