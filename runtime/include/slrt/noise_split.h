/* slrt/noise_split.h -- cutting an input box at the noise lattice lines.
 *
 * Shared by the interval and affine noise (noise_ia.c, noise_aa.c): which cells a
 * box covers per axis and the rigorous local-coordinate range of each piece. A box
 * is "splittable" when every bound is finite, below 2^52 in magnitude (so that the
 * cell indices k and k + 1 are exact doubles) and it covers at most two cells per
 * axis; otherwise the callers return the proven full range. A bound lying exactly
 * on a lattice line does not open a new cell: [k, k+1] is one cell.
 */
#ifndef SLRT_NOISE_SPLIT_H
#define SLRT_NOISE_SPLIT_H

#include "slrt/interval.h"
#include "slrt/rounding.h"

#include <math.h>

#ifdef __cplusplus
extern "C" {
#endif

/** The cells a box covers: per axis the lowest cell index and 1 or 2 cells. */
typedef struct slrt_noise_split {
  int dims;
  int pieces;     /**< product of cells[] */
  double cell[4]; /**< lowest covered cell index per axis (an integer) */
  int cells[4];   /**< 1 or 2 */
} slrt_noise_split;

/** Fills *s for the box [lo[k], hi[k]]; returns 0 when the box is not splittable
 *  (full range). */
static inline int slrt_noise_split_box(int dims, const double lo[], const double hi[],
                                       slrt_noise_split *s) {
  int k;
  s->dims = dims;
  s->pieces = 1;
  for (k = 0; k < dims; ++k) {
    double first, last;
    if (!(fabs(lo[k]) < 0x1p52 && fabs(hi[k]) < 0x1p52 && lo[k] <= hi[k]))
      return 0;
    first = floor(lo[k]);
    last = ceil(hi[k]) - 1.0;
    if (last < first)
      last = first;
    if (last - first > 1.0)
      return 0;
    s->cell[k] = first;
    s->cells[k] = last > first ? 2 : 1;
    s->pieces *= s->cells[k];
  }
  return 1;
}

/** Cell index along axis k for piece number `piece` (bit k of the piece number
 *  selects the upper cell when the axis has two). */
static inline double slrt_noise_piece_cell(const slrt_noise_split *s, int piece, int k) {
  int bit = 0, j;
  for (j = 0; j < k; ++j)
    piece /= s->cells[j];
  bit = piece % s->cells[k];
  return s->cell[k] + (double)bit;
}

/** Rigorous range [*tlo, *thi] subset of [0, 1] of x - cellIndex for x in
 *  [lo, hi] intersected with the cell [cellIndex, cellIndex + 1]. */
static inline void slrt_noise_piece_t(double lo, double hi, double cellIndex,
                                      double *tlo, double *thi) {
  double a = slrt_dn(lo - cellIndex), b = slrt_up(hi - cellIndex);
  *tlo = a > 0.0 ? a : 0.0;
  *thi = b < 1.0 ? b : 1.0;
  if (*tlo > *thi) /* only by rounding at a lattice line: keep a valid range */
    *tlo = *thi;
}

/** An enclosure of x whose nonzero endpoints are at least 2^-900 in magnitude: an
 *  endpoint in (-2^-900, 2^-900) moves outward to -+2^-900 (sound: the interval only
 *  grows, by a negligible amount). The outward rounding of rounding.h turns an exact
 *  0 into +-2^-1074; multiplying such subnormal endpoints costs a microcode assist of
 *  ~100 cycles on x86, which made the noise weights 10x slower. Used before every
 *  interval product in the noise code. */
static inline slrt_interval slrt_noise_ia_flush(slrt_interval x) {
  if (x.lo > -0x1p-900 && x.lo < 0x1p-900)
    x.lo = -0x1p-900;
  if (x.hi > -0x1p-900 && x.hi < 0x1p-900)
    x.hi = 0x1p-900;
  return x;
}

/** slrt_ia_mul on flushed operands (see slrt_noise_ia_flush). */
static inline slrt_interval slrt_noise_ia_mul(slrt_interval a, slrt_interval b) {
  return slrt_ia_mul(slrt_noise_ia_flush(a), slrt_noise_ia_flush(b));
}

/** slrt_ia_scale on a flushed operand (see slrt_noise_ia_flush). */
static inline slrt_interval slrt_noise_ia_scale(slrt_interval a, double k) {
  return slrt_ia_scale(slrt_noise_ia_flush(a), k);
}

/** The indices of the largest and second largest of w[0 .. n-1] (the first of equal
 *  ones; -1 when there are fewer than one / two): the two directions of an input set
 *  that slrt_noise_area_signed cuts. */
static inline void slrt_noise_two_largest(const double w[], int n, int *first,
                                          int *second) {
  int i, i0 = -1, i1 = -1;
  for (i = 0; i < n; ++i)
    if (i0 < 0 || w[i] > w[i0]) {
      i1 = i0;
      i0 = i;
    } else if (i1 < 0 || w[i] > w[i1])
      i1 = i;
  *first = i0;
  *second = i1;
}

/** The body of slrt_ia_lerp01 (noise_ia.c, where its error bound is derived), inline
 *  for the noise code's inner loops. */
static inline slrt_interval slrt_noise_lerp01(slrt_interval a, slrt_interval b,
                                              slrt_interval w) {
  double dl = b.lo - a.lo, dh = b.hi - a.hi;
  double pl = (dl >= 0 ? w.lo : w.hi) * dl, ph = (dh >= 0 ? w.hi : w.lo) * dh;
  slrt_interval r;
  r.lo = slrt_dn(slrt_dn(a.lo + pl) - fabs(pl) * 0x1p-51);
  r.hi = slrt_up(slrt_up(a.hi + ph) + fabs(ph) * 0x1p-51);
  if (!(r.lo <= r.hi))
    return slrt_ia_entire();
  return r;
}

#ifdef __cplusplus
}
#endif

#endif /* SLRT_NOISE_SPLIT_H */
