//===- DerivativeAnalysis.cpp - Which values need derivatives --------------===//
//
// Seeds come from the rows of ir/BuiltinTable.h (the call's symbol names its row);
// the marking is a backward worklist over the rules of DerivativeAnalysis.h.
//
//===----------------------------------------------------------------------===//

#include "passes/DerivativeAnalysis.h"

#include "ir/BuiltinTable.h"

#include "llvm/Support/raw_ostream.h"

namespace slc {
namespace passes {

using namespace ir;

llvm::StringRef builtinBaseName(llvm::StringRef Callee) {
  return Callee.split('.').first;
}

/// The row a call names: its symbol ("noise.fp", "texture.c"), else (IR written
/// by hand: "texture", "Du.f") the overload of its base name that sema's
/// resolution picks for the operand types and the first result's type.
static const BuiltinRow *rowOfCall(const Op &Call) {
  if (const BuiltinRow *R = BuiltinTable::get().bySymbol(Call.symbol()))
    return R;
  std::vector<BuiltinType> Args;
  for (unsigned I = 0; I < Call.numOperands(); ++I)
    Args.push_back(builtinTypeOf(Call.operand(I)->type()));
  BuiltinType Result;
  if (Call.numResults())
    Result = builtinTypeOf(Call.result(0)->type());
  return resolveBuiltin(builtinBaseName(Call.symbol()), Args,
                        Call.numResults() ? &Result : nullptr)
      .Best;
}

DerivativeUse derivativeUseOfCall(const Op &Call) {
  DerivativeUse Use;
  if (const BuiltinRow *R = rowOfCall(Call)) {
    Use.Args = R->DerivArgs;
    Use.Globals = R->DerivGlobals;
  }
  // Positions past the operands (an output argument lowered to a result) are moot.
  llvm::erase_if(Use.Args, [&](unsigned A) { return A >= Call.numOperands(); });
  return Use;
}

namespace {

class Marker {
public:
  explicit Marker(DerivativeInfo &Info) : Info(Info) {}

  void seedFunc(Func &F) {
    F.walk([&](Op &O) {
      if (O.code() != OpCode::Call)
        return;
      DerivativeUse Use = derivativeUseOfCall(O);
      for (unsigned A : Use.Args)
        mark(O.operand(A));
      Info.ImplicitGlobals.insert(Use.Globals.begin(), Use.Globals.end());
    });
  }

  void markAllVarying(Func &F) {
    for (unsigned I = 0; I < F.numParams(); ++I)
      mark(F.paramValue(I));
    F.walk([&](Op &O) {
      for (unsigned I = 0; I < O.numResults(); ++I)
        mark(O.result(I));
      for (unsigned I = 0; I < O.numIterArgs(); ++I)
        mark(O.iterArg(I));
    });
  }

  void propagate() {
    while (!Work.empty()) {
      const Value *V = Work.back();
      Work.pop_back();
      if (V->kind() == Value::Kind::Result)
        markInputsOfResult(*V->owner(), V->index());
      else if (V->kind() == Value::Kind::IterArg)
        markInputsOfIterArg(*V->owner(), V->index());
    }
  }

private:
  void mark(const Value *V) {
    if (V->isVarying() && Info.Marked.insert(V).second)
      Work.push_back(V);
  }

  void markYielded(const Region &R, unsigned I) {
    Op *Y = R.terminator();
    if (Y && I < Y->numOperands())
      mark(Y->operand(I));
  }

  void markInputsOfResult(const Op &O, unsigned I) {
    if (isIterating(O.code()))
      return mark(O.iterArg(I));
    if (O.code() != OpCode::If) {
      for (Value *Operand : O.operands())
        mark(Operand);
      return;
    }
    mark(O.operand(0));
    markYielded(O.region(0), I);
    markYielded(O.region(1), I);
  }

  void markInputsOfIterArg(const Op &O, unsigned I) {
    mark(O.operand(O.numFixedOperands() + I));
    markYielded(O.region(O.numRegions() - 1), I);
    if (O.code() == OpCode::Loop) {
      if (Op *C = O.region(0).terminator(); C && C->numOperands() == 1)
        mark(C->operand(0));
      return;
    }
    for (unsigned J = 0; J < O.numFixedOperands(); ++J)
      mark(O.operand(J));
  }

  DerivativeInfo &Info;
  std::vector<const Value *> Work;
};

unsigned countValues(Func &F) {
  unsigned N = F.numParams();
  F.walk([&](Op &O) { N += O.numResults() + O.numIterArgs(); });
  return N;
}

std::string valueLabel(const Value *V) {
  if (!V->name().empty())
    return "%" + V->name();
  if (V->kind() == Value::Kind::Param)
    return "param#" + std::to_string(V->index());
  return std::string(V->owner()->name()) + "#" + std::to_string(V->index());
}

void printMarked(Func &F, const DerivativeInfo &Info, llvm::raw_ostream &OS) {
  OS << "derivs @" << F.name() << ":";
  for (unsigned I = 0; I < F.numParams(); ++I)
    if (Info.isMarked(F.paramValue(I)))
      OS << " " << valueLabel(F.paramValue(I));
  F.walk([&](Op &O) {
    for (unsigned I = 0; I < O.numIterArgs(); ++I)
      if (Info.isMarked(O.iterArg(I)))
        OS << " " << valueLabel(O.iterArg(I));
    for (unsigned I = 0; I < O.numResults(); ++I)
      if (Info.isMarked(O.result(I)))
        OS << " " << valueLabel(O.result(I));
  });
  for (const std::string &G : Info.ImplicitGlobals)
    OS << " global:" << G;
  OS << "\n";
}

} // namespace

DerivativeInfo analyzeDerivatives(Func &F, bool Force) {
  DerivativeInfo Info;
  Info.NumValues = countValues(F);
  Marker M(Info);
  if (Force)
    M.markAllVarying(F);
  M.seedFunc(F);
  M.propagate();
  return Info;
}

DerivativeStats derivativeStats(Module &M, bool Force) {
  DerivativeStats S;
  for (auto &F : M.funcs()) {
    DerivativeInfo Info = analyzeDerivatives(*F, Force);
    S.Marked += Info.Marked.size();
    S.Values += Info.NumValues;
  }
  return S;
}

bool runDerivativeAnalysis(Module &M, const PassOptions &Opts) {
  if (!Opts.PrintDerivStats && !Opts.PrintMarkedDerivs)
    return false;
  llvm::raw_ostream &OS = Opts.report();
  DerivativeStats Total;
  for (auto &F : M.funcs()) {
    DerivativeInfo Info = analyzeDerivatives(*F, Opts.ForceDerivs);
    if (Opts.PrintMarkedDerivs)
      printMarked(*F, Info, OS);
    if (Opts.PrintDerivStats)
      OS << "deriv-stats @" << F->name() << ": " << Info.Marked.size() << " of "
                   << Info.NumValues << " values carry derivatives\n";
    Total.Marked += Info.Marked.size();
    Total.Values += Info.NumValues;
  }
  if (Opts.PrintDerivStats)
    OS << "deriv-stats total: " << Total.Marked << " of " << Total.Values
                 << " values carry derivatives\n";
  return false;
}

} // namespace passes
} // namespace slc
