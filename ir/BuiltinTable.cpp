//===- ir/BuiltinTable.cpp - parsing Builtins.def, overload resolution -----===//
//
// Builds the typed rows from the X-macro lines of Builtins.def and implements the
// resolution rules stated in BuiltinTable.h. A row that does not parse is recorded
// (and reported by the unit tests) rather than aborting, so one typo in the table
// cannot crash the compiler.
//
//===----------------------------------------------------------------------===//

#include "ir/BuiltinTable.h"

#include "llvm/ADT/SmallVector.h"
#include "llvm/ADT/StringSwitch.h"

#include <tuple>

namespace slc {
namespace ir {

namespace {

struct RawRow {
  const char *Name, *Signature, *Category, *Attributes, *Point, *Range;
};

const RawRow RawRows[] = {
#define SL_BUILTIN(Name, Sig, Cat, Attr, Point, Range)                                  \
  {#Name, Sig, #Cat, Attr, Point, Range},
#include "ir/Builtins.def"
};

BuiltinBase parseBase(llvm::StringRef S) {
  return llvm::StringSwitch<BuiltinBase>(S)
      .Case("float", BuiltinBase::Float)
      .Case("color", BuiltinBase::Color)
      .Case("point", BuiltinBase::Point)
      .Case("vector", BuiltinBase::Vector)
      .Case("normal", BuiltinBase::Normal)
      .Case("matrix", BuiltinBase::Matrix)
      .Case("string", BuiltinBase::String)
      .Case("void", BuiltinBase::Void)
      .Default(BuiltinBase::Unresolved);
}

// One type of a signature: [output ][uniform ]base[[]].
bool parseSigType(llvm::StringRef S, BuiltinType &T) {
  S = S.trim();
  T = BuiltinType();
  T.IsOutput = S.consume_front("output ");
  T.IsUniform = S.consume_front("uniform ");
  if (S.consume_back("[]"))
    T.ArraySize = BuiltinType::UnsizedArray;
  T.Base = parseBase(S.trim());
  return T.Base != BuiltinBase::Unresolved;
}

void splitList(llvm::StringRef S, std::vector<std::string> &Out) {
  llvm::SmallVector<llvm::StringRef, 4> Parts;
  S.split(Parts, ',', -1, false);
  for (llvm::StringRef P : Parts)
    Out.push_back(P.trim().str());
}

bool parseDerivArgs(llvm::StringRef Value, std::vector<unsigned> &Out) {
  std::vector<std::string> Idx;
  splitList(Value, Idx);
  for (const std::string &I : Idx) {
    unsigned N;
    if (llvm::StringRef(I).getAsInteger(10, N))
      return false;
    Out.push_back(N);
  }
  return true;
}

bool parseFlag(llvm::StringRef Key, BuiltinAttributes &A) {
  bool *Flag = llvm::StringSwitch<bool *>(Key)
                   .Case("varying", &A.AlwaysVarying)
                   .Case("renderer", &A.NeedsRenderer)
                   .Case("channel", &A.TakesChannel)
                   .Case("lighting", &A.LightingOnly)
                   .Case("noop-ok", &A.NoopOk)
                   .Case("internal", &A.Internal)
                   .Default(nullptr);
  if (Flag)
    *Flag = true;
  return Flag != nullptr;
}

// The range column: "-", or [TEMPLATE] followed by " #KEY=TEMPLATE" entries (a
// template itself may hold "$#k", never " #").
bool parseRangeColumn(llvm::StringRef Text, BuiltinRow &R) {
  if (Text == "-") {
    R.NoRangeImplementation = true;
    return true;
  }
  size_t At = Text.starts_with("#") ? 0 : Text.find(" #");
  R.RangeTemplate = Text.take_front(At).trim().str();
  for (llvm::StringRef Rest = Text.drop_front(R.RangeTemplate.size()).ltrim();
       !Rest.empty(); Rest = Rest.ltrim()) {
    llvm::StringRef Entry = Rest.take_front(Rest.find(" #"));
    Rest = Rest.drop_front(Entry.size());
    auto [Key, Template] = Entry.drop_front().split('=');
    if (!Entry.starts_with("#") || Template.empty())
      return false;
    if (Key == "uniform")
      R.RangeUniformTemplate = Template.str();
    else if (Key.starts_with("u"))
      R.RangeVariants.push_back({"#" + Key.str(), Template.str()});
    else
      return false;
  }
  return true;
}

char typeLetter(const BuiltinType &T) {
  switch (T.Base) {
  case BuiltinBase::Float: return 'f';
  case BuiltinBase::Color: return 'c';
  case BuiltinBase::Point: return 'p';
  case BuiltinBase::Vector: return 'v';
  case BuiltinBase::Normal: return 'n';
  case BuiltinBase::Matrix: return 'm';
  case BuiltinBase::String: return 's';
  default: return 'x';
  }
}

// Cost of a result of type Ret where the context expects Expected.
int returnCost(const BuiltinType &Ret, const BuiltinType &Expected) {
  if (Ret.Base == Expected.Base)
    return 0;
  if (Ret.isSpatial() && Expected.isSpatial())
    return 1;
  if (Ret.is(BuiltinBase::Float) &&
      (Expected.isTriple() || Expected.is(BuiltinBase::Matrix)))
    return 2;
  return 3;
}

// Cost of the arguments past the fixed ones, or -1; BadArg as in callCost.
int restCost(const BuiltinRow &R, llvm::ArrayRef<BuiltinType> Rest, size_t Fixed,
             int &BadArg) {
  int Total = 0;
  switch (R.VarArgs) {
  case BuiltinVarArgs::None:
  case BuiltinVarArgs::Any:
    return 0;
  case BuiltinVarArgs::Repeat:
    for (size_t I = 0; I < Rest.size(); ++I) {
      int C = Fixed ? builtinArgumentCost(Rest[I], R.Params.back()) : 0;
      if (C < 0) {
        BadArg = static_cast<int>(Fixed + I);
        return -1;
      }
      Total += C;
    }
    return Total;
  case BuiltinVarArgs::NameValue:
    if (Rest.size() % 2 != 0)
      return -1;
    for (size_t I = 0; I < Rest.size(); I += 2) {
      if (!Rest[I].is(BuiltinBase::String) && Rest[I].Base != BuiltinBase::Error) {
        BadArg = static_cast<int>(Fixed + I);
        return -1;
      }
    }
    return 0;
  }
  return 0;
}

// Total argument cost of calling R with Args, or -1 when it is not viable. Sets
// BadArg to the first argument that does not convert when the arity fits.
int callCost(const BuiltinRow &R, llvm::ArrayRef<BuiltinType> Args, int &BadArg) {
  BadArg = -1;
  size_t Fixed = R.Params.size();
  if (Args.size() < Fixed)
    return -1;
  if (Args.size() > Fixed && R.VarArgs == BuiltinVarArgs::None)
    return -1;
  int Total = 0;
  for (size_t I = 0; I < Fixed; ++I) {
    int C = builtinArgumentCost(Args[I], R.Params[I]);
    if (C < 0) {
      BadArg = static_cast<int>(I);
      return -1;
    }
    Total += C;
  }
  int Rest = restCost(R, Args.drop_front(Fixed), Fixed, BadArg);
  return Rest < 0 ? -1 : Total + Rest;
}

} // namespace

BuiltinType builtinTypeOf(const Type &T) {
  BuiltinType B;
  switch (T.Kind) {
  case TypeKind::Void: B.Base = BuiltinBase::Void; break;
  case TypeKind::Bool: B.Base = BuiltinBase::Unresolved; break;
  case TypeKind::Float: B.Base = BuiltinBase::Float; break;
  case TypeKind::Color: B.Base = BuiltinBase::Color; break;
  case TypeKind::Point: B.Base = BuiltinBase::Point; break;
  case TypeKind::Vector: B.Base = BuiltinBase::Vector; break;
  case TypeKind::Normal: B.Base = BuiltinBase::Normal; break;
  case TypeKind::Matrix: B.Base = BuiltinBase::Matrix; break;
  case TypeKind::String: B.Base = BuiltinBase::String; break;
  }
  B.ArraySize = static_cast<int>(T.ArrayLen);
  B.IsUniform = !T.isVarying();
  return B;
}

bool parseBuiltinAttributes(llvm::StringRef Text, BuiltinAttributes &A,
                            BuiltinSignature &S) {
  llvm::SmallVector<llvm::StringRef, 4> Items;
  Text.split(Items, ';', -1, false);
  for (llvm::StringRef Item : Items) {
    auto [Key, Value] = Item.trim().split(':');
    if (Key == "deriv") {
      if (!parseDerivArgs(Value, A.DerivArgs))
        return false;
    } else if (Key == "reads") {
      splitList(Value, A.ReadsGlobals);
    } else if (Key == "derivglobals") {
      splitList(Value, A.DerivGlobals);
    } else if (Key == "symbol") {
      A.Symbol = Value.str();
    } else if (Key == "varargs") {
      S.VarArgs = llvm::StringSwitch<BuiltinVarArgs>(Value)
                      .Case("repeat", BuiltinVarArgs::Repeat)
                      .Case("any", BuiltinVarArgs::Any)
                      .Default(BuiltinVarArgs::None);
      if (S.VarArgs == BuiltinVarArgs::None)
        return false;
    } else if (!parseFlag(Key, A)) {
      return false;
    }
  }
  return true;
}

bool parseBuiltinSignature(llvm::StringRef Text, BuiltinSignature &S) {
  size_t Open = Text.find('(');
  if (Open == llvm::StringRef::npos || !Text.ends_with(")"))
    return false;
  if (!parseSigType(Text.take_front(Open), S.Return) || S.Return.IsOutput)
    return false;
  llvm::StringRef Inner = Text.drop_front(Open + 1).drop_back();
  S.Params.clear();
  if (Inner.trim().empty())
    return true;
  llvm::SmallVector<llvm::StringRef, 8> Parts;
  Inner.split(Parts, ", ");
  for (size_t I = 0; I < Parts.size(); ++I) {
    if (Parts[I].trim() == "...") {
      if (I + 1 != Parts.size())
        return false;
      if (S.VarArgs == BuiltinVarArgs::None)
        S.VarArgs = BuiltinVarArgs::NameValue;
      return true;
    }
    BuiltinType T;
    if (!parseSigType(Parts[I], T) || T.Base == BuiltinBase::Void)
      return false;
    S.Params.push_back(T);
  }
  // varargs:repeat / varargs:any without `...` are table bugs.
  return S.VarArgs == BuiltinVarArgs::None;
}

std::string mangleBuiltin(llvm::StringRef Name, const BuiltinSignature &S) {
  std::string M = Name.str() + ".";
  M += typeLetter(S.Return);
  for (const BuiltinType &P : S.Params) {
    if (P.IsOutput)
      M += 'o';
    char C = typeLetter(P);
    M += P.isArray() ? char(C - 'a' + 'A') : C;
  }
  if (S.VarArgs != BuiltinVarArgs::None)
    M += '_';
  return M;
}

BuiltinTable::BuiltinTable() {
  for (const RawRow &Raw : RawRows) {
    BuiltinRow R;
    R.Index = static_cast<unsigned>(Rows.size());
    R.Name = Raw.Name;
    R.SignatureText = Raw.Signature;
    R.Category = Raw.Category;
    R.AttributeText = Raw.Attributes;
    R.PointTemplate = Raw.Point;
    // Attributes first: they say what the signature's `...` means.
    bool Ok = parseBuiltinAttributes(Raw.Attributes, R, R) &&
              parseBuiltinSignature(Raw.Signature, R) && parseRangeColumn(Raw.Range, R);
    R.IRSymbol = R.Symbol.empty() ? mangleBuiltin(R.Name, R) : R.Symbol;
    if (!Ok || !BySymbol.try_emplace(R.IRSymbol, R.Index).second)
      Malformed.push_back(std::string(Raw.Name) + " \"" + Raw.Signature + "\" \"" +
                          Raw.Attributes + "\"");
    Rows.push_back(std::move(R));
  }
}

const BuiltinTable &BuiltinTable::get() {
  static const BuiltinTable Table;
  return Table;
}

std::vector<const BuiltinRow *> BuiltinTable::lookup(llvm::StringRef Name) const {
  std::vector<const BuiltinRow *> Result;
  for (const BuiltinRow &R : Rows)
    if (R.Name == Name && !R.Internal)
      Result.push_back(&R);
  return Result;
}

const BuiltinRow *BuiltinTable::byIndex(int Index) const {
  if (Index < 0 || static_cast<size_t>(Index) >= Rows.size())
    return nullptr;
  return &Rows[Index];
}

const BuiltinRow *BuiltinTable::bySymbol(llvm::StringRef Symbol) const {
  auto It = BySymbol.find(Symbol);
  return It == BySymbol.end() ? nullptr : &Rows[It->second];
}

int builtinArgumentCost(const BuiltinType &Arg, const BuiltinType &Param) {
  if (Arg.Base == BuiltinBase::Error)
    return 0;
  if (Param.isArray() || Arg.isArray()) {
    if (!Param.isArray() || !Arg.isArray() || Arg.Base != Param.Base)
      return -1;
    bool Fits = Param.ArraySize == BuiltinType::UnsizedArray ||
                Param.ArraySize == Arg.ArraySize;
    return Fits ? 0 : -1;
  }
  if (Arg.Base == Param.Base)
    return 0;
  if (Param.IsOutput)
    return -1;
  if (Arg.isSpatial() && Param.isSpatial())
    return 1;
  if (Arg.is(BuiltinBase::Float) && (Param.isTriple() || Param.is(BuiltinBase::Matrix)))
    return 2;
  return -1;
}

BuiltinMatch resolveBuiltin(llvm::StringRef Name, llvm::ArrayRef<BuiltinType> Args,
                            const BuiltinType *Expected) {
  BuiltinMatch M;
  M.Candidates = BuiltinTable::get().lookup(Name);
  if (M.Candidates.empty())
    return M;
  M.Status = BuiltinMatch::NoMatch;
  // Ranking key: (argument cost, return cost, table row); smaller is better.
  std::tuple<int, int, unsigned> BestKey{0, 0, 0};
  int ArityFits = 0, LastBadArg = -1;
  for (const BuiltinRow *R : M.Candidates) {
    int BadArg;
    int Cost = callCost(*R, Args, BadArg);
    if (BadArg >= 0) {
      ++ArityFits;
      LastBadArg = BadArg;
    }
    if (Cost < 0)
      continue;
    int Ret = Expected ? returnCost(R->Return, *Expected)
                       : (R->Return.is(BuiltinBase::Float) ? 0 : 1);
    std::tuple<int, int, unsigned> Key{Cost, Ret, R->Index};
    if (!M.Best || Key < BestKey) {
      M.Best = R;
      BestKey = Key;
    }
  }
  if (M.Best)
    M.Status = BuiltinMatch::Resolved;
  else if (ArityFits == 1)
    M.BadArgument = LastBadArg;
  return M;
}

} // namespace ir
} // namespace slc
