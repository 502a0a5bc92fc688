// AffineKTest.cpp -- slrt/affine_k.h maps slrt_aa_* onto the type chosen by SLRT_AA_K,
// and every name it maps resolves for every type (AffineKNames.c, compiled per type).
#define SLRT_AA_K 2
#include "slrt/affine_k.h"

#include <gtest/gtest.h>

#include <type_traits>

extern "C" {
int slrt_affine_k_names_k2(void);
int slrt_affine_k_names_k4(void);
int slrt_affine_k_names_k8(void);
int slrt_affine_k_names_m2(void);
int slrt_affine_k_names_m4(void);
int slrt_affine_k_names_m8(void);
int slrt_affine_k_names_full(void);
}

namespace {

TEST(AffineK, SelectsTheBoundedTypeWithTwoSlots) {
  static_assert(std::is_same<slrt_aa, slrt_aa2>::value, "SLRT_AA_K 2 is slrt_aa2");
  slrt_aa X = slrt_aa_input(1.05, 0.05, 0), Y = slrt_aa_input(0.55, 0.05, 1);
  slrt_aa Z = slrt_aa_add(slrt_aa_sub(slrt_aa_mul(X, X), X), slrt_aa_mul(slrt_aa_sin(Y), X));
  slrt_aa2 W = slrt_aa2_add(slrt_aa2_sub(slrt_aa2_mul(X, X), X),
                            slrt_aa2_mul(slrt_aa2_sin(Y), X));
  EXPECT_EQ(Z.c, W.c);
  EXPECT_EQ(Z.r, W.r);
  slrt_aa3 P = slrt_aa3_make(X, Y, Z);
  EXPECT_GT(slrt_aa_range(slrt_aa3_length(P)).hi, 1.0);
}

#define SLRT_COUNT(name) +1
constexpr int EveryType = 0 SLRT_AA_NAMES_EVERY_TYPE(SLRT_COUNT);
constexpr int Slotted = 0 SLRT_AA_NAMES_SLOTTED(SLRT_COUNT);
constexpr int Triples = 0 SLRT_AA3_NAMES(SLRT_COUNT);
#undef SLRT_COUNT

TEST(AffineK, EveryMappedNameResolvesForEveryType) {
  EXPECT_GT(EveryType, 60); // the list is the API, not empty
  EXPECT_EQ(slrt_affine_k_names_k2(), EveryType + Slotted + Triples);
  EXPECT_EQ(slrt_affine_k_names_k4(), EveryType + Slotted + Triples);
  EXPECT_EQ(slrt_affine_k_names_k8(), EveryType + Slotted + Triples);
  EXPECT_EQ(slrt_affine_k_names_m2(), EveryType + Slotted + Triples);
  EXPECT_EQ(slrt_affine_k_names_m4(), EveryType + Slotted + Triples);
  EXPECT_EQ(slrt_affine_k_names_m8(), EveryType + Slotted + Triples);
  EXPECT_EQ(slrt_affine_k_names_full(), EveryType + Triples);
}

} // namespace
