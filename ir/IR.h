//===- IR.h - The slc intermediate representation ---------------*- C++ -*-===//
//
// SEMANTICS (read this first; everything below implements it)
//
// The slc IR is a small typed SSA IR with *structured* control flow. A Module holds
// Funcs; a Func has parameters, result types and one body Region; a Region is a
// single straight-line list of Ops ending in exactly one terminator. There are no
// basic blocks and no branches: control flow is expressed by ops that own regions
// (`if`, `loop`, `illuminance`, `illuminate`, `solar`) and pass values out of them
// with `yield`, in the spirit of MLIR's `scf` dialect.
//
// Values. Every Value is defined exactly once: as a function parameter, as a result
// of an op, or as an iteration argument of a region op (`loop`, `illuminance`, ...).
// A value is visible in the rest of the region that defines it, including inside
// nested regions, and nowhere else (region scoping is dominance). Iteration
// arguments are visible only inside their op's regions. Values are immutable;
// aggregates (triples, matrices, arrays) have value semantics: `insert` makes a new
// aggregate, there is no memory and no alloca.
//
// Types. float, color, point, vector, normal (the four "triple" kinds, three floats),
// matrix (4x4 floats), string, bool (only produced by cmp.* and bool.*, consumed by
// `if`, `select` and `condition`), and fixed-size arrays `T[N]` of the first seven.
// `void` appears only as "no result". Every value also carries a *detail* bit:
// `uniform` (the same at every shading point of the area being evaluated) or
// `varying` (may differ between points). A value is varying iff it depends on a
// varying global (P, u, v, ... see Globals.def), a varying parameter, a call marked
// `varying` (e.g. random()), or, through a region op, on a varying condition. The
// verifier only checks consistency (a uniform value never depends on a varying one);
// passes/Uniformity computes the least consistent assignment.
//
// Op families (the full list with properties is Ops.def; its Family column names them
// and the queries below derive from it):
//  - `constant` literal; `global NAME` reads a shading global; `store.global NAME, v`
//    and `store.output %param, v` write a global or a shader's output parameter
//    (the last store in program order wins).
//  - arithmetic add sub mul div mod neg dot cross, componentwise on triples; a float
//    operand mixed with a triple is promoted (as RSL does). `mul` of matrices is the
//    matrix product.
//  - aggregates: `extract %agg, %i [, %j]`, `insert %agg, %i [, %j], %v`, `triple`,
//    `matrix` (1 or 16 floats), `array`; `cast` converts between triple kinds, float
//    to triple (all three components) and float to matrix (diagonal);
//    `transform %from [, %to], %x` maps a point/vector/normal between named spaces
//    (or by a matrix operand) with point/vector/normal rules by the operand's kind;
//    `ctransform` does the same for colour spaces ("hsv", ...).
//  - `cmp.lt .. cmp.ne` produce bool; `bool.and/or/not` combine them.
//  - `weight.lt %x, %y` is the weight of the condition x < y: a float in [0, 1] equal
//    to step(y - x) at a point (1 when true, 0 when false). Over an area it is a
//    range inside [0, 1]: [1,1] means definitely true, [0,0] definitely false,
//    anything else undecided. Range arithmetic evaluates it as the range of the
//    *difference* y - x, so `x < x + 1` is decided exactly in AA.
//    `weight.and a, b` = a*b, `weight.or a, b` = a + b - a*b, `weight.not a` = 1 - a.
//  - `blend %w, %a, %b` = w*a + (1-w)*b: the merge of the two paths of an if-converted
//    conditional. At a point (w in {0,1}) it is exactly the selected value; over an
//    area a range implementation may evaluate only a (w >= 1) or only b (w <= 0).
//    `select %c, %a, %b` picks by a bool, for uniform conditions.
//  - `call @name(args) : T` calls a builtin by name (resolved later through the
//    builtin table). A plain `call` is a pure function of its arguments (CSE may
//    merge, DCE may delete it). `call varying @name` marks a builtin that is not:
//    its result varies even with uniform arguments, or it has an effect (random(),
//    printf()); it is never merged or deleted.
//    `call.func @f(args)` calls a user Func of the module; its results are the
//    function's results followed by the final values of its output parameters.
//  - `if %c : T... { then } else { else }`: runs one region; each ends in
//    `yield` of values matching the if's results.
//  - `loop iter(%x = %init, ...) : T... { cond } do { body }`: the iteration
//    arguments start as the inits; the cond region ends in `condition %b`; while %b
//    is true the body runs and its `yield` gives the next iteration arguments; when
//    %b is false the loop's results are the current iteration arguments. `for`,
//    `while`, `break` and `continue` lower into it (docs/ir.md).
//  - `illuminance(args) iter(...) { body }` runs the body once per light that
//    reaches the point (inside, `global L`, `Cl`, `Ol` are that light's values),
//    threading the iteration arguments; `illuminate` / `solar` (light shaders) run
//    their body if the point is lit; results are the final iteration arguments.
//  - range/derivative support: `stream.u %x` / `stream.v %x` is parameter or global
//    %x at the shifted point (u+du, v) / (u, v+dv) (derivative expansion);
//    `unbounded %x` has %x's type and the whole real line as its range (a loop that
//    hit its iteration cap); `loopcap.hit` records that event for the statistics.
//  - terminators: `yield`, `condition`, `return` (the func body's terminator).
//
// Every op carries a source Loc (file, line, column of the RSL construct it came
// from), printed as an optional `loc("file.sl":3:7)` suffix.
//
//===----------------------------------------------------------------------===//

