//===- GlobalsTableTest.cpp - the globals' ABI bits agree with the runtime -===//
//
// ir/Globals.def numbers the ABI bits of the shading globals (its Abi rows, in
// order: ir::globalAbiId, which the emitter writes into globals_read /
// globals_written / globals_shifted); the runtime's slrt_global_id (slrt/abi.h),
// which the host reads them with, must list the same order.
//
//===----------------------------------------------------------------------===//

#include "ir/IR.h"
#include "slrt/abi.h"

#include <gtest/gtest.h>

namespace {

TEST(GlobalsTable, AbiIdsAreTheRuntimeEnum) {
  int Rows = 0, Abi = 0;
#define SLC_CHECK_ABI_1(Name)                                                          \
  EXPECT_EQ(slc::ir::globalAbiId(#Name), int(SLRT_G_##Name)) << #Name;                  \
  ++Abi;
#define SLC_CHECK_ABI_0(Name) EXPECT_EQ(slc::ir::globalAbiId(#Name), -1) << #Name;
#define SLC_GLOBAL(Name, Kind, Varying, Writable, HasAbi)                               \
  ++Rows;                                                                              \
  EXPECT_NE(slc::ir::lookupGlobal(#Name), nullptr);                                    \
  SLC_CHECK_ABI_##HasAbi(Name)
#include "ir/Globals.def"
#undef SLC_CHECK_ABI_0
#undef SLC_CHECK_ABI_1
  EXPECT_EQ(Abi, int(SLRT_G_COUNT));
  EXPECT_GT(Rows, Abi);
  EXPECT_EQ(slc::ir::globalAbiId("no such global"), -1);
}

} // namespace
