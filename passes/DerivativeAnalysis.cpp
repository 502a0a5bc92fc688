//===- DerivativeAnalysis.cpp - Which values need derivatives --------------===//
//
// The builtin table is ir/Builtins.def expanded once into a small list of
// (name, parameter kinds, derivative attributes); the marking is a backward worklist
// over the rules of DerivativeAnalysis.h.
//
//===----------------------------------------------------------------------===//

#include "passes/DerivativeAnalysis.h"

#include "llvm/ADT/SmallVector.h"
#include "llvm/Support/CommandLine.h"
#include "llvm/Support/raw_ostream.h"

namespace slc {
namespace passes {

using namespace ir;

DerivativeOptions &derivativeOptions() {
  static DerivativeOptions Opts;
  return Opts;
}

namespace {

llvm::cl::opt<bool, true> ForceDerivsOpt(
    "force-derivs", llvm::cl::desc("Mark every varying value as needing derivatives"),
    llvm::cl::location(derivativeOptions().ForceDerivs));
llvm::cl::opt<bool, true>
    DerivStatsOpt("deriv-stats",
                  llvm::cl::desc("Print how many values carry derivative information"),
                  llvm::cl::location(derivativeOptions().PrintStats));
llvm::cl::opt<bool, true>
    PrintDerivsOpt("print-derivs",
                   llvm::cl::desc("List the values the derivative analysis marks"),
                   llvm::cl::location(derivativeOptions().PrintMarked));

/// One overload of Builtins.def reduced to what matching and seeding need.
struct BuiltinDerivRow {
  std::string Name;
  std::vector<std::string> Params; ///< "float", "output color", "float[]", ...
  enum { None, NameValue, Any } VarArgs = None;
  DerivativeUse Use;
};

std::vector<std::string> splitList(llvm::StringRef S, char Sep) {
  llvm::SmallVector<llvm::StringRef, 8> Parts;
  S.split(Parts, Sep, -1, /*KeepEmpty=*/false);
  std::vector<std::string> Out;
  for (llvm::StringRef P : Parts)
    Out.push_back(P.trim().str());
  return Out;
}

/// Builtins.def's contract: "RET(ARG, ARG, ...)" and "key:value;key" attributes.
BuiltinDerivRow parseRow(const char *Name, llvm::StringRef Sig, llvm::StringRef Attrs) {
  BuiltinDerivRow Row;
  Row.Name = Name;
  llvm::StringRef Inside = Sig.substr(Sig.find('(') + 1);
  Inside = Inside.substr(0, Inside.rfind(')'));
  Row.Params = splitList(Inside, ',');
  if (!Row.Params.empty() && Row.Params.back() == "...") {
    Row.Params.pop_back();
    Row.VarArgs = BuiltinDerivRow::NameValue;
  }
  for (const std::string &A : splitList(Attrs, ';')) {
    llvm::StringRef Key = llvm::StringRef(A).split(':').first;
    llvm::StringRef Val = llvm::StringRef(A).split(':').second;
    if (Key == "deriv")
      for (const std::string &I : splitList(Val, ','))
        Row.Use.Args.push_back(std::stoul(I));
    else if (Key == "derivglobals")
      Row.Use.Globals = splitList(Val, ',');
    else if (Key == "varargs")
      Row.VarArgs = BuiltinDerivRow::Any; // repeat or any: accept whatever follows
  }
  return Row;
}

const std::vector<BuiltinDerivRow> &builtinRows() {
  static const std::vector<BuiltinDerivRow> Rows = [] {
    std::vector<BuiltinDerivRow> R;
#define SL_BUILTIN(Name, Sig, Category, Attrs) R.push_back(parseRow(#Name, Sig, Attrs));
#include "ir/Builtins.def"
    return R;
  }();
  return Rows;
}

bool paramAccepts(llvm::StringRef P, const Type &T) {
  P.consume_front("output ");
  P.consume_front("uniform ");
  if (P.consume_back("[]"))
    return T.isArray();
  if (T.isArray())
    return false;
  if (P == "string")
    return T.isString();
  if (P == "float")
    return T.isFloat();
  if (P == "matrix")
    return T.isMatrix() || T.isFloat();
  return T.isTriple() || T.isFloat(); // color point vector normal, float promoted
}

/// Do the operands fit \p Row, with output parameters taken as operands or not?
bool rowFits(const BuiltinDerivRow &Row, const Op &Call, bool OutputsAreOperands) {
  unsigned I = 0;
  for (const std::string &P : Row.Params) {
    if (!OutputsAreOperands && llvm::StringRef(P).starts_with("output "))
      continue;
    if (I >= Call.numOperands() || !paramAccepts(P, Call.operand(I)->type()))
      return false;
    ++I;
  }
  unsigned Rest = Call.numOperands() - I;
  switch (Row.VarArgs) {
  case BuiltinDerivRow::None:
    return Rest == 0;
  case BuiltinDerivRow::Any:
    return true;
  case BuiltinDerivRow::NameValue:
    if (Rest % 2)
      return false;
    for (unsigned J = I; J < Call.numOperands(); J += 2)
      if (!Call.operand(J)->type().isString())
        return false;
    return true;
  }
  return false;
}

void addUse(DerivativeUse &To, const DerivativeUse &From) {
  for (unsigned A : From.Args)
    if (std::find(To.Args.begin(), To.Args.end(), A) == To.Args.end())
      To.Args.push_back(A);
  for (const std::string &G : From.Globals)
    if (std::find(To.Globals.begin(), To.Globals.end(), G) == To.Globals.end())
      To.Globals.push_back(G);
}

} // namespace

llvm::StringRef builtinBaseName(llvm::StringRef Callee) {
  return Callee.split('.').first;
}

DerivativeUse derivativeUseOfCall(const Op &Call) {
  llvm::StringRef Base = builtinBaseName(Call.symbol());
  DerivativeUse Fitting, All;
  bool AnyFits = false;
  for (const BuiltinDerivRow &Row : builtinRows()) {
    if (Row.Name != Base)
      continue;
    addUse(All, Row.Use);
    if (rowFits(Row, Call, true) || rowFits(Row, Call, false)) {
      AnyFits = true;
      addUse(Fitting, Row.Use);
    }
  }
  DerivativeUse Use = Fitting;
  if (!AnyFits && All.any()) {
    // No overload fits the operands (a lowering-specific form such as
    // texture.c(name, channel, s, t)): every operand may be a consumed one.
    Use.Globals = All.Globals;
    for (unsigned I = 0; I < Call.numOperands(); ++I)
      Use.Args.push_back(I);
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

bool runDerivativeAnalysis(Module &M) {
  const DerivativeOptions &Opts = derivativeOptions();
  if (!Opts.PrintStats && !Opts.PrintMarked)
    return false;
  DerivativeStats Total;
  for (auto &F : M.funcs()) {
    DerivativeInfo Info = analyzeDerivatives(*F, Opts.ForceDerivs);
    if (Opts.PrintMarked)
      printMarked(*F, Info, llvm::errs());
    if (Opts.PrintStats)
      llvm::errs() << "deriv-stats @" << F->name() << ": " << Info.Marked.size() << " of "
                   << Info.NumValues << " values carry derivatives\n";
    Total.Marked += Info.Marked.size();
    Total.Values += Info.NumValues;
  }
  if (Opts.PrintStats)
    llvm::errs() << "deriv-stats total: " << Total.Marked << " of " << Total.Values
                 << " values carry derivatives\n";
  return false;
}

} // namespace passes
} // namespace slc
