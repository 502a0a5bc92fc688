//===- Interpreter.cpp - Reference point evaluation of slc IR --------------===//
//
// A direct tree walk over regions. Errors (unsupported ops, bad indices, too many
// iterations) set a message and unwind through the Ok flag; nothing throws.
//
//===----------------------------------------------------------------------===//

#include "ir/Interpreter.h"

#include "ir/Printer.h"

#include "llvm/ADT/DenseMap.h"

#include <cmath>
#include <cstring>

namespace slc {
namespace ir {

namespace {

uint64_t mix(uint64_t X) {
  X += 0x9e3779b97f4a7c15ULL;
  X = (X ^ (X >> 30)) * 0xbf58476d1ce4e5b9ULL;
  X = (X ^ (X >> 27)) * 0x94d049bb133111ebULL;
  return X ^ (X >> 31);
}

uint64_t hashString(uint64_t H, const std::string &S) {
  for (char C : S)
    H = mix(H ^ static_cast<unsigned char>(C));
  return H;
}

uint64_t hashDouble(uint64_t H, double D) {
  uint64_t Bits;
  std::memcpy(&Bits, &D, sizeof(D));
  return mix(H ^ Bits);
}

/// Deterministic numbers in [0, 1) for \p Count components.
std::vector<double> madeUp(uint64_t H, unsigned Count) {
  std::vector<double> Out;
  for (unsigned I = 0; I < Count; ++I) {
    H = mix(H + I);
    Out.push_back(static_cast<double>(H >> 11) / 9007199254740992.0);
  }
  return Out;
}

unsigned totalScalars(const Type &T) {
  return T.scalarCount() * (T.ArrayLen ? T.ArrayLen : 1);
}

class Interp {
public:
  Interp(const Module &M, const std::map<std::string, RunValue> &Globals, unsigned Seed,
         unsigned MaxIter)
      : M(M), Globals(Globals), Seed(Seed), MaxIter(MaxIter) {}

  RunResult run(const Func &F) {
    std::vector<RunValue> Args;
    for (unsigned I = 0; I < F.numParams(); ++I) {
      const Param &P = F.param(I);
      RunValue V;
      V.Numbers = P.HasDefault ? P.Default.Numbers
                               : std::vector<double>(totalScalars(P.Val->type()), 0.0);
      V.Str = P.Default.Str;
      Args.push_back(V);
    }
    Result.Returned = call(F, Args);
    Result.Ok = Error.empty();
    Result.Error = Error;
    return Result;
  }

private:
  bool fail(const std::string &Msg) {
    if (Error.empty())
      Error = Msg;
    return false;
  }

  std::vector<RunValue> call(const Func &F, const std::vector<RunValue> &Args) {
    if (++Depth > 64) {
      fail("call depth limit");
      return {};
    }
    for (unsigned I = 0; I < F.numParams() && I < Args.size(); ++I)
      Env[F.paramValue(I)] = Args[I];
    CurFuncs.push_back(&F);
    std::vector<RunValue> Out = runRegion(F.body());
    CurFuncs.pop_back();
    --Depth;
    return Out;
  }

  std::vector<RunValue> runRegion(const Region &R) {
    for (auto &O : R.ops()) {
      if (!Error.empty())
        return {};
      if (O->isTerminator())
        return operandValues(*O, 0);
      runOp(*O);
    }
    fail("region without terminator");
    return {};
  }

  std::vector<RunValue> operandValues(const Op &O, unsigned From) {
    std::vector<RunValue> Out;
    for (unsigned I = From; I < O.numOperands(); ++I)
      Out.push_back(Env[O.operand(I)]);
    return Out;
  }

  const std::vector<double> &num(const Op &O, unsigned I) {
    return Env[O.operand(I)].Numbers;
  }

  void set(const Value *V, std::vector<double> Ns) {
    RunValue R;
    R.Numbers = std::move(Ns);
    Env[V] = std::move(R);
  }

