//===- codegen/EmitC.cpp - The C emitter ------------------------------------===//
//
// One Emitter per shader. Values get C locals named from their hints
// (`v12_PP`); ops expand the mode's templates; region ops become structured C.
// Every value that is never used gets a `(void)` so the C stays -Wall -Wextra
// -Werror clean, and region results are zero-initialised so no compiler can
// warn about maybe-uninitialised locals. The descriptor and parameter block are
// in EmitCDescriptor.cpp.
//
//===----------------------------------------------------------------------===//

#include "codegen/EmitCInternal.h"

#include "ir/Printer.h"

#include "llvm/ADT/StringExtras.h"

namespace slc {
namespace codegen {

using ir::OpCode;

std::string descriptorSymbol(const ir::Func &F) { return "slc_shader_" + F.name(); }

std::string Emitter::cType(const ir::Type &T) {
  if (T.isArray())
    return arrayType(T);
  switch (T.Kind) {
  case ir::TypeKind::Bool: return T.isVarying() ? Mode.BoolType : "int";
  case ir::TypeKind::Float: return T.isVarying() ? Mode.FloatType : "double";
  case ir::TypeKind::Matrix: return T.isVarying() ? Mode.MatrixType : "slrt_matrix";
  case ir::TypeKind::String: return "const char *";
  case ir::TypeKind::Void: return "void";
  default: return T.isVarying() ? Mode.TripleType : "slrt_vec3";
  }
}

std::string Emitter::arrayType(const ir::Type &T) {
  // Range modes keep varying elements as ranges (slc_arr_vfloat_3).
  bool RangeElems = range() && T.isVarying();
  ir::Type E = T.element().withDetail(RangeElems ? ir::Detail::Varying : ir::Detail::Uniform);
  std::string Name = std::string("slc_arr_") + (RangeElems ? "v" : "") +
                     ir::kindName(T.Kind) + "_" + std::to_string(T.ArrayLen);
  if (!ArrayTypes.count(Name)) {
    ArrayTypes.insert(Name);
    TypeDefs += "typedef struct " + Name + " { " + cType(E) + " a[" +
                std::to_string(T.ArrayLen) + "]; } " + Name + ";\n";
  }
  return Name;
}

char Emitter::shape(const ir::Type &T) {
  if (T.isArray())
    return 'a';
  switch (T.Kind) {
  case ir::TypeKind::Float: return 'f';
  case ir::TypeKind::Bool: return 'b';
  case ir::TypeKind::Matrix: return 'm';
  case ir::TypeKind::String: return 's';
  default: return 't';
  }
}

std::string Emitter::name(const ir::Value *V) {
  auto It = Names.find(V);
  if (It != Names.end())
    return It->second;
  std::string Hint;
  for (char C : V->name())
    if (llvm::isAlnum(C) || C == '_')
      Hint += C;
  std::string N = "v" + std::to_string(Names.size()) + (Hint.empty() ? "" : "_" + Hint);
  Names[V] = N;
  return N;
}

void Emitter::line(const std::string &S) {
  Body.append(Indent * 2, ' ');
  Body += S;
  Body += '\n';
}

void Emitter::define(const ir::Value *V, const std::string &Expr) {
  line(cType(V->type()) + " " + name(V) + " = " + Expr + ";");
  emitFresh(V);
  if (!Used.count(V))
    line("(void)" + name(V) + ";");
}

std::string Emitter::expand(const std::string &T, const std::vector<ir::Value *> &Ops,
                            const ModeDescriptor *M, bool Lift) {
  if (!M)
    M = &Mode;
  auto Operand = [&](const ir::Value *V) { return Lift ? lift(V) : name(V); };
  std::string Out;
  for (size_t I = 0; I < T.size(); ++I) {
    char C = T[I];
    if (C == '@') {
      if (I + 1 < T.size() && T[I + 1] == '3' && *M->TriplePrefix) {
        Out += M->TriplePrefix;
        ++I;
      } else {
        Out += M->Prefix;
      }
      continue;
    }
    if (C != '$') {
      Out += C;
      continue;
    }
    llvm::StringRef Rest = llvm::StringRef(T).substr(I + 1);
    if (Rest.starts_with("st")) {
      Out += "st";
      I += 2;
    } else if (Rest.starts_with("@") || Rest.starts_with("#")) {
      unsigned K = Rest[1] - '0';
      if (Rest[0] == '#') {
        Out += std::to_string(Ops.size() > K ? Ops.size() - K : 0);
      } else {
        for (size_t J = K; J < Ops.size(); ++J)
          Out += (J > K ? ", " : "") + Operand(Ops[J]);
      }
      I += 2;
    } else if (Rest.starts_with("r") && Rest.size() > 1 && llvm::isDigit(Rest[1])) {
      unsigned K = Rest[1] - '0';
      if (CurResults && K < CurResults->size())
        Out += (*CurResults)[K];
      else
        fail("template '" + T + "' refers to a missing result");
      I += 2;
    } else if (Rest.starts_with("len")) {
      unsigned K = Rest[3] - '0';
      Out += K < Ops.size() ? std::to_string(Ops[K]->type().ArrayLen) : "0";
      I += 4;
    } else if (Rest.starts_with("=") && Rest.size() > 1) {
      // An operand that must stay a uniform scalar.
      unsigned K = Rest[1] - '0';
      if (K >= Ops.size())
        fail("template '" + T + "' refers to a missing operand");
      else if (range() && Ops[K]->isVarying())
        fail(std::string("a varying operand ") + std::to_string(K) + " is not supported in " +
             Mode.Name + " mode here (it must be uniform)");
      else
        Out += name(Ops[K]);
      I += 2;
    } else {
      unsigned K = Rest[0] - '0';
      if (K < Ops.size())
        Out += Operand(Ops[K]);
      else
        fail("template '" + T + "' refers to a missing operand");
      I += 1;
    }
  }
  return Out;
}

void Emitter::fail(const std::string &Msg) {
  if (Err.empty())
    Err = Msg;
}

void Emitter::countUses(const ir::Region &R) {
  for (const auto &O : R.ops()) {
    // `unbounded %x` and `input.du/dv %x` name x without reading its C local (the
    // first is the whole line, the second reads st->at_du / at_dv or is 0).
    bool ReadsOperands = O->code() != OpCode::Unbounded &&
                         O->code() != OpCode::InputDu && O->code() != OpCode::InputDv;
    for (ir::Value *V : O->operands())
      if (ReadsOperands)
        Used.insert(V);
    for (unsigned I = 0; I < O->numRegions(); ++I)
      countUses(O->region(I));
  }
}

void Emitter::emitRegion(const ir::Region &R, const std::vector<Target> *Targets) {
  for (const auto &O : R.ops()) {
    if (O->code() == OpCode::Yield) {
      emitYield(*O, Targets);
      continue;
    }
    if (O->code() == OpCode::Condition || O->code() == OpCode::Return)
      continue; // handled by the loop / the end of the function
    emitOp(*O);
  }
}

void Emitter::emitYield(const ir::Op &Y, const std::vector<Target> *Targets) {
  if (!Targets || Y.numOperands() == 0)
    return;
  // Through temporaries: a yield may read the iteration arguments it replaces.
  // A uniform value yielded into a range result becomes a range here.
  std::vector<std::string> Tmp;
  for (unsigned I = 0; I < Y.numOperands() && I < Targets->size(); ++I) {
    std::string T = "y" + std::to_string(TmpCounter++);
    const ir::Type &To = (*Targets)[I].Ty;
    line(cType(To) + " " + T + " = " +
         convert(name(Y.operand(I)), Y.operand(I)->type(), To) + ";");
    Tmp.push_back(T);
  }
  for (unsigned I = 0; I < Tmp.size(); ++I)
    line((*Targets)[I].Name + " = " + Tmp[I] + ";");
}

void Emitter::assignAll(const std::vector<Target> &To, const std::vector<Target> &From) {
  for (unsigned I = 0; I < To.size() && I < From.size(); ++I)
    line(To[I].Name + " = " + From[I].Name + ";");
}

std::string Emitter::zero(const ir::Type &T) {
  if (T.isArray())
    return "{{0}}";
  switch (T.Kind) {
  case ir::TypeKind::Float:
  case ir::TypeKind::Bool: return "0";
  case ir::TypeKind::String: return "\"\"";
  case ir::TypeKind::Matrix: return "slrt_m_diag(0.0)";
  default: return "slrt_v3_splat(0.0)";
  }
}

/// A zero-initialised local (ranges: all bits zero, which is the point 0 of
/// intervals and of every affine type).
void Emitter::declareVar(const std::string &Name, const ir::Type &T) {
  if (range() && T.isVarying() && !T.isString()) {
    line(cType(T) + " " + Name + ";");
    line("memset(&" + Name + ", 0, sizeof " + Name + ");");
    return;
  }
  line(cType(T) + " " + Name + " = " + zero(T) + ";");
}

/// Declares the results of a region op as zero-initialised locals.
std::vector<Target> Emitter::declareResults(const ir::Op &O) {
  std::vector<Target> Targets;
  for (unsigned I = 0; I < O.numResults(); ++I) {
    const ir::Value *R = O.result(I);
    declareVar(name(R), R->type());
    Targets.push_back({name(R), R->type()});
  }
  return Targets;
}

void Emitter::emitIf(const ir::Op &O) {
  if (range() && O.operand(0)->isVarying())
    return emitWeightedIf(O);
  std::vector<Target> Targets = declareResults(O);
  line("if (" + name(O.operand(0)) + ") {");
  ++Indent;
  emitRegion(O.region(0), &Targets);
  --Indent;
  line("} else {");
  ++Indent;
  emitRegion(O.region(1), &Targets);
  --Indent;
  line("}");
  markUnusedResults(O);
}

void Emitter::markUnusedResults(const ir::Op &O) {
  for (unsigned I = 0; I < O.numResults(); ++I)
    if (!Used.count(O.result(I)))
      line("(void)" + name(O.result(I)) + ";");
}

/// Iteration arguments as locals initialised from the inits.
std::vector<Target> Emitter::declareIterArgs(const ir::Op &O) {
  std::vector<Target> Iter;
  unsigned First = O.numFixedOperands();
  for (unsigned I = 0; I < O.numIterArgs(); ++I) {
    const ir::Value *A = O.iterArg(I);
    const ir::Value *Init = O.operand(First + I);
    line(cType(A->type()) + " " + name(A) + " = " +
         convert(name(Init), Init->type(), A->type()) + ";");
    Iter.push_back({name(A), A->type()});
  }
  return Iter;
}

void Emitter::emitResultsFromIterArgs(const ir::Op &O) {
  for (unsigned I = 0; I < O.numResults(); ++I)
    define(O.result(I), name(O.iterArg(I)));
}

void Emitter::emitLoop(const ir::Op &O) {
  std::vector<Target> Results = declareResults(O);
  line("{");
  ++Indent;
  std::vector<Target> Iter = declareIterArgs(O);
  line("for (;;) {");
  ++Indent;
  const ir::Op *Cond = O.region(0).terminator();
  const ir::Value *C = Cond->operand(0);
  bool Converted = range() && C->isVarying();
  VaryingControl += Converted;
  emitRegion(O.region(0), nullptr);
  if (Converted) {
    // A converted loop (docs/range-passes.md): iterate while the weight that some
    // point still iterates may be nonzero.
    line("if (" + rangeOf(name(C)) + ".hi < 0.5)");
  } else {
    line("if (!" + name(C) + ")");
  }
  line("  break;");
  emitRegion(O.region(1), &Iter);
  VaryingControl -= Converted;
  --Indent;
  line("}");
  assignAll(Results, Iter);
  --Indent;
  line("}");
  markUnusedResults(O);
}

} // namespace codegen
} // namespace slc
