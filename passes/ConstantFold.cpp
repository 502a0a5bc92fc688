//===- ConstantFold.cpp - Constant folding and exact identities ------------===//
//
// Each rewrite rule is written above the code that applies it. Numbers are IEEE
// doubles; a fold happens only when the result is exact (see ConstantFold.h).
//
//===----------------------------------------------------------------------===//

#include "passes/ConstantFold.h"

#include "ir/IRBuilder.h"

#include <cfloat>
#include <cmath>
#include <optional>

namespace slc {
namespace passes {

using namespace ir;

namespace {

using Numbers = std::vector<double>;

//===-- exact arithmetic ----------------------------------------------------===//

bool finiteNormalOrZero(double R) {
  return std::isfinite(R) && (R == 0 || std::fabs(R) >= DBL_MIN);
}

/// a + b, exact iff the TwoSum rounding error is zero.
std::optional<double> exactAdd(double A, double B) {
  double S = A + B;
  if (!std::isfinite(S))
    return std::nullopt;
  double BB = S - A;
  double Err = (A - (S - BB)) + (B - BB);
  return Err == 0 ? std::optional<double>(S) : std::nullopt;
}

/// a * b, exact iff fma(a, b, -p) == 0 (and no underflow hides an error).
std::optional<double> exactMul(double A, double B) {
  double P = A * B;
  if (!finiteNormalOrZero(P) || std::fma(A, B, -P) != 0)
    return std::nullopt;
  if (P == 0 && A != 0 && B != 0)
    return std::nullopt; // underflow to zero
  return P;
}

/// a / b, exact iff q * b == a exactly.
std::optional<double> exactDiv(double A, double B) {
  if (B == 0)
    return std::nullopt;
  double Q = A / B;
  if (!finiteNormalOrZero(Q) || std::fma(Q, B, -A) != 0 || (Q == 0 && A != 0))
    return std::nullopt;
  return Q;
}

//===-- constant operands ----------------------------------------------------===//

const Literal *constantOf(const Value *V) {
  const Op *O = V->owner();
  if (V->kind() != Value::Kind::Result || !O || O->code() != OpCode::Constant)
    return nullptr;
  return &O->literal();
}

bool allFinite(const Numbers &Ns) {
  for (double D : Ns)
    if (!std::isfinite(D))
      return false;
  return true;
}

/// The components of constant \p V widened to \p N (a float is promoted), or
/// nothing when \p V is not a finite float/triple constant.
std::optional<Numbers> components(const Value *V, unsigned N) {
  const Literal *L = constantOf(V);
  const Type &T = V->type();
  if (!L || !(T.isFloat() || T.isTriple()) || !allFinite(L->Numbers))
    return std::nullopt;
  if (T.isFloat())
    return Numbers(N, L->Numbers[0]);
  if (L->Numbers.size() != N)
    return std::nullopt;
  return L->Numbers;
}

bool isSplat(const Value *V, double X) {
  const Literal *L = constantOf(V);
  if (!L || !(V->type().isFloat() || V->type().isTriple()))
    return false;
  for (double D : L->Numbers)
    if (D != X)
      return false;
  return true;
}

bool isBoolConst(const Value *V, bool &B) {
  const Literal *L = constantOf(V);
  if (!L || !V->type().isBool())
    return false;
  B = L->Numbers[0] != 0;
  return true;
}

/// Weight constant that is exactly 0 or 1.
bool isCrispWeight(const Value *V, double &W) {
  const Literal *L = constantOf(V);
  if (!L || !V->type().isFloat() || (L->Numbers[0] != 0 && L->Numbers[0] != 1))
    return false;
  W = L->Numbers[0];
  return true;
}

//===-- the rules -------------------------------------------------------------===//

class Folder {
public:
  explicit Folder(Func &F) : F(F) {}

  bool run() {
    processRegion(F.body());
    return Changed;
  }

private:
  void processRegion(Region &R) {
    for (auto It = R.ops().begin(); It != R.ops().end();) {
      Op &O = **It;
      for (unsigned I = 0; I < O.numRegions(); ++I)
        processRegion(O.region(I));
      Value *New = O.numResults() == 1 ? fold(O, R, It) : nullptr;
      if (!New) {
        ++It;
        continue;
      }
      replaceAllUsesWith(F, O.result(), New);
      It = R.ops().erase(It);
      Changed = true;
    }
  }

  Value *makeConstant(Region &R, Region::iterator At, const Op &O, Literal L) {
    IRBuilder B(R, At);
    B.setLoc(O.loc());
    return B.constant(O.result()->type(), std::move(L));
  }

  Value *fold(Op &O, Region &R, Region::iterator At) {
    if (Value *Same = foldIdentity(O))
      return Same;
    std::optional<Literal> L = foldToLiteral(O);
    return L ? makeConstant(R, At, O, std::move(*L)) : nullptr;
  }