  /// Component \p I of operand \p K widened to the result's width (float promoted).
  double comp(const Op &O, unsigned K, unsigned I) {
    const std::vector<double> &N = num(O, K);
    return N.size() == 1 ? N[0] : (I < N.size() ? N[I] : 0.0);
  }

  void runOp(const Op &O) {
    switch (O.code()) {
    case OpCode::Constant: {
      RunValue V;
      V.Numbers = O.literal().Numbers;
      V.Str = O.literal().Str;
      Env[O.result()] = V;
      return;
    }
    case OpCode::Global:
      return runGlobal(O);
    case OpCode::StoreGlobal:
      Result.Stores[O.symbol()] = Env[O.operand(0)];
      return;
    case OpCode::StoreOutput:
      Result.Stores["%" + O.operand(0)->name()] = Env[O.operand(1)];
      return;
    case OpCode::If:
      return runIf(O);
    case OpCode::Loop:
      return runLoop(O);
    case OpCode::Call:
      return runCall(O);
    case OpCode::CallFunc:
      return runCallFunc(O);
    default:
      runValueOp(O);
    }
  }

  void runGlobal(const Op &O) {
    auto It = Globals.find(O.symbol());
    if (It != Globals.end()) {
      Env[O.result()] = It->second;
      return;
    }
    uint64_t H = hashString(mix(Seed), O.symbol());
    set(O.result(), madeUp(H, totalScalars(O.result()->type())));
  }

  void runIf(const Op &O) {
    const Region &R = O.region(num(O, 0)[0] != 0 ? 0 : 1);
    bind(O, runRegion(R));
  }

  void bind(const Op &O, const std::vector<RunValue> &Vals) {
    for (unsigned I = 0; I < O.numResults() && I < Vals.size(); ++I)
      Env[O.result(I)] = Vals[I];
  }

  void runLoop(const Op &O) {
    std::vector<RunValue> Iter = operandValues(O, O.numFixedOperands());
    for (unsigned N = 0;; ++N) {
      if (N > MaxIter) {
        fail("loop iteration limit");
        return;
      }
      for (unsigned I = 0; I < O.numIterArgs(); ++I)
        Env[O.iterArg(I)] = Iter[I];
      std::vector<RunValue> C = runRegion(O.region(0));
      if (!Error.empty() || C.empty() || C[0].Numbers.empty() || C[0].Numbers[0] == 0)
        break;
      Iter = runRegion(O.region(1));
      if (!Error.empty() || Iter.size() != O.numIterArgs())
        return;
    }
    bind(O, Iter);
  }

  void runCall(const Op &O) {
    if (O.isVaryingCall()) {
      fail("cannot interpret 'call varying @" + O.symbol() + "'");
      return;
    }
    uint64_t H = hashString(mix(Seed ^ 0x5bd1e995), O.symbol());
    for (unsigned I = 0; I < O.numOperands(); ++I) {
      for (double D : num(O, I))
        H = hashDouble(H, D);
      H = hashString(H, Env[O.operand(I)].Str);
    }
    for (unsigned I = 0; I < O.numResults(); ++I)
      set(O.result(I), madeUp(mix(H + I), totalScalars(O.result(I)->type())));
  }

  void runCallFunc(const Op &O) {
    const Func *Callee = M.lookup(O.symbol());
    if (!Callee) {
      fail("call of unknown function @" + O.symbol());
      return;
    }
    bind(O, call(*Callee, operandValues(O, 0)));
  }

  void runValueOp(const Op &O);
  /// The ops of no family runValueOp evaluates as one; false when the result is set
  /// already (select) or the op cannot be interpreted.
  bool runOtherValueOp(const Op &O, std::vector<double> &Out);
  bool runArith(const Op &O, std::vector<double> &Out);
  bool runCompare(const Op &O, double &Out);
  bool runAggregate(const Op &O, std::vector<double> &Out);

