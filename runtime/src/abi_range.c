/* abi_range.c -- the helpers that range-mode (IA and AA) shaders call: lighting
 * over range light lists, named-space and matrix transforms of range triples,
 * depth, the admission weights of illuminance / illuminate / solar, triple
 * blends, filterstep over ranges, and the conservative stand-ins for random(),
 * texture() and environment() (slrt/abi.h, docs/codegen.md).
 *
 * One body (SLRT_RANGE_ABI_DEFINE) is instantiated per range type: intervals and
 * the affine types slrt_aa2, slrt_aa4, slrt_aa8, slrt_aaf and the mixed slrt_am2,
 * slrt_am4, slrt_am8. It only calls the
 * type's own arithmetic (PFX##add, P3##dot, ...), so every result is as rigorous
 * as that arithmetic. A condition over an area becomes a weight (1 surely true, 0
 * surely false, else undecided) and a light whose admission is undecided enters
 * every sum through PFX##v3_blend, which contains both the sum with and without it.
 *
 * Matrices: RSL matrices (slrt_matrix) act on row vectors, slrt_mat4 on column
 * vectors, so the transform helpers transpose; normals use the inverse transpose
 * computed in double as in point mode (slrt_m_transform_normal).
 */
#include "slrt/abi.h"

#include <stdarg.h>
#include <string.h>

/* IA spellings of the few AA-only names the body uses. */
static slrt_interval slrt_ia_from_interval(slrt_interval x) { return x; }

/* Row-vector RSL matrix -> column-vector slrt_mat4 (the transpose). */
static slrt_mat4 to_mat4(slrt_matrix m) {
  slrt_mat4 a;
  int i, j;
  for (i = 0; i < 4; ++i)
    for (j = 0; j < 4; ++j)
      a.m[i][j] = m.m[j][i];
  return a;
}

/* The inverse of m's linear part as the column-vector matrix that maps normals
 * (n' = n inv^T in row form, i.e. n'_i = sum_j inv[i][j] n_j); 0 if singular. */
static int normal_mat4(slrt_matrix m, slrt_mat4 *out) {
  slrt_matrix a = m, inv;
  int i, j;
  for (i = 0; i < 3; ++i)
    a.m[i][3] = a.m[3][i] = 0.0;
  a.m[3][3] = 1.0;
  if (!slrt_m_inverse(a, &inv))
    return 0;
  for (i = 0; i < 4; ++i)
    for (j = 0; j < 4; ++j)
      out->m[i][j] = (i < 3 && j < 3) ? inv.m[i][j] : (i == j ? 1.0 : 0.0);
  return 1;
}

static const slrt_space *find_space_in(const slrt_space *spaces, int n, const char *name) {
  int i;
  for (i = 0; i < n; ++i)
    if (slrt_str_eq(spaces[i].name, name))
      return &spaces[i];
  return NULL;
}