  // x + 0 -> x, 0 + x -> x, x - 0 -> x, x * 1 -> x, 1 * x -> x, x / 1 -> x
  // (only when x already has the result's shape, so no promotion is lost);
  // neg (neg x) -> x; bool.not (bool.not x) -> x; weight.not (weight.not x) -> x.
  Value *foldIdentity(const Op &O) {
    const Type &R = O.result()->type();
    auto Keep = [&](Value *X) { return X->type().sameShape(R) ? X : nullptr; };
    switch (O.code()) {
    case OpCode::Add:
      if (isSplat(O.operand(1), 0))
        return Keep(O.operand(0));
      return isSplat(O.operand(0), 0) ? Keep(O.operand(1)) : nullptr;
    case OpCode::Sub:
      return isSplat(O.operand(1), 0) ? Keep(O.operand(0)) : nullptr;
    case OpCode::Mul:
      if (R.isMatrix())
        return nullptr;
      if (isSplat(O.operand(1), 1))
        return Keep(O.operand(0));
      return isSplat(O.operand(0), 1) ? Keep(O.operand(1)) : nullptr;
    case OpCode::Div:
      return !R.isMatrix() && isSplat(O.operand(1), 1) ? Keep(O.operand(0)) : nullptr;
    case OpCode::Neg:
    case OpCode::BoolNot:
    case OpCode::WeightNot: {
      const Op *Inner = O.operand(0)->owner();
      if (O.operand(0)->kind() == Value::Kind::Result && Inner &&
          Inner->code() == O.code())
        return Keep(Inner->operand(0));
      return nullptr;
    }
    default:
      return nullptr;
    }
  }

  // Only the ops Ops.def marks foldable (Fold column): mod is arithmetic but has no
  // exact rule here.
  std::optional<Literal> foldToLiteral(const Op &O) {
    if (!O.info().Foldable)
      return std::nullopt;
    switch (O.info().Family) {
    case OpFamily::Arith:
      return foldArith(O);
    case OpFamily::Compare:
    case OpFamily::WeightCompare:
      return foldCompare(O);
    case OpFamily::Bool:
      return foldBoolLogic(O);
    case OpFamily::WeightBool:
      return foldWeightLogic(O);
    case OpFamily::Aggregate:
      return foldAggregate(O);
    default:
      return std::nullopt;
    }
  }

  std::optional<Literal> foldAggregate(const Op &O) {
    switch (O.code()) {
    case OpCode::Triple:
      return foldTriple(O);
    case OpCode::Cast:
      return foldCast(O);
    case OpCode::Extract:
      return foldExtract(O);
    default:
      return std::nullopt;
    }
  }

  // c1 op c2 -> c when every component of c is exact; componentwise on triples,
  // a float operand promoted to all three components. neg c -> -c (always exact).
  std::optional<Literal> foldArith(const Op &O) {
    const Type &R = O.result()->type();
    if (!(R.isFloat() || R.isTriple()))
      return std::nullopt;
    unsigned N = R.scalarCount();
    std::optional<Numbers> A = components(O.operand(0), N);
    if (!A)
      return std::nullopt;
    Numbers Out(N);
    if (O.code() == OpCode::Neg) {
      for (unsigned I = 0; I < N; ++I)
        Out[I] = -(*A)[I];
      return numbersLiteral(Out);
    }
    std::optional<Numbers> B = components(O.operand(1), N);
    if (!B)
      return std::nullopt;
    for (unsigned I = 0; I < N; ++I) {
      double X = (*A)[I], Y = (*B)[I];
      std::optional<double> C = O.code() == OpCode::Add   ? exactAdd(X, Y)
                                : O.code() == OpCode::Sub ? exactAdd(X, -Y)
                                : O.code() == OpCode::Mul ? exactMul(X, Y)
                                                          : exactDiv(X, Y);
      if (!C)
        return std::nullopt;
      Out[I] = *C;
    }
    return numbersLiteral(Out);
  }

  // cmp.lt c1, c2 -> true/false; weight.lt c1, c2 -> 1/0 (likewise le gt ge);
  // eq/ne compare componentwise (float promoted), or strings by content.
  std::optional<Literal> foldCompare(const Op &O) {
    std::optional<bool> Truth = compareConstants(O);
    if (!Truth)
      return std::nullopt;
    return numberLiteral(*Truth ? 1 : 0);
  }