#ifndef SLC_IR_IR_H
#define SLC_IR_IR_H

#include "ir/ArithConfig.h"

#include "llvm/ADT/DenseMap.h"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace slc {
namespace ir {

/// The operation codes, one per row of Ops.def.
enum class OpCode : uint8_t {
#define SLC_OP(Enum, ...) Enum,
#include "ir/Ops.def"
};

/// The group of ops that passes treat alike (Ops.def column Family).
enum class OpFamily : uint8_t {
  Leaf, Store, Arith, Vector, Aggregate, Transform, Compare, Bool, WeightCompare,
  WeightBool, Merge, Call, Branch, Loop, Light, Host, LoopCap, Terminator
};
/// The relation a comparison tests, operand 0 to operand 1 (Ops.def column Rel).
enum class Relation : uint8_t { None, Lt, Le, Gt, Ge, Eq, Ne };
/// How range arithmetic treats an op (Ops.def column Affine).
enum class AffineClass : uint8_t { A, N, X };
/// Derivative rule of an op (Ops.def column Deriv).
enum class DerivRule : uint8_t { None, Linear, Product, Quotient, Chain, Special };

/// Static properties of an opcode, read from Ops.def.
struct OpInfo {
  const char *Mnemonic;
  OpFamily Family;
  int MinOperands, MaxOperands; ///< MaxOperands -1: unbounded.
  int NumResults;               ///< -1: variadic.
  bool Pure, Effects, Commutative, Foldable;
  AffineClass Affine;
  DerivRule Deriv;
  unsigned NumRegions;
  bool Terminator; ///< Family Terminator: the op ends its region.
  Relation Rel;
  int WeightForm; ///< The Weight column as an OpCode value; -1: none.
};

/// Properties of \p Code.
const OpInfo &opInfo(OpCode Code);
/// The mnemonic of \p Code, e.g. "weight.lt".
const char *opName(OpCode Code);
/// Looks a mnemonic up; returns false if there is no such op.
bool lookupOpCode(const std::string &Mnemonic, OpCode &Code);

/// The family of \p Code, e.g. OpFamily::Compare for cmp.lt.
inline OpFamily opFamily(OpCode Code) { return opInfo(Code).Family; }
/// True for add, sub, mul, div, mod: the componentwise binary arithmetic.
bool isBinaryArith(OpCode Code);
/// True for the ops whose values are weights in [0, 1]: weight.lt .. weight.ne and
/// weight.and/or/not (families WeightCompare and WeightBool; blend is a merge).
bool isWeightOp(OpCode Code);
/// True for the region ops that thread iteration arguments through their regions
/// and may run them more than once: loop and the light ops.
bool isIterating(OpCode Code);
/// The weight form of a boolean op (cmp.lt -> weight.lt, bool.and -> weight.and,
/// select -> blend); nothing for every other op.
std::optional<OpCode> weightFormOf(OpCode Code);
/// True for the relations Eq and Ne (which compare every component, or strings).
inline bool isEquality(Relation R) { return R == Relation::Eq || R == Relation::Ne; }
/// Whether \p X R \p Y holds (R one of Lt .. Ne).
bool relationHolds(Relation R, double X, double Y);

/// Base kinds of types.
enum class TypeKind : uint8_t {
  Void, Bool, Float, Color, Point, Vector, Normal, Matrix, String
};

/// uniform or varying.
enum class Detail : uint8_t { Uniform, Varying };

inline Detail join(Detail A, Detail B) {
  return (A == Detail::Varying || B == Detail::Varying) ? Detail::Varying
                                                        : Detail::Uniform;
}

/// A value's type: base kind, optional array length, detail bit. A small value type.
struct Type {
  TypeKind Kind = TypeKind::Void;
  unsigned ArrayLen = 0; ///< 0: not an array.
  Detail Det = Detail::Uniform;

