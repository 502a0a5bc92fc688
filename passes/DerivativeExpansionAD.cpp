//===- DerivativeExpansionAD.cpp - Forward-mode automatic differentiation --===//
//
// The `ad` expansion of DerivativeExpansion.h: every marked varying value x gets two
// companions, dx/du and dx/dv, built op by op with the chain rule (the Deriv column
// of Ops.def, and one rule per Math builtin below). A missing companion means zero.
// Control flow is kept: an if's or loop's companions are extra results / iteration
// arguments, so the derivative is that of the path the point takes (derivatives of a
// piecewise function away from its breaks).
//
//===----------------------------------------------------------------------===//

#include "passes/DerivativeExpansion.h"

#include "passes/DerivativeAnalysis.h"
#include "passes/PassManager.h"

#include "ir/IRBuilder.h"

#include "llvm/Support/raw_ostream.h"

#include <set>

namespace slc {
namespace passes {

using namespace ir;

namespace {

enum Dir { DU = 0, DV = 1 };

class ADExpander {
public:
  ADExpander(Func &F, DerivativeInfo Info) : F(F), Info(std::move(Info)) {}

  bool run() {
    seedParams();
    expandRegion(F.body());
    for (const std::string &G : Info.ImplicitGlobals)
      warn(nullptr, "the implicit derivatives of global '" + G + "' are not expanded");
    return Changed;
  }

private:
  /// Values that get companions: marked, varying, and of a differentiable type
  /// (float, triple, matrix; not bool, string or array).
  bool marked(const Value *V) const {
    const Type &T = V->type();
    bool Differentiable = T.isFloat() || T.isTriple() || T.isMatrix();
    return Differentiable && V->isVarying() && Info.isMarked(V);
  }

  Value *comp(Value *V, int S) {
    auto It = D[S].find(V);
    return It == D[S].end() ? nullptr : It->second;
  }

  static Value *zeroOf(IRBuilder &B, const Type &T) {
    if (T.isTriple())
      return B.constantTriple(T.Kind, 0, 0, 0);
    if (T.isMatrix())
      return B.constantMatrix({});
    return B.constant(0.0);
  }

  /// \p X (null: zero) as a value of \p T's shape.
  static Value *fit(IRBuilder &B, Value *X, const Type &T) {
    if (!X)
      return zeroOf(B, T);
    if (X->type().sameShape(T))
      return X;
    return B.cast(X, T.Kind);
  }

  static Value *add(IRBuilder &B, Value *A, Value *C) {
    if (!A)
      return C;
    if (!C)
      return A;
    return B.add(A, C);
  }

  static Value *mul(IRBuilder &B, Value *A, Value *C) {
    return A && C ? B.mul(A, C) : nullptr;
  }

  static Value *neg(IRBuilder &B, Value *A) { return A ? B.neg(A) : nullptr; }

  void set(Value *V, int S, Value *C, IRBuilder &B) {
    if (C) {
      C = fit(B, C, V->type());
      if (!V->name().empty() && C->name().empty() && C->owner() &&
          C->owner()->code() != OpCode::Constant)
        C->setName(V->name() + (S == DU ? ".du" : ".dv"));
      D[S][V] = C;
    }
  }

  void seedParams() {
    IRBuilder B(F.body(), F.body().ops().begin());
    for (unsigned I = 0; I < F.numParams(); ++I) {
      Value *P = F.paramValue(I);
      if (!marked(P) || F.param(I).IsOutput)
        continue;
      set(P, DU, B.op(OpCode::InputDu, {P}), B);
      set(P, DV, B.op(OpCode::InputDv, {P}), B);
      Changed = true;
    }
  }

  void expandRegion(Region &R) {
    std::vector<Op *> Ops;
    for (auto &O : R.ops())
      Ops.push_back(O.get());
    for (Op *O : Ops)
      expandOp(*O);
  }

  bool anyMarked(const Op &O) const {
    for (unsigned I = 0; I < O.numResults(); ++I)
      if (marked(O.result(I)))
        return true;
    for (unsigned I = 0; I < O.numIterArgs(); ++I)
      if (marked(O.iterArg(I)))
        return true;
    return false;
  }

