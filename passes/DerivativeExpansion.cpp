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

#include <map>
#include <set>
#include <tuple>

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
  FuncExpander(Func &F, DerivativeInfo Info, bool Differences)
      : F(F), Info(std::move(Info)), Differences(Differences) {}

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
    return B.div(difference(B, Fv, S), Step);
  }

  /// f.s - f: in range modes by the difference rules (delta), else the streams'
  /// difference.
  Value *difference(IRBuilder &B, Value *Fv, Stream S) {
    if (Differences) {
      Value *D = delta(B, Fv, S);
      return D ? D : zeroOf(B, Fv->type());
    }
    return B.sub(streamOf(Fv, S), Fv);
  }

  //===-- differences (range modes) ---------------------------------------===//
  //
  // delta(x) = x.s - x, built from x's operands' differences where an identity
  // gives it without subtracting two independently rounded enclosures:
  //   a + b, a - b, -a          da + db, da - db, -da
  //   a * b, dot, cross         da * b.s + a * db   (dot / cross of the same terms)
  //   a / b                     (da - x * db) / b.s
  //   cast, extract, triple     of the differences
  //   transform (named spaces)  the transform of the difference as a vector
  //   sin a                     2 cos(a + da/2) sin(da/2)
  //   cos a                     -2 sin(a + da/2) sin(da/2)
  //   length a                  dot(da, a.s + a) / (|a.s| + |a|)
  //   normalize a               (da - x dlength(a)) / |a.s|
  // (exact for real numbers; x.s is the op on the shifted stream, which the
  // expansion has built). Anything else -- a global or parameter, an op with
  // regions, any other builtin -- is x.s - x; for a global the emitter then reads
  // the host's difference when it gives one (codegen: emitHostDifference). A
  // uniform value or one with no stream has difference 0 (null here).

  Value *delta(IRBuilder &B, Value *X, Stream S) {
    if (!X->isVarying() || streamOf(X, S) == X)
      return nullptr;
    auto Key = std::make_tuple(X, S == Stream::U, &B.region());
    if (auto It = Deltas.find(Key); It != Deltas.end())
      return It->second;
    Value *D = deltaRule(B, X, S);
    if (D) {
      ++Steps.Rules;
    } else {
      D = B.sub(streamOf(X, S), X);
      // Loose unless it is a global's (the host's difference) or a parameter's.
      Op *Def = X->owner();
      if (Def && Def->code() != OpCode::Global)
        Loose.insert(D);
      ++(Def && Def->code() == OpCode::Global ? Steps.Globals : Steps.Streams);
    }
    Deltas[Key] = D;
    return D;
  }

  /// Whether a difference was taken as f.u - f of a value that is not an input
  /// (noise, abs, a loop's result, ...): its enclosure carries both streams' own
  /// errors, so a product rule on it (da * b.u) multiplies that width by b.u's,
  /// which loses against f.u - f itself. The nonlinear rules need every operand's
  /// difference tight; the linear ones never lose.
  bool loose(Value *D) const { return D && Loose.count(D); }

  Value *orZero(IRBuilder &B, Value *D, const Type &T) { return D ? D : zeroOf(B, T); }
  Value *looseIf(Value *D, bool IsLoose) {
    if (IsLoose)
      Loose.insert(D);
    return D;
  }

  Value *deltaRule(IRBuilder &B, Value *X, Stream S) {
    Op *O = X->owner();
    if (!O || O->numRegions() || O->numResults() != 1)
      return nullptr;
    auto Op0 = [&] { return O->operand(0); };
    auto D = [&](unsigned I) { return delta(B, O->operand(I), S); };
    // A nonlinear rule only on tight operand differences (loose()).
    auto AnyLoose = [&] {
      bool L = false;
      for (unsigned I = 0; I < O->numOperands(); ++I)
        L |= loose(D(I));
      return L;
    };
    auto Sh = [&](unsigned I) { return streamOf(O->operand(I), S); };
    switch (O->code()) {
    case OpCode::Add:
    case OpCode::Sub: {
      Value *A = D(0), *C = D(1);
      if (!A && !C)
        return zeroOf(B, X->type());
      Value *R = O->code() == OpCode::Add
                     ? (!A ? C : !C ? A : B.add(A, C))
                     : (!C ? A : !A ? B.neg(C) : B.sub(A, C));
      return looseIf(castTo(B, R, X->type()), loose(A) || loose(C));
    }
    case OpCode::Neg: {
      Value *A = D(0);
      return A ? looseIf(B.neg(A), loose(A)) : zeroOf(B, X->type());
    }
    case OpCode::Mul:
    case OpCode::Dot:
    case OpCode::Cross: {
      if (O->numOperands() != 2 || AnyLoose())
        return nullptr;
      Value *A = D(0), *C = D(1);
      auto Prod = [&](Value *L, Value *R) { return B.op(O->code(), {L, R}); };
      Value *T1 = A ? Prod(A, Sh(1)) : nullptr;
      Value *T2 = C ? Prod(O->operand(0), C) : nullptr;
      if (!T1 && !T2)
        return zeroOf(B, X->type());
      return castTo(B, !T1 ? T2 : !T2 ? T1 : B.add(T1, T2), X->type());
    }
    case OpCode::Div: {
      if (AnyLoose())
        return nullptr;
      Value *A = D(0), *C = D(1);
      if (!A && !C)
        return zeroOf(B, X->type());
      Value *Num = !C ? A : !A ? B.neg(B.mul(X, C)) : B.sub(A, B.mul(X, C));
      return castTo(B, B.div(Num, Sh(1)), X->type());
    }
    case OpCode::Cast:
    case OpCode::Extract: {
      Value *A = D(0);
      if (!A)
        return zeroOf(B, X->type());
      if (O->code() == OpCode::Cast)
        return looseIf(B.cast(A, X->type().Kind), loose(A));
      std::vector<Value *> Ops = {A};
      for (unsigned I = 1; I < O->numOperands(); ++I)
        Ops.push_back(O->operand(I));
      return looseIf(B.op(OpCode::Extract, Ops), loose(A));
    }
    case OpCode::Triple: {
      Value *C[3];
      for (unsigned I = 0; I < 3; ++I)
        C[I] = orZero(B, D(I), O->operand(I)->type());
      return looseIf(B.triple(X->type().Kind, C[0], C[1], C[2]), AnyLoose());
    }
    case OpCode::Transform: {
      // Between named spaces (all affine: the host's world, object, shader and
      // camera; an unknown name is the identity): d(M x + t) = M dx, a point's
      // difference moving as a vector. A matrix operand may be projective: none.
      unsigned Last = O->numOperands() - 1;
      for (unsigned I = 0; I < Last; ++I)
        if (O->operand(I)->type().Kind != TypeKind::String)
          return nullptr;
      Value *A = D(Last);
      if (!A)
        return zeroOf(B, X->type());
      TypeKind K = O->operand(Last)->type().Kind;
      Value *Dx = K == TypeKind::Point ? B.cast(A, TypeKind::Vector) : A;
      std::vector<Value *> Ops = O->operands();
      Ops[Last] = Dx;
      Value *T = B.op(OpCode::Transform, Ops);
      return looseIf(castTo(B, T, X->type()), loose(A));
    }
    case OpCode::Call:
      break;
    default:
      return nullptr;
    }
    llvm::StringRef N = builtinBaseName(O->symbol());
    if (O->numOperands() != 1 || AnyLoose())
      return nullptr;
    Type FT(TypeKind::Float);
    if ((N == "sin" || N == "cos") && Op0()->type().Kind == TypeKind::Float) {
      Value *A = D(0);
      if (!A)
        return zeroOf(B, X->type());
      Value *Half = B.mul(A, B.constant(0.5));
      Value *Mid = B.add(Op0(), Half);
      Value *S1 = B.call("sin.ff", {Half}, FT);
      Value *T = B.call(N == "sin" ? "cos.ff" : "sin.ff", {Mid}, FT);
      return B.mul(B.mul(T, S1), B.constant(N == "sin" ? 2.0 : -2.0));
    }
    if ((N == "length" || N == "normalize") && Op0()->type().isTriple()) {
      Value *A = D(0);
      if (!A)
        return zeroOf(B, X->type());
      Value *Va = castTo(B, Op0(), Type(TypeKind::Vector));
      Value *VaS = castTo(B, Sh(0), Type(TypeKind::Vector));
      Value *Len = N == "length" ? X : B.call("length.fv", {Va}, FT);
      Value *LenS = N == "length" ? streamOf(X, S) : B.call("length.fv", {VaS}, FT);
      Value *DLen = B.div(B.dot(castTo(B, A, Type(TypeKind::Vector)), B.add(VaS, Va)),
                          B.add(LenS, Len));
      if (N == "length")
        return DLen;
      return castTo(B, B.div(B.sub(A, B.mul(X, DLen)), LenS), X->type());
    }
    return nullptr;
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
  /// Range modes: f.s - f by the difference rules (delta).
  bool Differences;
  std::map<std::tuple<Value *, bool, Region *>, Value *> Deltas;
  std::set<Value *> Loose;
  bool Changed = false;

public:
  /// What the differences were built from (-deriv-stats).
  struct StepCounts {
    unsigned Rules = 0, Globals = 0, Streams = 0;
  } Steps;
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
  bool Differences = M.config().Mode != ArithMode::Point;
  for (auto &F : M.funcs()) {
    FuncExpander E(*F, analyzeDerivatives(*F, Opts.ForceDerivs), Differences);
    Changed |= E.run();
    if (Opts.PrintDerivStats && Differences)
      Opts.report() << "deriv-stats @" << F->name() << ": dd steps: " << E.Steps.Rules
                    << " by difference rules, " << E.Steps.Globals
                    << " of globals (the host's differences when given), "
                    << E.Steps.Streams << " as the streams' difference\n";
  }
  return Changed;
}

} // namespace passes
} // namespace slc
