//===- frontend/LowerDeriv.cpp - divided differences for derivative builtins -===//
//
// RenderMan defines derivatives as divided differences over the neighbouring
// shading points: Du(f) = (f(u + du, v) - f(u, v)) / du. The lowering computes
// f(u + du, v) by re-evaluating f's slice in the IR: every op on the path from the
// varying globals to f is cloned with each `global G` replaced by `stream.u %G`
// (the global at the neighbour, which the host supplies: slrt/abi.h); uniform
// values and parameters (one value per evaluation) are shared. Region ops on the path
// (an `if` or `loop` whose results f uses) are cloned whole, with their free
// values shifted. Then
//   Du(x) = (x@du - x) / du                  Dv(x) = (x@dv - x) / dv
//   Deriv(n, d) = Du(n) / Du(d) + Dv(n) / Dv(d)
//   area(p) = length((p@du - p) ^ (p@dv - p))
//   calculatenormal(p) = Du(p) ^ Dv(p)
//   filterstep(e, s, ["width", w]) = filterstep(e, s - W/2, s + W/2) with
//     W = w * (|s@du - s| + |s@dv - s|)
// A value carried by an enclosing loop (an iteration argument seen from inside
// the loop) has no neighbour value at that point of the computation; such a
// derivative gets a diagnostic. docs/lowering.md, "Derivatives".
//
//===----------------------------------------------------------------------===//

#include "frontend/LowerInternal.h"

#include "llvm/ADT/DenseSet.h"