  bool containsDerivativeCall(Op &Root) {
    bool Found = false;
    Root.walk([&](Op &O) {
      Found |= O.code() == OpCode::Call && derivativeUseOfCall(O).any();
    });
    return Found;
  }

  void expandOp(Op &O) {
    if (O.code() == OpCode::Call && replaceDerivativeCall(O))
      return;
    if (O.numRegions()) {
      if (anyMarked(O) || containsDerivativeCall(O))
        expandInPlace(O);
      return;
    }
    if (!anyMarked(O))
      return;
    Region &R = *O.parent();
    IRBuilder B(R, std::next(R.find(&O)));
    B.setLoc(O.loc());
    for (int S : {DU, DV}) {
      if (O.numResults() == 1) {
        set(O.result(), S, rule(B, O, S), B);
        continue;
      }
      for (unsigned I = 0; I < O.numResults(); ++I) // builtins with output arguments
        if (marked(O.result(I)))
          set(O.result(I), S, fallbackFor(B, O, O.result(I)), B);
    }
    Changed = true;
  }

  //===-- the chain rule per op --------------------------------------------===//

  Value *globalRule(IRBuilder &B, Op &O, int S) {
    const std::string &G = O.symbol();
    if (G == "u")
      return S == DU ? B.constant(1.0) : nullptr;
    if (G == "v")
      return S == DV ? B.constant(1.0) : nullptr;
    if (G == "P")
      return B.global(S == DU ? "dPdu" : "dPdv");
    if (G == "du" || G == "dv")
      return nullptr; // the steps are constant over the surface element
    // In a light shader L is Ps - pos inside illuminate (or solar's axis): its
    // derivative is read as an input derivative, which the emitter forms from
    // Ps's (codegen, shiftedLightGlobal). In surface and volume shaders the light
    // loop sets L, Cl and Ol per light: their derivatives are input derivatives the
    // host puts in each light (the built-in lights' exact ones; a compiled light's
    // are unknown to the host, the whole real line: docs/sampler.md).
    if (G == "L" && F.kind() == FuncKind::Light)
      return B.op(S == DU ? OpCode::InputDu : OpCode::InputDv, {O.result()});
    if ((G == "L" || G == "Cl" || G == "Ol") && F.kind() == FuncKind::Light)
      return fallback(B, O, "the light global '" + G + "'");
    if (G == "L" || G == "Cl" || G == "Ol")
      return B.op(S == DU ? OpCode::InputDu : OpCode::InputDv, {O.result()});
    return B.op(S == DU ? OpCode::InputDu : OpCode::InputDv, {O.result()});
  }