  Type() = default;
  Type(TypeKind K, Detail D = Detail::Uniform, unsigned Len = 0)
      : Kind(K), ArrayLen(Len), Det(D) {}
  static Type uniform(TypeKind K, unsigned Len = 0) { return {K, Detail::Uniform, Len}; }
  static Type varying(TypeKind K, unsigned Len = 0) { return {K, Detail::Varying, Len}; }

  bool isArray() const { return ArrayLen != 0; }
  bool isTriple() const {
    return !isArray() && (Kind == TypeKind::Color || Kind == TypeKind::Point ||
                          Kind == TypeKind::Vector || Kind == TypeKind::Normal);
  }
  bool isFloat() const { return !isArray() && Kind == TypeKind::Float; }
  bool isBool() const { return !isArray() && Kind == TypeKind::Bool; }
  bool isMatrix() const { return !isArray() && Kind == TypeKind::Matrix; }
  bool isString() const { return !isArray() && Kind == TypeKind::String; }
  bool isVarying() const { return Det == Detail::Varying; }
  /// Same kind and array length, detail ignored.
  bool sameShape(const Type &O) const { return Kind == O.Kind && ArrayLen == O.ArrayLen; }
  /// The element type of an array (same detail).
  Type element() const { return {Kind, Det, 0}; }
  Type withDetail(Detail D) const { return {Kind, D, ArrayLen}; }
  bool operator==(const Type &O) const { return sameShape(O) && Det == O.Det; }
  bool operator!=(const Type &O) const { return !(*this == O); }
  /// Number of floats in one element (1, 3, 16; 0 for string/bool/void).
  unsigned scalarCount() const;
  /// "varying color[3]".
  std::string str() const;
  /// "color[3]" (no detail).
  std::string shapeStr() const;
};

/// Name of a kind as written in the text ("float", "normal", ...).
const char *kindName(TypeKind K);
bool lookupKind(const std::string &Name, TypeKind &K);

/// A source location in the RSL program; independent of any frontend.
struct Loc {
  std::string File;
  unsigned Line = 0, Col = 0;
  bool isValid() const { return Line != 0; }
};

/// A literal: the payload of `constant` and of parameter defaults. Numbers hold the
/// floats in order (1 for float, 3 for triples, 16 for matrix, element after element
/// for arrays); Str the string.
struct Literal {
  std::vector<double> Numbers;
  std::string Str;
  bool operator==(const Literal &O) const {
    return Str == O.Str && Numbers.size() == O.Numbers.size() &&
           std::equal(Numbers.begin(), Numbers.end(), O.Numbers.begin(),
                      [](double A, double B) { return A == B || (A != A && B != B); });
  }
};

class Op;
class Region;
class Func;

/// An SSA value: a parameter, an op result or an iteration argument.
class Value {
public:
  enum class Kind : uint8_t { Param, Result, IterArg };

  Value(Kind K, Type T, unsigned Index) : ValKind(K), Ty(T), Index(Index) {}

  Kind kind() const { return ValKind; }
  const Type &type() const { return Ty; }
  void setType(const Type &T) { Ty = T; }
  Detail detail() const { return Ty.Det; }
  void setDetail(Detail D) { Ty.Det = D; }
  bool isVarying() const { return Ty.isVarying(); }
  /// Position among the defining op's results / iteration args / the func's params.
  unsigned index() const { return Index; }
  /// The op that defines this result or iteration argument (null for params).
  Op *owner() const { return OwnerOp; }
  /// The func of a parameter (null otherwise).
  Func *paramOwner() const { return OwnerFunc; }

