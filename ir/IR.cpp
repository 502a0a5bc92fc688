//===- IR.cpp - Core data structures of the slc IR -------------------------===//
//
// The opcode property table (expanded from Ops.def), type names, and the ownership
// plumbing of values, ops, regions, functions and modules. See IR.h for semantics.
//
//===----------------------------------------------------------------------===//

#include "ir/IR.h"

#include <cassert>
#include <cstring>

namespace slc {
namespace ir {

namespace {
/// The names of the Weight column as OpCode values; None: no weight form.
namespace weight_column {
#define SLC_OP(Enum, ...) constexpr int Enum = static_cast<int>(OpCode::Enum);
#include "ir/Ops.def"
constexpr int None = -1;
} // namespace weight_column

const OpInfo OpTable[] = {
#define SLC_OP(Enum, Mn, F, Min, Max, Res, Pure, Eff, Comm, Fold, Aff, Der, Reg, R, W) \
  {Mn, OpFamily::F, Min, Max, Res, Pure != 0, Eff != 0, Comm != 0, Fold != 0,          \
   AffineClass::Aff, DerivRule::Der, Reg, OpFamily::F == OpFamily::Terminator,         \
   Relation::R, weight_column::W},
#include "ir/Ops.def"
};

const GlobalInfo GlobalTable[] = {
#define SLC_GLOBAL(Name, Kind, Varying, Writable, AbiId, Dbl, Type, S, L, D, V, I)      \
  {#Name, TypeKind::Kind, Varying != 0, Writable != 0, Dbl != 0},
#include "ir/Globals.def"
};
const int GlobalAbiIds[] = {
#define SLC_GLOBAL(Name, Kind, Varying, Writable, AbiId, Dbl, Type, S, L, D, V, I) AbiId,
#include "ir/Globals.def"
};
constexpr int NumGlobals = sizeof(GlobalAbiIds) / sizeof(GlobalAbiIds[0]);

const char *const KindNames[] = {"void",  "bool",   "float",  "color", "point",
                                 "vector", "normal", "matrix", "string"};
const char *const FuncKindNames[] = {"function", "surface", "displacement",
                                     "light",    "volume",  "imager"};
} // namespace

const OpInfo &opInfo(OpCode Code) { return OpTable[static_cast<unsigned>(Code)]; }
const char *opName(OpCode Code) { return opInfo(Code).Mnemonic; }

bool lookupOpCode(const std::string &Mnemonic, OpCode &Code) {
  for (unsigned I = 0; I < sizeof(OpTable) / sizeof(OpTable[0]); ++I)
    if (Mnemonic == OpTable[I].Mnemonic) {
      Code = static_cast<OpCode>(I);
      return true;
    }
  return false;
}

bool isBinaryArith(OpCode Code) {
  return opFamily(Code) == OpFamily::Arith && opInfo(Code).MinOperands == 2;
}

bool isWeightOp(OpCode Code) {
  OpFamily F = opFamily(Code);
  return F == OpFamily::WeightCompare || F == OpFamily::WeightBool;
}

bool isIterating(OpCode Code) {
  OpFamily F = opFamily(Code);
  return F == OpFamily::Loop || F == OpFamily::Light;
}

std::optional<OpCode> weightFormOf(OpCode Code) {
  int W = opInfo(Code).WeightForm;
  return W < 0 ? std::nullopt : std::optional<OpCode>(static_cast<OpCode>(W));
}

bool relationHolds(Relation R, double X, double Y) {
  switch (R) {
  case Relation::Lt: return X < Y;
  case Relation::Le: return X <= Y;
  case Relation::Gt: return X > Y;
  case Relation::Ge: return X >= Y;
  case Relation::Eq: return X == Y;
  case Relation::Ne: return X != Y;
  case Relation::None: break;
  }
  assert(false && "relationHolds of an op that is no comparison");
  return false;
}

const GlobalInfo *lookupGlobal(const std::string &Name) {
  for (const GlobalInfo &G : GlobalTable)
    if (Name == G.Name)
      return &G;
  return nullptr;
}

int globalAbiId(const std::string &Name) {
  for (int I = 0; I < NumGlobals; ++I)
    if (Name == GlobalTable[I].Name)
      return GlobalAbiIds[I];
  return -1;
}

const char *kindName(TypeKind K) { return KindNames[static_cast<unsigned>(K)]; }

bool lookupKind(const std::string &Name, TypeKind &K) {
  for (unsigned I = 0; I < sizeof(KindNames) / sizeof(KindNames[0]); ++I)
    if (Name == KindNames[I]) {
      K = static_cast<TypeKind>(I);
      return true;
    }
  return false;
}

const char *funcKindName(FuncKind K) { return FuncKindNames[static_cast<unsigned>(K)]; }

bool lookupFuncKind(const std::string &Name, FuncKind &K) {
  for (unsigned I = 0; I < sizeof(FuncKindNames) / sizeof(FuncKindNames[0]); ++I)
    if (Name == FuncKindNames[I]) {
      K = static_cast<FuncKind>(I);
      return true;
    }
  return false;
}

unsigned Type::scalarCount() const {
  switch (Kind) {
  case TypeKind::Float:
    return 1;
  case TypeKind::Color:
  case TypeKind::Point:
  case TypeKind::Vector:
  case TypeKind::Normal:
    return 3;
  case TypeKind::Matrix:
    return 16;
  default:
    return 0;
  }
}

std::string Type::shapeStr() const {
  std::string S = kindName(Kind);
  if (ArrayLen)
    S += "[" + std::to_string(ArrayLen) + "]";
  return S;
}

std::string Type::str() const {
  return std::string(Det == Detail::Varying ? "varying " : "uniform ") + shapeStr();
}

//===-- Region -------------------------------------------------------------===//

Op *Region::terminator() const {
  if (Ops.empty() || !Ops.back()->isTerminator())
    return nullptr;
  return Ops.back().get();
}

Op *Region::insert(iterator Pos, std::unique_ptr<Op> O) {
  assert(O && !O->ParentRegion && "op already in a region");
  O->ParentRegion = this;
  if (O->Regions.empty() && O->info().NumRegions)
    O->createRegions(ParentFn);
  return Ops.insert(Pos, std::move(O))->get();
}

Region::iterator Region::find(const Op *O) {
  for (auto It = Ops.begin(); It != Ops.end(); ++It)
    if (It->get() == O)
      return It;
  assert(false && "op not in region");
  return Ops.end();
}

std::unique_ptr<Op> Region::remove(Op *O) {
  auto It = find(O);
  std::unique_ptr<Op> Owned = std::move(*It);
  Ops.erase(It);
  Owned->ParentRegion = nullptr;
  return Owned;
}

//===-- Op -----------------------------------------------------------------===//

Value *Op::addResult(Type T) {
  Results.push_back(std::make_unique<Value>(Value::Kind::Result, T, Results.size()));
  Results.back()->OwnerOp = this;
  return Results.back().get();
}

void Op::eraseResult(unsigned I) {
  Results.erase(Results.begin() + I);
  for (unsigned J = I; J < Results.size(); ++J)
    Results[J]->Index = J;
}

Value *Op::addIterArg(Type T) {
  IterArgs.push_back(std::make_unique<Value>(Value::Kind::IterArg, T, IterArgs.size()));
  IterArgs.back()->OwnerOp = this;
  return IterArgs.back().get();
}

void Op::eraseIterArg(unsigned I) {
  IterArgs.erase(IterArgs.begin() + I);
  for (unsigned J = I; J < IterArgs.size(); ++J)
    IterArgs[J]->Index = J;
}

void Op::createRegions(Func *F) {
  assert(Regions.empty() && "regions already created");
  for (unsigned I = 0; I < info().NumRegions; ++I)
    Regions.push_back(std::make_unique<Region>(this, F));
}

bool Op::isCommutative() const {
  if (!info().Commutative)
    return false;
  if (Code == OpCode::Mul)
    for (Value *V : Operands)
      if (V->type().isMatrix())
        return false;
  return true;
}

void Op::walk(const std::function<void(Op &)> &Fn) {
  for (auto &R : Regions)
    for (auto &O : R->ops()) {
      Fn(*O);
      O->walk(Fn);
    }
}

//===-- Func and Module ----------------------------------------------------===//

Func::Func(std::string Name, FuncKind K)
    : Name(std::move(Name)), Kind(K), Body(std::make_unique<Region>(nullptr, this)) {}

Value *Func::addParam(const std::string &PName, Type T, bool IsOutput) {
  Param P;
  P.Val = std::make_unique<Value>(Value::Kind::Param, T, Params.size());
  P.Val->OwnerFunc = this;
  P.Val->setName(PName);
  P.IsOutput = IsOutput;
  Params.push_back(std::move(P));
  return Params.back().Val.get();
}

Value *Func::addParam(const std::string &PName, Type T, Literal Default, bool IsOutput) {
  Value *V = addParam(PName, T, IsOutput);
  Params.back().HasDefault = true;
  Params.back().Default = std::move(Default);
  return V;
}

std::vector<Type> Func::callResultTypes() const {
  std::vector<Type> Types = Results;
  for (const Param &P : Params)
    if (P.IsOutput)
      Types.push_back(P.Val->type());
  return Types;
}

void Func::walk(const std::function<void(Op &)> &Fn) {
  for (auto &O : Body->ops()) {
    Fn(*O);
    O->walk(Fn);
  }
}

Func &Module::addFunc(const std::string &Name, FuncKind K) {
  Funcs.push_back(std::make_unique<Func>(Name, K));
  return *Funcs.back();
}

Func *Module::lookup(const std::string &Name) const {
  for (auto &F : Funcs)
    if (F->name() == Name)
      return F.get();
  return nullptr;
}

void Module::eraseFunc(Func *F) {
  for (auto It = Funcs.begin(); It != Funcs.end(); ++It)
    if (It->get() == F) {
      Funcs.erase(It);
      return;
    }
}

//===-- Rewriting helpers --------------------------------------------------===//

void replaceUses(Region &R, const std::function<Value *(Value *)> &Map) {
  for (auto &O : R.ops()) {
    for (unsigned I = 0; I < O->numOperands(); ++I)
      if (Value *New = Map(O->operand(I)))
        O->setOperand(I, New);
    for (unsigned I = 0; I < O->numRegions(); ++I)
      replaceUses(O->region(I), Map);
  }
}

void replaceAllUsesWith(Func &F, Value *From, Value *To) {
  replaceUses(F.body(), [&](Value *V) { return V == From ? To : nullptr; });
}

std::unique_ptr<Op> cloneOp(const Op &Src, Func *F, ValueMap &Map) {
  auto New = std::make_unique<Op>(Src.code(), Src.loc());
  for (Value *V : Src.operands()) {
    auto It = Map.find(V);
    New->addOperand(It == Map.end() ? V : It->second);
  }
  New->setLiteral(Src.literal());
  New->setVaryingCall(Src.isVaryingCall());
  for (unsigned I = 0; I < Src.numResults(); ++I) {
    Value *R = New->addResult(Src.result(I)->type());
    R->setName(Src.result(I)->name());
    Map[Src.result(I)] = R;
  }
  for (unsigned I = 0; I < Src.numIterArgs(); ++I) {
    Value *A = New->addIterArg(Src.iterArg(I)->type());
    A->setName(Src.iterArg(I)->name());
    Map[Src.iterArg(I)] = A;
  }
  if (Src.numRegions())
    New->createRegions(F);
  for (unsigned I = 0; I < Src.numRegions(); ++I) {
    Region &To = New->region(I);
    for (auto &O : Src.region(I).ops())
      To.insert(To.ops().end(), cloneOp(*O, F, Map));
  }
  return New;
}

} // namespace ir
} // namespace slc