  Value *rule(IRBuilder &B, Op &O, int S) {
    auto X = [&](unsigned I) { return O.operand(I); };
    auto DX = [&](unsigned I) { return comp(O.operand(I), S); };
    switch (O.code()) {
    case OpCode::Global:
      return globalRule(B, O, S);
    case OpCode::Add:
      return add(B, DX(0), DX(1));
    case OpCode::Sub:
      return add(B, DX(0), neg(B, DX(1)));
    case OpCode::Neg:
      return neg(B, DX(0));
    case OpCode::Mul: // (ab)' = a'b + ab'
      return add(B, mul(B, DX(0), X(1)), mul(B, X(0), DX(1)));
    case OpCode::Div: { // (a/b)' = a'/b - a b' / b^2
      Value *T1 = DX(0) ? B.div(DX(0), X(1)) : nullptr;
      Value *T2 = DX(1) ? B.div(B.mul(X(0), DX(1)), B.mul(X(1), X(1))) : nullptr;
      return add(B, T1, neg(B, T2));
    }
    case OpCode::Mod: { // mod(a,b) = a - b floor(a/b): a' - b' (a - mod)/b
      Value *T2 = DX(1) ? B.mul(DX(1), B.div(B.sub(X(0), O.result()), X(1))) : nullptr;
      return add(B, DX(0), neg(B, T2));
    }
    case OpCode::Dot:
      return add(B, DX(0) ? B.dot(DX(0), X(1)) : nullptr,
                 DX(1) ? B.dot(X(0), DX(1)) : nullptr);
    case OpCode::Cross:
      return add(B, DX(0) ? B.cross(DX(0), X(1)) : nullptr,
                 DX(1) ? B.cross(X(0), DX(1)) : nullptr);
    case OpCode::Extract:
      if (X(0)->type().isArray() && X(0)->isVarying()) // arrays carry no companions
        return fallback(B, O, "an element of a varying array");
      return DX(0) ? B.op(OpCode::Extract, {DX(0), X(1)}) : nullptr;
    case OpCode::Insert: {
      unsigned Last = O.numOperands() - 1;
      if (!DX(0) && !DX(Last))
        return nullptr;
      std::vector<Value *> Ops = O.operands();
      Ops[0] = fit(B, DX(0), X(0)->type());
      Ops[Last] = fit(B, DX(Last), X(Last)->type());
      return B.op(OpCode::Insert, Ops);
    }
    case OpCode::Triple: {
      if (!DX(0) && !DX(1) && !DX(2))
        return nullptr;
      Type F1(TypeKind::Float);
      return B.triple(O.result()->type().Kind, fit(B, DX(0), F1), fit(B, DX(1), F1),
                      fit(B, DX(2), F1));
    }
    case OpCode::Cast:
      return DX(0) ? B.cast(DX(0), O.result()->type().Kind) : nullptr;
    case OpCode::Transform:
      return transformRule(B, O, S);
    case OpCode::Blend: // w' = 0 almost everywhere
      return DX(1) || DX(2) ? B.blend(X(0), fit(B, DX(1), X(1)->type()),
                                      fit(B, DX(2), X(2)->type()))
                            : nullptr;
    case OpCode::Select:
      return DX(1) || DX(2) ? B.select(X(0), fit(B, DX(1), X(1)->type()),
                                       fit(B, DX(2), X(2)->type()))
                            : nullptr;
    case OpCode::Call:
      return callRule(B, O, S);
    case OpCode::StreamU: // the input at a neighbour: its derivative is the input's
    case OpCode::StreamV:
      return DX(0);
    case OpCode::InputDu: // second derivatives are taken as zero
    case OpCode::InputDv:
      return nullptr;
    default:
      if (O.result()->type().isBool() || O.info().Deriv == DerivRule::None ||
          isWeightOp(O.code()))
        return nullptr; // booleans and step weights: derivative 0 almost everywhere
      return fallback(B, O, "op '" + std::string(O.name()) + "'");
    }
  }

  /// A point's derivative transforms as a vector (no translation).
  Value *transformRule(IRBuilder &B, Op &O, int S) {
    unsigned Last = O.numOperands() - 1;
    Value *DXv = comp(O.operand(Last), S);
    if (!DXv)
      return nullptr;
    TypeKind K = O.operand(Last)->type().Kind;
    if (K == TypeKind::Point)
      DXv = B.cast(DXv, TypeKind::Vector);
    std::vector<Value *> Ops = O.operands();
    Ops[Last] = DXv;
    Value *T = B.op(OpCode::Transform, Ops);
    return K == TypeKind::Point ? B.cast(T, TypeKind::Point) : T;
  }

  /// No rule: the derivative is the whole real line (sound over an area, NaN-like
  /// at a point), with a warning naming the op.
  Value *fallback(IRBuilder &B, Op &O, const std::string &What) {
    if (Warned.insert(&O).second)
      warn(&O, "no derivative rule for " + What + "; its derivative is unbounded");
    return B.op(OpCode::Unbounded, {O.result()});
  }

  Value *fallbackFor(IRBuilder &B, Op &O, Value *Result) {
    if (Warned.insert(&O).second)
      warn(&O, "no derivative rule for '" + O.symbol() +
                   "' (several results); their derivatives are unbounded");
    return B.op(OpCode::Unbounded, {Result});
  }

  /// A triple as a vector (the mangled length.fv takes a vector).
  static Value *castTo(IRBuilder &B, Value *X) {
    return X->type().Kind == TypeKind::Vector ? X : B.cast(X, TypeKind::Vector);
  }

