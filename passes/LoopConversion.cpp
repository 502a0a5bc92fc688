//===- LoopConversion.cpp - Loops on varying conditions --------------------===//
//
// The four steps of LoopConversion.h, one function each, applied innermost loop
// first (a post-order list taken before any change, since the steps insert ops next
// to the loops).
//
//===----------------------------------------------------------------------===//

#include "passes/LoopConversion.h"

#include "ir/IRBuilder.h"


#include <utility>

namespace slc {
namespace passes {

using namespace ir;

namespace {

using Use = std::pair<Op *, unsigned>;

std::vector<Use> usesOf(Func &F, const Value *V) {
  std::vector<Use> Uses;
  F.walk([&](Op &O) {
    for (unsigned I = 0; I < O.numOperands(); ++I)
      if (O.operand(I) == V)
        Uses.push_back({&O, I});
  });
  return Uses;
}

void collectLoopsPostOrder(Region &R, std::vector<Op *> &Loops) {
  for (auto &O : R.ops()) {
    for (unsigned I = 0; I < O->numRegions(); ++I)
      collectLoopsPostOrder(O->region(I), Loops);
    if (O->code() == OpCode::Loop)
      Loops.push_back(O.get());
  }
}

class LoopConverter {
public:
  LoopConverter(Func &F, Op &Loop, unsigned Cap) : F(F), L(Loop), Cap(Cap) {}

  void run() {
    NumOrig = L.numIterArgs();
    for (auto &O : L.region(0).ops())
      if (!O->isTerminator())
        CondOps.push_back(O.get());
    CondValue = L.region(0).terminator()->operand(0);
    std::vector<std::pair<Use, unsigned>> ResultUses; // (use, result index)
    for (unsigned I = 0; I < NumOrig; ++I)
      for (Use U : usesOf(F, L.result(I)))
        ResultUses.push_back({U, I});
    addStateArgs();
    rewriteBody();
    std::vector<Value *> Final = buildExit();
    rewriteCondition();
    for (auto &[U, I] : ResultUses)
      U.first->setOperand(U.second, Final[I]);
  }

private:
  /// Copies the original condition ops before \p Pos in \p R, operands mapped by
  /// \p Map; returns the copied condition value.
  Value *copyCondition(Region &R, Region::iterator Pos, ValueMap &Map) {
    for (Op *O : CondOps)
      R.insert(Pos, cloneOp(*O, &F, Map));
    auto It = Map.find(CondValue);
    return It == Map.end() ? CondValue : It->second;
  }

  Value *addState(Value *Init, Type T, const std::string &Name) {
    L.addOperand(Init);
    Value *A = L.addIterArg(T);
    Value *R = L.addResult(T);
    A->setName(Name);
    R->setName(Name + ".exit");
    return A;
  }

  /// %active = true, %iters = 0, %exited = false, %done_i = init_i.
  void addStateArgs() {
    Region &Outer = *L.parent();
    IRBuilder B(Outer, Outer.find(&L));
    B.setLoc(L.loc());
    CapValue = B.constant(double(Cap));
    Value *True = B.constantBool(true), *False = B.constantBool(false);
    Value *Zero = B.constant(0.0);
    Act = addState(True, Type::varying(TypeKind::Bool), "active");
    Count = addState(Zero, Type::varying(TypeKind::Float), "iters");
    Exited = addState(False, Type::varying(TypeKind::Bool), "exited");
    for (unsigned I = 0; I < NumOrig; ++I) {
      Value *Init = L.operand(L.numFixedOperands() + I);
      const std::string &X = L.iterArg(I)->name();
      Type T = L.iterArg(I)->type().withDetail(Detail::Varying);
      Done.push_back(addState(Init, T, X.empty() ? "done" : X + ".done"));
    }
  }

  /// condition (%active && %c && %iters < cap)
  void rewriteCondition() {
    Op *C = L.region(0).terminator();
    IRBuilder B(L.region(0), L.region(0).find(C));
    B.setLoc(C->loc());
    Value *Go = B.cmp(OpCode::BoolAnd, Act, CondValue);
    Value *Below = B.cmp(OpCode::CmpLt, Count, CapValue);
    C->setOperand(0, B.cmp(OpCode::BoolAnd, Go, Below));
  }

