//===- frontend/LowerInternal.h - state of the AST -> IR lowering -*- C++ -*-===//
//
// Private to the Lower*.cpp files. The Lowerer walks one shader at a time:
// LowerDecl.cpp (shaders, parameters, inlined functions, slots), LowerStmt.cpp
// (statements and structured control flow), LowerExpr.cpp (operators, casts,
// assignments), LowerCall.cpp (builtin calls and their mangled names; the
// derivative builtins stay calls for passes/DerivativeExpansion.h).
//
// Slots. Every variable, writable global and control flag is a slot with a dense
// id; `Env[id]` is its current SSA value (null when out of scope). Regions start
// from a copy of Env; a slot whose value differs at the end of a region becomes a
// result of the region op, so values flow out through `yield`. Slot ids are dense
// and assigned in source order, which keeps the output deterministic.
//
//===----------------------------------------------------------------------===//

#ifndef SLC_FRONTEND_LOWERINTERNAL_H
#define SLC_FRONTEND_LOWERINTERNAL_H

#include "frontend/Globals.h"
#include "frontend/Lowering.h"
#include "ir/IRBuilder.h"

#include "llvm/ADT/DenseMap.h"
#include "llvm/ADT/StringMap.h"

#include <algorithm>
#include <functional>
#include <vector>

namespace slc {
namespace lower {

using Env = std::vector<ir::Value *>;

/// One enclosing loop: its break and continue flags.
struct LoopContext {
  unsigned BreakSlot, ContinueSlot;
};

/// One function being inlined (or the shader itself): its return flag and slot.
struct FrameContext {
  unsigned ReturnFlagSlot = 0;
  int ReturnValueSlot = -1;
  Type ReturnType;
  /// Depth of the loop stack when the frame began.
  size_t LoopBase = 0;
};

/// Lowers one translation unit.
class Lowerer {
public:
  Lowerer(const SemaInfo &Info, DiagnosticsEngine &Diags)
      : Info(Info), Diags(Diags), SM(Diags.getSourceMgr()) {}
  std::unique_ptr<ir::Module> run(const TranslationUnit &TU);

  // --- LowerDecl.cpp ------------------------------------------------------------
  void lowerShader(const ShaderDecl &S);
  void declareParams(const ShaderDecl &S);
  bool evalDefault(const Expr *E, const Type &T, ir::Literal &L);
  void readGlobals(const ShaderDecl &S);
  void storeGlobalsAndOutputs();
  ir::Value *inlineCall(const CallExpr &CE);
  unsigned newSlot(ir::Value *Init);
  /// Vals = E, padded with nulls for slots created since.
  void restore(const Env &E);
  unsigned slotForDecl(const VarDecl *D);
  int slotForGlobal(llvm::StringRef Name);
  void declareLocal(const VarDecl &D);

  // --- LowerStmt.cpp ------------------------------------------------------------
  void lowerStmt(const Stmt *S);
  void lowerStmtList(const std::vector<const Stmt *> &List, size_t From);
  void lowerIf(const IfStmt &S);
  void lowerLoop(const Stmt &S, const Expr *Cond, const Expr *Step, const Stmt *Body);
  void lowerLoopStep(const Stmt *Body, const Expr *Step, const LoopContext &LC);
  using CreateCarriedFn = std::function<ir::Op *(const std::vector<ir::Value *> &)>;
  using FillCarriedFn = std::function<Env(ir::Op &, const Env &AtStart)>;
  /// A loop or light op whose iteration arguments are the slots its body changes:
  /// \p Create makes the op for the inits, \p Fill lowers its regions (iteration
  /// arguments bound) and returns the environment to yield from region
  /// \p BodyRegion. When the body changed slots that are not carried yet, the op
  /// is removed and built again with the larger set (a fixpoint).
  void buildCarried(const CreateCarriedFn &Create, const FillCarriedFn &Fill,
                    unsigned BodyRegion, SourceLocation Loc);
  void lowerBreakContinue(unsigned Level, bool IsBreak, SourceLocation Loc);
  void lowerReturn(const ReturnStmt &S);
  void lowerIlluminance(const IlluminanceStmt &S);
  void lowerLightRegion(ir::OpCode Code, std::vector<ir::Value *> Fixed,
                        const Stmt *Body);
  /// Builds `if Cond` whose then-region runs \p Then (and else-region \p Else, may
  /// be null), merging changed slots into results.
  void buildIf(ir::Value *Cond, const std::function<void()> &Then,
               const std::function<void()> &Else);
  ir::Value *activePredicate();
  void markCarriedVarying(ir::Op &O);
  bool mayJump(const Stmt *S, unsigned Depth) const;