#define SLRT_RANGE_ABI_DEFINE(T, T3, PFX, P3)                                            \
  T3 PFX##v3_blend(T w, T3 a, T3 b) {                                                   \
    return P3##make(PFX##blend(w, P3##comp(a, 0), P3##comp(b, 0)),                      \
                    PFX##blend(w, P3##comp(a, 1), P3##comp(b, 1)),                      \
                    PFX##blend(w, P3##comp(a, 2), P3##comp(b, 2)));                     \
  }                                                                                     \
  slrt_vec3 PFX##v3_centre(T3 a) {                                                      \
    return slrt_v3(slrt_ia_mid(PFX##range(P3##comp(a, 0))),                             \
                   slrt_ia_mid(PFX##range(P3##comp(a, 1))),                             \
                   slrt_ia_mid(PFX##range(P3##comp(a, 2))));                            \
  }                                                                                     \
  static T3 PFX##zero3(void) { return P3##make(PFX##const(0.0), PFX##const(0.0),        \
                                               PFX##const(0.0)); }                      \
  /* c + w * x: the sum with the light when w is surely 1, the blend otherwise. */      \
  static T3 PFX##accumulate(T3 c, T w, T3 x) {                                          \
    slrt_interval wr = PFX##range(w);                                                   \
    T3 s;                                                                               \
    if (wr.hi < 0.5)                                                                   \
      return c;                                                                         \
    s = P3##add(c, x);                                                                  \
    return wr.lo > 0.5 ? s : PFX##v3_blend(w, s, c);                                   \
  }                                                                                     \
  /* Each ambient Cl is a single point (the host checks): their doubles summed in  \
     the order of slrt_ambient give the point build's value exactly, where the     \
     centre of a rounded-outward sum could be an ulp off it. */                      \
  slrt_vec3 PFX##ambient(const PFX##state *st) {                                        \
    slrt_vec3 c = {0.0, 0.0, 0.0};                                                      \
    int i;                                                                              \
    for (i = 0; i < st->num_lights; ++i)                                                \
      if (st->lights[i].isAmbient) {                                                    \
        slrt_vec3 x = PFX##v3_centre(st->lights[i].Cl);                                 \
        c.x = c.x + x.x;                                                                \
        c.y = c.y + x.y;                                                                \
        c.z = c.z + x.z;                                                                \
      }                                                                                 \
    return c;                                                                           \
  }                                                                                     \
  T PFX##light_in_cone(const PFX##light *light, T3 axis, double angle) {                \
    T d = P3##dot(light->L, axis);                                                      \
    if (angle >= SLRT_PI)                                                               \
      return PFX##const(1.0);                                                           \
    if (angle == SLRT_PI / 2)                                                           \
      return PFX##gt(d, PFX##const(0.0));                                               \
    return PFX##ge(d, PFX##mul(PFX##const(cos(angle)),                                  \
                               PFX##mul(P3##length(light->L), P3##length(axis))));      \
  }                                                                                     \
  int PFX##light_in_category(const PFX##light *light, const char *selector) {           \
    slrt_light_sample s;                                                                \
    memset(&s, 0, sizeof s);                                                            \
    s.isAmbient = light->isAmbient;                                                     \
    s.category = light->category;                                                       \
    return slrt_light_in_category(&s, selector);                                        \
  }                                                                                     \
  /* The lights illuminance(P, N, PI/2) visits: non-ambient, dot(L, N) > 0. */           \
  static T PFX##lit_from(const PFX##light *light, T3 n) {                               \
    return light->isAmbient ? PFX##const(0.0) : PFX##light_in_cone(light, n, SLRT_PI / 2); \
  }                                                                                     \
  T3 PFX##diffuse(const PFX##state *st, T3 n) {                                         \
    T3 c = PFX##zero3(), nn = P3##normalize(n);                                         \
    int i;                                                                              \
    for (i = 0; i < st->num_lights; ++i) {                                              \
      const PFX##light *l = &st->lights[i];                                             \
      T w = PFX##lit_from(l, n);                                                        \
      if (PFX##range(w).hi < 0.5)                                                      \
        continue;                                                                       \
      c = PFX##accumulate(c, w, P3##scale(l->Cl, P3##dot(P3##normalize(l->L), nn)));    \
    }                                                                                   \
    return c;                                                                           \
  }                                                                                     \
  T PFX##specularbrdf(T3 l, T3 n, T3 v, double roughness) {                             \
    T3 h = P3##normalize(P3##add(l, v));                                                \
    return PFX##powr(PFX##max(PFX##const(0.0), P3##dot(n, h)), 1.0 / roughness);       \
  }                                                                                     \
  T3 PFX##specular(const PFX##state *st, T3 n, T3 v, double roughness) {                     \
    T3 c = PFX##zero3();                                                                \
    int i;                                                                              \
    for (i = 0; i < st->num_lights; ++i) {                                              \
      const PFX##light *l = &st->lights[i];                                             \
      T w = PFX##lit_from(l, n);                                                        \
      if (PFX##range(w).hi < 0.5)                                                      \
        continue;                                                                       \
      c = PFX##accumulate(                                                              \
          c, w, P3##scale(l->Cl, PFX##specularbrdf(P3##normalize(l->L), n, v, roughness))); \
    }                                                                                   \
    return c;                                                                           \
  }                                                                                     \
  T3 PFX##phong(const PFX##state *st, T3 n, T3 v, double size) {                             \
    T3 c = PFX##zero3();                                                                \
    T3 r = P3##reflect(P3##neg(P3##normalize(v)), P3##normalize(n));                    \
    int i;                                                                              \
    for (i = 0; i < st->num_lights; ++i) {                                              \
      const PFX##light *l = &st->lights[i];                                             \
      T w = PFX##lit_from(l, n);                                                        \
      if (PFX##range(w).hi < 0.5)                                                      \
        continue;                                                                       \
      T dp = PFX##max(PFX##const(0.0), P3##dot(r, P3##normalize(l->L)));                \
      c = PFX##accumulate(c, w, P3##scale(l->Cl, PFX##powr(dp, size)));                  \
    }                                                                                   \
    return c;                                                                           \
  }                                                                                     \
  T PFX##illuminate_admit(T3 ps, T3 pos, T3 axis, double angle, T3 *L) {                \
    T len;                                                                              \
    *L = P3##sub(ps, pos);                                                              \
    if (angle < 0)                                                                      \
      return PFX##const(1.0);                                                           \
    len = PFX##mul(P3##length(*L), P3##length(axis));                                   \
    /* point mode admits when |L||axis| == 0: or the two tests */                       \
    return PFX##or(PFX##eq(len, PFX##const(0.0)),                                       \
                   PFX##ge(P3##dot(*L, axis), PFX##mul(PFX##const(cos(angle)), len)));  \
  }                                                                                     \
  T PFX##solar_admit(T3 axis, double angle, T3 *L) {                                    \
    (void)angle;                                                                        \
    *L = axis;                                                                          \
    return PFX##const(1.0);                                                             \
  }                                                                                     \
  T3 PFX##matrix_transform(slrt_matrix m, T3 x, int kind) {                             \
    slrt_mat4 a;                                                                        \
    if (kind == 0) {                                                                    \
      a = to_mat4(m);                                                                   \
      return P3##xform_point(&a, x);                                                    \
    }                                                                                   \
    if (kind == 1) {                                                                    \
      a = to_mat4(m);                                                                   \
      return P3##xform_vector(&a, x);                                                   \
    }                                                                                   \
    if (!normal_mat4(m, &a))                                                            \
      return PFX##zero3();                                                              \
    return P3##xform_vector(&a, x);                                                     \
  }                                                                                     \
  T3 PFX##space_transform(const PFX##state *st, const char *from, const char *to, T3 x, \
                          int kind) {                                                   \
    const slrt_space *f = find_space_in(st->spaces, st->num_spaces, from);              \
    const slrt_space *t = find_space_in(st->spaces, st->num_spaces, to);                \
    if (f)                                                                              \
      x = PFX##matrix_transform(f->to_current, x, kind);                                \
    if (t)                                                                              \
      x = PFX##matrix_transform(t->from_current, x, kind);                              \
    return x;                                                                           \
  }                                                                                     \
  T PFX##depth(const PFX##state *st, T3 p) {                                            \
    T3 pc = PFX##space_transform(st, "current", "camera", p, 0);                        \
    return PFX##divc(PFX##addc(P3##comp(pc, 2), -st->near_clip),                        \
                     st->far_clip - st->near_clip);                                     \
  }                                                                                     \
  /* filterstep_range = clamp((hi - e) / (hi - lo), 0, 1) (lo, hi the sorted s1,      \
     s2; step(e, s) when they are equal): 1 when e <= lo surely, 0 when hi < e      \
     surely, else some value in [0, 1]. */                                             \
  T PFX##filterstep_range(T edge, T s1, T s2) {                                         \
    slrt_interval e = PFX##range(edge), a = PFX##range(s1), b = PFX##range(s2);         \
    if (e.hi <= slrt_min(a.lo, b.lo))                                                   \
      return PFX##const(1.0);                                                           \
    if (slrt_max(a.hi, b.hi) < e.lo)                                                    \
      return PFX##const(0.0);                                                           \
    return PFX##from_interval(slrt_ia_make(0.0, 1.0));                                  \
  }                                                                                     \
  T PFX##random_f(void) { return PFX##from_interval(slrt_ia_make(0.0, 1.0)); }          \
  T3 PFX##random_v3(void) {                                                             \
    return P3##make(PFX##random_f(), PFX##random_f(), PFX##random_f());                 \
  }                                                                                     \
  T PFX##entire_f(void) { return PFX##entire(); }                                       \
  T3 PFX##entire_v3(void) {                                                             \
    return P3##make(PFX##entire(), PFX##entire(), PFX##entire());                       \
  }

