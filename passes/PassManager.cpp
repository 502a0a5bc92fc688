//===- PassManager.cpp - Running named passes over a module ----------------===//
//
// The registry is generated from Passes.def; the run loop is dump/verify
// instrumentation around each pass's entry point.
//
//===----------------------------------------------------------------------===//

#include "passes/PassManager.h"

#include "ir/Printer.h"
#include "ir/Verifier.h"

// One include per row of Passes.def.
#include "passes/CSE.h"
#include "passes/ConstantFold.h"
#include "passes/DCE.h"
#include "passes/DerivativeAnalysis.h"
#include "passes/DerivativeExpansion.h"
#include "passes/IfConversion.h"
#include "passes/LoopConversion.h"
#include "passes/Schedule.h"
#include "passes/Inline.h"
#include "passes/SimplifyBranches.h"
#include "passes/Uniformity.h"

namespace slc {
namespace passes {

const std::vector<PassInfo> &registeredPasses() {
  static const std::vector<PassInfo> Table = {
#define SLC_PASS(Name, Entry, Header, Desc) {Name, Desc, passRunner(&Entry)},
#include "passes/Passes.def"
  };
  return Table;
}

const PassInfo *lookupPass(llvm::StringRef Name) {
  for (const PassInfo &P : registeredPasses())
    if (Name == P.Name)
      return &P;
  return nullptr;
}

bool PassManager::addPass(llvm::StringRef Name, std::string &Err) {
  const PassInfo *P = lookupPass(Name);
  if (!P) {
    Err = "unknown pass '" + Name.str() + "'";
    return false;
  }
  Passes.push_back(P);
  return true;
}

bool PassManager::addPipeline(llvm::StringRef List, std::string &Err) {
  llvm::SmallVector<llvm::StringRef, 8> Names;
  List.split(Names, ',', -1, /*KeepEmpty=*/false);
  for (llvm::StringRef N : Names)
    if (!addPass(N.trim(), Err))
      return false;
  return true;
}

bool PassManager::shouldPrintAfter(llvm::StringRef Name) const {
  if (Opts.PrintAfterAll)
    return true;
  for (const std::string &P : Opts.PrintAfter)
    if (Name == P)
      return true;
  return false;
}

bool PassManager::run(ir::Module &M, llvm::raw_ostream &Dump, llvm::raw_ostream &Errs) {
  for (const PassInfo *P : Passes) {
    P->Run(M, Opts.Pass);
    if (shouldPrintAfter(P->Name)) {
      Dump << "// -----// IR Dump After " << P->Name << " //----- //\n";
      ir::printModule(M, Dump);
    }
    if (!Opts.VerifyEach)
      continue;
    std::vector<ir::VerifierError> Found = ir::verifyModule(M);
    for (const ir::VerifierError &E : Found)
      Errs << "error: verifier failed after pass '" << P->Name
           << "': " << ir::formatVerifierError(E) << "\n";
    if (!Found.empty())
      return false;
  }
  return true;
}

void passWarning(llvm::StringRef Pass, const ir::Func &F, const ir::Op *O,
                 const std::string &Msg) {
  llvm::errs() << "warning: " << Pass << ": ";
  if (O && O->loc().isValid())
    llvm::errs() << O->loc().File << ":" << O->loc().Line << ":" << O->loc().Col << ": ";
  llvm::errs() << "in @" << F.name() << ": " << Msg << "\n";
}

} // namespace passes
} // namespace slc