  // --- LowerExpr.cpp ------------------------------------------------------------
  ir::Value *lowerExpr(const Expr *E);
  ir::Value *lowerExprAs(const Expr *E, const Type &T);
  ir::Value *lowerCond(const Expr *E);
  ir::Value *lowerVarRef(const VarRefExpr &E);
  ir::Value *lowerUnary(const UnaryExpr &E);
  ir::Value *lowerBinary(const BinaryExpr &E);
  ir::Value *lowerAssign(const AssignExpr &E);
  ir::Value *lowerConditional(const ConditionalExpr &E);
  ir::Value *lowerCast(const CastExpr &E);
  ir::Value *lowerTuple(const TupleExpr &E);
  ir::Value *lowerInitList(const InitListExpr &E, const Type &T);
  ir::Value *lowerIndex(const IndexExpr &E);
  /// Converts \p V to the frontend type \p T (float->triple/matrix, triple kinds).
  ir::Value *convert(ir::Value *V, const Type &T);
  ir::Value *convertKind(ir::Value *V, ir::TypeKind K);
  /// Stores \p V into the lvalue \p LHS (a VarRefExpr or IndexExpr of one).
  void assignTo(const Expr *LHS, ir::Value *V);
  int lvalueSlot(const Expr *LHS);
  ir::Value *arith(BinaryOp Op, ir::Value *A, ir::Value *B, const Type &Result);

  // --- LowerCall.cpp ------------------------------------------------------------
  ir::Value *lowerCall(const CallExpr &E);
  ir::Value *lowerBuiltin(const CallExpr &E, const BuiltinOverload &O);
  ir::Value *lowerGenericCall(const CallExpr &E, const BuiltinOverload &O);
  ir::Value *lowerBuiltinAsOp(const CallExpr &E, const BuiltinOverload &O, bool &Done);
  ir::Value *lowerTransformCall(const CallExpr &E, const BuiltinOverload &O);
  ir::Value *lowerTextureCall(const CallExpr &E, const BuiltinOverload &O);
  std::vector<ir::Value *> lowerArgs(const CallExpr &E, const BuiltinOverload &O);
  ir::Value *lowerFilterstep(const CallExpr &E);

  // --- helpers ------------------------------------------------------------------
  ir::Type irType(const Type &T) const;
  ir::TypeKind irKind(BaseType B) const;
  ir::Loc loc(SourceLocation L) const;
  void at(SourceLocation L) { B->setLoc(loc(L)); }
  void error(SourceLocation L, const llvm::Twine &Msg);
  /// Runs \p Fn with the builder appending to the end of \p R.
  void inRegion(ir::Region &R, const std::function<void()> &Fn);

  const SemaInfo &Info;
  DiagnosticsEngine &Diags;
  llvm::SourceMgr &SM;
  std::unique_ptr<ir::Module> M;
  ir::Func *F = nullptr;
  ir::IRBuilder *B = nullptr;
  const ShaderDecl *Shader = nullptr;
  bool Failed = false;

  Env Vals;
  /// Type of each slot's values.
  std::vector<ir::Type> SlotTypes;
  llvm::DenseMap<const VarDecl *, unsigned> DeclSlots;
  llvm::StringMap<unsigned> GlobalSlots;
  /// Initial value of each global slot (to store only globals that changed).
  std::vector<std::pair<std::string, ir::Value *>> GlobalInits;
  /// Output parameters: slot and IR parameter.
  std::vector<std::pair<unsigned, ir::Value *>> OutputParams;
  std::vector<LoopContext> Loops;
  std::vector<FrameContext> Frames;
  /// Depth of illuminance/illuminate/solar nesting.
  unsigned LightDepth = 0;
  /// Functions being inlined (for a recursion check).
  std::vector<const FunctionDecl *> InlineStack;
};

} // namespace lower
} // namespace slc

#endif // SLC_FRONTEND_LOWERINTERNAL_H
