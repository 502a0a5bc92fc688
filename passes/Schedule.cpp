//===- Schedule.cpp - Latency-first order of straight-line ops -------------===//
//
// See Schedule.h for the contract. Segments are small (a shader has hundreds of
// ops), so the scheduler scans its candidates linearly at each step.
//
//===----------------------------------------------------------------------===//

#include "passes/Schedule.h"

#include "passes/DerivativeAnalysis.h"

#include "llvm/ADT/DenseMap.h"
#include "llvm/ADT/StringSwitch.h"

#include <vector>

namespace slc {
namespace passes {

using namespace ir;

namespace {

/// True for the ops the pass may move: pure and without regions.
bool isMovable(const Op &O) {
  return O.isPure() && O.numRegions() == 0 && !O.isTerminator();
}

/// The estimated latency of \p O in the range modes (units: a runtime addition).
unsigned latencyOf(const Op &O) {
  switch (O.code()) {
  case OpCode::Constant:
  case OpCode::Global:
    return 0;
  case OpCode::Mul:
  case OpCode::Dot:
  case OpCode::Cross:
  case OpCode::WeightAnd:
  case OpCode::WeightOr:
  case OpCode::Blend:
    return 8;
  case OpCode::Div:
  case OpCode::Mod:
    return 12;
  case OpCode::Call: {
    llvm::StringRef Base = builtinBaseName(O.symbol());
    return llvm::StringSwitch<unsigned>(Base)
        .Cases("sin", "cos", "tan", "asin", "acos", "atan", 40)
        .Cases("exp", "log", "pow", "sqrt", "inversesqrt", 40)
        .Cases("noise", "snoise", "pnoise", "cellnoise", "spline", 40)
        .Cases("length", "normalize", "distance", "smoothstep", 12)
        .Default(8);
  }
  default:
    return 4;
  }
}

/// List-schedules the movable ops Seg (in their original order); returns the new
/// order.
std::vector<Op *> scheduleSegment(const std::vector<Op *> &Seg) {
  const unsigned N = Seg.size();
  llvm::DenseMap<const Value *, unsigned> DefIndex;
  for (unsigned I = 0; I < N; ++I)
    for (unsigned R = 0; R < Seg[I]->numResults(); ++R)
      DefIndex[Seg[I]->result(R)] = I;
  std::vector<std::vector<unsigned>> Preds(N), Succs(N);
  for (unsigned I = 0; I < N; ++I)
    for (Value *V : Seg[I]->operands()) {
      auto It = DefIndex.find(V);
      if (It != DefIndex.end()) {
        Preds[I].push_back(It->second);
        Succs[It->second].push_back(I);
      }
    }
  std::vector<unsigned> Lat(N), Height(N, 0);
  for (unsigned I = 0; I < N; ++I)
    Lat[I] = latencyOf(*Seg[I]);
  for (unsigned I = N; I-- > 0;) { // users come later in the original order
    unsigned H = 0;
    for (unsigned S : Succs[I])
      H = std::max(H, Height[S]);
    Height[I] = Lat[I] + H;
  }
  std::vector<unsigned> Waiting(N), Finish(N, 0);
  std::vector<bool> Done(N, false);
  for (unsigned I = 0; I < N; ++I)
    Waiting[I] = Preds[I].size();
  std::vector<Op *> Order;
  Order.reserve(N);
  unsigned Clock = 0;
  while (Order.size() < N) {
    int Best = -1;
    unsigned BestStart = 0;
    for (unsigned I = 0; I < N; ++I) {
      if (Done[I] || Waiting[I])
        continue;
      unsigned Start = Clock;
      for (unsigned P : Preds[I])
        Start = std::max(Start, Finish[P]);
      bool Better;
      if (Best < 0)
        Better = true;
      else if ((Start <= Clock) != (BestStart <= Clock))
        Better = Start <= Clock; // an op that can start now first
      else if (Start > Clock && Start != BestStart)
        Better = Start < BestStart; // else the one that can start soonest
      else
        Better = Height[I] > Height[Best]; // then the longest remaining chain
      if (Better) {
        Best = static_cast<int>(I);
        BestStart = Start;
      }
    }
    Done[Best] = true;
    Clock = std::max(Clock, BestStart);
    Finish[Best] = Clock + Lat[Best];
    ++Clock;
    Order.push_back(Seg[Best]);
    for (unsigned S : Succs[Best])
      --Waiting[S];
  }
  return Order;
}

bool scheduleRegion(Region &R) {
  bool Changed = false;
  for (auto &O : R.ops())
    for (unsigned I = 0; I < O->numRegions(); ++I)
      Changed |= scheduleRegion(O->region(I));
  Region::OpList &Ops = R.ops();
  auto It = Ops.begin();
  while (It != Ops.end()) {
    if (!isMovable(**It)) {
      ++It;
      continue;
    }
    auto Begin = It;
    std::vector<Op *> Seg;
    while (It != Ops.end() && isMovable(**It))
      Seg.push_back((It++)->get());
    if (Seg.size() < 3)
      continue;
    std::vector<Op *> Order = scheduleSegment(Seg);
    if (Order == Seg)
      continue;
    Changed = true;
    // move each op, in the new order, to the end of the segment (before It)
    llvm::DenseMap<const Op *, Region::iterator> Pos;
    for (auto P = Begin; P != It; ++P)
      Pos[P->get()] = P;
    for (Op *O : Order)
      Ops.splice(It, Ops, Pos[O]);
  }
  return Changed;
}

} // namespace

bool scheduleOps(Module &M) {
  bool Changed = false;
  for (auto &F : M.funcs())
    Changed |= scheduleRegion(F->body());
  return Changed;
}

} // namespace passes
} // namespace slc