SLRT_RANGE_ABI_DEFINE(slrt_interval, slrt_interval3, slrt_ia_, slrt_ia3_)
SLRT_RANGE_ABI_DEFINE(slrt_aa2, slrt_aa2_3, slrt_aa2_, slrt_aa2_3_)
SLRT_RANGE_ABI_DEFINE(slrt_aa4, slrt_aa4_3, slrt_aa4_, slrt_aa4_3_)
SLRT_RANGE_ABI_DEFINE(slrt_aa8, slrt_aa8_3, slrt_aa8_, slrt_aa8_3_)
SLRT_RANGE_ABI_DEFINE(slrt_aaf, slrt_aaf_3, slrt_aaf_, slrt_aaf_3_)
SLRT_RANGE_ABI_DEFINE(slrt_am2, slrt_am2_3, slrt_am2_, slrt_am2_3_)
SLRT_RANGE_ABI_DEFINE(slrt_am4, slrt_am4_3, slrt_am4_, slrt_am4_3_)
SLRT_RANGE_ABI_DEFINE(slrt_am8, slrt_am8_3, slrt_am8_, slrt_am8_3_)

/* ---- spline over ranges ------------------------------------------------------
 * On one segment the spline is the cubic c0 t^3 + c1 t^2 + c2 t + c3 in the local
 * parameter t, c_i = sum_j B[i][j] K_j with the basis matrix B of spline.c (the
 * same doubles) and the segment's four knots K_j; RSL's linear basis is
 * K1 + (K2 - K1) t. When the parameter's range stays in one segment the cubic is
 * evaluated by Horner on the range type itself (t = value * segments - seg is
 * affine in value, so AA keeps the dependence); across segments each covered
 * segment is evaluated in IA over its part of t and the pieces are joined. */
