//===- sampler/ShaderParams.cpp - parameter blocks and -p name=value ------===//
//
// Writes user-given parameter values into a shader's parameter block at the
// offsets of its descriptor, with the C layout stated in ShaderLoader.h, and
// reports unknown names and malformed values with the parameter's name and type.
//
//===----------------------------------------------------------------------===//

#include "sampler/ShaderLoader.h"

#include "llvm/ADT/SmallVector.h"
#include "llvm/ADT/StringExtras.h"

#include <cmath>
#include <cstring>

namespace slc::sampler {

static llvm::Error makeError(const llvm::Twine &Msg) {
  return llvm::createStringError(llvm::inconvertibleErrorCode(), Msg);
}

ParamBlock::ParamBlock(size_t Size)
    : Size(Size),
      Storage((Size + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t) + 1) {
  std::memset(Storage.data(), 0, Storage.size() * sizeof(std::max_align_t));
}

void *ParamBlock::copyTo(std::vector<std::max_align_t> &Buffer) const {
  size_t Words = Size / sizeof(std::max_align_t) + 1;
  if (Buffer.size() < Words)
    Buffer.resize(Words);
  std::memcpy(Buffer.data(), Storage.data(), Size);
  return Buffer.data();
}

const char *ParamBlock::keepString(std::string S) {
  Strings.push_back(std::make_unique<std::string>(std::move(S)));
  return Strings.back()->c_str();
}

ParamBlock ShaderModule::defaultParams() const {
  ParamBlock B(Desc->params_size);
  if (Desc->init_params)
    Desc->init_params(B.data());
  return B;
}

static const char *typeName(slrt_type T) {
  switch (T) {
  case SLRT_T_FLOAT:
    return "float";
  case SLRT_T_COLOR:
    return "color";
  case SLRT_T_POINT:
    return "point";
  case SLRT_T_VECTOR:
    return "vector";
  case SLRT_T_NORMAL:
    return "normal";
  case SLRT_T_MATRIX:
    return "matrix";
  case SLRT_T_STRING:
    return "string";
  }
  return "?";
}

/// Doubles per element of a numeric type.
static unsigned scalarsOf(slrt_type T) {
  switch (T) {
  case SLRT_T_FLOAT:
    return 1;
  case SLRT_T_MATRIX:
    return 16;
  case SLRT_T_STRING:
    return 0;
  default:
    return 3;
  }
}

/// Parses a comma-separated list of finite numbers.
static bool parseNumbers(llvm::StringRef Text, std::vector<double> &Out) {
  llvm::SmallVector<llvm::StringRef, 16> Parts;
  Text.split(Parts, ',');
  for (llvm::StringRef P : Parts) {
    double X;
    P = P.trim();
    if (P.empty() || P.getAsDouble(X) || !std::isfinite(X))
      return false;
    Out.push_back(X);
  }
  return true;
}

/// Expands a single number to a whole element (triples: all components; matrix:
/// times the identity); other counts must match exactly.
static bool expandElement(std::vector<double> &V, unsigned Scalars) {
  if (V.size() == Scalars)
    return true;
  if (V.size() != 1)
    return false;
  double X = V[0];
  V.assign(Scalars, Scalars == 16 ? 0.0 : X);
  if (Scalars == 16)
    for (int I = 0; I < 4; ++I)
      V[I * 5] = X;
  return true;
}

static std::string expectedForm(const slrt_param_desc &P) {
  unsigned N = scalarsOf(P.type);
  std::string One = N == 1   ? "a number"
                    : N == 3 ? "x,y,z or one number"
                             : "16 numbers or one";
  if (P.array_len > 0)
    return std::to_string(P.array_len * N) + " comma-separated numbers";
  return One;
}

llvm::Error ShaderModule::setParam(ParamBlock &Block, llvm::StringRef Name,
                                   llvm::StringRef Value) const {
  const slrt_param_desc *P = nullptr;
  std::string Known;
  for (int I = 0; I < Desc->num_params; ++I) {
    Known += (I ? ", " : "") + std::string(Desc->params[I].name);
    if (Name == Desc->params[I].name)
      P = &Desc->params[I];
  }
  if (!P)
    return makeError("shader '" + llvm::Twine(Desc->name) + "' has no parameter '" +
                     Name + "'" +
                     (Known.empty() ? " (it has none)" : " (parameters: " + Known + ")"));
  if (P->is_output)
    return makeError("parameter '" + Name + "' of shader '" + Desc->name +
                     "' is an output and cannot be set");
  char *Base = static_cast<char *>(Block.data()) + P->offset;
  if (P->type == SLRT_T_STRING) {
    if (P->array_len > 0)
      return makeError("setting string array parameter '" + Name + "' is not supported");
    const char *S = Block.keepString(Value.str());
    std::memcpy(Base, &S, sizeof(S));
    return llvm::Error::success();
  }
  unsigned N = scalarsOf(P->type);
  std::vector<double> V;
  bool Ok = parseNumbers(Value, V);
  if (Ok && P->array_len > 0)
    Ok = V.size() == size_t(P->array_len) * N;
  else if (Ok)
    Ok = expandElement(V, N);
  if (!Ok)
    return makeError("bad value '" + Value + "' for parameter '" + Name + "' (" +
                     typeName(P->type) +
                     (P->array_len ? "[" + std::to_string(P->array_len) + "]" : "") +
                     "): expected " + expectedForm(*P));
  // Every numeric C type of the block is a run of doubles (double, slrt_vec3,
  // slrt_matrix and arrays of them).
  std::memcpy(Base, V.data(), V.size() * sizeof(double));
  return llvm::Error::success();
}

llvm::Expected<ShaderBuild> loadShaderBuild(const std::string &Path,
                                            const std::vector<std::string> &Assignments,
                                            const LoaderOptions &Opts, slrt_shader_kind Kind,
                                            const char *KindName) {
  auto M = ShaderModule::load(Path, Opts);
  if (!M)
    return M.takeError();
  if ((*M)->desc().kind != Kind)
    return makeError("'" + Path + "' is not a " + KindName + " shader");
  ParamBlock P = (*M)->defaultParams();
  for (const std::string &A : Assignments)
    if (llvm::Error E = (*M)->setParamAssignment(P, A))
      return std::move(E);
  return ShaderBuild{std::shared_ptr<const ShaderModule>(std::move(*M)), std::move(P)};
}

llvm::Error ShaderModule::setParamAssignment(ParamBlock &Block,
                                             llvm::StringRef Assignment) const {
  auto [Name, Value] = Assignment.split('=');
  if (Name.trim().empty() || Assignment.find('=') == llvm::StringRef::npos)
    return makeError("bad -p '" + Assignment + "': expected name=value");
  return setParam(Block, Name.trim(), Value.trim());
}

} // namespace slc::sampler