namespace slc {
namespace lower {

using ir::OpCode;

/// Values used inside \p O (operands of O and of nested ops) defined outside it.
static void freeValues(const ir::Op &O, llvm::DenseSet<const ir::Value *> &Defined,
                       std::vector<ir::Value *> &Free) {
  for (ir::Value *V : O.operands())
    if (!Defined.count(V) && std::find(Free.begin(), Free.end(), V) == Free.end())
      Free.push_back(V);
  for (unsigned I = 0; I < O.numIterArgs(); ++I)
    Defined.insert(O.iterArg(I));
  for (unsigned R = 0; R < O.numRegions(); ++R)
    for (const auto &Inner : O.region(R).ops()) {
      freeValues(*Inner, Defined, Free);
      for (unsigned I = 0; I < Inner->numResults(); ++I)
        Defined.insert(Inner->result(I));
    }
}

ir::Value *Lowerer::shifted(ir::Value *V, bool InU, SourceLocation Loc) {
  auto Memo = ShiftMemo.find(V);
  if (Memo != ShiftMemo.end())
    return Memo->second;
  ir::Value *R = shiftedUncached(V, InU, Loc);
  ShiftMemo[V] = R;
  return R;
}

ir::Value *Lowerer::shiftedUncached(ir::Value *V, bool InU, SourceLocation Loc) {
  if (V->kind() == ir::Value::Kind::Param)
    return V;
  if (V->kind() == ir::Value::Kind::IterArg) {
    if (V->isVarying()) {
      error(Loc, "the derivative of a value carried by an enclosing loop or light "
                 "statement is not supported in point mode");
    }
    return V;
  }
  ir::Op *O = V->owner();
  if (!O || O->code() == OpCode::Constant || O->isVaryingCall())
    return V;
  if (O->code() == OpCode::Global) {
    const ir::GlobalInfo *G = ir::lookupGlobal(O->symbol());
    if (!G || !G->Varying)
      return V;
    return B->op(InU ? OpCode::StreamU : OpCode::StreamV, {V});
  }
  // Shift the free values; share the op when none of them changes.
  llvm::DenseSet<const ir::Value *> Defined;
  std::vector<ir::Value *> Free;
  freeValues(*O, Defined, Free);
  ir::ValueMap Map;
  for (ir::Value *Fv : Free) {
    ir::Value *S = shifted(Fv, InU, Loc);
    if (S != Fv)
      Map[Fv] = S;
  }
  if (Map.empty())
    return V;
  std::unique_ptr<ir::Op> Clone = ir::cloneOp(*O, F, Map);
  ir::Op *New = B->region().insert(B->region().ops().end(), std::move(Clone));
  return New->result(V->index());
}

ir::Value *Lowerer::neighbour(ir::Value *V, bool InU, SourceLocation Loc) {
  ShiftMemo.clear();
  ir::Value *R = shifted(V, InU, Loc);
  ShiftMemo.clear();
  return R;
}

/// x@du - x (the difference, not yet divided by du).
ir::Value *Lowerer::difference(ir::Value *V, bool InU, SourceLocation Loc) {
  ir::Value *N = neighbour(V, InU, Loc);
  at(Loc);
  ir::Value *D = B->sub(N, V);
  if (D->type().isTriple() && D->type().Kind != ir::TypeKind::Color)
    D = convertKind(D, ir::TypeKind::Vector);
  return D;
}

ir::Value *Lowerer::divided(ir::Value *V, bool InU, SourceLocation Loc) {
  ir::Value *D = difference(V, InU, Loc);
  return B->div(D, B->global(InU ? "du" : "dv"));
}

ir::Value *Lowerer::lowerDerivCall(const CallExpr &E, const BuiltinOverload &O,
                                   bool &Done) {
  llvm::StringRef N = O.Name;
  Done = true;
  SourceLocation L = E.getLoc();
  auto Arg = [&](unsigned I) { return lowerExprAs(E.Args[I].get(), O.Params[I]); };
  if (N == "Du" || N == "Dv") {
    ir::Value *X = Arg(0);
    return convert(divided(X, N == "Du", L), E.Ty);
  }
  if (N == "Deriv") {
    ir::Value *Num = Arg(0), *Den = Arg(1);
    ir::Value *U = B->div(divided(Num, true, L), divided(Den, true, L));
    ir::Value *Vv = B->div(divided(Num, false, L), divided(Den, false, L));
    return convert(B->add(U, Vv), E.Ty);
  }
  if (N == "area") {
    ir::Value *P = Arg(0);
    ir::Value *C = B->cross(difference(P, true, L), difference(P, false, L));
    return B->call("length.fv", {convertKind(C, ir::TypeKind::Vector)},
                   ir::Type(ir::TypeKind::Float));
  }
  if (N == "calculatenormal") {
    ir::Value *P = Arg(0);
    ir::Value *C = B->cross(divided(P, true, L), divided(P, false, L));
    return convertKind(C, ir::TypeKind::Normal);
  }
  if (N == "filterstep" && O.Params.size() == 2)
    return lowerFilterstep(E);
  Done = false;
  return nullptr;
}

ir::Value *Lowerer::lowerFilterstep(const CallExpr &E) {
  Type FloatT(BaseType::Float);
  ir::Value *Edge = lowerExprAs(E.Args[0].get(), FloatT);
  ir::Value *S = lowerExprAs(E.Args[1].get(), FloatT);
  ir::Value *Scale = nullptr;
  for (size_t I = 2; I + 1 < E.Args.size(); I += 2) {
    const auto *Name = llvm::dyn_cast<StringLiteral>(E.Args[I].get());
    if (Name && Name->Value == "width")
      Scale = lowerExprAs(E.Args[I + 1].get(), FloatT);
    else
      Diags.warning(E.Args[I]->getLoc(), "filterstep option ignored in point mode");
  }
  SourceLocation L = E.getLoc();
  ir::Type FT(ir::TypeKind::Float);
  // Deferred derivatives (-defer-derivatives, -deriv=ad): |Du(s) du| + |Dv(s) dv| as
  // calls for the derivative-expansion pass.
  auto Step = [&](bool InU) {
    if (Opts.ExpandDerivatives)
      return difference(S, InU, L);
    ir::Value *D = B->call(InU ? "Du.ff" : "Dv.ff", {S}, FT);
    return B->mul(D, B->global(InU ? "du" : "dv"));
  };
  ir::Value *Wu = B->call("abs.ff", {Step(true)}, FT);
  ir::Value *Wv = B->call("abs.ff", {Step(false)}, FT);
  ir::Value *W = B->add(Wu, Wv);
  if (Scale)
    W = B->mul(W, Scale);
  ir::Value *Half = B->mul(W, B->constant(0.5));
  return B->call("filterstep.ffff_", {Edge, B->sub(S, Half), B->add(S, Half)}, FT);
}

} // namespace lower
} // namespace slc
