//===- frontend/Globals.cpp - the shading globals table ---------------------===//
//
// Expands ir/Globals.def into GlobalVar records. ShaderKind's enumerator order
// (Surface, Displacement, Light, Volume, Imager) differs from the table's column
// order (Surface, Light, Displacement, Volume, Imager); the expansion maps columns
// to kinds by name so the two orders can never be confused.
//
//===----------------------------------------------------------------------===//

#include "frontend/Globals.h"

namespace slc {

namespace {

constexpr GlobalAccess NA = GlobalAccess::None;
constexpr GlobalAccess R = GlobalAccess::Read;
constexpr GlobalAccess RW = GlobalAccess::ReadWrite;
constexpr GlobalAccess RI = GlobalAccess::ReadInLighting;

Type parseGlobalType(llvm::StringRef S) {
  auto [DetailWord, BaseWord] = S.split(' ');
  Detail D = DetailWord == "uniform" ? Detail::Uniform : Detail::Varying;
  BaseType B = BaseType::Float;
  if (BaseWord == "color")
    B = BaseType::Color;
  else if (BaseWord == "point")
    B = BaseType::Point;
  else if (BaseWord == "vector")
    B = BaseType::Vector;
  else if (BaseWord == "normal")
    B = BaseType::Normal;
  return Type(B, D);
}

GlobalVar makeGlobal(unsigned Index, const char *Name, const char *Ty, GlobalAccess Surf,
                     GlobalAccess Light, GlobalAccess Displ, GlobalAccess Vol,
                     GlobalAccess Img) {
  GlobalVar G{Index, Name, parseGlobalType(Ty), {}};
  G.Access[static_cast<int>(ShaderKind::Surface)] = Surf;
  G.Access[static_cast<int>(ShaderKind::Light)] = Light;
  G.Access[static_cast<int>(ShaderKind::Displacement)] = Displ;
  G.Access[static_cast<int>(ShaderKind::Volume)] = Vol;
  G.Access[static_cast<int>(ShaderKind::Imager)] = Img;
  return G;
}

std::vector<GlobalVar> buildGlobals() {
  std::vector<GlobalVar> Table;
#define SLC_GLOBAL(Name, Kind, Varying, Writable, AbiId, Dbl, Ty, Surf, Light, Displ, Vol,   \
                   Img)                                                                \
  Table.push_back(makeGlobal(Table.size(), #Name, Ty, Surf, Light, Displ, Vol, Img));
#include "ir/Globals.def"
  return Table;
}

const std::vector<GlobalVar> &table() {
  static const std::vector<GlobalVar> Table = buildGlobals();
  return Table;
}

} // namespace

bool GlobalVar::existsInAnyKind() const {
  for (GlobalAccess A : Access)
    if (A != GlobalAccess::None)
      return true;
  return false;
}

bool GlobalVar::writableInAnyKind() const {
  for (GlobalAccess A : Access)
    if (A == GlobalAccess::ReadWrite)
      return true;
  return false;
}

llvm::ArrayRef<GlobalVar> allGlobals() { return table(); }

const GlobalVar *findGlobal(llvm::StringRef Name) {
  for (const GlobalVar &G : table())
    if (G.Name == Name)
      return &G;
  return nullptr;
}

const GlobalVar *globalByIndex(int Index) {
  if (Index < 0 || static_cast<size_t>(Index) >= table().size())
    return nullptr;
  return &table()[Index];
}

int piGlobalIndex() { return static_cast<int>(table().size()); }

} // namespace slc
