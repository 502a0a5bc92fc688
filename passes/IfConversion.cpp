//===- IfConversion.cpp - Varying conditions become weights ----------------===//
//
// Three sweeps over each function, in the order of IfConversion.h: retype the
// varying booleans, replace their producers (and selects on them), then convert the
// uniform booleans that now flow into weight positions.
//
//===----------------------------------------------------------------------===//

#include "passes/IfConversion.h"
#include "passes/PassManager.h"

#include "ir/IRBuilder.h"

#include "llvm/Support/raw_ostream.h"

namespace slc {
namespace passes {

using namespace ir;

namespace {

bool isVaryingBool(const Value *V) { return V->type().isBool() && V->isVarying(); }

/// Effects that would run twice (or in the wrong order) when both paths run.
bool hasPathEffects(const Region &R) {
  for (auto &O : R.ops()) {
    if (O->isTerminator() || O->code() == OpCode::LoopCapHit)
      continue;
    if (O->hasEffects() && O->code() != OpCode::Call)
      return true;
    for (unsigned I = 0; I < O->numRegions(); ++I)
      if (hasPathEffects(O->region(I)))
        return true;
  }
  return false;
}

class FuncIfConverter {
public:
  explicit FuncIfConverter(Func &F) : F(F) {}

  bool run() {
    retypeVaryingBools();
    replaceProducers();
    clampUnknownWeights();
    convertUniformBoolUses();
    warnUnconvertible();
    return Changed;
  }

private:
  void retypeVaryingBools() {
    F.walk([&](Op &O) {
      for (unsigned I = 0; I < O.numResults(); ++I)
        retype(O.result(I));
      for (unsigned I = 0; I < O.numIterArgs(); ++I)
        retype(O.iterArg(I));
    });
  }

  void retype(Value *V) {
    if (!isVaryingBool(V))
      return;
    V->setType(Type::varying(TypeKind::Float));
    if (V->owner() && V->owner()->code() == OpCode::Unbounded)
      UnknownWeights.push_back(V);
    Changed = true;
  }

  /// `unbounded` of a bool is "either value": as a weight, the range [0, 1], i.e.
  /// clamp(unbounded, 0, 1) (the whole line clamped).
  void clampUnknownWeights() {
    for (Value *V : UnknownWeights) {
      Op &O = *V->owner();
      Region &R = *O.parent();
      IRBuilder B(R, std::next(R.find(&O)));
      B.setLoc(O.loc());
      Value *W = B.call("clamp.ffff", {V, B.constant(0.0), B.constant(1.0)}, V->type());
      replaceAllUsesWith(F, V, W);
      W->owner()->setOperand(0, V);
    }
  }

  /// Ops whose result became a weight, and selects choosing by a weight.
  void replaceProducers() {
    std::vector<Op *> ToReplace;
    F.walk([&](Op &O) {
      if (!weightFormOf(O.code()))
        return;
      bool Select = O.code() == OpCode::Select;
      if ((Select && O.operand(0)->type().isFloat()) ||
          (!Select && O.result()->type().isFloat()))
        ToReplace.push_back(&O);
    });
    for (Op *O : ToReplace)
      replaceWithCode(*O, *weightFormOf(O->code()));
  }

  void replaceWithCode(Op &Old, OpCode Code) {
    auto New = std::make_unique<Op>(Code, Old.loc());
    New->setOperands(Old.operands());
    Value *R = New->addResult(Old.result()->type());
    R->setName(Old.result()->name());
    Region &Parent = *Old.parent();
    Parent.insert(Parent.find(&Old), std::move(New));
    replaceAllUsesWith(F, Old.result(), R);
    Parent.remove(&Old);
    Changed = true;
  }

  void convertUniformBoolUses() {
    std::vector<Op *> All;
    F.walk([&](Op &O) { All.push_back(&O); });
    for (Op *O : All)
      convertOperandsOf(*O);
  }

  void convertOperandsOf(Op &O) {
    if (isWeightOp(O.code())) {
      for (unsigned I = 0; I < O.numOperands(); ++I)
        convertOperand(O, I, O);
      return;
    }
    if (O.code() == OpCode::Blend)
      return convertOperand(O, 0, O);
    if (O.code() == OpCode::Yield)
      return convertYield(O);
    for (unsigned I = 0; I < O.numIterArgs(); ++I)
      if (O.iterArg(I)->type().isFloat())
        convertOperand(O, O.numFixedOperands() + I, O);
  }

  void convertYield(Op &Y) {
    Op *Parent = Y.parent()->parentOp();
    if (!Parent)
      return;
    for (unsigned I = 0; I < Y.numOperands(); ++I) {
      const Value *Dest = Parent->code() == OpCode::If ? Parent->result(I)
                                                        : Parent->iterArg(I);
      if (Dest->type().isFloat())
        convertOperand(Y, I, Y);
    }
  }

  /// Makes operand \p I of \p O a weight, inserting the conversion before \p At.
  void convertOperand(Op &O, unsigned I, Op &At) {
    Value *B = O.operand(I);
    if (!B->type().isBool())
      return;
    IRBuilder Build(*At.parent(), At.parent()->find(&At));
    Build.setLoc(At.loc());
    Value *W;
    if (B->owner() && B->owner()->code() == OpCode::Constant)
      W = Build.constant(B->owner()->literal().Numbers[0] != 0 ? 1.0 : 0.0);
    else
      W = Build.select(B, Build.constant(1.0), Build.constant(0.0));
    O.setOperand(I, W);
    Changed = true;
  }

  void warnUnconvertible() {
    F.walk([&](Op &O) {
      if (O.code() != OpCode::If || !O.operand(0)->type().isFloat())
        return;
      bool Strings = false;
      for (unsigned I = 0; I < O.numResults(); ++I)
        Strings |= O.result(I)->type().Kind == TypeKind::String;
      if (Strings || hasPathEffects(O.region(0)) || hasPathEffects(O.region(1)))
        warn(O, Strings ? "a varying if yields strings, which cannot be blended"
                        : "a varying if contains stores; both paths may run");
    });
  }

  void warn(const Op &O, const char *Msg) { passWarning("if-conversion", F, &O, Msg); }

  Func &F;
  std::vector<Value *> UnknownWeights;
  bool Changed = false;
};

} // namespace

bool convertIfs(Module &M) {
  bool Changed = false;
  for (auto &F : M.funcs())
    Changed |= FuncIfConverter(*F).run();
  return Changed;
}

} // namespace passes
} // namespace slc