  Value *callF(IRBuilder &B, const char *Name, std::vector<Value *> Args) {
    return B.call(Name, std::move(Args), Type(TypeKind::Float));
  }

  /// f'(x) for the univariate Math builtins; null if none.
  Value *unaryDerivative(IRBuilder &B, llvm::StringRef N, Value *X, Value *Y) {
    auto One = [&] { return B.constant(1.0); };
    if (N == "sin") return callF(B, "cos.ff", {X});
    if (N == "cos") return B.neg(callF(B, "sin.ff", {X}));
    auto InvRoot = [&] { // 1 / sqrt(1 - x^2)
      return B.div(One(), callF(B, "sqrt.ff", {B.sub(One(), B.mul(X, X))}));
    };
    if (N == "tan") {
      Value *C = callF(B, "cos.ff", {X});
      return B.div(One(), B.mul(C, C));
    }
    if (N == "asin") return InvRoot();
    if (N == "acos") return B.neg(InvRoot());
    if (N == "atan") return B.div(One(), B.add(One(), B.mul(X, X)));
    if (N == "exp") return Y;
    if (N == "log") return B.div(One(), X);
    if (N == "sqrt") return B.div(B.constant(0.5), Y);
    if (N == "inversesqrt") return B.mul(B.constant(-0.5), B.div(Y, X));
    if (N == "abs") return callF(B, "sign.ff", {X});
    if (N == "radians") return B.constant(3.14159265358979323846 / 180);
    if (N == "degrees") return B.constant(180 / 3.14159265358979323846);
    return nullptr;
  }

  static bool isPiecewiseConstant(llvm::StringRef N) {
    return N == "floor" || N == "ceil" || N == "round" || N == "step" || N == "sign" ||
           N == "cellnoise";
  }

  Value *callRule(IRBuilder &B, Op &O, int S) {
    llvm::StringRef N = builtinBaseName(O.symbol());
    if (O.numResults() != 1)
      return fallback(B, O, "builtin '" + N.str() + "'");
    if (isPiecewiseConstant(N))
      return nullptr;
    Value *Y = O.result();
    if (O.numOperands() == 1 && Y->type().isFloat() && O.operand(0)->type().isFloat()) {
      Value *DX = comp(O.operand(0), S);
      if (!DX)
        return nullptr;
      if (Value *FP = unaryDerivative(B, N, O.operand(0), Y))
        return B.mul(FP, DX);
    }
    if (Value *R = multiArgRule(B, O, N, S))
      return R;
    bool AnyVaryingArg = false;
    for (Value *A : O.operands())
      AnyVaryingArg |= comp(A, S) != nullptr;
    return AnyVaryingArg ? fallback(B, O, "builtin '" + N.str() + "'") : nullptr;
  }

