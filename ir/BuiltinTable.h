//===- ir/BuiltinTable.h - ir/Builtins.def, parsed once -----------*- C++ -*-===//
//
// The one reader of ir/Builtins.def. Every row's signature string and attribute
// string are parsed here, once, into typed records (return and parameter types
// with their output / uniform / array qualifiers, the varargs kind, the
// attributes, the IR symbol and the point / range templates), and calls are
// resolved against them here: sema (frontend/Builtins.h, which converts these
// types into its own) and the derivative analysis (passes/DerivativeAnalysis.h,
// for IR that does not name a row) use the same rules.
//
// Resolution rules (RSL 3.2 practice; docs/language-coverage.md states them too):
//   - An argument converts to a parameter at a cost: 0 same base type; 1 one
//     spatial triple for another (point, vector and normal mix freely in RSL); 2
//     float promoted to a triple or a matrix. Colour and the spatial triples do not
//     convert into each other; output parameters take only their exact base type;
//     array parameters (`T[]`) take an array of T of any length.
//   - The trailing `...`: name/value pairs (an even number of further arguments,
//     each name a string), or `varargs:repeat` (more of the last fixed type), or
//     `varargs:any`.
//   - Among the viable overloads, the least total argument cost wins; ties are
//     broken by the expected type (return-type overloading: `color c = noise(P)`),
//     cost 0 exact, 1 spatial for spatial, 2 float promoted to it, 3 anything
//     else; with no expected type a float result is preferred (RSL's default,
//     `noise(P)` is float), then the first line in the table.
// Rows marked `internal` (calls the lowering and the passes emit) are in the
// table, with their symbols and templates, but resolution never sees them.
//
//===----------------------------------------------------------------------===//

#ifndef SLC_IR_BUILTINTABLE_H
#define SLC_IR_BUILTINTABLE_H

#include "ir/IR.h"

#include "llvm/ADT/ArrayRef.h"
#include "llvm/ADT/StringMap.h"
#include "llvm/ADT/StringRef.h"

#include <string>
#include <utility>
#include <vector>

namespace slc {
namespace ir {

/// Base types of signatures; Unresolved and Error only describe arguments being
/// resolved (in the order of frontend/Types.h's BaseType, which converts by value).
enum class BuiltinBase : uint8_t {
  Unresolved, Error, Void, Float, String, Color, Point, Vector, Normal, Matrix,
};

/// One type of a signature, or of an argument in resolution.
struct BuiltinType {
  /// ArraySize of `T[]`; NotArray of a scalar; a positive size only for arguments.
  static constexpr int UnsizedArray = -1, NotArray = 0;
  BuiltinBase Base = BuiltinBase::Unresolved;
  int ArraySize = NotArray;
  bool IsOutput = false;
  bool IsUniform = false;

  bool isArray() const { return ArraySize != NotArray; }
  bool is(BuiltinBase B) const { return Base == B && !isArray(); }
  bool isSpatial() const {
    return is(BuiltinBase::Point) || is(BuiltinBase::Vector) || is(BuiltinBase::Normal);
  }
  bool isTriple() const { return isSpatial() || is(BuiltinBase::Color); }
};

/// The argument type resolution sees for an IR value of type \p T.
BuiltinType builtinTypeOf(const Type &T);

/// What a trailing `...` in a signature stands for.
enum class BuiltinVarArgs : uint8_t {
  None,      ///< No trailing arguments.
  NameValue, ///< `"name", value` pairs.
  Repeat,    ///< More arguments of the last fixed parameter's type.
  Any,       ///< Any arguments (printf, format).
};

/// A parsed signature string.
struct BuiltinSignature {
  BuiltinType Return;
  /// Fixed parameters, qualifiers as written.
  std::vector<BuiltinType> Params;
  /// Set from the attributes before the signature is parsed (varargs:...).
  BuiltinVarArgs VarArgs = BuiltinVarArgs::None;
};

/// A parsed attribute string (Builtins.def's contract lists the keys).
struct BuiltinAttributes {
  std::vector<unsigned> DerivArgs;
  std::vector<std::string> ReadsGlobals;
  std::vector<std::string> DerivGlobals;
  bool AlwaysVarying = false;
  bool NeedsRenderer = false;
  bool TakesChannel = false;
  bool LightingOnly = false;
  bool NoopOk = false;
  /// Not an RSL function: emitted by the lowering or a pass, hidden from sema.
  bool Internal = false;
  /// The IR symbol when it is not the mangled name (`symbol:texture.f`).
  std::string Symbol;
};

/// One line of Builtins.def, parsed.
struct BuiltinRow : BuiltinSignature, BuiltinAttributes {
  /// Position of the line among the rows (0-based); the AST records it.
  unsigned Index = 0;
  llvm::StringRef Name, SignatureText, Category, AttributeText;
  /// The IR call's symbol: the `symbol` attribute, else mangleBuiltin().
  std::string IRSymbol;
  /// The point column: the C template of a call in point mode, "" for none.
  llvm::StringRef PointTemplate;
  /// The range column split up: the template of a varying result ("" for none),
  /// `#uI` variants (key suffix, template), the `#uniform` template of a uniform
  /// result that reads the range state ("" for none).
  std::string RangeTemplate;
  std::vector<std::pair<std::string, std::string>> RangeVariants;
  std::string RangeUniformTemplate;
  /// The range column is `-`: a call, but no range implementation yet.
  bool NoRangeImplementation = false;
};

/// The whole table, parsed on first use.
class BuiltinTable {
public:
  /// The process-wide table.
  static const BuiltinTable &get();