  std::optional<bool> compareConstants(const Op &O) {
    const Value *A = O.operand(0), *B = O.operand(1);
    const Literal *LA = constantOf(A), *LB = constantOf(B);
    if (!LA || !LB)
      return std::nullopt;
    Relation Rel = O.info().Rel;
    bool Negate = Rel == Relation::Ne;
    if (A->type().isString() && B->type().isString())
      return (LA->Str == LB->Str) != Negate;
    unsigned N = std::max(A->type().scalarCount(), B->type().scalarCount());
    if (!isEquality(Rel)) {
      if (!A->type().isFloat() || !B->type().isFloat() || !allFinite(LA->Numbers) ||
          !allFinite(LB->Numbers))
        return std::nullopt;
      return relationHolds(Rel, LA->Numbers[0], LB->Numbers[0]);
    }
    std::optional<Numbers> CA = components(A, N), CB = components(B, N);
    if (!CA || !CB)
      return std::nullopt;
    return (*CA == *CB) != Negate;
  }

  // bool.and/or/not of constant bools -> the constant bool.
  std::optional<Literal> foldBoolLogic(const Op &O) {
    bool A, B = false;
    if (!isBoolConst(O.operand(0), A))
      return std::nullopt;
    if (O.code() == OpCode::BoolNot)
      return numberLiteral(A ? 0 : 1);
    if (!isBoolConst(O.operand(1), B))
      return std::nullopt;
    bool R = O.code() == OpCode::BoolAnd ? (A && B) : (A || B);
    return numberLiteral(R ? 1 : 0);
  }

  // weight.and/or/not of crisp weights (exactly 0 or 1): and = a*b,
  // or = a + b - a*b, not = 1 - a; exact for crisp weights.
  std::optional<Literal> foldWeightLogic(const Op &O) {
    double A, B = 0;
    if (!isCrispWeight(O.operand(0), A))
      return std::nullopt;
    if (O.code() == OpCode::WeightNot)
      return numberLiteral(1 - A);
    if (!isCrispWeight(O.operand(1), B))
      return std::nullopt;
    return numberLiteral(O.code() == OpCode::WeightAnd ? A * B : A + B - A * B);
  }

  // triple c1, c2, c3 -> constant (c1, c2, c3).
  std::optional<Literal> foldTriple(const Op &O) {
    Numbers Out;
    for (Value *V : O.operands()) {
      std::optional<Numbers> C = components(V, 1);
      if (!C || !V->type().isFloat())
        return std::nullopt;
      Out.push_back((*C)[0]);
    }
    return numbersLiteral(Out);
  }

  // cast c -> c converted: float to triple repeats it, triple to triple keeps the
  // components, float to matrix is c times the identity, same shape is a copy.
  std::optional<Literal> foldCast(const Op &O) {
    const Literal *L = constantOf(O.operand(0));
    const Type &From = O.operand(0)->type(), &To = O.result()->type();
    if (!L)
      return std::nullopt;
    if (From.sameShape(To) || (From.isTriple() && To.isTriple()))
      return *L;
    if (From.isFloat() && To.isTriple())
      return numbersLiteral(Numbers(3, L->Numbers[0]));
    if (From.isFloat() && To.isMatrix()) {
      Numbers M(16, 0.0);
      for (unsigned I = 0; I < 4; ++I)
        M[I * 5] = L->Numbers[0];
      return numbersLiteral(M);
    }
    return std::nullopt;
  }

  // extract c, i [, j] -> the component when c is a constant aggregate and the
  // indices are constant integers in range (matrix: row i, column j).
  std::optional<Literal> foldExtract(const Op &O) {
    const Literal *L = constantOf(O.operand(0));
    if (!L)
      return std::nullopt;
    std::vector<unsigned> Idx;
    for (unsigned I = 1; I < O.numOperands(); ++I) {
      const Literal *LI = constantOf(O.operand(I));
      if (!LI || LI->Numbers.empty())
        return std::nullopt;
      double D = LI->Numbers[0];
      if (!(D >= 0 && D < 16 && D == std::floor(D)))
        return std::nullopt;
      Idx.push_back(static_cast<unsigned>(D));
    }
    const Type &T = O.operand(0)->type();
    unsigned Per = T.isArray() ? T.scalarCount() : 1;
    unsigned Count = T.isArray() ? T.ArrayLen : T.isMatrix() ? 4 : T.scalarCount();
    if (Idx[0] >= Count || (Idx.size() == 2 && Idx[1] >= 4))
      return std::nullopt;
    unsigned First = Idx.size() == 2 ? Idx[0] * 4 + Idx[1] : Idx[0] * Per;
    if (T.Kind == TypeKind::String || First + Per > L->Numbers.size())
      return std::nullopt;
    return numbersLiteral(Numbers(L->Numbers.begin() + First,
                                  L->Numbers.begin() + First + Per));
  }

  Func &F;
  bool Changed = false;
};

} // namespace

bool foldConstants(Module &M) {
  bool Changed = false;
  for (auto &F : M.funcs())
    Changed |= Folder(*F).run();
  return Changed;
}

} // namespace passes
} // namespace slc