  /// Optional name hint kept for readable output ("P", "Ks"); not semantic.
  const std::string &name() const { return Name; }
  void setName(std::string N) { Name = std::move(N); }

private:
  friend class Op;
  friend class Func;
  Kind ValKind;
  Type Ty;
  unsigned Index;
  Op *OwnerOp = nullptr;
  Func *OwnerFunc = nullptr;
  std::string Name;
};

/// A single-block region: a list of ops ending with a terminator.
class Region {
public:
  using OpList = std::list<std::unique_ptr<Op>>;
  using iterator = OpList::iterator;

  explicit Region(Op *Parent, Func *ParentFunc) : ParentOp(Parent), ParentFn(ParentFunc) {}
  OpList &ops() { return Ops; }
  const OpList &ops() const { return Ops; }
  bool empty() const { return Ops.empty(); }
  /// The terminator, or null if the region does not end in one.
  Op *terminator() const;
  /// The op owning this region (null for a function body).
  Op *parentOp() const { return ParentOp; }
  /// The function this region belongs to.
  Func *parentFunc() const { return ParentFn; }

  /// Inserts \p O before \p Pos and takes ownership.
  Op *insert(iterator Pos, std::unique_ptr<Op> O);
  /// Unlinks \p O from this region and returns ownership.
  std::unique_ptr<Op> remove(Op *O);
  /// Iterator pointing at \p O (which must be in this region).
  iterator find(const Op *O);

private:
  friend class Op;
  Op *ParentOp;
  Func *ParentFn;
  OpList Ops;
};

/// An operation: opcode, operands, results, regions, iteration arguments and a
/// literal/symbol payload (for constant, global, call, store.global).
class Op {
public:
  Op(OpCode Code, Loc L = {}) : Code(Code), Location(std::move(L)) {}
  Op(const Op &) = delete;
  Op &operator=(const Op &) = delete;

  OpCode code() const { return Code; }
  const OpInfo &info() const { return opInfo(Code); }
  const char *name() const { return opName(Code); }
  const Loc &loc() const { return Location; }
  void setLoc(Loc L) { Location = std::move(L); }

  // Operands.
  unsigned numOperands() const { return Operands.size(); }
  Value *operand(unsigned I) const { return Operands[I]; }
  const std::vector<Value *> &operands() const { return Operands; }
  void setOperand(unsigned I, Value *V) { Operands[I] = V; }
  void addOperand(Value *V) { Operands.push_back(V); }
  void setOperands(std::vector<Value *> Ops) { Operands = std::move(Ops); }
  /// For `loop`/`illuminance`/`illuminate`/`solar`: the operands that are not inits
  /// of iteration arguments (the inits are the last numIterArgs() operands).
  unsigned numFixedOperands() const { return Operands.size() - IterArgs.size(); }

  // Results.
  unsigned numResults() const { return Results.size(); }
  Value *result(unsigned I = 0) const { return Results[I].get(); }
  Value *addResult(Type T);
  /// Deletes result \p I; later results shift down. The result must be unused.
  void eraseResult(unsigned I);

  // Iteration arguments (loop and light ops): visible inside the op's regions.
  unsigned numIterArgs() const { return IterArgs.size(); }
  Value *iterArg(unsigned I) const { return IterArgs[I].get(); }
  Value *addIterArg(Type T);
  void eraseIterArg(unsigned I);

  // Regions.
  unsigned numRegions() const { return Regions.size(); }
  Region &region(unsigned I) const { return *Regions[I]; }
  /// Creates the regions the opcode owns; called once the op knows its parent func.
  void createRegions(Func *F);

  /// The region containing this op (null while detached).
  Region *parent() const { return ParentRegion; }

  // Payload.
  const Literal &literal() const { return Lit; }
  void setLiteral(Literal L) { Lit = std::move(L); }
  /// Symbol: global name, callee name.
  const std::string &symbol() const { return Lit.Str; }
  void setSymbol(std::string S) { Lit.Str = std::move(S); }
  /// For `call`: result varies even with uniform operands; never merged.
  bool isVaryingCall() const { return VaryingCall; }
  void setVaryingCall(bool B) { VaryingCall = B; }

  bool isPure() const { return info().Pure && !VaryingCall; }
  bool hasEffects() const { return info().Effects || VaryingCall; }
  bool isTerminator() const { return info().Terminator; }
  /// Operands may be swapped (mul only when neither operand is a matrix).
  bool isCommutative() const;

