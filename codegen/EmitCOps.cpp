//===- codegen/EmitCOps.cpp - C for each op family ---------------------------===//
//
// Leaves (constants, globals, stores), templated arithmetic and builtins,
// aggregates (extract/insert/triple/matrix/array/cast), transforms, and the light
// ops. Point-mode light ops loop over the host's light list (slrt/abi.h): inside
// the body `global L` and `global Cl` read the current light, which the loop
// stores into state->g before running the body.
//
//===----------------------------------------------------------------------===//

#include "codegen/EmitCInternal.h"

#include "ir/Printer.h"

#include <cctype>

namespace slc {
namespace codegen {

using ir::OpCode;

static std::string cNumber(double X) {
  if (X != X)
    return "(0.0 / 0.0)";
  if (X == 1.0 / 0.0)
    return "HUGE_VAL";
  if (X == -1.0 / 0.0)
    return "(-HUGE_VAL)";
  std::string S = ir::formatNumber(X);
  if (S.find_first_of(".eE") == std::string::npos)
    S += ".0";
  return S;
}

std::string Emitter::literalExpr(const ir::Type &T, const ir::Literal &L, size_t First) {
  const std::vector<double> &N = L.Numbers;
  auto At = [&](size_t I) { return cNumber(First + I < N.size() ? N[First + I] : 0.0); };
  switch (T.Kind) {
  case ir::TypeKind::Float:
  case ir::TypeKind::Bool:
    return At(0);
  case ir::TypeKind::String:
    return ir::quoteString(L.Str);
  case ir::TypeKind::Matrix: {
    std::string S = "slrt_m_from_array((const double[16]){";
    for (size_t I = 0; I < 16; ++I)
      S += (I ? ", " : "") + At(I);
    return S + "})";
  }
  default:
    return "slrt_v3(" + At(0) + ", " + At(1) + ", " + At(2) + ")";
  }
}

void Emitter::emitConstant(const ir::Op &O) {
  const ir::Type &T = O.result()->type();
  if (T.isBool()) {
    define(O.result(), O.literal().Numbers.empty() || O.literal().Numbers[0] == 0 ? "0"
                                                                                 : "1");
    return;
  }
  if (!T.isArray()) {
    define(O.result(), literalExpr(T, O.literal(), 0));
    return;
  }
  line(cType(T) + " " + name(O.result()) + ";");
  unsigned Per = T.scalarCount();
  for (unsigned I = 0; I < T.ArrayLen; ++I)
    line(name(O.result()) + ".a[" + std::to_string(I) +
         "] = " + literalExpr(T.element(), O.literal(), I * Per) + ";");
  if (!Used.count(O.result()))
    line("(void)" + name(O.result()) + ";");
}

void Emitter::emitTemplated(const ir::Op &O) {
  std::string E = templatedExpr(O);
  if (!E.empty())
    define(O.result(), E);
}

std::string Emitter::templatedExpr(const ir::Op &O) {
  std::string Key = O.name();
  Key += '.';
  for (ir::Value *V : O.operands())
    Key += shape(V->type());
  bool Range = range() && O.result()->isVarying();
  if (O.code() == OpCode::Select) {
    if (Range && O.operand(0)->isVarying()) {
      fail("select on a varying condition left after if-conversion");
      return "";
    }
    return "(" + name(O.operand(0)) + " ? " +
           (Range ? lift(O.operand(1)) : name(O.operand(1))) + " : " +
           (Range ? lift(O.operand(2)) : name(O.operand(2))) + ")";
  }
  // Uniform results are computed in double even in the range modes.
  const ModeDescriptor &M = Range || !range() ? Mode : pointMode();
  auto It = M.OpTemplates.end();
  // x * x of one varying value: the square ("mul.ff#same" -> sqr), which interval
  // arithmetic bounds below by 0 and affine arithmetic computes with fewer operations
  if (Range && O.numOperands() == 2 && O.operand(0) == O.operand(1) &&
      O.operand(0)->isVarying())
    It = M.OpTemplates.find(Key + "#same");
  if (Range && It == M.OpTemplates.end()) { // a variant for uniform operands ("mul.ff#u1")
    std::string Mask;
    for (unsigned I = 0; I < O.numOperands() && I < 10; ++I)
      if (!O.operand(I)->isVarying())
        Mask += char('0' + I);
    if (!Mask.empty())
      It = M.OpTemplates.find(Key + "#u" + Mask);
  }
  if (It == M.OpTemplates.end())
    It = M.OpTemplates.find(Key);
  if (It == M.OpTemplates.end()) {
    fail(std::string("no ") + Mode.Name + "-mode code for op '" + Key + "'" +
         (Range ? " on varying values" : ""));
    return "";
  }
  return expand(It->second, O.operands(), &M, Range);
}

/// Range modes: `sub (stream.u %G), %G` of a global G -- the step of a divided
/// difference (passes/DerivativeExpansion.h) -- is the host's difference
/// st->delta_du->G (delta_dv for stream.v) when the host gives one (slrt/abi.h).
/// Enclosed jointly with the main globals, it is tighter than the difference of the
/// two streams' forms, whose independent error radii add in bounded AA and whose
/// whole widths add in IA. Without one (NULL) the difference is computed as before.
bool Emitter::emitHostDifference(const ir::Op &O) {
  if (!range() || !O.result()->isVarying())
    return false;
  const ir::Value *Shifted = O.operand(0), *G = O.operand(1);
  const ir::Op *S = Shifted->owner(), *Def = G->owner();
  if (!S || (S->code() != OpCode::StreamU && S->code() != OpCode::StreamV) ||
      S->operand(0) != G || !Def || Def->code() != OpCode::Global)
    return false;
  const std::string &Sym = Def->symbol();
  if (Sym == "L" || Sym == "Cl" || Sym == "Ol" || globalId(Sym) < 0)
    return false; // the per-light globals' shifted values come with the light
  std::string Sub = templatedExpr(O);
  if (Sub.empty())
    return true; // the failure is recorded
  std::string Field =
      std::string("st->") + (S->code() == OpCode::StreamU ? "delta_du" : "delta_dv");
  define(O.result(), "(" + Field + " ? " +
                         globalRead(Field + "->" + Sym, Sym, O.result()->type()) + " : " +
                         Sub + ")");
  return true;
}

void Emitter::emitCall(const ir::Op &O) {
  const std::string &Sym = O.symbol();
  llvm::StringRef S(Sym);
  if (S.starts_with("ambient.") || S.starts_with("diffuse.") ||
      S.starts_with("specular.") || S.starts_with("phong."))
    UsesLighting = true;
  bool Range = range();
  if (Range) {
    Range = O.numResults() == 0;
    for (unsigned I = 0; I < O.numResults(); ++I)
      Range |= O.result(I)->isVarying();
  }
  // Range modes: varying results use the range table; uniform ones the range
  // mode's uniform overrides (ambient()), else the point table.
  const ModeDescriptor *M = &Mode;
  const llvm::StringMap<std::string> *Table = &Mode.BuiltinTemplates;
  if (range() && !Range) {
    if (Mode.UniformBuiltinTemplates.count(Sym)) {
      Table = &Mode.UniformBuiltinTemplates;
    } else {
      M = &pointMode();
      Table = &M->BuiltinTemplates;
    }
  }
  auto It = Table->end();
  // Range modes: a variant for uniform operands first ("pow.fff#u1").
  if (Range) {
    std::string Mask;
    for (unsigned I = 0; I < O.numOperands() && I < 10; ++I)
      if (!O.operand(I)->isVarying() && !O.operand(I)->type().isString())
        Mask += char('0' + I);
    if (!Mask.empty())
      It = Table->find(Sym + "#u" + Mask);
  }
  if (It == Table->end())
    It = Table->find(Sym);
  if (It == Table->end()) {
    fail(std::string("builtin '") + Sym + "' has no " + Mode.Name + "-mode implementation" +
         (range() ? " over an area yet" : ""));
    return;
  }
  if (range() && M == &pointMode() && It->second.find("$st") != std::string::npos) {
    fail(std::string("builtin '") + Sym + "' with uniform arguments has no " + Mode.Name +
         "-mode implementation yet");
    return;
  }
  if (Range && (llvm::StringRef(Sym).starts_with("texture.") ||
                llvm::StringRef(Sym).starts_with("environment.")))
    Warnings.push_back(std::string("'") + Sym + "' over an area is the whole real line in " +
                       Mode.Name + " mode (the host has no range texture lookup)");
  // Globals a template reads directly ("$st->g.Ng").
  for (size_t At = It->second.find("$st->g."); At != std::string::npos;
       At = It->second.find("$st->g.", At + 1)) {
    size_t B = At + 7, E = B;
    while (E < It->second.size() && std::isalnum((unsigned char)It->second[E]))
      ++E;
    int Id = globalId(It->second.substr(B, E - B));
    if (Id >= 0)
      GlobalsRead |= 1ul << Id;
  }
  // min/max of more than two arguments fold left.
  if (It->second.find("$r") != std::string::npos) {
    // Results through pointers: declare them, then the call as a statement.
    std::vector<Target> ResultTargets = declareResults(O);
    std::vector<std::string> Results;
    for (const Target &T : ResultTargets)
      Results.push_back(T.Name);
    CurResults = &Results;
    std::string Call = expand(It->second, O.operands(), M, Range);
    CurResults = nullptr;
    line(Call + ";");
    voidUnmentioned(O, Call);
    markUnusedResults(O);
    return;
  }
  bool Fold = (S.starts_with("min.") || S.starts_with("max.")) && O.numOperands() > 2;
  std::string E = Fold ? expand(It->second, {O.operand(0), O.operand(1)}, M, Range)
                       : expand(It->second, O.operands(), M, Range);
  if (Fold) {
    for (unsigned I = 2; I < O.numOperands(); ++I) {
      std::string T = It->second;
      size_t P = T.find("$0");
      T.replace(P, 2, "(" + E + ")");
      // $0 now holds the folded prefix; $1 the next operand.
      std::string Next = expand(T, {O.operand(0), O.operand(I)}, M, Range);
      E = Next;
    }
  }
  voidUnmentioned(O, E);
  if (O.numResults() == 0) {
    line(E + ";");
    return;
  }
  define(O.result(), E);
}

/// True when \p Text contains the identifier \p Name (not as a prefix of another).
static bool mentions(const std::string &Text, const std::string &Name) {
  for (size_t At = Text.find(Name); At != std::string::npos; At = Text.find(Name, At + 1)) {
    size_t End = At + Name.size();
    bool Before = At == 0 || !(std::isalnum((unsigned char)Text[At - 1]) || Text[At - 1] == '_');
    bool After = End >= Text.size() ||
                 !(std::isalnum((unsigned char)Text[End]) || Text[End] == '_');
    if (Before && After)
      return true;
  }
  return false;
}

void Emitter::voidUnmentioned(const ir::Op &O, const std::string &Text) {
  // Operands a template does not read (the incoming values of output arguments)
  // would otherwise be unused C variables.
  for (ir::Value *V : O.operands())
    if (!mentions(Text, name(V)))
      line("(void)" + name(V) + ";");
}

static const char *transformKind(const ir::Type &T) {
  return T.Kind == ir::TypeKind::Vector ? "1" : T.Kind == ir::TypeKind::Normal ? "2" : "0";
}

void Emitter::emitTransform(const ir::Op &O) {
  std::vector<ir::Value *> Ops = O.operands();
  bool Range = range() && O.result()->isVarying();
  std::string X = Range ? lift(Ops.back()) : name(Ops.back());
  const char *K = transformKind(Ops.back()->type());
  std::string P = Range ? Mode.Prefix : "slrt_";
  if (Range) {
    for (ir::Value *V : Ops)
      if (V != Ops.back() && V->isVarying())
        return fail(std::string("a transform with a varying space or matrix is not "
                                "supported in ") + Mode.Name + " mode");
    if (O.code() == OpCode::CTransform)
      return fail(std::string("ctransform of a varying colour is not supported in ") +
                  Mode.Name + " mode yet");
  }
  if (range() && !Range && O.code() == OpCode::Transform &&
      !(Ops.size() == 2 && Ops[0]->type().isMatrix()))
    return fail(std::string("a transform by a named space of a uniform value is not "
                            "supported in ") + Mode.Name + " mode yet");
  if (O.code() == OpCode::CTransform) {
    std::string From = Ops.size() == 3 ? name(Ops[0]) : "\"rgb\"";
    std::string To = name(Ops[Ops.size() - 2]);
    define(O.result(), P + "ctransform_v(" + From + ", " + To + ", " + X + ")");
    return;
  }
  if (Ops.size() == 2) {
    if (Ops[0]->type().isMatrix())
      define(O.result(), P + "matrix_transform(" + name(Ops[0]) + ", " + X + ", " + K + ")");
    else
      define(O.result(), P + "space_transform(st, \"current\", " + name(Ops[0]) + ", " +
                             X + ", " + K + ")");
    return;
  }
  if (Ops[1]->type().isMatrix()) {
    std::string Cur = P + "space_transform(st, " + name(Ops[0]) + ", \"current\", " + X +
                      ", " + K + ")";
    define(O.result(), P + "matrix_transform(" + name(Ops[1]) + ", " + Cur + ", " + K + ")");
    return;
  }
  define(O.result(), P + "space_transform(st, " + name(Ops[0]) + ", " + name(Ops[1]) +
                         ", " + X + ", " + K + ")");
}

/// Index operand as a C int clamped to [0, N).
static std::string clampIndex(const std::string &I, unsigned N) {
  return "((int)" + I + " < 0 ? 0 : (int)" + I + " > " + std::to_string(N - 1) + " ? " +
         std::to_string(N - 1) + " : (int)" + I + ")";
}

void Emitter::emitAggregate(const ir::Op &O) {
  const ir::Type &T0 = O.operand(0)->type();
  bool Range = range() && O.result()->isVarying();
  std::string A = Range ? lift(O.operand(0)) : name(O.operand(0));
  std::string P = Range ? Mode.Prefix : "slrt_";
  if (Range && (O.result()->type().isMatrix() || T0.isMatrix()))
    return fail(std::string("varying matrices are not supported in ") + Mode.Name +
                " mode");
  switch (O.code()) {
  case OpCode::Triple:
    if (Range)
      return define(O.result(), std::string(Mode.TriplePrefix) + "make(" + A + ", " +
                                    lift(O.operand(1)) + ", " + lift(O.operand(2)) + ")");
    define(O.result(), P + "v3(" + A + ", " + name(O.operand(1)) + ", " +
                           name(O.operand(2)) + ")");
    return;
  case OpCode::Matrix: {
    if (O.numOperands() == 1) {
      define(O.result(), P + "m_diag(" + A + ")");
      return;
    }
    std::string S = P + "m_from_array((const double[16]){";
    for (unsigned I = 0; I < 16; ++I)
      S += (I ? ", " : "") + name(O.operand(I));
    define(O.result(), S + "})");
    return;
  }
  case OpCode::Array: {
    std::string S = "{{";
    for (unsigned I = 0; I < O.numOperands(); ++I)
      S += (I ? ", " : "") + (Range ? lift(O.operand(I)) : name(O.operand(I)));
    line(cType(O.result()->type()) + " " + name(O.result()) + " = " + S + "}};");
    if (!Used.count(O.result()))
      line("(void)" + name(O.result()) + ";");
    return;
  }
  case OpCode::Cast: {
    const ir::Type &R = O.result()->type();
    if (T0.isFloat() && R.isTriple())
      define(O.result(), P + "v3_splat(" + A + ")");
    else if (Range && T0.isArray())
      fail(std::string("casts of arrays are not supported in ") + Mode.Name + " mode");
    else if (T0.isFloat() && R.isMatrix())
      define(O.result(), P + "m_diag(" + A + ")");
    else
      define(O.result(), A);
    return;
  }
  case OpCode::Extract: {
    std::string I = name(O.operand(1));
    if (range() && O.operand(1)->isVarying())
      return fail(std::string("a varying index is not supported in ") + Mode.Name + " mode");
    if (T0.isArray())
      define(O.result(), A + ".a[" + clampIndex(I, T0.ArrayLen) + "]");
    else if (T0.isMatrix())
      define(O.result(), P + "m_comp(" + A + ", (int)" + I + ", (int)" +
                             name(O.operand(2)) + ")");
    else if (Range) // an index outside 0..2 gives 0, as slrt_comp does in point mode
      define(O.result(), "((unsigned)(int)" + I + " <= 2u ? " + Mode.TriplePrefix + "comp(" +
                             A + ", (int)" + I + ") : " + P + "const(0.0))");
    else
      define(O.result(), P + "comp(" + A + ", (int)" + I + ")");
    return;
  }
  case OpCode::Insert: {
    std::string R = name(O.result());
    line(cType(O.result()->type()) + " " + R + " = " + A + ";");
    std::string I = name(O.operand(1));
    std::string X = Range ? lift(O.operand(2)) : name(O.operand(2));
    if (range() && O.operand(1)->isVarying())
      return fail(std::string("a varying index is not supported in ") + Mode.Name + " mode");
    if (T0.isArray())
      line(R + ".a[" + clampIndex(I, T0.ArrayLen) + "] = " + X + ";");
    else if (Range)
      // An index outside 0..2 changes nothing, as slrt_setcomp in point mode.
      line("switch ((int)" + I + ") { case 0: " + R + ".x = " + X + "; break; " +
           "case 1: " + R + ".y = " + X + "; break; case 2: " + R + ".z = " + X +
           "; break; default: break; }");
    else if (T0.isMatrix())
      line("(void)" + P + "m_setcomp(&" + R + ", (int)" + I + ", (int)" +
           name(O.operand(2)) + ", " + name(O.operand(3)) + ");");
    else
      line("(void)" + P + "setcomp(&" + R + ", (int)" + I + ", " + name(O.operand(2)) +
           ");");
    if (!Used.count(O.result()))
      line("(void)" + R + ";");
    return;
  }
  default:
    return;
  }
}

/// `for (each light) { filters; st->g.L/Cl/Ol = the light's; ` (body follows).
void Emitter::openIlluminance(const ir::Op &O) {
  unsigned N = O.numFixedOperands();
  unsigned First = (N > 0 && O.operand(0)->type().isString()) ? 1 : 0;
  std::string P = Mode.Prefix;
  line("int li;");
  line("for (li = 0; li < st->lights.count; ++li) {");
  ++Indent;
  line("const slrt_light_sample *lt = &st->lights.lights[li];");
  line("if (lt->isAmbient)");
  line("  continue;");
  if (First) {
    line("if (!" + P + "light_in_category(lt, " + name(O.operand(0)) + "))");
    line("  continue;");
  }
  if (N - First == 3) {
    line("if (!" + P + "light_in_cone(lt, " + name(O.operand(First + 1)) + ", " +
         name(O.operand(First + 2)) + "))");
    line("  continue;");
  }
  line("st->g.L = lt->L;");
  line("st->g.Cl = lt->Cl;");
  line("st->g.Ol = " + P + "v3_splat(1.0);");
}

/// `if (admitted) { st->g.L = ...; ` for illuminate(pos [, axis, angle]) and
/// solar([axis, angle]) (body follows).
void Emitter::openLightSource(const ir::Op &O) {
  unsigned N = O.numFixedOperands();
  std::string P = Mode.Prefix;
  bool Illuminate = O.code() == OpCode::Illuminate;
  unsigned Cone = Illuminate ? 1 : 0; // index of the axis operand
  bool HasCone = N == Cone + 2;
  std::string Axis = HasCone ? name(O.operand(Cone)) : P + "v3_splat(0.0)";
  std::string Angle = HasCone ? name(O.operand(Cone + 1)) : "-1.0";
  GlobalsWritten |= 1ul << globalId("L");
  line("slrt_vec3 lightL;");
  if (Illuminate) {
    GlobalsRead |= 1ul << globalId("Ps");
    line("if (" + P + "illuminate_admit(st->g.Ps, " + name(O.operand(0)) + ", " + Axis +
         ", " + Angle + ", &lightL)) {");
  } else {
    line("if (" + P + "solar_admit(" + Axis + ", " + Angle + ", &lightL)) {");
  }
  ++Indent;
  line("st->g.L = lightL;");
}

/// Range illuminance: `for (each light) { filters; W = the cone weight; if surely
/// outside, continue; st->g.L/Cl/Ol = the light's; ` (body follows).
void Emitter::openRangeIlluminance(const ir::Op &O, const std::string &W) {
  unsigned N = O.numFixedOperands();
  unsigned First = (N > 0 && O.operand(0)->type().isString()) ? 1 : 0;
  std::string P = Mode.Prefix;
  line("int li;");
  line("for (li = 0; li < st->num_lights; ++li) {");
  ++Indent;
  line("const " + P + "light *lt = &st->lights[li];");
  line("if (lt->isAmbient)");
  line("  continue;");
  if (First) {
    line("if (!" + P + "light_in_category(lt, " + name(O.operand(0)) + "))");
    line("  continue;");
  }
  if (N - First == 3) {
    if (O.operand(First + 2)->isVarying())
      return fail(std::string("a varying illuminance angle is not supported in ") +
                  Mode.Name + " mode");
    line(std::string(Mode.FloatType) + " " + W + " = " + P + "light_in_cone(lt, " +
         lift(O.operand(First + 1)) + ", " + name(O.operand(First + 2)) + ");");
  } else {
    line(std::string(Mode.FloatType) + " " + W + " = " + P + "const(1.0);");
  }
  line("if (" + rangeOf(W) + ".hi < 0.5)");
  line("  continue;");
  line("st->g.L = lt->L;");
  line("st->g.Cl = lt->Cl;");
  line("st->g.Ol = " + std::string(Mode.TriplePrefix) + "const(1.0, 1.0, 1.0);");
}

/// Range illuminate / solar: `W = admission weight; if (may admit) { st->g.L = ...;`.
void Emitter::openRangeLightSource(const ir::Op &O, const std::string &W) {
  unsigned N = O.numFixedOperands();
  std::string P = Mode.Prefix;
  bool Illuminate = O.code() == OpCode::Illuminate;
  unsigned Cone = Illuminate ? 1 : 0;
  bool HasCone = N == Cone + 2;
  std::string Zero3 = std::string(Mode.TriplePrefix) + "const(0.0, 0.0, 0.0)";
  std::string Axis = HasCone ? lift(O.operand(Cone)) : Zero3;
  if (HasCone && O.operand(Cone + 1)->isVarying())
    return fail(std::string("a varying light cone angle is not supported in ") +
                Mode.Name + " mode");
  std::string Angle = HasCone ? name(O.operand(Cone + 1)) : "-1.0";
  GlobalsWritten |= 1ul << globalId("L");
  line(std::string(Mode.TripleType) + " lightL;");
  // L before this statement: the L of an earlier statement that admits a point, or
  // the host's 0 where none does. Where this statement's admission is undecided, L
  // after it is the blend of its L and this one (emitRangeLightOp), so over the area
  // L contains, at every point, the L of the last statement that admits the point,
  // which is what point mode delivers.
  line(std::string(Mode.TripleType) + " lightL_before = st->g.L;");
  if (Illuminate) {
    GlobalsRead |= 1ul << globalId("Ps");
    line(std::string(Mode.FloatType) + " " + W + " = " + P + "illuminate_admit(st->g.Ps, " +
         lift(O.operand(0)) + ", " + Axis + ", " + Angle + ", &lightL);");
  } else {
    line(std::string(Mode.FloatType) + " " + W + " = " + P + "solar_admit(" + Axis + ", " +
         Angle + ", &lightL);");
  }
  // The host reads the admission (slrt/abi.h, light_admit) to tell a light that
  // surely reaches the area from one that may not.
  line("st->light_admit = " + P + "or(st->light_admit, " + W + ");");
  line("if (" + rangeOf(W) + ".hi >= 0.5) {");
  ++Indent;
  line("st->g.L = lightL;");
}

/// A light op in a range mode: the body runs for every light (or the light
/// itself) that may be admitted; when the admission is undecided, each iteration
/// argument becomes the blend of its value with and without this light.
void Emitter::emitRangeLightOp(const ir::Op &O) {
  // Under a varying condition illuminate / solar runs at some points of the area
  // and not at others, and its L, written to the state, is no result the weighted
  // if or the converted loop blends; its admission would also claim points the
  // condition excludes. Refused rather than unsound (docs/sampler.md).
  if (VaryingControl && O.code() != OpCode::Illuminance)
    return fail(std::string(O.code() == OpCode::Illuminate ? "illuminate" : "solar") +
                " under a condition that varies over the area (a varying if or loop) is "
                "not supported in " + Mode.Name + " mode");
  UsesLighting = true;
  std::vector<Target> Results = declareResults(O);
  line("{");
  ++Indent;
  std::vector<Target> Iter = declareIterArgs(O);
  for (unsigned I = 0; I < O.numFixedOperands(); ++I)
    line("(void)" + name(O.operand(I)) + ";");
  for (const Target &T : Iter)
    if (!T.Ty.isVarying() && !T.Ty.isString())
      return fail(std::string("a uniform value changed inside a light loop is not "
                              "supported in ") + Mode.Name + " mode");
  std::string W = "lw" + std::to_string(TmpCounter++);
  if (O.code() == OpCode::Illuminance)
    openRangeIlluminance(O, W);
  else
    openRangeLightSource(O, W);
  std::vector<Target> Before;
  for (const Target &T : Iter) {
    Before.push_back({T.Name + "_before", T.Ty});
    line(cType(T.Ty) + " " + T.Name + "_before = " + T.Name + ";");
  }
  LightOps.push_back(&O);
  emitRegion(O.region(0), &Iter);
  LightOps.pop_back();
  line("if (!(" + rangeOf(W) + ".lo > 0.5)) {");
  ++Indent;
  for (unsigned I = 0; I < Iter.size(); ++I)
    line(Iter[I].Name + " = " + blendExpr(W, Iter[I].Ty, Iter[I].Name, Before[I].Name) +
         ";");
  if (O.code() != OpCode::Illuminance)
    line("st->g.L = " + std::string(Mode.Prefix) + "v3_blend(" + W +
         ", st->g.L, lightL_before);");
  else if (Iter.empty())
    line("(void)" + W + ";");
  --Indent;
  line("}");
  --Indent;
  line("}");
  assignAll(Results, Iter);
  --Indent;
  line("}");
  markUnusedResults(O);
}

void Emitter::emitLightOp(const ir::Op &O) {
  if (range())
    return emitRangeLightOp(O);
  UsesLighting = true;
  std::vector<Target> Results = declareResults(O);
  line("{");
  ++Indent;
  std::vector<Target> Iter = declareIterArgs(O);
  // The illuminance position is the shading point itself in point mode.
  for (unsigned I = 0; I < O.numFixedOperands(); ++I)
    line("(void)" + name(O.operand(I)) + ";");
  if (O.code() == OpCode::Illuminance)
    openIlluminance(O);
  else
    openLightSource(O);
  LightOps.push_back(&O);
  emitRegion(O.region(0), &Iter);
  LightOps.pop_back();
  --Indent;
  line("}");
  assignAll(Results, Iter);
  --Indent;
  line("}");
  markUnusedResults(O);
}

/// The global at the neighbour point (u + du, v) or (u, v + dv); a parameter has
/// one value per evaluation, so its stream is itself.
void Emitter::emitStream(const ir::Op &O) {
  const ir::Value *X = O.operand(0);
  const ir::Op *Def = X->owner();
  if (!Def || Def->code() != OpCode::Global)
    return define(O.result(), name(X));
  ReadsStreams = true;
  emitAtRead(O, *Def, O.code() == OpCode::StreamU);
}

/// Defines O's result as global Def read from st->at_du (AtU) or st->at_dv, where
/// the host puts the dd streams or the ad derivatives, and records the read; the two
/// kinds cannot share the fields.
void Emitter::emitAtRead(const ir::Op &O, const ir::Op &Def, bool AtU) {
  NeedsDerivs = true;
  if (ReadsStreams && ReadsInputDerivs)
    return fail("the IR mixes divided-difference streams (stream.u/v) with input "
                "derivatives (input.du/dv): at_du / at_dv can hold only one of them");
  int Id = globalId(Def.symbol());
  if (Id >= 0)
    GlobalsShifted |= 1ul << Id;
  const std::string &Sym = Def.symbol();
  if (Sym == "L" || Sym == "Cl" || Sym == "Ol") {
    std::string E = shiftedLightGlobal(Sym, AtU);
    if (!E.empty())
      define(O.result(), E);
    return;
  }
  std::string Field =
      std::string("st->") + (AtU ? "at_du" : "at_dv") + "->" + Def.symbol();
  define(O.result(), globalRead(Field, Def.symbol(), O.result()->type()));
}

/// The per-light globals at the shifted points, read where Du / Dv / ... of them are
/// taken, which is inside a light op:
///   - in an illuminance body (surface, volume shaders): the light's L and Cl at the
///     shifted points, which the host puts in the light (at_du_L, at_du_Cl, ...:
///     slrt/shading.h, slrt/abi.h); Ol is 1 for every light at every point;
///   - in an illuminate(pos, ...) body (light shaders): L = Ps - pos at the shifted
///     Ps (at_du->Ps, which the host supplies), pos being uniform; in a solar(axis,
///     ...) body L is the uniform axis. (The lowering refuses assignments to L, so L
///     is always that.) Cl and Ol of a light shader are its own variables: their
///     derivatives never read at_du.
/// Under -deriv=ad (input.du/dv) the same rules give the derivatives: dL/du =
/// dPs/du inside illuminate (at_du->Ps holds dPs/du then), 0 inside solar; in an
/// illuminance body the light's at_du_L, at_du_Cl, ... hold dL/du, dCl/du (the
/// host's), and Ol's derivative is 0.
std::string Emitter::shiftedLightGlobal(const std::string &Sym, bool AtU) {
  const char *At = AtU ? "at_du" : "at_dv";
  std::string P = range() ? Mode.TriplePrefix : std::string("slrt_v3_");
  std::string Zero3 = range() ? P + "const(0.0, 0.0, 0.0)" : P + "splat(0.0)";
  const ir::Op *Light = LightOps.empty() ? nullptr : LightOps.back();
  if (!Light) {
    fail("the derivative of '" + Sym + "' outside an illuminance, illuminate or solar "
         "statement is not supported");
    return "";
  }
  if (Light->code() == OpCode::Illuminance) {
    if (Sym == "Ol") // 1 for every light at every point: its derivative is 0
      return ReadsInputDerivs ? Zero3
                              : range() ? P + "const(1.0, 1.0, 1.0)" : P + "splat(1.0)";
    return std::string("lt->") + At + "_" + Sym;
  }
  if (Sym != "L") {
    fail("the derivative of the global '" + Sym + "' of a light shader is not "
         "supported (read it into a variable first)");
    return "";
  }
  if (Light->code() == OpCode::Solar) {
    if (Light->numFixedOperands() == 0)
      return Zero3;
    const ir::Value *Axis = Light->operand(0);
    if (Axis->isVarying()) {
      fail("the derivative of L in a solar statement with a varying axis is not "
           "supported");
      return "";
    }
    if (ReadsInputDerivs) // -deriv=ad: the derivative of a uniform axis
      return Zero3;
    return range() ? lift(Axis) : name(Axis);
  }
  const ir::Value *Pos = Light->operand(0);
  if (Pos->isVarying()) {
    fail("the derivative of L in an illuminate statement with a varying position is "
         "not supported");
    return "";
  }
  GlobalsShifted |= 1ul << globalId("Ps");
  if (ReadsInputDerivs) // -deriv=ad: dL/du = dPs/du, pos being uniform
    return std::string("st->") + At + "->Ps";
  return P + "sub(st->" + At + "->Ps, " + (range() ? lift(Pos) : name(Pos)) + ")";
}

/// -deriv=ad: the partial derivative d/du or d/dv of a global, which the host puts
/// in at_du / at_dv (descriptor deriv_mode 1) in the shader's arithmetic. A
/// parameter has one value per evaluation (the host supplies no primitive
/// variables, so a varying parameter is constant over the surface element, as the
/// dd streams also take it): its derivative is 0.
void Emitter::emitInputDeriv(const ir::Op &O) {
  const ir::Value *X = O.operand(0);
  const ir::Op *Def = X->owner();
  const ir::Type &T = O.result()->type();
  if (X->kind() == ir::Value::Kind::Param)
    return define(O.result(), convert(zero(T), T.withDetail(ir::Detail::Uniform), T));
  if (!Def || Def->code() != OpCode::Global)
    return fail(std::string(O.name()) + " of a value that is neither a global nor a "
                "parameter: the host supplies derivatives of inputs only");
  ReadsInputDerivs = true;
  emitAtRead(O, *Def, O.code() == OpCode::InputDu);
}

void Emitter::emitOp(const ir::Op &O) {
  switch (O.info().Family) {
  case ir::OpFamily::Aggregate:
    return emitAggregate(O);
  case ir::OpFamily::Transform:
    return emitTransform(O);
  case ir::OpFamily::Light:
    return emitLightOp(O);
  default:
    break;
  }
  switch (O.code()) {
  case OpCode::Constant:
    return emitConstant(O);
  case OpCode::Global: {
    int Id = globalId(O.symbol());
    if (Id >= 0)
      GlobalsRead |= 1ul << Id;
    return define(O.result(), globalRead("st->g." + O.symbol(), O.symbol(),
                                         O.result()->type()));
  }
  case OpCode::StoreGlobal: {
    int Id = globalId(O.symbol());
    if (Id >= 0)
      GlobalsWritten |= 1ul << Id;
    return line("st->g." + O.symbol() + " = " + lift(O.operand(0)) + ";");
  }
  case OpCode::StoreOutput:
    if (range() && O.operand(1)->isVarying())
      return fail("output parameter '" + O.operand(0)->name() + "' gets a varying value: "
                  "output parameters are not supported in " + Mode.Name + " mode yet");
    return line("p->" + O.operand(0)->name() + " = " + name(O.operand(1)) + ";");
  case OpCode::Unbounded:
    return define(O.result(), entireOf(O.result()->type()));
  case OpCode::LoopCapHit:
    if (range())
      return line("st->loop_cap_hits++;");
    return line("/* loopcap.hit: point mode has no loop-cap counter */");
  case OpCode::InputDu:
  case OpCode::InputDv:
    return emitInputDeriv(O);
  case OpCode::Call:
    return emitCall(O);
  case OpCode::StreamU:
  case OpCode::StreamV:
    return emitStream(O);
  case OpCode::CallFunc:
    return fail("call.func of @" + O.symbol() + " left after inlining");
  case OpCode::If:
    return emitIf(O);
  case OpCode::Loop:
    return emitLoop(O);
  case OpCode::Sub:
    if (emitHostDifference(O))
      return;
    return emitTemplated(O);
  default:
    return emitTemplated(O);
  }
}

} // namespace codegen
} // namespace slc