static const double RangeCatmullRom[4][4] = {{-0.5, 1.5, -1.5, 0.5},
                                             {1.0, -2.5, 2.0, -0.5},
                                             {-0.5, 0.0, 0.5, 0.0},
                                             {0.0, 1.0, 0.0, 0.0}};
static const double RangeBSpline[4][4] = {{-1.0 / 6, 3.0 / 6, -3.0 / 6, 1.0 / 6},
                                          {3.0 / 6, -6.0 / 6, 3.0 / 6, 0.0},
                                          {-3.0 / 6, 0.0, 3.0 / 6, 0.0},
                                          {1.0 / 6, 4.0 / 6, 1.0 / 6, 0.0}};
static const double RangeBezier[4][4] = {{-1.0, 3.0, -3.0, 1.0},
                                         {3.0, -6.0, 3.0, 0.0},
                                         {-3.0, 3.0, 0.0, 0.0},
                                         {1.0, 0.0, 0.0, 0.0}};
static const double RangeHermite[4][4] = {{2.0, 1.0, -2.0, 1.0},
                                          {-3.0, -2.0, 3.0, -1.0},
                                          {0.0, 1.0, 0.0, 0.0},
                                          {1.0, 0.0, 0.0, 0.0}};
static const double RangeLinear[4][4] = {{0.0, 0.0, 0.0, 0.0},
                                         {0.0, 0.0, 0.0, 0.0},
                                         {0.0, -1.0, 1.0, 0.0},
                                         {0.0, 1.0, 0.0, 0.0}};

