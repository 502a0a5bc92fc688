//===- codegen/EmitCDescriptor.cpp - Parameter block and the exported descriptor -===//
//
// The shape of one emitted file (docs/codegen.md):
//   #include "slrt/abi.h" (+ the mode's runtime headers)
//   array typedefs
//   typedef struct NAME_params { one field per parameter } NAME_params;
//   static void NAME_init_params(void *)      -- stores the defaults
//   static const double NAME_default_P[]      -- defaults for the table
//   static const slrt_param_desc NAME_param_table[]
//   static void NAME_eval(slrt_point_state *st, void *params)
//   const slrt_shader_desc slc_shader_NAME = { ... };
//
//===----------------------------------------------------------------------===//

#include "codegen/EmitCInternal.h"

#include "ir/Printer.h"

#include <algorithm>

namespace slc {
namespace codegen {

static const char *abiType(ir::TypeKind K) {
  switch (K) {
  case ir::TypeKind::Float: return "SLRT_T_FLOAT";
  case ir::TypeKind::Color: return "SLRT_T_COLOR";
  case ir::TypeKind::Point: return "SLRT_T_POINT";
  case ir::TypeKind::Vector: return "SLRT_T_VECTOR";
  case ir::TypeKind::Normal: return "SLRT_T_NORMAL";
  case ir::TypeKind::Matrix: return "SLRT_T_MATRIX";
  default: return "SLRT_T_STRING";
  }
}

static const char *abiKind(ir::FuncKind K) {
  switch (K) {
  case ir::FuncKind::Displacement: return "SLRT_DISPLACEMENT";
  case ir::FuncKind::Light: return "SLRT_LIGHT";
  case ir::FuncKind::Volume: return "SLRT_VOLUME";
  case ir::FuncKind::Imager: return "SLRT_IMAGER";
  default: return "SLRT_SURFACE";
  }
}

void Emitter::emitParamStruct(llvm::raw_ostream &OS) {
  OS << "typedef struct " << F.name() << "_params {\n";
  if (F.numParams() == 0)
    OS << "  int unused;\n";
  for (unsigned I = 0; I < F.numParams(); ++I) {
    const ir::Value *V = F.paramValue(I);
    OS << "  " << cType(V->type().withDetail(ir::Detail::Uniform)) << " " << V->name()
       << ";\n";
  }
  OS << "} " << F.name() << "_params;\n\n";
}

void Emitter::emitInitParams(llvm::raw_ostream &OS) {
  OS << "static void " << F.name() << "_init_params(void *params) {\n";
  OS << "  " << F.name() << "_params *p = (" << F.name() << "_params *)params;\n";
  OS << "  (void)p;\n";
  for (unsigned I = 0; I < F.numParams(); ++I) {
    const ir::Param &P = F.param(I);
    const ir::Type &T = P.Val->type();
    const std::string &N = P.Val->name();
    if (!T.isArray()) {
      std::string E = P.HasDefault ? literalExpr(T, P.Default, 0) : zero(T);
      if (T.isString() && !P.HasDefault)
        E = "\"\"";
      OS << "  p->" << N << " = " << E << ";\n";
      continue;
    }
    for (unsigned K = 0; K < T.ArrayLen; ++K)
      OS << "  p->" << N << ".a[" << K << "] = "
         << (P.HasDefault ? literalExpr(T.element(), P.Default, K * T.scalarCount())
                          : zero(T.element()))
         << ";\n";
  }
  OS << "}\n\n";
  for (unsigned I = 0; I < F.numParams(); ++I) {
    const ir::Param &P = F.param(I);
    if (!P.HasDefault || P.Default.Numbers.empty())
      continue;
    OS << "static const double " << F.name() << "_default_" << P.Val->name() << "[] = {";
    for (size_t K = 0; K < P.Default.Numbers.size(); ++K)
      OS << (K ? ", " : "") << ir::formatNumber(P.Default.Numbers[K]);
    OS << "};\n";
  }
}

void Emitter::emitDescriptor(llvm::raw_ostream &OS) {
  std::string Table = F.name() + "_param_table";
  OS << "\nstatic const slrt_param_desc " << Table << "[] = {\n";
  for (unsigned I = 0; I < F.numParams(); ++I) {
    const ir::Param &P = F.param(I);
    const ir::Type &T = P.Val->type();
    const std::string &N = P.Val->name();
    bool Nums = P.HasDefault && !P.Default.Numbers.empty();
    bool Str = P.HasDefault && T.isString();
    OS << "  {\"" << N << "\", " << abiType(T.Kind) << ", " << T.ArrayLen << ", "
       << (P.IsOutput ? 1 : 0) << ", " << (T.isVarying() ? 1 : 0) << ", offsetof("
       << F.name() << "_params, " << N << "), "
       << (Nums ? F.name() + "_default_" + N : std::string("NULL")) << ", "
       << (Str ? ir::quoteString(P.Default.Str) : std::string("NULL")) << "},\n";
  }
  if (F.numParams() == 0)
    OS << "  {NULL, SLRT_T_FLOAT, 0, 0, 0, 0, NULL, NULL},\n";
  OS << "};\n\n";
  OS << "const slrt_shader_desc " << descriptorSymbol(F) << " = {\n"
     << "  SLRT_ABI_VERSION,\n"
     << "  \"" << F.name() << "\",\n"
     << "  " << abiKind(F.kind()) << ",\n"
     << "  " << Mode.AbiModeName << ",\n"
     << "  " << F.numParams() << ",\n"
     << "  " << Table << ",\n"
     << "  sizeof(" << F.name() << "_params),\n"
     << "  " << F.name() << "_init_params,\n"
     << "  " << GlobalsRead << "ul, /* globals read */\n"
     << "  " << GlobalsWritten << "ul, /* globals written */\n"
     << "  " << (NeedsDerivs ? 1 : 0) << ", /* needs_derivs */\n"
     << "  " << (UsesLighting ? 1 : 0) << ", /* uses_lighting */\n";
  if (range())
    OS << "  NULL, /* eval (point mode) */\n"
       << "  " << F.name() << "_eval, /* eval_range */\n";
  else
    OS << "  " << F.name() << "_eval,\n"
       << "  NULL, /* eval_range */\n";
  OS << "  " << Mode.AASymbols << ", /* aa_symbols */\n"
     << "  " << GlobalsShifted << "ul, /* globals_shifted */\n"
     << "  " << (Mode.AAMixed ? 1 : 0) << ", /* aa_mixed */\n"
     << "  " << (derivModeAD() ? 1 : 0) << " /* deriv_mode */\n"
     << "};\n";
}

void Emitter::emitPrologue() {
  line(F.name() + "_params *p = (" + F.name() + "_params *)params;");
  line("(void)p;");
  line("(void)st;");
  for (unsigned I = 0; I < F.numParams(); ++I) {
    const ir::Value *V = F.paramValue(I);
    // Output parameters are only written (through p->), so always void them.
    // The block holds uniform values; a varying parameter becomes a range here.
    define(V, convert("p->" + V->name(), V->type().withDetail(ir::Detail::Uniform),
                      V->type()));
    if (F.param(I).IsOutput && Used.count(V))
      line("(void)" + name(V) + ";");
  }
}

void Emitter::run(llvm::raw_ostream &OS) {
  countUses(F.body());
  assignSlots();
  for (unsigned I = 0; I < F.numParams(); ++I)
    name(F.paramValue(I));
  if (range())
    line(std::string(Mode.StateType) + " *st = (" + Mode.StateType + " *)state;");
  emitPrologue();
  emitRegion(F.body(), nullptr);
  OS << "/* Generated by slc --mode=" << Mode.Name;
  if (Mode.AASymbols >= 0)
    OS << (Mode.AASymbols == 0 ? std::string(" --aa-policy=full")
                               : std::string(Mode.AAMixed ? " --aa-policy=mixed"
                                                          : " --aa-policy=bounded") +
                                     " --aa-symbols=" + std::to_string(Mode.AASymbols));
  OS << " from shader '" << F.name() << "'. Do not edit. */\n";
  OS << Mode.Preamble;
  OS << "#include \"slrt/abi.h\"\n#include \"slrt/noise.h\"\n#include \"slrt/point_color.h\"\n"
     << "#include \"slrt/spline.h\"\n";
  if (range())
    OS << "#include \"slrt/noise_ia.h\"\n#include <string.h>\n";
  OS << "\n";
  if (!FreshSlot.empty()) {
    OS << "/* Noise-symbol slots (docs/codegen.md): 0 = e_u, 1 = e_v";
    std::vector<std::pair<unsigned, std::string>> Slots;
    for (const auto &KV : FreshSlot)
      Slots.push_back({KV.second, Names.lookup(KV.first)});
    std::sort(Slots.begin(), Slots.end());
    for (const auto &S : Slots)
      OS << ", " << S.first << " = " << S.second;
    OS << ". */\n\n";
  }
  OS << TypeDefs << (TypeDefs.empty() ? "" : "\n");
  emitParamStruct(OS);
  emitInitParams(OS);
  if (range())
    OS << "\nstatic void " << F.name() << "_eval(void *state, void *params) {\n";
  else
    OS << "\nstatic void " << F.name() << "_eval(slrt_point_state *st, void *params) {\n";
  OS << Body << "}\n";
  emitDescriptor(OS);
}

bool emitShaderC(const ir::Func &F, const ModeDescriptor &Mode, llvm::raw_ostream &OS,
                 std::string &Err) {
  return emitShaderC(F, Mode, EmitOptions(), OS, Err);
}

bool emitShaderC(const ir::Func &F, const ModeDescriptor &Mode, const EmitOptions &Opts,
                 llvm::raw_ostream &OS, std::string &Err) {
  Err.clear();
  std::string Text;
  llvm::raw_string_ostream S(Text);
  Emitter E(F, Mode, Opts, Err);
  E.run(S);
  if (!Err.empty())
    return false;
  if (Opts.Warnings)
    for (const std::string &W : E.Warnings)
      if (std::find(Opts.Warnings->begin(), Opts.Warnings->end(), W) ==
          Opts.Warnings->end())
        Opts.Warnings->push_back(W);
  OS << S.str();
  return true;
}

} // namespace codegen
} // namespace slc