  Value *multiArgRule(IRBuilder &B, Op &O, llvm::StringRef N, int S) {
    auto X = [&](unsigned I) { return O.operand(I); };
    auto DX = [&](unsigned I) { return comp(O.operand(I), S); };
    Value *Y = O.result();
    if (N == "pow" && O.numOperands() == 2) { // y' = b x^(b-1) x' + ln(x) x^b b'
      Value *T1 = nullptr;
      if (DX(0)) {
        Value *Bm1 = B.sub(X(1), B.constant(1.0));
        T1 = B.mul(B.mul(X(1), callF(B, "pow.fff", {X(0), Bm1})), DX(0));
      }
      Value *T2 = DX(1) ? B.mul(B.mul(callF(B, "log.ff", {X(0)}), Y), DX(1)) : nullptr;
      return add(B, T1, T2);
    }
    bool Scalar = Y->type().isFloat(); // min, max, clamp compare floats
    if (Scalar && (N == "min" || N == "max") && O.numOperands() == 2) {
      OpCode C = N == "min" ? OpCode::CmpLe : OpCode::CmpGe;
      return B.select(B.cmp(C, X(0), X(1)), fit(B, DX(0), Y->type()),
                      fit(B, DX(1), Y->type()));
    }
    if (Scalar && N == "clamp" && O.numOperands() == 3) { // the active piece's
      Value *In = B.cmp(OpCode::BoolAnd, B.cmp(OpCode::CmpGt, X(0), X(1)),
                        B.cmp(OpCode::CmpLt, X(0), X(2)));
      Value *Lo = B.cmp(OpCode::CmpLe, X(0), X(1));
      return B.select(In, fit(B, DX(0), Y->type()),
                      B.select(Lo, fit(B, DX(1), Y->type()), fit(B, DX(2), Y->type())));
    }
    // mix(a, b, t)' = (1-t) a' + t b' + (b - a) t'
    if (N == "mix" && O.numOperands() == 3 && X(2)->type().isFloat()) {
      Value *One = B.constant(1.0);
      Value *T1 = DX(0) ? B.mul(B.sub(One, X(2)), DX(0)) : nullptr;
      Value *T2 = DX(1) ? B.mul(X(2), DX(1)) : nullptr;
      Value *T3 = DX(2) ? B.mul(B.sub(X(1), X(0)), DX(2)) : nullptr;
      return add(B, add(B, T1, T2), T3);
    }
    if (N == "length" && O.numOperands() == 1) { // dot(x, x') / |x|
      return DX(0) ? B.div(B.dot(X(0), DX(0)), Y) : nullptr;
    }
    if (N == "distance" && O.numOperands() == 2) { // dot(a - b, a' - b') / |a - b|
      if (!DX(0) && !DX(1))
        return nullptr;
      Value *Diff = castTo(B, B.sub(X(0), X(1)));
      Value *DDiff = castTo(B, add(B, fit(B, DX(0), X(0)->type()), neg(B, DX(1))));
      return B.div(B.dot(Diff, DDiff), Y);
    }
    // noise(x)' = noisegrad(x) x', noise(p)' = dot(noisegrad(p), p') for the float
    // noise of a float or a point (the runtime's enclosure of the noise polynomial's
    // gradient; entire over a box wider than two lattice cells)
    if (N == "noise" && Scalar && O.numOperands() == 1 && DX(0)) {
      TypeKind K = X(0)->type().Kind;
      if (K == TypeKind::Float)
        return B.mul(callF(B, "noisegrad.ff", {X(0)}), DX(0));
      if (K == TypeKind::Point) {
        Value *G = B.call("noisegrad.vp", {X(0)}, Type(TypeKind::Vector));
        return B.dot(G, castTo(B, DX(0)));
      }
    }
    if (N == "normalize" && O.numOperands() == 1 && DX(0)) { // (x' - y dot(y, x'))/|x|
      Value *Len = callF(B, "length.fv", {castTo(B, X(0))});
      return B.div(B.sub(DX(0), B.mul(Y, B.dot(Y, DX(0)))), Len);
    }
    return nullptr;
  }

  //===-- derivative builtins ----------------------------------------------===//

  bool replaceDerivativeCall(Op &O) {
    llvm::StringRef N = builtinBaseName(O.symbol());
    bool Known = (N == "Du" || N == "Dv" || N == "area" || N == "calculatenormal") &&
                 O.numOperands() == 1;
    Known |= N == "Deriv" && O.numOperands() == 2;
    Known |= isImplicitFilterstep(O);
    if (!Known) {
      if (derivativeUseOfCall(O).any())
        warn(&O, "the derivatives '" + O.symbol() + "' consumes are not expanded");
      return false;
    }
    Region &R = *O.parent();
    IRBuilder B(R, R.find(&O));
    B.setLoc(O.loc());
    const Type &T = O.result()->type();
    Value *X = O.operand(0);
    Value *New;
    if (isImplicitFilterstep(O)) {
      New = expandFilterstep(B, O, [&](bool InU) {
        Value *S = O.operand(1);
        return B.mul(fit(B, comp(S, InU ? DU : DV), S->type()),
                     B.global(InU ? "du" : "dv"));
      });
    } else if (N == "Du" || N == "Dv") {
      New = fit(B, comp(X, N == "Du" ? DU : DV), T);
    } else if (N == "Deriv") {
      Value *G = O.operand(1);
      Value *A = B.div(fit(B, comp(X, DU), X->type()), fit(B, comp(G, DU), G->type()));
      Value *C = B.div(fit(B, comp(X, DV), X->type()), fit(B, comp(G, DV), G->type()));
      New = fit(B, B.add(A, C), T);
    } else {
      Value *Pu = fit(B, comp(X, DU), Type(TypeKind::Vector));
      Value *Pv = fit(B, comp(X, DV), Type(TypeKind::Vector));
      if (N == "area")
        New = callF(B, "length.fv", {B.cross(B.mul(Pu, B.global("du")),
                                          B.mul(Pv, B.global("dv")))});
      else
        New = B.cast(B.cross(Pu, Pv), TypeKind::Normal);
    }
    if (!O.result()->name().empty() && New->name().empty())
      New->setName(O.result()->name());
    replaceAllUsesWith(F, O.result(), New);
    R.remove(&O);
    Changed = true;
    return true;
  }

