//===- frontend/LowerCall.cpp - builtin and user function calls ------------===//
//
// A call of a user function is inlined (LowerDecl.cpp). A builtin call uses the
// overload sema chose (CallExpr::SemaRef / BuiltinIndex) and becomes
//   - an IR op when the IR has one: xcomp/ycomp/zcomp/comp -> extract,
//     setxcomp/.../setcomp -> insert, transform/vtransform/ntransform -> transform,
//     ctransform -> ctransform;
//   - the derivative builtins stay calls, which passes/DerivativeExpansion.h
//     expands in every mode (filterstep over its own width keeps edge, s and the
//     "width" pair: `filterstep.fff_`);
//   - `call @texture.c(name, channel, s, t)` and friends for the texture family
//     (channel selection and the coordinate defaults made explicit);
//   - otherwise `call @NAME.SIG(args)` with SIG from mangleBuiltin(); arguments are
//     converted to the overload's parameter types first, so the mangled name fixes
//     every operand's type. Output arguments are passed in and come back as extra
//     results, which are assigned to the argument's lvalue.
// Builtins marked `renderer` are rejected with a diagnostic; `noop-ok` (printf)
// lower to nothing.
//
//===----------------------------------------------------------------------===//

#include "frontend/LowerInternal.h"

namespace slc {

std::string mangleBuiltin(const BuiltinOverload &O) {
  ir::BuiltinSignature S;
  S.Return = toBuiltinType(O.Return);
  for (const Type &P : O.Params)
    S.Params.push_back(toBuiltinType(P));
  S.VarArgs = O.VarArgs;
  return ir::mangleBuiltin(O.Name, S);
}

const char *unsupportedReason(llvm::StringRef Name) {
  if (Name == "concat" || Name == "format" || Name == "match")
    return "strings are uniform constants in slc, they are not built at run time";
  if (Name == "shadow")
    return "slc has no shadow maps";
  if (Name == "bump")
    return "bump() is obsolete in RSL 3.2; displace P and use calculatenormal";
  if (Name == "shadername")
    return "the shader has no renderer context to ask";
  return nullptr;
}

BuiltinLowering classifyBuiltin(const BuiltinOverload &O) {
  llvm::StringRef N = O.Name;
  if (O.NeedsRenderer)
    return BuiltinLowering::Renderer;
  if (O.NoopOk)
    return BuiltinLowering::Nothing;
  if (unsupportedReason(N))
    return BuiltinLowering::Unsupported;
  if (N == "Du" || N == "Dv" || N == "Deriv" || N == "area" || N == "calculatenormal" ||
      (N == "filterstep" && O.Params.size() == 2))
    return BuiltinLowering::Derivative;
  if (N == "xcomp" || N == "ycomp" || N == "zcomp" || N == "setxcomp" ||
      N == "setycomp" || N == "setzcomp" || N == "comp" || N == "setcomp" ||
      N == "transform" || N == "vtransform" || N == "ntransform" || N == "ctransform")
    return BuiltinLowering::Op;
  if (N == "texture" || N == "environment")
    return BuiltinLowering::Texture;
  return BuiltinLowering::Call;
}

namespace lower {

using ir::OpCode;

ir::Value *Lowerer::lowerCall(const CallExpr &E) {
  if (E.CalleeDecl) {
    ir::Value *R = inlineCall(E);
    return R ? R : B->constant(0.0);
  }
  const BuiltinOverload *O = static_cast<const BuiltinOverload *>(E.SemaRef);
  if (!O)
    O = BuiltinTable::get().byIndex(E.BuiltinIndex);
  if (!O) {
    error(E.getLoc(), "call of '" + E.Callee + "' was not resolved by sema");
    return B->constant(0.0);
  }
  ir::Value *R = lowerBuiltin(E, *O);
  return R ? R : B->constant(0.0);
}

std::vector<ir::Value *> Lowerer::lowerArgs(const CallExpr &E, const BuiltinOverload &O) {
  std::vector<ir::Value *> Args;
  for (size_t I = 0; I < E.Args.size(); ++I) {
    const Expr *A = E.Args[I].get();
    if (I < O.Params.size()) {
      const Type &P = O.Params[I];
      Args.push_back(P.IsOutput || P.isArray() ? lowerExpr(A) : lowerExprAs(A, P));
      continue;
    }
    if (O.VarArgs == VarArgKind::Repeat && !O.Params.empty()) {
      Args.push_back(lowerExprAs(A, O.Params.back()));
      continue;
    }
    if (O.VarArgs == VarArgKind::NameValue) {
      Diags.warning(A->getLoc(), "optional parameter ignored in point mode");
      ++I; // skip the value of the pair
      continue;
    }
    Args.push_back(lowerExpr(A));
  }
  return Args;
}

ir::Value *Lowerer::lowerBuiltin(const CallExpr &E, const BuiltinOverload &O) {
  bool Done = false;
  switch (classifyBuiltin(O)) {
  case BuiltinLowering::Renderer:
    error(E.getLoc(), "'" + E.Callee + "' needs a renderer; it is not supported in "
                      "point mode");
    return nullptr;
  case BuiltinLowering::Nothing:
    return nullptr;
  case BuiltinLowering::Unsupported:
    error(E.getLoc(), "'" + E.Callee + "' is not supported in point mode: " +
                          unsupportedReason(O.Name));
    return nullptr;
  case BuiltinLowering::Derivative:
    // Calls the derivative-expansion pass expands (passes/DerivativeExpansion.h).
    if (O.Name == "filterstep" && O.Params.size() == 2)
      return lowerFilterstep(E);
    return lowerGenericCall(E, O);
  case BuiltinLowering::Op:
  case BuiltinLowering::Texture:
    return lowerBuiltinAsOp(E, O, Done);
  case BuiltinLowering::Call:
    break;
  }
  return lowerGenericCall(E, O);
}

ir::Value *Lowerer::lowerGenericCall(const CallExpr &E, const BuiltinOverload &O) {
  std::vector<ir::Value *> Args = lowerArgs(E, O);
  std::vector<ir::Type> Results;
  if (!O.Return.isVoid())
    Results.push_back(irType(Type(O.Return.Base)));
  std::vector<size_t> Outs;
  for (size_t I = 0; I < O.Params.size() && I < E.Args.size(); ++I)
    if (O.Params[I].IsOutput) {
      Results.push_back(irType(Type(O.Params[I].Base)));
      Outs.push_back(I);
    }
  at(E.getLoc());
  std::vector<ir::Value *> Vs =
      B->callMulti(mangleBuiltin(O), Args, Results, O.AlwaysVarying);
  size_t First = O.Return.isVoid() ? 0 : 1;
  for (size_t K = 0; K < Outs.size(); ++K)
    assignTo(E.Args[Outs[K]].get(), Vs[First + K]);
  return O.Return.isVoid() ? nullptr : convert(Vs[0], E.Ty);
}

ir::Value *Lowerer::lowerBuiltinAsOp(const CallExpr &E, const BuiltinOverload &O,
                                     bool &Done) {
  llvm::StringRef N = O.Name;
  Done = true;
  auto Arg = [&](unsigned I) { return lowerExprAs(E.Args[I].get(), O.Params[I]); };
  auto Index = [&](int I) { return B->constant(double(I)); };
  if (N == "xcomp" || N == "ycomp" || N == "zcomp") {
    ir::Value *P = Arg(0);
    at(E.getLoc());
    return B->extract(P, Index(N[0] - 'x'));
  }
  if (N == "setxcomp" || N == "setycomp" || N == "setzcomp") {
    ir::Value *P = lowerExpr(E.Args[0].get()), *X = Arg(1);
    at(E.getLoc());
    assignTo(E.Args[0].get(), B->insert(P, Index(N[3] - 'x'), X));
    return nullptr;
  }
  if (N == "comp") {
    std::vector<ir::Value *> Ops;
    for (unsigned I = 0; I < E.Args.size(); ++I)
      Ops.push_back(Arg(I));
    at(E.getLoc());
    return B->op(OpCode::Extract, Ops);
  }
  if (N == "setcomp") {
    std::vector<ir::Value *> Ops = {lowerExpr(E.Args[0].get())};
    for (unsigned I = 1; I < E.Args.size(); ++I)
      Ops.push_back(Arg(I));
    at(E.getLoc());
    assignTo(E.Args[0].get(), B->op(OpCode::Insert, Ops));
    return nullptr;
  }
  if (N == "transform" || N == "vtransform" || N == "ntransform")
    return lowerTransformCall(E, O);
  if (N == "ctransform") {
    std::vector<ir::Value *> Ops;
    for (unsigned I = 0; I < E.Args.size(); ++I)
      Ops.push_back(Arg(I));
    at(E.getLoc());
    return B->op(OpCode::CTransform, Ops);
  }
  if (N == "texture" || N == "environment")
    return lowerTextureCall(E, O);
  Done = false;
  return nullptr;
}

ir::Value *Lowerer::lowerTransformCall(const CallExpr &E, const BuiltinOverload &O) {
  std::vector<ir::Value *> Ops;
  for (unsigned I = 0; I < E.Args.size(); ++I)
    Ops.push_back(lowerExprAs(E.Args[I].get(), O.Params[I]));
  at(E.getLoc());
  // The operand's kind selects the point, vector or normal rule.
  ir::TypeKind K = O.Name == "vtransform"   ? ir::TypeKind::Vector
                   : O.Name == "ntransform" ? ir::TypeKind::Normal
                                            : irKind(O.Params.back().Base);
  Ops.back() = convertKind(Ops.back(), K);
  return convert(B->op(OpCode::Transform, Ops), E.Ty);
}

/// texture/environment: `call @texture.f(name, channel, s, t)`,
/// `@environment.c(name, channel, D)` (and .c/.f by the result type). Explicit
/// filter corners are averaged to one point; "name", value options are ignored.
ir::Value *Lowerer::lowerTextureCall(const CallExpr &E, const BuiltinOverload &O) {
  std::vector<ir::Value *> Ops = {lowerExprAs(E.Args[0].get(), Type(BaseType::String))};
  Ops.push_back(E.Channel ? lowerExprAs(E.Channel.get(), Type(BaseType::Float))
                          : B->constant(0.0));
  unsigned Coords = 0;
  for (size_t I = 1; I < O.Params.size(); ++I)
    ++Coords;
  std::vector<ir::Value *> C;
  for (unsigned I = 0; I < Coords; ++I)
    C.push_back(lowerExprAs(E.Args[1 + I].get(), O.Params[1 + I]));
  for (size_t I = 1 + Coords; I < E.Args.size(); I += 2)
    Diags.warning(E.Args[I]->getLoc(), "texture option ignored in point mode");
  at(E.getLoc());
  bool Tex = O.Name == "texture";
  if (Tex && Coords == 0) {
    C = {Vals[slotForGlobal("s")], Vals[slotForGlobal("t")]};
    if (!C[0] || !C[1]) {
      error(E.getLoc(), "texture() without coordinates needs s and t");
      return nullptr;
    }
  }
  unsigned Want = Tex ? 2 : 1;
  if (C.size() == 4 * Want) {
    // Filter corners: the point sample at their average.
    std::vector<ir::Value *> Avg;
    for (unsigned K = 0; K < Want; ++K) {
      ir::Value *Sum = C[K];
      for (unsigned J = 1; J < 4; ++J)
        Sum = B->add(Sum, C[J * Want + K]);
      Avg.push_back(B->mul(Sum, B->constant(0.25)));
    }
    C = Avg;
  }
  Ops.insert(Ops.end(), C.begin(), C.end());
  std::string Name = O.Name.str() + "." + (O.Return.Base == BaseType::Color ? "c" : "f");
  ir::Type RT = irType(Type(O.Return.Base));
  return convert(B->call(Name, Ops, RT), E.Ty);
}

/// filterstep(edge, s, ...) filters over the width of s, |Du(s) du| + |Dv(s) dv|
/// scaled by the "width" option, which the derivative-expansion pass computes
/// (passes/DerivativeExpansion.h): the call keeps edge, s and, when given, the
/// "width" pair; the other options are ignored with a warning.
ir::Value *Lowerer::lowerFilterstep(const CallExpr &E) {
  Type FloatT(BaseType::Float);
  std::vector<ir::Value *> Ops = {lowerExprAs(E.Args[0].get(), FloatT),
                                  lowerExprAs(E.Args[1].get(), FloatT)};
  ir::Value *Scale = nullptr;
  for (size_t I = 2; I + 1 < E.Args.size(); I += 2) {
    const auto *Name = llvm::dyn_cast<StringLiteral>(E.Args[I].get());
    if (Name && Name->Value == "width")
      Scale = lowerExprAs(E.Args[I + 1].get(), FloatT);
    else
      Diags.warning(E.Args[I]->getLoc(), "filterstep option ignored in point mode");
  }
  at(E.getLoc());
  if (Scale)
    Ops.insert(Ops.end(), {B->constantString("width"), Scale});
  return B->call("filterstep.fff_", Ops, ir::Type(ir::TypeKind::Float));
}

} // namespace lower
} // namespace slc
