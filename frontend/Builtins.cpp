//===- frontend/Builtins.cpp - ir::BuiltinTable in the frontend's types ----===//
//
// Converts each row of ir::BuiltinTable into a BuiltinOverload and the frontend's
// argument types into ir::BuiltinType for ir::resolveBuiltin. Nothing is parsed
// here: the base types and the array encoding of both sides agree, so a
// conversion is a copy of fields.
//
//===----------------------------------------------------------------------===//

#include "frontend/Builtins.h"

namespace slc {

static_assert(static_cast<int>(BaseType::Matrix) ==
                      static_cast<int>(ir::BuiltinBase::Matrix) &&
                  static_cast<int>(BaseType::Error) ==
                      static_cast<int>(ir::BuiltinBase::Error),
              "frontend BaseType and ir::BuiltinBase convert by value");
static_assert(Type::UnsizedArray == ir::BuiltinType::UnsizedArray &&
                  Type::NotArray == ir::BuiltinType::NotArray,
              "array sizes convert by value");

Type fromBuiltinType(const ir::BuiltinType &T) {
  Type R(static_cast<BaseType>(T.Base), T.IsUniform ? Detail::Uniform : Detail::Unspecified,
         T.ArraySize);
  R.IsOutput = T.IsOutput;
  return R;
}

ir::BuiltinType toBuiltinType(const Type &T) {
  ir::BuiltinType R;
  R.Base = static_cast<ir::BuiltinBase>(T.Base);
  R.ArraySize = T.ArraySize;
  R.IsOutput = T.IsOutput;
  R.IsUniform = T.isUniform();
  return R;
}

static void setSignature(BuiltinOverload &O, const ir::BuiltinSignature &S) {
  O.Return = fromBuiltinType(S.Return);
  O.Params.clear();
  for (const ir::BuiltinType &P : S.Params)
    O.Params.push_back(fromBuiltinType(P));
  O.VarArgs = S.VarArgs;
}

bool parseBuiltinSignature(llvm::StringRef Sig, BuiltinOverload &O) {
  ir::BuiltinSignature S;
  S.VarArgs = O.VarArgs;
  bool Ok = ir::parseBuiltinSignature(Sig, S);
  setSignature(O, S);
  return Ok;
}

std::string BuiltinOverload::prototype() const {
  std::string S = Return.str() + " " + Name.str() + "(";
  for (size_t I = 0; I < Params.size(); ++I) {
    if (I)
      S += ", ";
    S += Params[I].str();
  }
  if (VarArgs != VarArgKind::None)
    S += Params.empty() ? "..." : ", ...";
  return S + ")";
}

BuiltinTable::BuiltinTable() {
  for (const ir::BuiltinRow &Row : ir::BuiltinTable::get().all()) {
    BuiltinOverload O;
    static_cast<ir::BuiltinAttributes &>(O) = Row;
    O.Index = Row.Index;
    O.Name = Row.Name;
    O.Signature = Row.SignatureText;
    O.Category = Row.Category;
    O.Attributes = Row.AttributeText;
    setSignature(O, Row);
    Overloads.push_back(std::move(O));
  }
}

const BuiltinTable &BuiltinTable::get() {
  static const BuiltinTable Table;
  return Table;
}

std::vector<const BuiltinOverload *> BuiltinTable::lookup(llvm::StringRef Name) const {
  std::vector<const BuiltinOverload *> Result;
  for (const ir::BuiltinRow *Row : ir::BuiltinTable::get().lookup(Name))
    Result.push_back(&Overloads[Row->Index]);
  return Result;
}

const BuiltinOverload *BuiltinTable::byIndex(int Index) const {
  const ir::BuiltinRow *Row = ir::BuiltinTable::get().byIndex(Index);
  return Row ? &Overloads[Row->Index] : nullptr;
}

int argumentCost(const Type &Arg, const Type &Param) {
  return ir::builtinArgumentCost(toBuiltinType(Arg), toBuiltinType(Param));
}

BuiltinResolution resolveBuiltin(llvm::StringRef Name, llvm::ArrayRef<Type> Args,
                                 const Type *Expected) {
  std::vector<ir::BuiltinType> IRArgs;
  for (const Type &A : Args)
    IRArgs.push_back(toBuiltinType(A));
  ir::BuiltinType Want;
  bool Wants = Expected && Expected->isResolved() && !Expected->isError();
  if (Wants)
    Want = toBuiltinType(*Expected);
  ir::BuiltinMatch M = ir::resolveBuiltin(Name, IRArgs, Wants ? &Want : nullptr);
  const BuiltinTable &T = BuiltinTable::get();
  BuiltinResolution R;
  R.Status = static_cast<BuiltinResolution::StatusKind>(M.Status);
  R.Best = M.Best ? T.byIndex(M.Best->Index) : nullptr;
  for (const ir::BuiltinRow *Row : M.Candidates)
    R.Candidates.push_back(T.byIndex(Row->Index));
  R.BadArgument = M.BadArgument;
  return R;
}

} // namespace slc