  /// The exit rule: points whose condition fails now leave with x.
  ///   merged = select(%exited, select(%e, x, done), x)
  Value *merge(IRBuilder &B, Value *E, Value *Ex, Value *X, Value *D) {
    return B.select(Ex, B.select(E, X, D), X);
  }

  /// %c' = copy(%c); %e = %active && !%c'; done' = merge; %exited' = %exited || %e;
  /// %active' = %active && %c'; x' as before (not blended); %iters' = %iters + 1.
  void rewriteBody() {
    Region &Body = L.region(1);
    ValueMap Map;
    Value *C = copyCondition(Body, Body.ops().begin(), Map);
    Op *Y = Body.terminator();
    IRBuilder B(Body, Body.find(Y));
    B.setLoc(L.loc());
    Value *E = B.cmp(OpCode::BoolAnd, Act, B.op(OpCode::BoolNot, {C}));
    std::vector<Value *> Next(Y->operands().begin(), Y->operands().end());
    Next.push_back(B.cmp(OpCode::BoolAnd, Act, C));
    Next.push_back(B.add(Count, B.constant(1.0)));
    Next.push_back(B.cmp(OpCode::BoolOr, Exited, E));
    for (unsigned I = 0; I < NumOrig; ++I)
      Next.push_back(merge(B, E, Exited, L.iterArg(I), Done[I]));
    Y->setOperands(Next);
  }

  Value *result(const Value *IterArg) { return L.result(IterArg->index()); }

  /// After the loop: r = merge(%e, %exited, x, done) with %e = %active && !%c, then
  /// if (%active && %c && %iters >= cap) { loopcap.hit; unbounded r } else { r }.
  std::vector<Value *> buildExit() {
    Region &Outer = *L.parent();
    auto After = std::next(Outer.find(&L));
    ValueMap Map;
    for (unsigned I = 0; I < L.numIterArgs(); ++I)
      Map[L.iterArg(I)] = L.result(I);
    Value *C = copyCondition(Outer, After, Map);
    IRBuilder B(Outer, After);
    B.setLoc(L.loc());
    Value *ActR = result(Act);
    Value *E = B.cmp(OpCode::BoolAnd, ActR, B.op(OpCode::BoolNot, {C}));
    std::vector<Value *> Merged;
    std::vector<Type> Types;
    for (unsigned I = 0; I < NumOrig; ++I) {
      Merged.push_back(merge(B, E, result(Exited), L.result(I), result(Done[I])));
      Types.push_back(L.result(I)->type());
    }
    Value *Still = B.cmp(OpCode::BoolAnd, ActR, C);
    Value *AtCap = B.cmp(OpCode::CmpGe, result(Count), CapValue);
    Value *Hit = B.cmp(OpCode::BoolAnd, Still, AtCap);
    return B.ifOp(
        Hit, Types,
        [&](IRBuilder &T) {
          T.setLoc(L.loc());
          T.region().insert(T.region().ops().end(),
                            std::make_unique<Op>(OpCode::LoopCapHit, L.loc()));
          std::vector<Value *> Wide;
          for (Value *R : Merged) // a string has no range to widen
            Wide.push_back(R->type().Kind == TypeKind::String
                               ? R
                               : T.op(OpCode::Unbounded, {R}));
          T.yield(Wide);
        },
        [&](IRBuilder &E2) { E2.yield(Merged); });
  }

  Func &F;
  Op &L;
  unsigned Cap;
  unsigned NumOrig = 0;
  std::vector<Op *> CondOps;
  Value *CondValue = nullptr, *CapValue = nullptr;
  Value *Act = nullptr, *Count = nullptr, *Exited = nullptr;
  std::vector<Value *> Done;
};

} // namespace

bool convertLoops(Module &M) {
  bool Changed = false;
  for (auto &F : M.funcs()) {
    std::vector<Op *> Loops;
    collectLoopsPostOrder(F->body(), Loops);
    for (Op *L : Loops) {
      Op *C = L->region(0).terminator();
      if (!C || C->numOperands() != 1 || !C->operand(0)->isVarying())
        continue;
      LoopConverter(*F, *L, M.config().LoopCap).run();
      Changed = true;
    }
  }
  return Changed;
}

} // namespace passes
} // namespace slc