  /// Calls \p Fn on every op nested inside this op's regions, pre-order.
  void walk(const std::function<void(Op &)> &Fn);

private:
  friend class Region;
  OpCode Code;
  Loc Location;
  std::vector<Value *> Operands;
  std::vector<std::unique_ptr<Value>> Results;
  std::vector<std::unique_ptr<Value>> IterArgs;
  std::vector<std::unique_ptr<Region>> Regions;
  Region *ParentRegion = nullptr;
  Literal Lit;
  bool VaryingCall = false;
};

/// Kind of a function: a shader of some type, or a user function.
enum class FuncKind : uint8_t { Function, Surface, Displacement, Light, Volume, Imager };
const char *funcKindName(FuncKind K);
bool lookupFuncKind(const std::string &Name, FuncKind &K);

/// A function parameter.
struct Param {
  std::unique_ptr<Value> Val;
  bool IsOutput = false;
  bool HasDefault = false;
  Literal Default;
};

/// A function: parameters, result types, one body region ending in `return`.
/// For user functions, `return` takes the declared results followed by the final
/// values of the output parameters (so a call has both as results).
class Func {
public:
  Func(std::string Name, FuncKind K);
  const std::string &name() const { return Name; }
  void setName(std::string N) { Name = std::move(N); }
  FuncKind kind() const { return Kind; }
  bool isShader() const { return Kind != FuncKind::Function; }

  /// Adds a parameter; returns its value.
  Value *addParam(const std::string &Name, Type T, bool IsOutput = false);
  /// Adds a parameter with a default literal.
  Value *addParam(const std::string &Name, Type T, Literal Default, bool IsOutput);
  unsigned numParams() const { return Params.size(); }
  Param &param(unsigned I) { return Params[I]; }
  const Param &param(unsigned I) const { return Params[I]; }
  Value *paramValue(unsigned I) const { return Params[I].Val.get(); }

  std::vector<Type> &resultTypes() { return Results; }
  const std::vector<Type> &resultTypes() const { return Results; }
  /// The types a `call.func` of this function returns: results then output params.
  std::vector<Type> callResultTypes() const;

  Region &body() { return *Body; }
  const Region &body() const { return *Body; }

  /// Calls \p Fn on every op of the function, pre-order.
  void walk(const std::function<void(Op &)> &Fn);

private:
  std::string Name;
  FuncKind Kind;
  std::vector<Param> Params;
  std::vector<Type> Results;
  std::unique_ptr<Region> Body;
};

/// A module: an ordered list of functions.
class Module {
public:
  Func &addFunc(const std::string &Name, FuncKind K = FuncKind::Function);
  Func *lookup(const std::string &Name) const;
  std::vector<std::unique_ptr<Func>> &funcs() { return Funcs; }
  const std::vector<std::unique_ptr<Func>> &funcs() const { return Funcs; }
  void eraseFunc(Func *F);

  /// The arithmetic the module is compiled for (ir/ArithConfig.h): what the passes
  /// read of the configuration (the derivative method, the loop cap). The driver
  /// (or slc-opt) sets it; the IR text does not carry it.
  const ArithConfig &config() const { return Config; }
  void setConfig(const ArithConfig &C) { Config = C; }

private:
  std::vector<std::unique_ptr<Func>> Funcs;
  ArithConfig Config;
};

/// Information about a shading global from Globals.def.
struct GlobalInfo {
  const char *Name;
  TypeKind Kind;
  bool Varying, Writable;
  /// The range modes' state holds it as a plain double (Globals.def).
  bool RangeDouble;
};
/// Finds a shading global by name; null if unknown.
const GlobalInfo *lookupGlobal(const std::string &Name);
/// The ABI bit of a shading global (slrt_global_id: Globals.def's AbiId), or -1
/// when it has none or is unknown.
int globalAbiId(const std::string &Name);

/// A value-to-value mapping used by cloning and rewriting.
using ValueMap = llvm::DenseMap<const Value *, Value *>;

/// Replaces every use of a key of \p Map by its value inside \p R (recursively).
void replaceUses(Region &R, const std::function<Value *(Value *)> &Map);
/// Replaces every use of \p From by \p To inside \p F.
void replaceAllUsesWith(Func &F, Value *From, Value *To);
/// Deep-copies \p Src into a new detached op; operands are mapped through \p Map
/// (values not in the map are kept), and \p Map is extended with the new results and
/// iteration arguments. Regions are created for \p F.
std::unique_ptr<Op> cloneOp(const Op &Src, Func *F, ValueMap &Map);

} // namespace ir
} // namespace slc

#endif // SLC_IR_IR_H
