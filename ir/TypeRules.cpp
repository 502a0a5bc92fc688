//===- TypeRules.cpp - Operand and result typing of each op ----------------===//
//
// The typing rules of IR.h, written once per op family. RSL is loose about triple
// kinds (point - point is used as a vector, colors mix with floats), so arithmetic
// accepts any two triples and a float with a triple; the result kind must then be
// the kind of one of the triple operands. Arrays never take part in arithmetic.
//
//===----------------------------------------------------------------------===//

#include "ir/TypeRules.h"

namespace slc {
namespace ir {

Detail joinDetails(const std::vector<Value *> &Operands) {
  Detail D = Detail::Uniform;
  for (Value *V : Operands)
    D = join(D, V->detail());
  return D;
}

namespace {

using Types = std::vector<Type>;

std::string got(const char *What, unsigned I, const Type &T) {
  return "operand " + std::to_string(I) + " must be " + What + ", got " + T.shapeStr();
}

bool isNumeric(const Type &T) { return T.isFloat() || T.isTriple() || T.isMatrix(); }

/// Arithmetic result shape of two operands, or Void if incompatible.
/// Rule: float.float -> float; float.triple, triple.float, triple.triple -> triple
/// (kind of the first triple); matrix.matrix and matrix.float -> matrix.
Type arithShape(const Type &A, const Type &B, OpCode Code) {
  if (!isNumeric(A) || !isNumeric(B))
    return {};
  if (A.isFloat() && B.isFloat())
    return Type(TypeKind::Float);
  if (A.isMatrix() || B.isMatrix()) {
    bool Ok = (A.isMatrix() || A.isFloat()) && (B.isMatrix() || B.isFloat());
    if (!Ok || Code == OpCode::Mod)
      return {};
    return Type(TypeKind::Matrix);
  }
  return Type(A.isTriple() ? A.Kind : B.Kind);
}

bool resultKindOk(const Type &R, const Type &A, const Type &B, const Type &Shape) {
  if (Shape.isTriple())
    return R.isTriple() && (R.Kind == A.Kind || R.Kind == B.Kind);
  return R.sameShape(Shape);
}

std::string checkArith(const Op &O, const Types &In, const Type &R) {
  Type Shape = arithShape(In[0], In[1], O.code());
  if (Shape.Kind == TypeKind::Void)
    return std::string("operands ") + In[0].shapeStr() + " and " + In[1].shapeStr() +
           " are not valid for '" + O.name() + "'";
  if (!resultKindOk(R, In[0], In[1], Shape))
    return "result must be " + Shape.shapeStr() + ", got " + R.shapeStr();
  return "";
}

bool sameOrPromoted(const Type &A, const Type &B) {
  if (A.sameShape(B))
    return !A.isArray();
  return (A.isFloat() && B.isTriple()) || (A.isTriple() && B.isFloat()) ||
         (A.isTriple() && B.isTriple());
}

std::string expectResult(const Type &R, const Type &Want) {
  if (R.sameShape(Want))
    return "";
  return "result must be " + Want.shapeStr() + ", got " + R.shapeStr();
}

std::string checkAllFloat(const Types &In, unsigned From, unsigned To) {
  for (unsigned I = From; I < To && I < In.size(); ++I)
    if (!In[I].isFloat())
      return got("a float", I, In[I]);
  return "";
}

std::string checkExtract(const Types &In, const Type &R) {
  const Type &Agg = In[0];
  unsigned NumIdx = In.size() - 1;
  if (std::string E = checkAllFloat(In, 1, In.size()); !E.empty())
    return E;
  if (Agg.isArray())
    return NumIdx == 1 ? expectResult(R, Agg.element())
                       : "an array takes exactly one index";
  if (Agg.isTriple())
    return NumIdx == 1 ? expectResult(R, Type(TypeKind::Float))
                       : "a triple takes exactly one index";
  if (Agg.isMatrix())
    return NumIdx == 2 ? expectResult(R, Type(TypeKind::Float))
                       : "a matrix takes exactly two indices";
  return got("a triple, matrix or array", 0, Agg);
}

std::string checkInsert(const Types &In, const Type &R) {
  Types Head(In.begin(), In.end() - 1);
  Type Elem;
  const Type &Agg = In[0];
  if (Agg.isArray())
    Elem = Agg.element();
  else if (Agg.isTriple() || Agg.isMatrix())
    Elem = Type(TypeKind::Float);
  else
    return got("a triple, matrix or array", 0, Agg);
  Types ForExtract = Head;
  if (std::string E = checkExtract(ForExtract, Elem); !E.empty())
    return E;
  if (!In.back().sameShape(Elem))
    return got(("a " + Elem.shapeStr()).c_str(), In.size() - 1, In.back());
  return expectResult(R, Agg);
}

std::string checkCast(const Type &A, const Type &R) {
  bool Ok = (A.isFloat() && (R.isTriple() || R.isMatrix() || R.isFloat())) ||
            (A.isTriple() && R.isTriple()) || (A.isMatrix() && R.isMatrix());
  return Ok ? "" : "cannot cast " + A.shapeStr() + " to " + R.shapeStr();
}

std::string checkTransform(const Types &In, const Type &R) {
  const Type &X = In.back();
  if (!X.isTriple() || X.Kind == TypeKind::Color)
    return got("a point, vector or normal", In.size() - 1, X);
  for (unsigned I = 0; I + 1 < In.size(); ++I) {
    bool Ok = In[I].isString() || (In[I].isMatrix() && I + 2 == In.size());
    if (!Ok)
      return got("a string (space name) or a matrix", I, In[I]);
  }
  return expectResult(R, X);
}

std::string checkCTransform(const Types &In, const Type &R) {
  for (unsigned I = 0; I + 1 < In.size(); ++I)
    if (!In[I].isString())
      return got("a string (colour space name)", I, In[I]);
  if (In.back().Kind != TypeKind::Color || In.back().isArray())
    return got("a color", In.size() - 1, In.back());
  return expectResult(R, Type(TypeKind::Color));
}

std::string checkLiteral(const Op &O, const Type &R) {
  const Literal &L = O.literal();
  if (R.isString())
    return L.Numbers.empty() ? "" : "a string constant takes a string literal";
  if (R.Kind == TypeKind::String)
    return "string arrays cannot be constants";
  unsigned Want = R.isBool() ? 1 : R.scalarCount() * (R.ArrayLen ? R.ArrayLen : 1);
  if (Want == 0 || L.Numbers.size() != Want || !L.Str.empty())
    return "literal does not match type " + R.shapeStr();
  return "";
}

std::string checkGlobal(const Op &O, const Type &T, bool Store) {
  const GlobalInfo *G = lookupGlobal(O.symbol());
  if (!G)
    return "unknown shading global '" + O.symbol() + "'";
  if (Store && !G->Writable)
    return "shading global '" + O.symbol() + "' is read-only";
  if (!T.sameShape(Type(G->Kind)))
    return "shading global '" + O.symbol() + "' is a " + kindName(G->Kind) + ", not " +
           T.shapeStr();
  return "";
}

std::string checkCompare(const Op &O, const Types &In, const Type &R, TypeKind Want) {
  bool Ok = isEquality(O.info().Rel) ? sameOrPromoted(In[0], In[1])
                                      : In[0].isFloat() && In[1].isFloat();
  if (!Ok)
    return std::string("operands ") + In[0].shapeStr() + " and " + In[1].shapeStr() +
           " are not valid for '" + O.name() + "'";
  return expectResult(R, Type(Want));
}

std::string checkLogic(const Types &In, const Type &R, TypeKind Want) {
  for (unsigned I = 0; I < In.size(); ++I)
    if (!In[I].sameShape(Type(Want)))
      return got(Want == TypeKind::Bool ? "a bool" : "a float (weight)", I, In[I]);
  return expectResult(R, Type(Want));
}

std::string checkChoice(const Types &In, const Type &R, TypeKind Cond) {
  if (!In[0].sameShape(Type(Cond)))
    return got(Cond == TypeKind::Bool ? "a bool" : "a float (weight)", 0, In[0]);
  if (!In[1].sameShape(In[2]))
    return "operands 1 and 2 must have the same type, got " + In[1].shapeStr() +
           " and " + In[2].shapeStr();
  return expectResult(R, In[1]);
}

std::string checkLightOperands(const Op &O, const Types &In) {
  unsigned N = O.numFixedOperands();
  unsigned First = 0;
  if (O.code() == OpCode::Illuminance && N > 0 && In[0].isString())
    First = 1; // optional light category
  unsigned Pos = N - First;
  bool Ok = O.code() == OpCode::Solar ? (Pos == 0 || Pos == 2)
                                      : (Pos == 1 || Pos == 3);
  if (!Ok)
    return std::string("'") + O.name() + "' takes " +
           (O.code() == OpCode::Solar ? "0 or 2" : "1 or 3") + " position operands";
  if (O.code() != OpCode::Solar && !In[First].isTriple())
    return got("a point", First, In[First]);
  if (Pos >= 2 && !In[N - 1].isFloat())
    return got("a float (cone angle)", N - 1, In[N - 1]);
  return "";
}

std::string checkIterArgs(const Op &O) {
  if (O.numIterArgs() != O.numResults())
    return "needs one result per iteration argument";
  for (unsigned I = 0; I < O.numIterArgs(); ++I) {
    const Type &Init = O.operand(O.numFixedOperands() + I)->type();
    if (!O.iterArg(I)->type().sameShape(Init) || !O.result(I)->type().sameShape(Init))
      return "iteration argument " + std::to_string(I) + " has type " +
             O.iterArg(I)->type().shapeStr() + " but its init is " + Init.shapeStr();
  }
  return "";
}

std::string checkValueOp(const Op &O, const Types &In, const Type &R) {
  if (isBinaryArith(O.code()))
    return checkArith(O, In, R);
  if (O.info().Family == OpFamily::Host) {
    if (In[0].Kind == TypeKind::String || In[0].Kind == TypeKind::Bool)
      return got("numeric", 0, In[0]);
    return expectResult(R, In[0]);
  }
  switch (O.code()) {
  case OpCode::Constant:
    return checkLiteral(O, R);
  case OpCode::Global:
    return checkGlobal(O, R, false);
  case OpCode::Neg:
    return isNumeric(In[0]) ? expectResult(R, In[0]) : got("numeric", 0, In[0]);
  case OpCode::Unbounded: // of a bool: either value (loop conversion past the cap)
    if (In[0].Kind == TypeKind::String)
      return got("numeric or bool", 0, In[0]);
    return expectResult(R, In[0]);
  case OpCode::Dot:
    if (!In[0].isTriple() || !In[1].isTriple())
      return got("a triple", In[0].isTriple() ? 1 : 0, In[0].isTriple() ? In[1] : In[0]);
    return expectResult(R, Type(TypeKind::Float));
  case OpCode::Cross:
    if (!In[0].isTriple() || !In[1].isTriple())
      return got("a triple", In[0].isTriple() ? 1 : 0, In[0].isTriple() ? In[1] : In[0]);
    return resultKindOk(R, In[0], In[1], In[0]) ? "" : "result must be a triple";
  case OpCode::Extract:
    return checkExtract(In, R);
  case OpCode::Insert:
    return checkInsert(In, R);
  case OpCode::Triple:
    if (std::string E = checkAllFloat(In, 0, 3); !E.empty())
      return E;
    return R.isTriple() ? "" : "result must be a triple, got " + R.shapeStr();
  case OpCode::Matrix:
    if (In.size() != 1 && In.size() != 16)
      return "'matrix' takes 1 or 16 floats";
    if (std::string E = checkAllFloat(In, 0, In.size()); !E.empty())
      return E;
    return expectResult(R, Type(TypeKind::Matrix));
  case OpCode::Array:
    for (unsigned I = 1; I < In.size(); ++I)
      if (!In[I].sameShape(In[0]))
        return "array elements must have one type";
    if (In[0].isArray() || In[0].isBool())
      return got("a scalar, triple, matrix or string", 0, In[0]);
    return expectResult(R, Type(In[0].Kind, Detail::Uniform, In.size()));
  case OpCode::Cast:
    return checkCast(In[0], R);
  case OpCode::Transform:
    return checkTransform(In, R);
  case OpCode::CTransform:
    return checkCTransform(In, R);
  default:
    return "";
  }
}

/// The kind of condition an op of family \p F produces: bool (cmp.*, bool.*) or a
/// float weight (weight.*); Void for the other families.
TypeKind conditionKind(OpFamily F) {
  switch (F) {
  case OpFamily::Compare:
  case OpFamily::Bool:
    return TypeKind::Bool;
  case OpFamily::WeightCompare:
  case OpFamily::WeightBool:
    return TypeKind::Float;
  default:
    return TypeKind::Void;
  }
}

std::string checkConditionOps(const Op &O, const Types &In, const Type &R) {
  switch (O.info().Family) {
  case OpFamily::Compare:
  case OpFamily::WeightCompare:
    return checkCompare(O, In, R, conditionKind(O.info().Family));
  case OpFamily::Bool:
  case OpFamily::WeightBool:
    return checkLogic(In, R, conditionKind(O.info().Family));
  case OpFamily::Merge:
    return checkChoice(In, R,
                       O.code() == OpCode::Blend ? TypeKind::Float : TypeKind::Bool);
  default:
    return "";
  }
}

} // namespace

std::string checkOpTypes(const Op &O) {
  Types In;
  for (Value *V : O.operands())
    In.push_back(V->type());
  Type R = O.numResults() ? O.result()->type() : Type();
  if (O.info().Family == OpFamily::Light) {
    if (std::string E = checkLightOperands(O, In); !E.empty())
      return E;
    return checkIterArgs(O);
  }
  switch (O.code()) {
  case OpCode::StoreGlobal:
    return checkGlobal(O, In[0], true);
  case OpCode::If:
  case OpCode::Condition:
    // A varying float condition is a weight in [0, 1] (passes/IfConversion.h); a
    // uniform condition is always a bool.
    return In[0].isBool() || (In[0].isFloat() && In[0].isVarying()) ? ""
                                                                    : got("a bool", 0, In[0]);
  case OpCode::Loop:
    return checkIterArgs(O);
  case OpCode::Call:
  case OpCode::CallFunc:
  case OpCode::StoreOutput:
  case OpCode::Yield:
  case OpCode::Return:
    return ""; // checked structurally by the verifier
  default:
    break;
  }
  if (std::string E = checkValueOp(O, In, R); !E.empty())
    return E;
  return checkConditionOps(O, In, R);
}

bool inferResultType(OpCode Code, const std::vector<Value *> &Operands, Type &Result) {
  Types In;
  for (Value *V : Operands)
    In.push_back(V->type());
  Detail D = joinDetails(Operands);
  auto Set = [&](Type T) {
    Result = T.withDetail(D);
    return T.Kind != TypeKind::Void;
  };
  if (isBinaryArith(Code))
    return In.size() == 2 && Set(arithShape(In[0], In[1], Code));
  if (TypeKind K = conditionKind(opFamily(Code)); K != TypeKind::Void)
    return Set(Type(K));
  switch (Code) {
  case OpCode::Neg:
  case OpCode::Cross:
  case OpCode::Insert:
  case OpCode::StreamU:
  case OpCode::StreamV:
  case OpCode::InputDu:
  case OpCode::InputDv:
  case OpCode::Unbounded:
    return !In.empty() && Set(In[0]);
  case OpCode::Dot:
    return Set(Type(TypeKind::Float));
  case OpCode::Extract:
    if (In.empty())
      return false;
    return Set(In[0].isArray() ? In[0].element() : Type(TypeKind::Float));
  case OpCode::Matrix:
    return Set(Type(TypeKind::Matrix));
  case OpCode::Array:
    return !In.empty() && Set(Type(In[0].Kind, Detail::Uniform, In.size()));
  case OpCode::Transform:
  case OpCode::CTransform:
    return !In.empty() && Set(In.back());
  case OpCode::Blend:
  case OpCode::Select:
    return In.size() == 3 && Set(In[1]);
  default:
    return false;
  }
}

} // namespace ir
} // namespace slc
