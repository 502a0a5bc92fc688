//===- frontend/Builtins.cpp - parsing Builtins.def, overload resolution --------===//
//
// Builds the typed overload table from the X-macro rows of Builtins.def and
// implements the resolution rules stated in Builtins.h. The table is parsed once;
// a row that does not parse is recorded (and reported by the unit tests) rather
// than aborting, so one typo in the table cannot crash the compiler.
//
//===----------------------------------------------------------------------===//

#include "frontend/Builtins.h"

#include "llvm/ADT/SmallVector.h"
#include "llvm/ADT/StringSwitch.h"

#include <tuple>

namespace slc {

namespace {

struct RawRow {
  const char *Name;
  const char *Signature;
  const char *Category;
  const char *Attributes;
};

const RawRow RawRows[] = {
#define SL_BUILTIN(Name, Sig, Cat, Attr) {#Name, Sig, #Cat, Attr},
#include "ir/Builtins.def"
};

BaseType parseBaseType(llvm::StringRef S) {
  return llvm::StringSwitch<BaseType>(S)
      .Case("float", BaseType::Float)
      .Case("color", BaseType::Color)
      .Case("point", BaseType::Point)
      .Case("vector", BaseType::Vector)
      .Case("normal", BaseType::Normal)
      .Case("matrix", BaseType::Matrix)
      .Case("string", BaseType::String)
      .Case("void", BaseType::Void)
      .Default(BaseType::Unresolved);
}

// One type of a signature: [output ][uniform |varying ]base[[]].
bool parseSigType(llvm::StringRef S, Type &T) {
  S = S.trim();
  T = Type();
  if (S.consume_front("output "))
    T.IsOutput = true;
  if (S.consume_front("uniform "))
    T.Det = Detail::Uniform;
  else if (S.consume_front("varying "))
    T.Det = Detail::Varying;
  if (S.consume_back("[]"))
    T.ArraySize = Type::UnsizedArray;
  T.Base = parseBaseType(S.trim());
  return T.Base != BaseType::Unresolved;
}

void splitList(llvm::StringRef S, std::vector<std::string> &Out) {
  llvm::SmallVector<llvm::StringRef, 4> Parts;
  S.split(Parts, ',', -1, false);
  for (llvm::StringRef P : Parts)
    Out.push_back(P.trim().str());
}

bool parseAttributes(llvm::StringRef S, BuiltinOverload &O) {
  llvm::SmallVector<llvm::StringRef, 4> Items;
  S.split(Items, ';', -1, false);
  for (llvm::StringRef Item : Items) {
    auto [Key, Value] = Item.trim().split(':');
    if (Key == "deriv") {
      std::vector<std::string> Idx;
      splitList(Value, Idx);
      for (const std::string &I : Idx) {
        unsigned N;
        if (llvm::StringRef(I).getAsInteger(10, N))
          return false;
        O.DerivArgs.push_back(N);
      }
    } else if (Key == "reads") {
      splitList(Value, O.ReadsGlobals);
    } else if (Key == "derivglobals") {
      splitList(Value, O.DerivGlobals);
    } else if (Key == "varying") {
      O.AlwaysVarying = true;
    } else if (Key == "renderer") {
      O.NeedsRenderer = true;
    } else if (Key == "channel") {
      O.TakesChannel = true;
    } else if (Key == "lighting") {
      O.LightingOnly = true;
    } else if (Key == "noop-ok") {
      O.NoopOk = true;
    } else if (Key == "varargs") {
      if (Value == "repeat")
        O.VarArgs = VarArgKind::Repeat;
      else if (Value == "any")
        O.VarArgs = VarArgKind::Any;
      else
        return false;
    } else {
      return false;
    }
  }
  return true;
}

// Cost of a result of type Ret where the context expects Expected.
int returnCost(const Type &Ret, const Type &Expected) {
  if (Ret.Base == Expected.Base)
    return 0;
  if (Ret.isSpatial() && Expected.isSpatial())
    return 1;
  if (Ret.isFloat() && (Expected.isTriple() || Expected.isMatrix()))
    return 2;
  return 3;
}

// Total argument cost of calling O with Args, or -1 when it is not viable. Sets
// BadArg to the first argument that does not convert when the arity fits.
int callCost(const BuiltinOverload &O, llvm::ArrayRef<Type> Args, int &BadArg) {
  BadArg = -1;
  size_t Fixed = O.Params.size();
  if (Args.size() < Fixed)
    return -1;
  if (Args.size() > Fixed && O.VarArgs == VarArgKind::None)
    return -1;
  int Total = 0;
  for (size_t I = 0; I < Fixed; ++I) {
    int C = argumentCost(Args[I], O.Params[I]);
    if (C < 0) {
      BadArg = static_cast<int>(I);
      return -1;
    }
    Total += C;
  }
  llvm::ArrayRef<Type> Rest = Args.drop_front(Fixed);
  switch (O.VarArgs) {
  case VarArgKind::None:
  case VarArgKind::Any:
    return Total;
  case VarArgKind::Repeat:
    for (size_t I = 0; I < Rest.size(); ++I) {
      int C = Fixed ? argumentCost(Rest[I], O.Params.back()) : 0;
      if (C < 0) {
        BadArg = static_cast<int>(Fixed + I);
        return -1;
      }
      Total += C;
    }
    return Total;
  case VarArgKind::NameValue:
    if (Rest.size() % 2 != 0)
      return -1;
    for (size_t I = 0; I < Rest.size(); I += 2) {
      if (!Rest[I].isString() && !Rest[I].isError()) {
        BadArg = static_cast<int>(Fixed + I);
        return -1;
      }
    }
    return Total;
  }
  return Total;
}

} // namespace

bool parseBuiltinSignature(llvm::StringRef Sig, BuiltinOverload &O) {
  size_t Open = Sig.find('(');
  if (Open == llvm::StringRef::npos || !Sig.ends_with(")"))
    return false;
  if (!parseSigType(Sig.take_front(Open), O.Return) || O.Return.IsOutput)
    return false;
  llvm::StringRef Inner = Sig.drop_front(Open + 1).drop_back();
  O.Params.clear();
  if (Inner.trim().empty())
    return true;
  llvm::SmallVector<llvm::StringRef, 8> Parts;
  Inner.split(Parts, ", ");
  for (size_t I = 0; I < Parts.size(); ++I) {
    if (Parts[I].trim() == "...") {
      if (I + 1 != Parts.size())
        return false;
      if (O.VarArgs == VarArgKind::None)
        O.VarArgs = VarArgKind::NameValue;
      return true;
    }
    Type T;
    if (!parseSigType(Parts[I], T) || T.Base == BaseType::Void)
      return false;
    O.Params.push_back(T);
  }
  // varargs:repeat / varargs:any without `...` are table bugs.
  return O.VarArgs == VarArgKind::None;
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
  unsigned Index = 0;
  for (const RawRow &Row : RawRows) {
    BuiltinOverload O;
    O.Index = Index++;
    O.Name = Row.Name;
    O.Signature = Row.Signature;
    O.Category = Row.Category;
    O.Attributes = Row.Attributes;
    // Attributes first: they say what the signature's `...` means.
    bool Ok =
        parseAttributes(Row.Attributes, O) && parseBuiltinSignature(Row.Signature, O);
    if (!Ok)
      Malformed.push_back(std::string(Row.Name) + " \"" + Row.Signature + "\" \"" +
                          Row.Attributes + "\"");
    Overloads.push_back(std::move(O));
  }
}

const BuiltinTable &BuiltinTable::get() {
  static const BuiltinTable Table;
  return Table;
}

std::vector<const BuiltinOverload *> BuiltinTable::lookup(llvm::StringRef Name) const {
  std::vector<const BuiltinOverload *> Result;
  for (const BuiltinOverload &O : Overloads)
    if (O.Name == Name)
      Result.push_back(&O);
  return Result;
}

const BuiltinOverload *BuiltinTable::byIndex(int Index) const {
  if (Index < 0 || static_cast<size_t>(Index) >= Overloads.size())
    return nullptr;
  return &Overloads[Index];
}

int argumentCost(const Type &Arg, const Type &Param) {
  if (Arg.isError())
    return 0;
  if (Param.isArray() || Arg.isArray()) {
    if (!Param.isArray() || !Arg.isArray() || Arg.Base != Param.Base)
      return -1;
    return (Param.isUnsizedArray() || Param.ArraySize == Arg.ArraySize) ? 0 : -1;
  }
  if (Arg.Base == Param.Base)
    return 0;
  if (Param.IsOutput)
    return -1;
  if (Arg.isSpatial() && Param.isSpatial())
    return 1;
  if (Arg.isFloat() && (Param.isTriple() || Param.isMatrix()))
    return 2;
  return -1;
}

BuiltinResolution resolveBuiltin(llvm::StringRef Name, llvm::ArrayRef<Type> Args,
                                 const Type *Expected) {
  BuiltinResolution R;
  R.Candidates = BuiltinTable::get().lookup(Name);
  if (R.Candidates.empty())
    return R;
  R.Status = BuiltinResolution::NoMatch;
  // Ranking key: (argument cost, return cost, table row); smaller is better.
  std::tuple<int, int, unsigned> BestKey{0, 0, 0};
  int ArityFits = 0, LastBadArg = -1;
  for (const BuiltinOverload *O : R.Candidates) {
    int BadArg;
    int Cost = callCost(*O, Args, BadArg);
    if (BadArg >= 0) {
      ++ArityFits;
      LastBadArg = BadArg;
    }
    if (Cost < 0)
      continue;
    int Ret = Expected && Expected->isResolved() && !Expected->isError()
                  ? returnCost(O->Return, *Expected)
                  : (O->Return.isFloat() ? 0 : 1);
    std::tuple<int, int, unsigned> Key{Cost, Ret, O->Index};
    if (!R.Best || Key < BestKey) {
      R.Best = O;
      BestKey = Key;
    }
  }
  if (R.Best)
    R.Status = BuiltinResolution::Resolved;
  else if (ArityFits == 1)
    R.BadArgument = LastBadArg;
  return R;
}

} // namespace slc