  //===-- region ops: companions as extra results / iteration arguments ---===//

  Value *compOrZeroBefore(Value *V, int S, Op &Before) {
    if (Value *C = comp(V, S))
      return C;
    IRBuilder B(*Before.parent(), Before.parent()->find(&Before));
    return zeroOf(B, V->type());
  }

  void expandInPlace(Op &O) {
    if (O.code() == OpCode::If) {
      expandRegion(O.region(0));
      expandRegion(O.region(1));
      unsigned N = O.numResults();
      for (unsigned I = 0; I < N; ++I) {
        if (!marked(O.result(I)))
          continue;
        for (int S : {DU, DV}) {
          Value *R = O.addResult(O.result(I)->type().withDetail(Detail::Varying));
          if (!O.result(I)->name().empty())
            R->setName(O.result(I)->name() + (S == DU ? ".du" : ".dv"));
          D[S][O.result(I)] = R;
          for (unsigned Reg = 0; Reg < 2; ++Reg) {
            Op *Y = O.region(Reg).terminator();
            Y->addOperand(compOrZeroBefore(Y->operand(I), S, *Y));
          }
        }
      }
      Changed = true;
      return;
    }
    unsigned N = O.numIterArgs();
    std::vector<std::pair<unsigned, int>> Added;
    for (unsigned I = 0; I < N; ++I) {
      if (!marked(O.iterArg(I)))
        continue;
      for (int S : {DU, DV}) {
        O.addOperand(compOrZeroBefore(O.operand(O.numFixedOperands() + I), S, O));
        Type T = O.iterArg(I)->type().withDetail(Detail::Varying);
        const char *Suffix = S == DU ? ".du" : ".dv";
        D[S][O.iterArg(I)] = O.addIterArg(T);
        D[S][O.result(I)] = O.addResult(T);
        if (!O.iterArg(I)->name().empty())
          D[S][O.iterArg(I)]->setName(O.iterArg(I)->name() + Suffix);
        if (!O.result(I)->name().empty())
          D[S][O.result(I)]->setName(O.result(I)->name() + Suffix);
        Added.push_back({I, S});
      }
    }
    for (unsigned R = 0; R < O.numRegions(); ++R)
      expandRegion(O.region(R));
    Op *Y = O.region(O.numRegions() - 1).terminator();
    for (auto [I, S] : Added)
      Y->addOperand(compOrZeroBefore(Y->operand(I), S, *Y));
    Changed = true;
  }

  void warn(const Op *O, const std::string &Msg) {
    passWarning("derivative-expansion (ad)", F, O, Msg);
  }

  Func &F;
  DerivativeInfo Info;
  ValueMap D[2];
  std::set<const Op *> Warned;
  bool Changed = false;
};

} // namespace

bool expandDerivativesAD(Module &M, const PassOptions &Opts) {
  bool Changed = false;
  for (auto &F : M.funcs())
    Changed |=
        ADExpander(*F, analyzeDerivatives(*F, Opts.ForceDerivs)).run();
  return Changed;
}

} // namespace passes
} // namespace slc
