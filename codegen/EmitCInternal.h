//===- codegen/EmitCInternal.h - State of the C emitter -----------*- C++ -*-===//
//
// Private to codegen/EmitC*.cpp: EmitC.cpp (values, templates, regions, loops),
// EmitCOps.cpp (one case per op family, light ops), EmitCDescriptor.cpp (the
// parameter block, the parameter table, the exported descriptor).
//
//===----------------------------------------------------------------------===//

#ifndef SLC_CODEGEN_EMITCINTERNAL_H
#define SLC_CODEGEN_EMITCINTERNAL_H

#include "codegen/EmitC.h"

#include "llvm/ADT/DenseMap.h"
#include "llvm/ADT/DenseSet.h"
#include "llvm/ADT/StringSet.h"

#include <string>
#include <vector>

namespace slc {
namespace codegen {

/// A C variable a region's yield assigns, with the IR type it holds.
struct Target {
  std::string Name;
  ir::Type Ty;
};

/// Emits one shader.
class Emitter {
public:
  Emitter(const ir::Func &F, const ModeDescriptor &Mode, const EmitOptions &Opts,
          std::string &Err)
      : F(F), Mode(Mode), Opts(Opts), Err(Err) {}
  void run(llvm::raw_ostream &OS);

  // EmitC.cpp
  std::string cType(const ir::Type &T);
  std::string arrayType(const ir::Type &T);
  static char shape(const ir::Type &T);
  std::string name(const ir::Value *V);
  void line(const std::string &S);
  void define(const ir::Value *V, const std::string &Expr);
  std::string expand(const std::string &T, const std::vector<ir::Value *> &Ops,
                     const ModeDescriptor *M = nullptr, bool Lift = false);
  void fail(const std::string &Msg);
  void countUses(const ir::Region &R);
  void emitRegion(const ir::Region &R, const std::vector<Target> *Targets);
  void emitYield(const ir::Op &Y, const std::vector<Target> *Targets);
  std::string zero(const ir::Type &T);
  void declareVar(const std::string &Name, const ir::Type &T);
  std::vector<Target> declareResults(const ir::Op &O);
  std::vector<Target> declareIterArgs(const ir::Op &O);
  void markUnusedResults(const ir::Op &O);
  void emitResultsFromIterArgs(const ir::Op &O);
  void emitIf(const ir::Op &O);
  void emitWeightedIf(const ir::Op &O);
  void emitWeightedIfFlags(const ir::Op &O, const std::string &W);
  void emitLoop(const ir::Op &O);
  void assignAll(const std::vector<Target> &To, const std::vector<Target> &From);

  // EmitCRange.cpp: range-mode conversions, weights, noise-symbol slots.
  bool range() const { return Mode.isRange(); }
  std::string convert(const std::string &Expr, const ir::Type &From, const ir::Type &To);
  std::string lift(const ir::Value *V);
  std::string rangeOf(const std::string &Expr);
  std::string blendExpr(const std::string &W, const ir::Type &T, const std::string &A,
                        const std::string &B);
  std::string globalRead(const std::string &Field, const std::string &Sym,
                         const ir::Type &T);
  std::string entireOf(const ir::Type &T);
  void assignSlots();
  void emitFresh(const ir::Value *V);

  // EmitCOps.cpp
  void emitOp(const ir::Op &O);
  void emitConstant(const ir::Op &O);
  void emitTemplated(const ir::Op &O);
  std::string templatedExpr(const ir::Op &O);
  bool emitHostDifference(const ir::Op &O);
  void emitCall(const ir::Op &O);
  void emitStream(const ir::Op &O);
  void emitInputDeriv(const ir::Op &O);
  void emitAtRead(const ir::Op &O, const ir::Op &Def, bool AtU);
  void voidUnmentioned(const ir::Op &O, const std::string &Text);
  void emitAggregate(const ir::Op &O);
  void emitTransform(const ir::Op &O);
  void emitLightOp(const ir::Op &O);
  void openIlluminance(const ir::Op &O);
  void openLightSource(const ir::Op &O);
  void openRangeIlluminance(const ir::Op &O, const std::string &W);
  void openRangeLightSource(const ir::Op &O, const std::string &W);
  void emitRangeLightOp(const ir::Op &O);
  std::string literalExpr(const ir::Type &T, const ir::Literal &L, size_t First);

  // EmitCDescriptor.cpp
  void emitParamStruct(llvm::raw_ostream &OS);
  void emitInitParams(llvm::raw_ostream &OS);
  void emitDescriptor(llvm::raw_ostream &OS);
  void emitPrologue();

  const ir::Func &F;
  const ModeDescriptor &Mode;
  const EmitOptions &Opts;
  std::string &Err;
  /// AA bounded: the slot (>= 2) each chosen value starts a fresh symbol in.
  llvm::DenseMap<const ir::Value *, unsigned> FreshSlot;
  unsigned long GlobalsShifted = 0;
  std::vector<std::string> Warnings;
  llvm::DenseMap<const ir::Value *, std::string> Names;
  llvm::DenseSet<const ir::Value *> Used;
  llvm::StringSet<> ArrayTypes;
  std::string TypeDefs, Body;
  unsigned Indent = 1;
  unsigned TmpCounter = 0;
  /// Names of the results `$rK` refers to while expanding a statement template.
  const std::vector<std::string> *CurResults = nullptr;
  unsigned long GlobalsRead = 0, GlobalsWritten = 0;
  bool NeedsDerivs = false, UsesLighting = false;
  /// The light ops (illuminance, illuminate, solar) enclosing the op being emitted,
  /// innermost last: a shifted read of L, Cl or Ol takes its value from them.
  std::vector<const ir::Op *> LightOps;
  /// Range modes: how many weighted ifs and converted loops (conditions that vary
  /// over the area) enclose the op being emitted.
  unsigned VaryingControl = 0;
  /// The shifted L, Cl or Ol (stream.u/v of the per-light global Sym) read inside
  /// the innermost light op, or "" after a diagnostic (emitAtRead).
  std::string shiftedLightGlobal(const std::string &Sym, bool AtU);
  /// Which reading of at_du / at_dv the body uses: stream.u/v (dd: the globals at
  /// the shifted points) or input.du/dv (ad: their partial derivatives).
  bool ReadsStreams = false, ReadsInputDerivs = false;
  /// The descriptor's deriv_mode: 1 (ad) when the body reads input derivatives, or
  /// under -deriv=ad when it reads no streams either.
  bool derivModeAD() const { return ReadsInputDerivs || (Opts.Arith.ad() && !ReadsStreams); }
};

/// Index of a shading global in slrt_global_id (ir/Globals.def's AbiId), or -1.
inline int globalId(const std::string &Name) { return ir::globalAbiId(Name); }

} // namespace codegen
} // namespace slc

#endif // SLC_CODEGEN_EMITCINTERNAL_H
