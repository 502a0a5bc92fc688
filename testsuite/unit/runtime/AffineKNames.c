/* AffineKNames.c -- every name of slrt/affine_k.h resolves for one affine type.
 *
 * Compiled once per type (bounded K = 2, 4, 8, mixed K = 2, 4, 8, full) by
 * CMakeLists.txt with SLRT_AA_K, SLRT_AA_MIXED and SLRT_AFFINE_K_NAMES_FN (the
 * name of the function below) defined, as C99 with -Werror like emitted code: a
 * name of the lists in slrt/affine_k_names.h that the type lacks does not compile.
 * AffineKTest.cpp checks the counts.
 */
#include "slrt/affine_k.h"

typedef void (*slrt_any_fn)(void);

#define SLRT_TAKE(name) (slrt_any_fn)&slrt_aa_##name,
#define SLRT_TAKE3(name) (slrt_any_fn)&slrt_aa3_##name,

static const slrt_any_fn names[] = {
    SLRT_AA_NAMES_EVERY_TYPE(SLRT_TAKE)
#if SLRT_AA_K != 0
    SLRT_AA_NAMES_SLOTTED(SLRT_TAKE)
#endif
    SLRT_AA3_NAMES(SLRT_TAKE3)
};

/** The number of names that resolved to a function. */
int SLRT_AFFINE_K_NAMES_FN(void);
int SLRT_AFFINE_K_NAMES_FN(void) {
  int n = 0;
  unsigned i;
  for (i = 0; i < sizeof names / sizeof names[0]; ++i)
    n += names[i] != 0;
  return n;
}
