//===- OpsTableTest.cpp - the columns of ir/Ops.def agree ------------------===//
//
// The family columns of the op table (Family, Rel, Weight) and the queries built on
// them (ir/IR.h): every boolean op has one weight form with the same shape and
// relation, every weight op is the form of exactly one boolean op, relations belong
// to the comparisons, and the families agree with the mnemonics and the Regions
// column.
//
//===----------------------------------------------------------------------===//

#include "ir/IR.h"

#include <gtest/gtest.h>

#include <string>

using namespace slc::ir;

namespace {

const OpCode AllOps[] = {
#define SLC_OP(Enum, ...) OpCode::Enum,
#include "ir/Ops.def"
};

bool startsWith(const std::string &S, const std::string &Prefix) {
  return S.compare(0, Prefix.size(), Prefix) == 0;
}

/// The family a boolean op's weight form belongs to.
OpFamily weightFamilyOf(OpFamily F) {
  return F == OpFamily::Compare ? OpFamily::WeightCompare
         : F == OpFamily::Bool  ? OpFamily::WeightBool
                                : OpFamily::Merge;
}

TEST(OpsTable, BooleanOpsHaveAWeightFormOfTheSameShape) {
  for (OpCode C : AllOps) {
    const OpInfo &I = opInfo(C);
    bool Boolean = I.Family == OpFamily::Compare || I.Family == OpFamily::Bool ||
                   C == OpCode::Select;
    std::optional<OpCode> W = weightFormOf(C);
    ASSERT_EQ(Boolean, W.has_value()) << I.Mnemonic;
    if (!W)
      continue;
    const OpInfo &WI = opInfo(*W);
    EXPECT_EQ(WI.Family, weightFamilyOf(I.Family)) << I.Mnemonic;
    EXPECT_EQ(WI.MinOperands, I.MinOperands) << I.Mnemonic;
    EXPECT_EQ(WI.MaxOperands, I.MaxOperands) << I.Mnemonic;
    EXPECT_EQ(WI.Commutative, I.Commutative) << I.Mnemonic;
    EXPECT_EQ(WI.Rel, I.Rel) << I.Mnemonic;
    EXPECT_FALSE(weightFormOf(*W)) << WI.Mnemonic << " is a weight already";
  }
}

TEST(OpsTable, EveryWeightOpIsTheFormOfExactlyOneBooleanOp) {
  for (OpCode W : AllOps) {
    if (!isWeightOp(W) && W != OpCode::Blend)
      continue;
    int Forms = 0;
    for (OpCode C : AllOps)
      Forms += weightFormOf(C) == W;
    EXPECT_EQ(Forms, 1) << opName(W);
  }
}

TEST(OpsTable, WeightFormsShareTheMnemonicSuffix) {
  for (OpCode C : AllOps) {
    std::optional<OpCode> W = weightFormOf(C);
    if (!W || C == OpCode::Select)
      continue;
    std::string Mn = opName(C);
    EXPECT_EQ(std::string(opName(*W)), "weight" + Mn.substr(Mn.find('.'))) << Mn;
  }
}

TEST(OpsTable, FamiliesAgreeWithMnemonics) {
  for (OpCode C : AllOps) {
    const OpInfo &I = opInfo(C);
    std::string Mn = I.Mnemonic;
    EXPECT_EQ(I.Family == OpFamily::Compare, startsWith(Mn, "cmp.")) << Mn;
    EXPECT_EQ(I.Family == OpFamily::Bool, startsWith(Mn, "bool.")) << Mn;
    EXPECT_EQ(isWeightOp(C), startsWith(Mn, "weight.")) << Mn;
  }
}

TEST(OpsTable, RelationsBelongToTheComparisonsOnce) {
  for (OpFamily F : {OpFamily::Compare, OpFamily::WeightCompare}) {
    for (Relation R : {Relation::Lt, Relation::Le, Relation::Gt, Relation::Ge,
                       Relation::Eq, Relation::Ne}) {
      int Ops = 0;
      for (OpCode C : AllOps)
        Ops += opFamily(C) == F && opInfo(C).Rel == R;
      EXPECT_EQ(Ops, 1) << "relation " << int(R) << " in family " << int(F);
    }
  }
  for (OpCode C : AllOps) {
    bool Comparison =
        opFamily(C) == OpFamily::Compare || opFamily(C) == OpFamily::WeightCompare;
    EXPECT_EQ(Comparison, opInfo(C).Rel != Relation::None) << opName(C);
    EXPECT_EQ(isEquality(opInfo(C).Rel), Comparison && opInfo(C).Commutative)
        << opName(C);
  }
}

TEST(OpsTable, RegionsBelongToTheControlFamilies) {
  for (OpCode C : AllOps) {
    const OpInfo &I = opInfo(C);
    bool Control = I.Family == OpFamily::Branch || isIterating(C);
    EXPECT_EQ(Control, I.NumRegions > 0) << I.Mnemonic;
    EXPECT_EQ(I.Terminator, I.Family == OpFamily::Terminator) << I.Mnemonic;
    if (I.Terminator)
      EXPECT_EQ(I.NumResults, 0) << I.Mnemonic;
  }
}

TEST(OpsTable, BinaryArithmeticIsTheTwoOperandArithmetic) {
  std::string Binary;
  for (OpCode C : AllOps)
    if (isBinaryArith(C))
      Binary += std::string(Binary.empty() ? "" : " ") + opName(C);
  EXPECT_EQ(Binary, "add sub mul div mod");
}

TEST(OpsTable, RelationsHoldAsTheirOperators) {
  const double Xs[] = {-1.0, 0.0, 0.5, 2.0};
  for (double X : Xs)
    for (double Y : Xs) {
      EXPECT_EQ(relationHolds(Relation::Lt, X, Y), X < Y);
      EXPECT_EQ(relationHolds(Relation::Le, X, Y), X <= Y);
      EXPECT_EQ(relationHolds(Relation::Gt, X, Y), X > Y);
      EXPECT_EQ(relationHolds(Relation::Ge, X, Y), X >= Y);
      EXPECT_EQ(relationHolds(Relation::Eq, X, Y), X == Y);
      EXPECT_EQ(relationHolds(Relation::Ne, X, Y), X != Y);
    }
}

} // namespace
