//===- Uniformity.cpp - Uniform/varying analysis ---------------------------===//
//
// The contract and the rules are in Uniformity.h; the code below is one function
// per rule family and a fixed-point driver.
//
//===----------------------------------------------------------------------===//

#include "passes/Uniformity.h"

#include <utility>
#include <vector>

namespace slc {
namespace passes {

using namespace ir;

namespace {

class UniformityAnalysis {
public:
  explicit UniformityAnalysis(Module &M) : M(M) {}

  bool run() {
    std::vector<std::pair<Value *, Detail>> Before = snapshot();
    reset();
    do {
      Changed = false;
      for (auto &F : M.funcs())
        sweepFunc(*F);
    } while (Changed);
    for (auto &[V, D] : Before)
      if (V->detail() != D)
        return true;
    return false;
  }

private:
  void forEachValue(const std::function<void(Value *)> &Fn) {
    for (auto &F : M.funcs())
      F->walk([&](Op &O) {
        for (unsigned I = 0; I < O.numResults(); ++I)
          Fn(O.result(I));
        for (unsigned I = 0; I < O.numIterArgs(); ++I)
          Fn(O.iterArg(I));
      });
  }

  std::vector<std::pair<Value *, Detail>> snapshot() {
    std::vector<std::pair<Value *, Detail>> S;
    forEachValue([&](Value *V) { S.push_back({V, V->detail()}); });
    for (auto &F : M.funcs())
      for (unsigned I = 0; I < F->numParams(); ++I)
        S.push_back({F->paramValue(I), F->paramValue(I)->detail()});
    return S;
  }

  void reset() {
    forEachValue([](Value *V) { V->setDetail(Detail::Uniform); });
    for (auto &F : M.funcs()) {
      if (F->isShader())
        continue;
      for (Type &T : F->resultTypes())
        T.Det = Detail::Uniform;
    }
  }

  void raise(Value *V, bool Varying) {
    if (Varying && !V->isVarying()) {
      V->setDetail(Detail::Varying);
      Changed = true;
    }
  }

  void raise(Type &T, bool Varying) {
    if (Varying && T.Det != Detail::Varying) {
      T.Det = Detail::Varying;
      Changed = true;
    }
  }

  static bool anyVarying(const Op &O, unsigned From, unsigned To) {
    for (unsigned I = From; I < To; ++I)
      if (O.operand(I)->isVarying())
        return true;
    return false;
  }

  void sweepFunc(Func &F) {
    CurFunc = &F;
    sweepRegion(F.body());
  }

  void sweepRegion(Region &R) {
    for (auto &O : R.ops())
      sweepOp(*O);
  }

  void sweepOp(Op &O) {
    for (unsigned I = 0; I < O.numRegions(); ++I)
      sweepRegion(O.region(I));
    if (isIterating(O.code()))
      return sweepIterating(O);
    switch (O.code()) {
    case OpCode::Global: {
      const GlobalInfo *G = lookupGlobal(O.symbol());
      return raise(O.result(), !G || G->Varying);
    }
    case OpCode::If:
      return sweepIf(O);
    case OpCode::CallFunc:
      return sweepCallFunc(O);
    case OpCode::Return:
      return sweepReturn(O);
    default:
      break;
    }
    bool Varying = O.isVaryingCall() || anyVarying(O, 0, O.numOperands());
    for (unsigned I = 0; I < O.numResults(); ++I)
      raise(O.result(I), Varying);
  }

  static Op *yieldOf(Region &R) { return R.terminator(); }

  static bool yieldedVarying(Region &R, unsigned I) {
    Op *Y = yieldOf(R);
    return Y && I < Y->numOperands() && Y->operand(I)->isVarying();
  }

  void sweepIf(Op &O) {
    bool Cond = O.operand(0)->isVarying();
    for (unsigned I = 0; I < O.numResults(); ++I)
      raise(O.result(I), Cond || yieldedVarying(O.region(0), I) ||
                             yieldedVarying(O.region(1), I));
  }

  void sweepIterating(Op &O) {
    bool Light = O.code() != OpCode::Loop;
    bool Cond = false;
    if (!Light) {
      Op *C = yieldOf(O.region(0));
      Cond = C && C->numOperands() == 1 && C->operand(0)->isVarying();
    }
    Region &Body = O.region(O.numRegions() - 1);
    for (unsigned I = 0; I < O.numIterArgs(); ++I) {
      bool V = Light || Cond || O.operand(O.numFixedOperands() + I)->isVarying() ||
               yieldedVarying(Body, I);
      raise(O.iterArg(I), V);
      raise(O.result(I), O.iterArg(I)->isVarying());
    }
  }

  void sweepCallFunc(Op &O) {
    bool Args = anyVarying(O, 0, O.numOperands());
    Func *Callee = M.lookup(O.symbol());
    std::vector<Type> Res = Callee ? Callee->callResultTypes() : std::vector<Type>();
    for (unsigned I = 0; I < O.numResults(); ++I)
      raise(O.result(I), Args || (I < Res.size() && Res[I].isVarying()) || !Callee);
  }

  void sweepReturn(Op &O) {
    Func &F = *CurFunc;
    if (F.isShader())
      return;
    unsigned I = 0;
    for (; I < F.resultTypes().size() && I < O.numOperands(); ++I)
      raise(F.resultTypes()[I], O.operand(I)->isVarying());
    for (unsigned P = 0; P < F.numParams() && I < O.numOperands(); ++P)
      if (F.param(P).IsOutput)
        raise(F.paramValue(P), O.operand(I++)->isVarying());
  }

  Module &M;
  Func *CurFunc = nullptr;
  bool Changed = false;
};

} // namespace

bool computeUniformity(Module &M) { return UniformityAnalysis(M).run(); }

} // namespace passes
} // namespace slc
