//===- frontend/LowerDecl.cpp - shaders, parameters, slots, inlining -------===//
//
// The top of the lowering: one Func per shader, its parameters (defaults folded to
// literals), the shading globals read once at entry into slots, the stores of
// changed globals and output parameters at exit, and the inlining of user
// functions at their call sites (docs/lowering.md, "Functions").
//
//===----------------------------------------------------------------------===//

#include "frontend/LowerInternal.h"

#include "ir/IRBuilder.h"

#include "llvm/Support/Path.h"

#include <algorithm>

#include <cmath>

namespace slc {

std::unique_ptr<ir::Module> lowerTranslationUnit(const TranslationUnit &TU,
                                                 const SemaInfo &Info,
                                                 DiagnosticsEngine &Diags) {
  lower::Lowerer L(Info, Diags);
  return L.run(TU);
}

namespace lower {

std::unique_ptr<ir::Module> Lowerer::run(const TranslationUnit &TU) {
  M = std::make_unique<ir::Module>();
  for (const auto &D : TU.Decls)
    if (const auto *S = llvm::dyn_cast<ShaderDecl>(D.get()))
      lowerShader(*S);
  if (Failed)
    return nullptr;
  return std::move(M);
}

static ir::FuncKind funcKind(ShaderKind K) {
  switch (K) {
  case ShaderKind::Surface:
    return ir::FuncKind::Surface;
  case ShaderKind::Displacement:
    return ir::FuncKind::Displacement;
  case ShaderKind::Light:
    return ir::FuncKind::Light;
  case ShaderKind::Volume:
    return ir::FuncKind::Volume;
  case ShaderKind::Imager:
    return ir::FuncKind::Imager;
  }
  return ir::FuncKind::Surface;
}

void Lowerer::lowerShader(const ShaderDecl &S) {
  Shader = &S;
  F = &M->addFunc(S.Name, funcKind(S.Kind));
  ir::IRBuilder Top(F->body());
  B = &Top;
  Vals.clear();
  SlotTypes.clear();
  DeclSlots.clear();
  GlobalSlots.clear();
  GlobalInits.clear();
  OutputParams.clear();
  Loops.clear();
  Frames.clear();
  at(S.getLoc());
  declareParams(S);
  readGlobals(S);
  FrameContext Frame;
  Frame.ReturnFlagSlot = newSlot(B->constantBool(false));
  Frames.push_back(Frame);
  if (S.Body) {
    std::vector<const Stmt *> List;
    for (const auto &St : S.Body->Body)
      List.push_back(St.get());
    lowerStmtList(List, 0);
  }
  at(S.getLoc());
  storeGlobalsAndOutputs();
  B->ret({});
  B = nullptr;
}

void Lowerer::declareParams(const ShaderDecl &S) {
  for (const auto &P : S.Params) {
    ir::Type T = irType(P->DeclType);
    if (P->DeclType.isUnsizedArray()) {
      error(P->getLoc(), "unsized array parameter '" + P->Name +
                             "' is not supported by slc's shader interface");
      continue;
    }
    ir::Literal Default;
    bool Has = P->Init && evalDefault(P->Init.get(), P->DeclType, Default);
    ir::Value *V = Has ? F->addParam(P->Name, T, Default, P->DeclType.IsOutput)
                       : F->addParam(P->Name, T, P->DeclType.IsOutput);
    if (P->Init && !Has)
      error(P->Init->getLoc(), "the default of parameter '" + P->Name +
                                   "' is not a constant expression slc can fold");
    unsigned Slot = newSlot(V);
    DeclSlots[P.get()] = Slot;
    if (P->DeclType.IsOutput)
      OutputParams.push_back({Slot, V});
  }
}

static bool evalNumbers(const Expr *E, std::vector<double> &Out, std::string &Str,
                        bool &SpaceCast);

/// `a op b` on folded floats or triples (a float operand is splat).
static bool evalBinary(const BinaryExpr &Bin, std::vector<double> &Out, std::string &Str,
                       bool &SpaceCast) {
  std::vector<double> A, Bv;
  if (!evalNumbers(Bin.LHS.get(), A, Str, SpaceCast) ||
      !evalNumbers(Bin.RHS.get(), Bv, Str, SpaceCast) || !Str.empty())
    return false;
  if (A.size() == 1 && Bv.size() == 3)
    A = {A[0], A[0], A[0]};
  if (Bv.size() == 1 && A.size() == 3)
    Bv = {Bv[0], Bv[0], Bv[0]};
  if (A.size() != Bv.size() || A.size() > 3)
    return false;
  Out = A;
  for (size_t I = 0; I < A.size(); ++I) {
    switch (Bin.Op) {
    case BinaryOp::Add: Out[I] = A[I] + Bv[I]; break;
    case BinaryOp::Sub: Out[I] = A[I] - Bv[I]; break;
    case BinaryOp::Mul: Out[I] = A[I] * Bv[I]; break;
    case BinaryOp::Div: Out[I] = A[I] / Bv[I]; break;
    default: return false;
    }
  }
  return true;
}

/// radians, degrees, cos, sin, sqrt of a folded float.
static bool evalCall(const CallExpr &Call, std::vector<double> &Out, std::string &Str,
                     bool &SpaceCast) {
  if (Call.Args.size() != 1 || Call.CalleeDecl)
    return false;
  std::vector<double> A;
  if (!evalNumbers(Call.Args[0].get(), A, Str, SpaceCast) || A.size() != 1)
    return false;
  double X = A[0];
  const std::string &N = Call.Callee;
  if (N == "radians") X = X * (PiValue / 180);
  else if (N == "degrees") X = X * (180 / PiValue);
  else if (N == "cos") X = std::cos(X);
  else if (N == "sin") X = std::sin(X);
  else if (N == "sqrt") X = std::sqrt(X);
  else return false;
  Out = {X};
  return true;
}

/// Folds a parameter default to numbers (or a string). Handles what shader
/// parameter lists contain: literals, PI, tuples, unary minus, + - * /, casts and
/// a few pure math builtins of constants.
static bool evalNumbers(const Expr *E, std::vector<double> &Out, std::string &Str,
                        bool &SpaceCast) {
  if (const auto *FL = llvm::dyn_cast<FloatLiteral>(E)) {
    Out = {FL->Value};
    return true;
  }
  if (const auto *SL = llvm::dyn_cast<StringLiteral>(E)) {
    Str = SL->Value;
    return true;
  }
  if (const auto *VR = llvm::dyn_cast<VarRefExpr>(E)) {
    if (!VR->Decl && VR->GlobalIndex == piGlobalIndex()) {
      Out = {PiValue};
      return true;
    }
    return false;
  }
  if (const auto *U = llvm::dyn_cast<UnaryExpr>(E)) {
    if (U->Op == UnaryOp::Not || !evalNumbers(U->Operand.get(), Out, Str, SpaceCast))
      return false;
    if (U->Op == UnaryOp::Neg)
      for (double &X : Out)
        X = -X;
    return Str.empty();
  }
  if (const auto *T = llvm::dyn_cast<TupleExpr>(E)) {
    Out.clear();
    for (const auto &El : T->Elements) {
      std::vector<double> One;
      if (!evalNumbers(El.get(), One, Str, SpaceCast) || One.size() != 1)
        return false;
      Out.push_back(One[0]);
    }
    return true;
  }
  if (const auto *I = llvm::dyn_cast<InitListExpr>(E)) {
    Out.clear();
    for (const auto &El : I->Elements) {
      std::vector<double> One;
      if (!evalNumbers(El.get(), One, Str, SpaceCast))
        return false;
      Out.insert(Out.end(), One.begin(), One.end());
    }
    return true;
  }
  if (const auto *C = llvm::dyn_cast<CastExpr>(E)) {
    if (C->HasSpace && C->Space != "current" && C->Space != "rgb")
      SpaceCast = true;
    if (!evalNumbers(C->Operand.get(), Out, Str, SpaceCast))
      return false;
    if (Out.size() == 1 && C->Target.isTriple())
      Out = {Out[0], Out[0], Out[0]};
    return true;
  }
  if (const auto *Bin = llvm::dyn_cast<BinaryExpr>(E))
    return evalBinary(*Bin, Out, Str, SpaceCast);
  if (const auto *Call = llvm::dyn_cast<CallExpr>(E))
    return evalCall(*Call, Out, Str, SpaceCast);
  return false;
}

bool Lowerer::evalDefault(const Expr *E, const Type &T, ir::Literal &L) {
  std::vector<double> Nums;
  std::string Str;
  bool SpaceCast = false;
  if (!evalNumbers(E, Nums, Str, SpaceCast))
    return false;
  if (T.Base == BaseType::String) {
    L = ir::stringLiteral(Str);
    return Nums.empty();
  }
  if (!Str.empty())
    return false;
  unsigned Count = irType(T).scalarCount();
  if (Nums.size() == 1 && Count == 3)
    Nums = {Nums[0], Nums[0], Nums[0]};
  if (Nums.size() == 1 && Count == 16) {
    double D = Nums[0];
    Nums.assign(16, 0.0);
    for (int I = 0; I < 4; ++I)
      Nums[I * 5] = D;
  }
  unsigned Want = Count * (T.isArray() ? T.ArraySize : 1);
  if (Nums.size() != Want)
    return false;
  if (SpaceCast)
    Diags.warning(E->getLoc(), "the default is taken as \"current\"-space coordinates: "
                               "slc folds parameter defaults before any coordinate "
                               "system is known");
  L = ir::numbersLiteral(Nums);
  return true;
}

/// Globals that live in slots; L, Cl and Ol inside illuminance are per light.
void Lowerer::readGlobals(const ShaderDecl &S) {
  const ShaderSemaInfo *SI = Info.find(&S);
  if (!SI)
    return;
  std::vector<unsigned> Rows = SI->GlobalsRead;
  Rows.insert(Rows.end(), SI->GlobalsWritten.begin(), SI->GlobalsWritten.end());
  std::sort(Rows.begin(), Rows.end());
  Rows.erase(std::unique(Rows.begin(), Rows.end()), Rows.end());
  for (unsigned Row : Rows) {
    const GlobalVar *G = globalByIndex(Row);
    if (!G)
      continue;
    std::string Name = G->Name.str();
    bool PerLight = Name == "L" || Name == "Cl" || Name == "Ol";
    if (PerLight && (S.Kind != ShaderKind::Light || Name == "L"))
      continue;
    if (!ir::lookupGlobal(Name)) {
      error(S.getLoc(), "shading global '" + Name + "' is not supported by slc");
      continue;
    }
    ir::Value *V = B->global(Name);
    GlobalSlots[Name] = newSlot(V);
    GlobalInits.push_back({Name, V});
  }
}

void Lowerer::storeGlobalsAndOutputs() {
  for (auto &[Name, Init] : GlobalInits) {
    ir::Value *Now = Vals[GlobalSlots[Name]];
    const ir::GlobalInfo *G = ir::lookupGlobal(Name);
    if (Now != Init && G && G->Writable)
      B->storeGlobal(Name, Now);
  }
  for (auto &[Slot, Param] : OutputParams)
    if (Vals[Slot] != Param)
      B->storeOutput(Param, Vals[Slot]);
}

unsigned Lowerer::newSlot(ir::Value *Init) {
  unsigned Id = SlotTypes.size();
  SlotTypes.push_back(Init ? Init->type() : ir::Type());
  Vals.resize(Id + 1, nullptr);
  Vals[Id] = Init;
  return Id;
}

void Lowerer::restore(const Env &E) {
  Vals = E;
  Vals.resize(SlotTypes.size(), nullptr);
}

unsigned Lowerer::slotForDecl(const VarDecl *D) {
  auto It = DeclSlots.find(D);
  if (It != DeclSlots.end())
    return It->second;
  // A variable used before the lowering saw its declaration (not expected from a
  // checked AST): give it a zero value so lowering can continue.
  unsigned S = newSlot(B->constant(0.0));
  DeclSlots[D] = S;
  return S;
}

int Lowerer::slotForGlobal(llvm::StringRef Name) {
  auto It = GlobalSlots.find(Name);
  return It == GlobalSlots.end() ? -1 : int(It->second);
}

/// A zero value of type \p T (uninitialised RSL variables start at zero in slc).
static ir::Value *zeroOf(ir::IRBuilder &B, const ir::Type &T) {
  if (T.Kind == ir::TypeKind::String)
    return T.isArray() ? nullptr : B.constantString("");
  unsigned N = T.scalarCount() * (T.isArray() ? T.ArrayLen : 1);
  ir::Literal L = ir::numbersLiteral(std::vector<double>(N, 0.0));
  return B.constant(T.withDetail(ir::Detail::Uniform), L);
}

void Lowerer::declareLocal(const VarDecl &D) {
  if (D.DeclType.IsExtern) {
    // Alias the enclosing variable's (or global's) slot.
    auto It = Info.Externs.find(&D);
    if (It != Info.Externs.end() && It->second.Var)
      DeclSlots[&D] = slotForDecl(It->second.Var);
    else if (It != Info.Externs.end())
      if (const GlobalVar *G = globalByIndex(It->second.GlobalIndex))
        if (int S = slotForGlobal(G->Name); S >= 0)
          DeclSlots[&D] = unsigned(S);
    return;
  }
  at(D.getLoc());
  ir::Type T = irType(D.DeclType);
  ir::Value *V = nullptr;
  if (D.Init) {
    if (const auto *IL = llvm::dyn_cast<InitListExpr>(D.Init.get()))
      V = lowerInitList(*IL, D.DeclType);
    else
      V = lowerExprAs(D.Init.get(), D.DeclType);
  } else {
    V = zeroOf(*B, T);
  }
  if (!V) {
    error(D.getLoc(), "cannot lower the declaration of '" + D.Name + "'");
    V = B->constant(0.0);
  }
  unsigned S = newSlot(V);
  SlotTypes[S] = T;
  DeclSlots[&D] = S;
}

ir::Value *Lowerer::inlineCall(const CallExpr &CE) {
  const FunctionDecl &FD = *CE.CalleeDecl;
  if (std::find(InlineStack.begin(), InlineStack.end(), &FD) != InlineStack.end()) {
    error(CE.getLoc(), "recursive call of '" + FD.Name + "' cannot be inlined");
    return B->constant(0.0);
  }
  // Arguments are evaluated in the caller, then bound to fresh parameter slots.
  std::vector<ir::Value *> Args;
  for (size_t I = 0; I < CE.Args.size() && I < FD.Params.size(); ++I)
    Args.push_back(lowerExprAs(CE.Args[I].get(), FD.Params[I]->DeclType));
  std::vector<std::pair<unsigned, const Expr *>> OutBindings;
  for (size_t I = 0; I < Args.size(); ++I) {
    unsigned S = newSlot(Args[I]);
    DeclSlots[FD.Params[I].get()] = S;
    if (FD.Params[I]->DeclType.IsOutput)
      OutBindings.push_back({S, CE.Args[I].get()});
  }
  FrameContext Frame;
  at(CE.getLoc());
  Frame.ReturnFlagSlot = newSlot(B->constantBool(false));
  Frame.ReturnType = FD.ReturnType;
  Frame.LoopBase = Loops.size();
  if (!FD.ReturnType.isVoid()) {
    ir::Type RT = irType(FD.ReturnType);
    Frame.ReturnValueSlot = newSlot(zeroOf(*B, RT));
    SlotTypes[Frame.ReturnValueSlot] = RT;
  }
  Frames.push_back(Frame);
  InlineStack.push_back(&FD);
  if (FD.Body) {
    std::vector<const Stmt *> List;
    for (const auto &St : FD.Body->Body)
      List.push_back(St.get());
    lowerStmtList(List, 0);
  }
  InlineStack.pop_back();
  Frames.pop_back();
  for (auto &[Slot, ArgExpr] : OutBindings)
    assignTo(ArgExpr, Vals[Slot]);
  if (Frame.ReturnValueSlot < 0)
    return nullptr;
  return Vals[Frame.ReturnValueSlot];
}

//===--- helpers -----------------------------------------------------------===//

ir::TypeKind Lowerer::irKind(BaseType B) const {
  switch (B) {
  case BaseType::Float: return ir::TypeKind::Float;
  case BaseType::String: return ir::TypeKind::String;
  case BaseType::Color: return ir::TypeKind::Color;
  case BaseType::Point: return ir::TypeKind::Point;
  case BaseType::Vector: return ir::TypeKind::Vector;
  case BaseType::Normal: return ir::TypeKind::Normal;
  case BaseType::Matrix: return ir::TypeKind::Matrix;
  default: return ir::TypeKind::Void;
  }
}

ir::Type Lowerer::irType(const Type &T) const {
  ir::Detail D = T.isVarying() ? ir::Detail::Varying : ir::Detail::Uniform;
  unsigned Len = T.ArraySize > 0 ? unsigned(T.ArraySize) : 0;
  return ir::Type(irKind(T.Base), D, Len);
}

ir::Loc Lowerer::loc(SourceLocation L) const {
  ir::Loc R;
  if (!L.isValid())
    return R;
  unsigned Buf = SM.FindBufferContainingLoc(L);
  if (!Buf)
    return R;
  auto [Line, Col] = SM.getLineAndColumn(L, Buf);
  llvm::StringRef Id = SM.getMemoryBuffer(Buf)->getBufferIdentifier();
  R.File = llvm::sys::path::filename(Id).str();
  R.Line = Line;
  R.Col = Col;
  return R;
}

void Lowerer::error(SourceLocation L, const llvm::Twine &Msg) {
  Diags.error(L, Msg);
  Failed = true;
}

void Lowerer::inRegion(ir::Region &R, const std::function<void()> &Fn) {
  ir::IRBuilder Inner(R);
  Inner.setLoc(B->loc());
  ir::IRBuilder *Saved = B;
  B = &Inner;
  Fn();
  B = Saved;
}

} // namespace lower
} // namespace slc