  const Module &M;
  const std::map<std::string, RunValue> &Globals;
  unsigned Seed, MaxIter;
  unsigned Depth = 0;
  std::vector<const Func *> CurFuncs;
  llvm::DenseMap<const Value *, RunValue> Env;
  RunResult Result;
  std::string Error;
};

bool Interp::runArith(const Op &O, std::vector<double> &Out) {
  const Type &R = O.result()->type();
  if (R.isMatrix() || R.isArray())
    return fail(std::string("cannot interpret matrix/array '") + O.name() + "'");
  unsigned N = R.scalarCount();
  for (unsigned I = 0; I < N; ++I) {
    double A = comp(O, 0, I), B = O.numOperands() > 1 ? comp(O, 1, I) : 0;
    switch (O.code()) {
    case OpCode::Add: Out.push_back(A + B); break;
    case OpCode::Sub: Out.push_back(A - B); break;
    case OpCode::Mul: Out.push_back(A * B); break;
    case OpCode::Div: Out.push_back(A / B); break;
    case OpCode::Mod: Out.push_back(A - B * std::floor(A / B)); break;
    default: Out.push_back(-A); break; // Neg
    }
  }
  return true;
}

bool Interp::runCompare(const Op &O, double &Out) {
  const RunValue &A = Env[O.operand(0)], &B = Env[O.operand(1)];
  bool Equal;
  if (O.operand(0)->type().isString()) {
    Equal = A.Str == B.Str;
  } else {
    unsigned N = std::max(A.Numbers.size(), B.Numbers.size());
    Equal = true;
    for (unsigned I = 0; I < N; ++I)
      Equal &= comp(O, 0, I) == comp(O, 1, I);
  }
  double X = A.Numbers.empty() ? 0 : A.Numbers[0], Y = B.Numbers.empty() ? 0 : B.Numbers[0];
  Relation Rel = O.info().Rel;
  Out = isEquality(Rel) ? Equal == (Rel == Relation::Eq) : relationHolds(Rel, X, Y);
  return true;
}

bool Interp::runAggregate(const Op &O, std::vector<double> &Out) {
  const Type &T = O.operand(0)->type();
  unsigned Per = T.isArray() ? T.scalarCount() : 1;
  auto Index = [&](unsigned K) {
    double D = num(O, K)[0];
    return D >= 0 && D == std::floor(D) ? static_cast<int>(D) : -1;
  };
  int First = Index(1);
  if (T.isMatrix())
    First = (First < 0 || Index(2) < 0 || First > 3 || Index(2) > 3) ? -1
                                                                     : First * 4 + Index(2);
  else
    First = First < 0 ? -1 : First * Per;
  const std::vector<double> &Agg = num(O, 0);
  if (First < 0 || First + Per > Agg.size())
    return fail(std::string("index out of range in '") + O.name() + "'");
  if (O.code() == OpCode::Extract) {
    Out.assign(Agg.begin() + First, Agg.begin() + First + Per);
    return true;
  }
  Out = Agg;
  const std::vector<double> &V = num(O, O.numOperands() - 1);
  std::copy(V.begin(), V.end(), Out.begin() + First);
  return true;
}

void Interp::runValueOp(const Op &O) {
  std::vector<double> Out;
  double X;
  switch (O.info().Family) {
  case OpFamily::Arith:
    if (!runArith(O, Out))
      return;
    break;
  case OpFamily::Compare:
  case OpFamily::WeightCompare:
    runCompare(O, X);
    Out = {X};
    break;
  default:
    if (!runOtherValueOp(O, Out))
      return;
  }
  set(O.result(), std::move(Out));
}

bool Interp::runOtherValueOp(const Op &O, std::vector<double> &Out) {
  double W, X;
  switch (O.code()) {
  case OpCode::Dot:
    Out = {comp(O, 0, 0) * comp(O, 1, 0) + comp(O, 0, 1) * comp(O, 1, 1) +
           comp(O, 0, 2) * comp(O, 1, 2)};
    break;
  case OpCode::Cross:
    Out = {comp(O, 0, 1) * comp(O, 1, 2) - comp(O, 0, 2) * comp(O, 1, 1),
           comp(O, 0, 2) * comp(O, 1, 0) - comp(O, 0, 0) * comp(O, 1, 2),
           comp(O, 0, 0) * comp(O, 1, 1) - comp(O, 0, 1) * comp(O, 1, 0)};
    break;
  case OpCode::Extract: case OpCode::Insert:
    return runAggregate(O, Out);
  case OpCode::Triple: case OpCode::Array: case OpCode::Matrix:
    for (unsigned I = 0; I < O.numOperands(); ++I)
      Out.insert(Out.end(), num(O, I).begin(), num(O, I).end());
    if (O.code() == OpCode::Matrix && Out.size() == 1) {
      X = Out[0];
      Out.assign(16, 0.0);
      for (unsigned I = 0; I < 4; ++I)
        Out[I * 5] = X;
    }
    break;
  case OpCode::Cast:
    X = num(O, 0)[0];
    if (O.operand(0)->type().isFloat() && O.result()->type().isMatrix()) {
      Out.assign(16, 0.0);
      for (unsigned I = 0; I < 4; ++I)
        Out[I * 5] = X;
    } else if (O.operand(0)->type().isFloat()) {
      Out.assign(O.result()->type().scalarCount(), X);
    } else {
      Out = num(O, 0);
    }
    break;
  case OpCode::BoolAnd: Out = {double(num(O, 0)[0] != 0 && num(O, 1)[0] != 0)}; break;
  case OpCode::BoolOr: Out = {double(num(O, 0)[0] != 0 || num(O, 1)[0] != 0)}; break;
  case OpCode::BoolNot: Out = {double(num(O, 0)[0] == 0)}; break;
  case OpCode::WeightAnd: Out = {num(O, 0)[0] * num(O, 1)[0]}; break;
  case OpCode::WeightOr:
    W = num(O, 0)[0], X = num(O, 1)[0];
    Out = {W + X - W * X};
    break;
  case OpCode::WeightNot: Out = {1 - num(O, 0)[0]}; break;
  case OpCode::Blend:
    // Exactly the selected value at a crisp weight (IR.h), the formula otherwise.
    W = num(O, 0)[0];
    if (W == 1 || W == 0)
      Out = num(O, W == 1 ? 1 : 2);
    else
      for (unsigned I = 0; I < num(O, 1).size(); ++I)
        Out.push_back(W * num(O, 1)[I] + (1 - W) * num(O, 2)[I]);
    break;
  case OpCode::Select:
    Env[O.result()] = Env[O.operand(num(O, 0)[0] != 0 ? 1 : 2)];
    return false;
  default:
    return fail(std::string("cannot interpret '") + O.name() + "'");
  }
  return true;
}

std::string formatValue(const RunValue &V) {
  if (V.Numbers.empty())
    return quoteString(V.Str);
  if (V.Numbers.size() == 1)
    return formatNumber(V.Numbers[0]);
  std::string S = "(";
  for (size_t I = 0; I < V.Numbers.size(); ++I)
    S += (I ? ", " : "") + formatNumber(V.Numbers[I]);
  return S + ")";
}

} // namespace

RunResult runFunction(const Module &M, const Func &F,
                      const std::map<std::string, RunValue> &Globals, unsigned Seed,
                      unsigned MaxIterations) {
  return Interp(M, Globals, Seed, MaxIterations).run(F);
}

std::string formatRunResult(const RunResult &R) {
  if (!R.Ok)
    return "error: " + R.Error + "\n";
  std::string S;
  for (auto &[Name, V] : R.Stores)
    S += Name + " = " + formatValue(V) + "\n";
  for (size_t I = 0; I < R.Returned.size(); ++I)
    S += "return " + std::to_string(I) + " = " + formatValue(R.Returned[I]) + "\n";
  return S;
}

} // namespace ir
} // namespace slc
