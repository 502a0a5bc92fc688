//===- GlobalsTableTest.cpp - the one table of shading globals -------------===//
//
// ir/Globals.def is the one table of the shading globals. Its IR columns (Kind,
// Varying, Writable) must agree with its sema columns ("Type" and the access per
// shader kind), and its AbiId column, the bit the emitter writes into
// globals_read / globals_written / globals_shifted (ir::globalAbiId), must be the
// runtime's slrt_global_id (slrt/abi.h), which the host reads the bits with.
//
//===----------------------------------------------------------------------===//

#include "ir/IR.h"
#include "slrt/abi.h"

#include <gtest/gtest.h>

#include <string>

namespace {

// The access codes of the table, as numbers.
enum { NA, R, RW, RI };
// Globals the shader ABI has no field for.
enum { SLRT_G_dPdtime = -1 };

TEST(GlobalsTable, ColumnsAgree) {
  int Rows = 0;
#define SLC_GLOBAL(Name, Kind_, Varying_, Writable_, AbiId, Dbl, Type, S, L, D, Vo, Im) \
  {                                                                                    \
    ++Rows;                                                                            \
    const slc::ir::GlobalInfo *G = slc::ir::lookupGlobal(#Name);                       \
    ASSERT_NE(G, nullptr) << #Name;                                                    \
    std::string T = Type;                                                              \
    EXPECT_EQ(G->Varying, T.rfind("varying ", 0) == 0) << #Name;                       \
    EXPECT_EQ(T.substr(T.find(' ') + 1), slc::ir::kindName(G->Kind)) << #Name;         \
    int Access[] = {S, L, D, Vo, Im};                                                  \
    bool AnyWrite = false;                                                             \
    for (int A : Access)                                                               \
      AnyWrite |= A == RW;                                                             \
    EXPECT_EQ(G->Writable, AnyWrite) << #Name;                                         \
    /* A plain double in the range state is a float with an ABI field. */              \
    if (Dbl)                                                                           \
      EXPECT_TRUE(G->Kind == slc::ir::TypeKind::Float && AbiId >= 0) << #Name;         \
    EXPECT_EQ(G->RangeDouble, Dbl != 0) << #Name;                                      \
  }
#include "ir/Globals.def"
  EXPECT_GT(Rows, int(SLRT_G_COUNT));
}

TEST(GlobalsTable, AbiIdsAreTheRuntimeEnum) {
  int Abi = 0;
#define SLC_GLOBAL(Name, Kind_, Varying_, Writable_, AbiId, Dbl, Type, S, L, D, Vo, Im) \
  EXPECT_EQ(AbiId, int(SLRT_G_##Name)) << #Name;                                        \
  EXPECT_EQ(slc::ir::globalAbiId(#Name), AbiId) << #Name;                               \
  Abi += AbiId >= 0;
#include "ir/Globals.def"
  EXPECT_EQ(Abi, int(SLRT_G_COUNT));
  EXPECT_EQ(slc::ir::globalAbiId("no such global"), -1);
}

} // namespace