static const double (*range_basis(slrt_spline_basis b))[4] {
  switch (b) {
  case SLRT_SPLINE_BSPLINE: return RangeBSpline;
  case SLRT_SPLINE_BEZIER: return RangeBezier;
  case SLRT_SPLINE_HERMITE: return RangeHermite;
  case SLRT_SPLINE_LINEAR: return RangeLinear;
  default: return RangeCatmullRom;
  }
}

static int range_basis_step(slrt_spline_basis b) {
  return b == SLRT_SPLINE_BEZIER ? 3 : b == SLRT_SPLINE_HERMITE ? 2 : 1;
}

/** Most knots a range spline takes (more: the whole real line). */
#define SLRT_RANGE_SPLINE_MAX 256

#define SLRT_RANGE_SPLINE_DEFINE(T, PFX)                                               \
  static T PFX##spline_cubic(slrt_spline_basis basis, T t, const T *k) {              \
    const double(*b)[4] = range_basis(basis);                                          \
    T c[4], r;                                                                         \
    int i, j;                                                                          \
    for (i = 0; i < 4; ++i) {                                                          \
      c[i] = PFX##const(0.0);                                                          \
      for (j = 0; j < 4; ++j)                                                          \
        if (b[i][j] != 0.0)                                                            \
          c[i] = PFX##add(c[i], PFX##mul(PFX##const(b[i][j]), k[j]));                  \
    }                                                                                  \
    r = c[0];                                                                          \
    for (i = 1; i < 4; ++i)                                                            \
      r = PFX##add(PFX##mul(r, t), c[i]);                                              \
    return r;                                                                          \
  }                                                                                    \
  T PFX##spline_f(slrt_spline_basis basis, T value, int n, const T *knots) {          \
    int segs = slrt_spline_segments(basis, n), step = range_basis_step(basis);         \
    slrt_interval v, x, hull;                                                          \
    int s0, s1, seg, first = 1;                                                        \
    if (segs == 0)                                                                     \
      return PFX##entire();                                                            \
    value = PFX##clamp(value, PFX##const(0.0), PFX##const(1.0));                       \
    v = PFX##range(value);                                                             \
    x = slrt_ia_scale(v, (double)segs);                                                \
    s0 = (int)slrt_max(0.0, slrt_min(floor(x.lo), segs - 1.0));                        \
    s1 = (int)slrt_max(0.0, slrt_min(floor(x.hi), segs - 1.0));                        \
    if (s0 == s1) {                                                                    \
      T t = PFX##addc(PFX##scale(value, (double)segs), -(double)s0);                   \
      return PFX##spline_cubic(basis, t, knots + s0 * step);                           \
    }                                                                                  \
    hull = slrt_ia_point(0.0);                                                         \
    for (seg = s0; seg <= s1; ++seg) {                                                 \
      slrt_interval k[4], t = slrt_ia_intersect(slrt_ia_addc(x, -(double)seg),         \
                                                slrt_ia_make(0.0, 1.0));               \
      int j;                                                                           \
      for (j = 0; j < 4; ++j)                                                          \
        k[j] = PFX##range(knots[seg * step + j]);                                      \
      t = slrt_ia_spline_cubic(basis, t, k);                                           \
      hull = first ? t : slrt_ia_hull(hull, t);                                        \
      first = 0;                                                                       \
    }                                                                                  \
    return PFX##from_interval(hull);                                                   \
  }                                                                                    \
  T PFX##spline_fv(slrt_spline_basis basis, T value, int n, ...) {                     \
    T k[SLRT_RANGE_SPLINE_MAX];                                                        \
    va_list args;                                                                      \
    int i;                                                                             \
    if (n > SLRT_RANGE_SPLINE_MAX)                                                     \
      return PFX##entire();                                                            \
    va_start(args, n);                                                                 \
    for (i = 0; i < n; ++i)                                                            \
      k[i] = va_arg(args, T);                                                          \
    va_end(args);                                                                      \
    return PFX##spline_f(basis, value, n, k);                                          \
  }