  /// Every row in table order (internal ones included).
  llvm::ArrayRef<BuiltinRow> all() const { return Rows; }
  /// The rows named \p Name that sema may see (not internal), in table order.
  std::vector<const BuiltinRow *> lookup(llvm::StringRef Name) const;
  /// The row on line \p Index, or null.
  const BuiltinRow *byIndex(int Index) const;
  /// The row whose IR symbol is \p Symbol ("noise.fp", "texture.c"), or null.
  const BuiltinRow *bySymbol(llvm::StringRef Symbol) const;
  /// Lines whose signature, attributes or templates could not be parsed (a bug in
  /// Builtins.def; the unit tests require this to be empty).
  llvm::ArrayRef<std::string> malformedRows() const { return Malformed; }

private:
  BuiltinTable();
  std::vector<BuiltinRow> Rows;
  llvm::StringMap<unsigned> BySymbol;
  std::vector<std::string> Malformed;
};

/// Parses signature string \p Text into \p S (Return, Params; VarArgs given by
/// the attributes, NameValue for a bare `...`). False on a malformed signature.
bool parseBuiltinSignature(llvm::StringRef Text, BuiltinSignature &S);

/// Parses attribute string \p Text into \p A and the varargs kind into \p S.
/// False on an unknown key or a malformed value.
bool parseBuiltinAttributes(llvm::StringRef Text, BuiltinAttributes &A,
                            BuiltinSignature &S);

/// The stable name of an overload in the IR: `NAME.SIG`, where SIG is one letter
/// for the return type followed by one per fixed parameter:
///   f float, c color, p point, v vector, n normal, m matrix, s string, x void;
///   an `output` parameter is prefixed with `o`, an array parameter `T[]` is the
///   upper-case letter; a trailing `...` appends `_`.
/// Examples: float noise(point) = `noise.fp`, color mix(color, color, float) =
/// `mix.cccf`, spline(string, float, color[]) = `spline.csfC`.
std::string mangleBuiltin(llvm::StringRef Name, const BuiltinSignature &S);

/// Cost of passing an argument of type \p Arg for parameter \p Param (see the file
/// comment), or -1 when it does not convert.
int builtinArgumentCost(const BuiltinType &Arg, const BuiltinType &Param);

/// The outcome of overload resolution, over rows (BuiltinMatch) or over another
/// view of them (the frontend's BuiltinResolution).
template <typename RowT> struct BuiltinMatchOf {
  enum StatusKind { Resolved, NotABuiltin, NoMatch } Status = NotABuiltin;
  /// The chosen row when Resolved.
  const RowT *Best = nullptr;
  /// Every row of the name, for the "candidate" notes.
  std::vector<const RowT *> Candidates;
  /// When NoMatch and exactly one candidate has the right arity: the index of the
  /// first argument that does not convert (for a precise note), else -1.
  int BadArgument = -1;
};
using BuiltinMatch = BuiltinMatchOf<BuiltinRow>;

/// Resolves a call of \p Name with arguments \p Args; \p Expected is the result
/// type the context wants (null when it does not say).
BuiltinMatch resolveBuiltin(llvm::StringRef Name, llvm::ArrayRef<BuiltinType> Args,
                            const BuiltinType *Expected);

} // namespace ir
} // namespace slc

#endif // SLC_IR_BUILTINTABLE_H