#define SLRT_RANGE_SPLINE3_DEFINE(T, T3, PFX, P3)                                      \
  T3 PFX##spline_v3(slrt_spline_basis basis, T value, int n, const T3 *knots) {       \
    T k[3][SLRT_RANGE_SPLINE_MAX];                                                     \
    int i, c;                                                                          \
    if (n > SLRT_RANGE_SPLINE_MAX)                                                     \
      return PFX##entire_v3();                                                         \
    for (i = 0; i < n; ++i)                                                            \
      for (c = 0; c < 3; ++c)                                                          \
        k[c][i] = P3##comp(knots[i], c);                                               \
    return P3##make(PFX##spline_f(basis, value, n, k[0]),                              \
                    PFX##spline_f(basis, value, n, k[1]),                              \
                    PFX##spline_f(basis, value, n, k[2]));                             \
  }                                                                                    \
  T3 PFX##spline_v3v(slrt_spline_basis basis, T value, int n, ...) {                   \
    T3 k[SLRT_RANGE_SPLINE_MAX];                                                       \
    va_list args;                                                                      \
    int i;                                                                             \
    if (n > SLRT_RANGE_SPLINE_MAX)                                                     \
      return PFX##entire_v3();                                                         \
    va_start(args, n);                                                                 \
    for (i = 0; i < n; ++i)                                                            \
      k[i] = va_arg(args, T3);                                                         \
    va_end(args);                                                                      \
    return PFX##spline_v3(basis, value, n, k);                                         \
  }

SLRT_RANGE_SPLINE_DEFINE(slrt_interval, slrt_ia_)
SLRT_RANGE_SPLINE_DEFINE(slrt_aa2, slrt_aa2_)
SLRT_RANGE_SPLINE_DEFINE(slrt_aa4, slrt_aa4_)
SLRT_RANGE_SPLINE_DEFINE(slrt_aa8, slrt_aa8_)
SLRT_RANGE_SPLINE_DEFINE(slrt_aaf, slrt_aaf_)
SLRT_RANGE_SPLINE_DEFINE(slrt_am2, slrt_am2_)
SLRT_RANGE_SPLINE_DEFINE(slrt_am4, slrt_am4_)
SLRT_RANGE_SPLINE_DEFINE(slrt_am8, slrt_am8_)
SLRT_RANGE_SPLINE3_DEFINE(slrt_interval, slrt_interval3, slrt_ia_, slrt_ia3_)
SLRT_RANGE_SPLINE3_DEFINE(slrt_aa2, slrt_aa2_3, slrt_aa2_, slrt_aa2_3_)
SLRT_RANGE_SPLINE3_DEFINE(slrt_aa4, slrt_aa4_3, slrt_aa4_, slrt_aa4_3_)
SLRT_RANGE_SPLINE3_DEFINE(slrt_aa8, slrt_aa8_3, slrt_aa8_, slrt_aa8_3_)
SLRT_RANGE_SPLINE3_DEFINE(slrt_aaf, slrt_aaf_3, slrt_aaf_, slrt_aaf_3_)
SLRT_RANGE_SPLINE3_DEFINE(slrt_am2, slrt_am2_3, slrt_am2_, slrt_am2_3_)
SLRT_RANGE_SPLINE3_DEFINE(slrt_am4, slrt_am4_3, slrt_am4_, slrt_am4_3_)
SLRT_RANGE_SPLINE3_DEFINE(slrt_am8, slrt_am8_3, slrt_am8_, slrt_am8_3_)
