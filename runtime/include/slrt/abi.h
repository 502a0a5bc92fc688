/* slrt/abi.h -- the interface between C emitted by slc and the host that calls it.
 *
 * Every compiled shader exports ONE object of type slrt_shader_desc, named
 * `slc_shader_<name>` (and, for convenience when one shader is linked alone, the
 * alias `slc_shader` is NOT emitted: hosts look the symbol up by name). The
 * descriptor says what the shader is (name, kind, arithmetic mode), what it takes
 * (parameters with types, defaults, output flags and their offsets in the
 * shader's parameter block), which shading globals it reads and writes, whether it
 * needs the derivative streams, and how to run it (the entry point).
 *
 * Range modes (IA, AA; the "range modes" section below): the same descriptor with
 * eval NULL and eval_range set, a state per range type (slrt_ia_state,
 * slrt_aaK_state, slrt_aaf_state) filled from one area of parameter space, and
 * aa_symbols saying which affine type (docs/codegen.md, "The range ABI").
 *
 * Point mode (this header's state structs): the host fills one slrt_point_state
 * per shading point -- the globals of RSL (P, N, s, t, ...), the lights that reach
 * the point (the slrt_light_list of slrt/shading.h, also used by ambient(),
 * diffuse(), specular(), phong() and illuminance), the named coordinate systems as
 * matrices, and, when the descriptor's needs_derivs is set, the globals at the
 * neighbouring points (u + du, v) and (u, v + dv) from which Du, Dv, area,
 * calculatenormal and filterstep take their divided differences (RenderMan
 * semantics; see docs/codegen.md). It calls `eval(state, params)`; the shader
 * reads the globals it needs, writes Ci, Oi (surface), Cl (light), P, N
 * (displacement), ... back into state->g, and writes output parameters into the
 * parameter block.
 *
 * The parameter block is a plain C struct emitted with the shader; the host
 * allocates params_size bytes, calls init_params() to store the defaults, then
 * overrides parameters through the offsets of the parameter table.
 */
#ifndef SLRT_ABI_H
#define SLRT_ABI_H

#include "slrt/point.h"
#include "slrt/point_matrix.h"
#include "slrt/shading.h"
#include "slrt/spline.h"
#include "slrt/affine.h"
#include "slrt/interval.h"

#include <math.h>
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Version of this interface; bumped on every incompatible change. */
#define SLRT_ABI_VERSION 5

/** The RSL shader kinds. */
typedef enum slrt_shader_kind {
  SLRT_SURFACE = 0,
  SLRT_DISPLACEMENT,
  SLRT_LIGHT,
  SLRT_VOLUME,
  SLRT_IMAGER
} slrt_shader_kind;

/** The arithmetic a compiled shader evaluates in. */
typedef enum slrt_arith_mode {
  SLRT_MODE_POINT = 0,
  SLRT_MODE_IA,
  SLRT_MODE_AA
} slrt_arith_mode;

/** Base types of parameters. */
typedef enum slrt_type {
  SLRT_T_FLOAT = 0,
  SLRT_T_COLOR,
  SLRT_T_POINT,
  SLRT_T_VECTOR,
  SLRT_T_NORMAL,
  SLRT_T_MATRIX,
  SLRT_T_STRING
} slrt_type;

/** The shading globals, one bit each in the globals_read / globals_written masks
 *  (the order of ir/Globals.def's Abi rows, which the compiler numbers the bits
 *  by; codegen_tests checks that the two agree). */
typedef enum slrt_global_id {
  SLRT_G_P = 0, SLRT_G_N, SLRT_G_Ng, SLRT_G_I, SLRT_G_E, SLRT_G_s, SLRT_G_t,
  SLRT_G_u, SLRT_G_v, SLRT_G_du, SLRT_G_dv, SLRT_G_dPdu, SLRT_G_dPdv, SLRT_G_Cs,
  SLRT_G_Os, SLRT_G_Ci, SLRT_G_Oi, SLRT_G_L, SLRT_G_Cl, SLRT_G_Ol, SLRT_G_Ps,
  SLRT_G_alpha, SLRT_G_ncomps, SLRT_G_time, SLRT_G_dtime, SLRT_G_COUNT
} slrt_global_id;

/** One parameter of a shader. Defaults: `default_numbers` holds the floats in
 *  order (1 per float, 3 per triple, 16 per matrix, times the array length);
 *  strings use `default_string` (arrays of strings: not supported). */
typedef struct slrt_param_desc {
  const char *name;
  slrt_type type;
  int array_len;      /**< 0: not an array */
  int is_output;      /**< written by the shader */
  int is_varying;     /**< declared varying */
  size_t offset;      /**< byte offset in the parameter block */
  const double *default_numbers; /**< NULL for strings or no default */
  const char *default_string;    /**< NULL unless a string */
} slrt_param_desc;

/** The shading globals in point mode. Matrices and strings are not globals. */
typedef struct slrt_point_globals {
  slrt_vec3 P, N, Ng, I, E;
  double s, t, u, v, du, dv;
  slrt_vec3 dPdu, dPdv, Cs, Os, Ci, Oi, L, Cl, Ol, Ps;
  double alpha, ncomps, time, dtime;
} slrt_point_globals;

/** A named coordinate system: `to_current` maps points of the space to "current"
 *  space, `from_current` is its inverse (RenderMan row-vector matrices). */
typedef struct slrt_space {
  const char *name;
  slrt_matrix to_current, from_current;
} slrt_space;

/** Texture lookup callback: fills out[0..nchannels-1] for map `name` at (s, t);
 *  returns 0 when the map does not exist (the lookup then gives 0). */
typedef int (*slrt_texture_fn)(void *user, const char *name, int first_channel,
                               int nchannels, double s, double t, double *out);
/** Environment lookup callback in direction d. */
typedef int (*slrt_environment_fn)(void *user, const char *name, int first_channel,
                                   int nchannels, slrt_vec3 d, double *out);

/** Everything one point-mode evaluation reads and writes besides parameters. */
typedef struct slrt_point_state {
  slrt_point_globals g;
  /** The globals at (u + du, v) and (u, v + dv); required when the descriptor's
   *  needs_derivs is set (Du, Dv, area, calculatenormal, filterstep). */
  const slrt_point_globals *at_du, *at_dv;
  slrt_light_list lights;
  /** Named coordinate systems ("shader", "object", "world", "camera", ...);
   *  "current" needs no entry. */
  const slrt_space *spaces;
  int num_spaces;
  /** Camera-space depths of the clipping planes, for depth(). */
  double near_clip, far_clip;
  slrt_texture_fn texture;
  slrt_environment_fn environment;
  void *user;
  /** State of random(): any value; the host seeds it (e.g. per pixel) for
   *  reproducible noise. */
  unsigned long random_state;
} slrt_point_state;

/** The entry point of a point-mode shader. */
typedef void (*slrt_point_eval_fn)(slrt_point_state *state, void *params);

/** The one object a compiled shader exports. */
typedef struct slrt_shader_desc {
  int abi_version;            /**< SLRT_ABI_VERSION */
  const char *name;
  slrt_shader_kind kind;
  slrt_arith_mode mode;
  int num_params;
  const slrt_param_desc *params;
  size_t params_size;                  /**< bytes of the parameter block */
  void (*init_params)(void *params);   /**< stores every default */
  unsigned long globals_read;          /**< bit (1ul << slrt_global_id) */
  unsigned long globals_written;
  int needs_derivs;                    /**< at_du / at_dv must be filled */
  int uses_lighting;                   /**< illuminance/ambient/diffuse/... */
  slrt_point_eval_fn eval;             /**< point mode entry (NULL in ia/aa) */
  /** Range-mode entry (NULL in point mode): `state` is the slrt_ia_state (IA) or
   *  the slrt_aaK_state / slrt_aaf_state of aa_symbols (AA). */
  void (*eval_range)(void *state, void *params);
  /** AA: the bounded type's slot count K (2, 4, 8) or 0 for the full policy
   *  (slrt_aaf); -1 in point and IA mode. */
  int aa_symbols;
  /** Globals read at the shifted points (at_du / at_dv), same bits as
   *  globals_read; 0 when needs_derivs is 0. */
  unsigned long globals_shifted;
  /** AA: 1 when the type is the mixed form of aa_symbols' bounded type (slrt_amK:
   *  the form plus an interval hull, the state is slrt_amK_state); 0 otherwise. */
  int aa_mixed;
  /** How at_du / at_dv are read when needs_derivs: 0 (dd) they are the globals at
   *  the shifted points (u + du, v) and (u, v + dv); 1 (ad) they are the partial
   *  derivatives d/du and d/dv of the globals (globals_shifted lists which). */
  int deriv_mode;
} slrt_shader_desc;

/* ---- helpers the emitted point-mode code calls (abi_point.c) -------------- */

/** 1 when the strings are equal. */
int slrt_str_eq(const char *a, const char *b);
/** RSL transform(from, to, x) for a point (kind 0), vector (1) or normal (2);
 *  an unknown space name leaves x unchanged. */
slrt_vec3 slrt_space_transform(const slrt_point_state *st, const char *from,
                               const char *to, slrt_vec3 x, int kind);
/** RSL transform(to, m, x) by a matrix (kind as above). */
slrt_vec3 slrt_matrix_transform(slrt_matrix m, slrt_vec3 x, int kind);
/** RSL matrix division a / b = a * inverse(b). */
slrt_matrix slrt_m_div(slrt_matrix a, slrt_matrix b);
/** RSL ctransform for the emitted code: rgb result; unknown names keep c. */
slrt_vec3 slrt_ctransform_v(const char *from, const char *to, slrt_vec3 c);
/** RSL depth(P): camera-space z mapped to 0 at near_clip, 1 at far_clip (P is in
 *  "current" space, taken as camera space when no "camera" entry exists). */
double slrt_depth(const slrt_point_state *st, slrt_vec3 p);
/** Float / colour texture and environment lookups through the host callbacks
 *  (0 when there is no callback or no such map). */
double slrt_texture_f(const slrt_point_state *st, const char *name, int channel,
                      double s, double t);
slrt_vec3 slrt_texture_c(const slrt_point_state *st, const char *name, int channel,
                         double s, double t);
double slrt_environment_f(const slrt_point_state *st, const char *name, int channel,
                          slrt_vec3 d);
slrt_vec3 slrt_environment_c(const slrt_point_state *st, const char *name, int channel,
                             slrt_vec3 d);
/** illuminate(pos [, axis, angle]): sets *L = Ps - pos and returns whether the
 *  point is inside the cone (angle < 0: no cone). */
int slrt_illuminate_admit(slrt_vec3 ps, slrt_vec3 pos, slrt_vec3 axis, double angle,
                          slrt_vec3 *L);
/** RSL random(): uniform in [0, 1), from st->random_state (xorshift64*-style
 *  generator on the low 32 bits of the state, see abi_point.c). */
double slrt_random_f(slrt_point_state *st);
/** Three independent random() values. */
slrt_vec3 slrt_random_v3(slrt_point_state *st);
/** solar([axis, angle]): sets *L = axis (the direction light travels) and
 *  returns 1. */
int slrt_solar_admit(slrt_vec3 axis, double angle, slrt_vec3 *L);


/* ---- range modes (IA and AA): state, lights, helpers (abi_range.c) --------------
 *
 * Per range type T with triple T3 and function prefix P (IA: slrt_interval,
 * slrt_interval3, slrt_ia_; AA bounded: slrt_aaK, slrt_aaK_3, slrt_aaK_ for K = 2, 4,
 * 8; AA full: slrt_aaf, slrt_aaf_3, slrt_aaf_) this header declares
 *   P##globals  the point globals with range members (du, dv, ncomps, time, dtime
 *               stay double; E is a range that must be a single point: the eye does
 *               not move over an area, and the shader, whose IR treats E as uniform,
 *               reads its centre);
 *   P##light    one light as seen from the whole area: L (surface to light) and Cl
 *               as ranges, the ambient flag and the category (ambient lights' Cl
 *               must be single points too: RSL's ambient() is uniform);
 *   P##state    the globals, the shifted globals at_du / at_dv (required when
 *               needs_derivs; in AA with the same noise symbols e_u = slot 0,
 *               e_v = slot 1 as g), optionally the globals' differences over the
 *               steps delta_du / delta_dv (dd; NULL: not given), the lights, the
 *               named spaces, the clipping
 *               planes, and loop_cap_hits, which capped range loops increment;
 *               light shaders also write light_admit, the admission weight of
 *               their illuminate / solar (the host reads it to tell a light that
 *               surely reaches the area from one that may not, see
 *               docs/sampler.md, "Compiled light shaders in range modes");
 * and the helpers the emitted range code calls (see docs/codegen.md). The host
 * of the full policy calls slrt_aaf_reset() before it builds the inputs of an area
 * sample, never between the inputs and the shader (the shader draws fresh symbols
 * from the same counter).
 */
#define SLRT_RANGE_ABI_DECLARE(T, T3, PFX)                                                 \
  typedef struct PFX##globals {                                                           \
    T3 P, N, Ng, I, E;                                                                  \
    T s, t, u, v;                                                                       \
    double du, dv;                                                                      \
    T3 dPdu, dPdv, Cs, Os, Ci, Oi, L, Cl, Ol, Ps;                                       \
    T alpha;                                                                            \
    double ncomps, time, dtime;                                                         \
  } PFX##globals;                                                                         \
  typedef struct PFX##light {                                                             \
    T3 L, Cl;                                                                           \
    int isAmbient;                                                                      \
    const char *category;                                                               \
    /* The same light at the shifted points (u + du, v) and (u, v + dv) (deriv_mode \
       0), or the partial derivatives of L and Cl over the area (deriv_mode 1; the  \
       whole real line when the host has none), for a surface's derivatives of L  \
       and Cl inside illuminance (L or Cl in globals_shifted); else unset. As       \
       slrt_light_sample's (slrt/shading.h). */                                     \
    T3 at_du_L, at_du_Cl, at_dv_L, at_dv_Cl;                                            \
  } PFX##light;                                                                           \
  typedef struct PFX##state {                                                             \
    PFX##globals g;                                                                       \
    const PFX##globals *at_du, *at_dv;                                                    \
    const PFX##light *lights;                                                             \
    int num_lights;                                                                     \
    const slrt_space *spaces;                                                           \
    int num_spaces;                                                                     \
    double near_clip, far_clip;                                                         \
    unsigned long loop_cap_hits;                                                        \
    /* Light shaders: the admission weight of their illuminate / solar over the area   \
       (1 surely admitted, 0 surely not, else undecided), or-ed over the statements \
       by the emitted code; the host sets it to 0 before eval_range. */              \
    T light_admit;                                                                      \
    /* dd builds (deriv_mode 0), optional: the differences G(u + du, v) - G(u, v) and  \
       G(u, v + dv) - G(u, v) of the globals in the same fields (du, dv, ncomps, time, \
       dtime unused), enclosed jointly with g. The emitted code takes a global's     \
       divided-difference step from them instead of subtracting g from at_du (whose \
       independent error radii add in bounded AA). NULL: not given.                 \
       Version 5. */                                                                 \
    const PFX##globals *delta_du, *delta_dv;                                          \
  } PFX##state;                                                                           \
  /** Blend of triples by one weight (each component as PFX##blend). */                  \
  T3 PFX##v3_blend(T w, T3 a, T3 b);                                                      \
  /** The centre of a triple that is a single point (E). */                            \
  slrt_vec3 PFX##v3_centre(T3 a);                                                         \
  /** The sum of the ambient lights' Cl, single points, as slrt_ambient sums them (RSL's uniform ambient()). */    \
  slrt_vec3 PFX##ambient(const PFX##state *st);                                             \
  T3 PFX##diffuse(const PFX##state *st, T3 n);                                              \
  /* roughness and size are uniform doubles: the exponent 1 / roughness is the      \
     double point mode computes, and pow of a base straddling 0 by rounding stays  \
     bounded (PFX##powr clips the base to [0, inf)). */                             \
  T3 PFX##specular(const PFX##state *st, T3 n, T3 v, double roughness);                     \
  T3 PFX##phong(const PFX##state *st, T3 n, T3 v, double size);                             \
  T PFX##specularbrdf(T3 l, T3 n, T3 v, double roughness);                                \
  /** Weight of the illuminance cone test (1 surely in, 0 surely out). */              \
  T PFX##light_in_cone(const PFX##light *light, T3 axis, double angle);                     \
  int PFX##light_in_category(const PFX##light *light, const char *selector);                \
  /** illuminate(pos [, axis, angle]): *L = Ps - pos; returns the admission weight. */ \
  T PFX##illuminate_admit(T3 ps, T3 pos, T3 axis, double angle, T3 *L);                  \
  T PFX##solar_admit(T3 axis, double angle, T3 *L);                                       \
  T3 PFX##space_transform(const PFX##state *st, const char *from, const char *to, T3 x,     \
                        int kind);                                                      \
  T3 PFX##matrix_transform(slrt_matrix m, T3 x, int kind);                                \
  T PFX##depth(const PFX##state *st, T3 p);                                                 \
  /** filterstep(edge, s1, s2) over ranges: hull of the box-filtered step. */          \
  T PFX##filterstep_range(T edge, T s1, T s2);                                            \
  /** A range of random() ([0, 1]). */                                                 \
  T PFX##random_f(void);                                                                  \
  T3 PFX##random_v3(void);                                                                \
  /** texture/environment over an area: not supported, the whole real line. */        \
  T PFX##entire_f(void);                                                                  \
  T3 PFX##entire_v3(void);                                                                \
  /** spline(value, knots): rigorous over a range of value and knots. */                \
  T PFX##spline_f(slrt_spline_basis basis, T value, int n, const T *knots);            \
  T PFX##spline_fv(slrt_spline_basis basis, T value, int n, ...);                      \
  T3 PFX##spline_v3(slrt_spline_basis basis, T value, int n, const T3 *knots);         \
  T3 PFX##spline_v3v(slrt_spline_basis basis, T value, int n, ...);

SLRT_RANGE_ABI_DECLARE(slrt_interval, slrt_interval3, slrt_ia_)
SLRT_RANGE_ABI_DECLARE(slrt_aa2, slrt_aa2_3, slrt_aa2_)
SLRT_RANGE_ABI_DECLARE(slrt_aa4, slrt_aa4_3, slrt_aa4_)
SLRT_RANGE_ABI_DECLARE(slrt_aa8, slrt_aa8_3, slrt_aa8_)
SLRT_RANGE_ABI_DECLARE(slrt_aaf, slrt_aaf_3, slrt_aaf_)
SLRT_RANGE_ABI_DECLARE(slrt_am2, slrt_am2_3, slrt_am2_)
SLRT_RANGE_ABI_DECLARE(slrt_am4, slrt_am4_3, slrt_am4_)
SLRT_RANGE_ABI_DECLARE(slrt_am8, slrt_am8_3, slrt_am8_)

/** IA spellings of the AA names the emitter uses. */
static inline slrt_interval slrt_ia_const(double c) { return slrt_ia_point(c); }
static inline slrt_interval slrt_ia_range(slrt_interval x) { return x; }
static inline slrt_interval slrt_ia_divc(slrt_interval x, double k) {
  return slrt_ia_div(x, slrt_ia_point(k));
}
static inline slrt_interval slrt_ia_modc(slrt_interval x, double k) {
  return slrt_ia_mod(x, slrt_ia_point(k));
}
static inline slrt_interval3 slrt_ia3_const(double x, double y, double z) {
  return slrt_ia3_point(x, y, z);
}

#ifdef __cplusplus
}
#endif


/* ---- AA in emitted code: one type per translation unit ---------------------------
 * Emitted AA code defines SLRT_AA_K (2, 4, 8; 0 = full) before including this
 * header; slrt/affine_k.h then names the type slrt_aa / slrt_aa3, and the names
 * below map the ABI's and the affine noise's per-type names the same way. */
#ifdef SLRT_AA_K
#include "slrt/affine_k.h"
#include "slrt/noise_aa.h"
#define slrt_aa_globals SLRT_AA_SEL(globals)
#define slrt_aa_light SLRT_AA_SEL(light)
#define slrt_aa_state SLRT_AA_SEL(state)
#define slrt_aa_v3_blend SLRT_AA_SEL(v3_blend)
#define slrt_aa_v3_centre SLRT_AA_SEL(v3_centre)
#define slrt_aa_ambient SLRT_AA_SEL(ambient)
#define slrt_aa_diffuse SLRT_AA_SEL(diffuse)
#define slrt_aa_specular SLRT_AA_SEL(specular)
#define slrt_aa_phong SLRT_AA_SEL(phong)
#define slrt_aa_specularbrdf SLRT_AA_SEL(specularbrdf)
#define slrt_aa_light_in_cone SLRT_AA_SEL(light_in_cone)
#define slrt_aa_light_in_category SLRT_AA_SEL(light_in_category)
#define slrt_aa_illuminate_admit SLRT_AA_SEL(illuminate_admit)
#define slrt_aa_solar_admit SLRT_AA_SEL(solar_admit)
#define slrt_aa_space_transform SLRT_AA_SEL(space_transform)
#define slrt_aa_matrix_transform SLRT_AA_SEL(matrix_transform)
#define slrt_aa_depth SLRT_AA_SEL(depth)
#define slrt_aa_filterstep_range SLRT_AA_SEL(filterstep_range)
#define slrt_aa_random_f SLRT_AA_SEL(random_f)
#define slrt_aa_random_v3 SLRT_AA_SEL(random_v3)
#define slrt_aa_entire_f SLRT_AA_SEL(entire_f)
#define slrt_aa_entire_v3 SLRT_AA_SEL(entire_v3)
#define slrt_aa_spline_f SLRT_AA_SEL(spline_f)
#define slrt_aa_spline_fv SLRT_AA_SEL(spline_fv)
#define slrt_aa_spline_v3 SLRT_AA_SEL(spline_v3)
#define slrt_aa_spline_v3v SLRT_AA_SEL(spline_v3v)
#define slrt_aa_noise1 SLRT_AA_SEL(noise1)
#define slrt_aa_noise1_grad SLRT_AA_SEL(noise1_grad)
#define slrt_aa_noise3_grad SLRT_AA_SEL(noise3_grad)
#define slrt_aa_noise2 SLRT_AA_SEL(noise2)
#define slrt_aa_noise3 SLRT_AA_SEL(noise3)
#define slrt_aa_noise4 SLRT_AA_SEL(noise4)
#define slrt_aa_vnoise1 SLRT_AA_SEL(vnoise1)
#define slrt_aa_vnoise2 SLRT_AA_SEL(vnoise2)
#define slrt_aa_vnoise3 SLRT_AA_SEL(vnoise3)
#define slrt_aa_vnoise4 SLRT_AA_SEL(vnoise4)
#define slrt_aa_pnoise1 SLRT_AA_SEL(pnoise1)
#define slrt_aa_pnoise2 SLRT_AA_SEL(pnoise2)
#define slrt_aa_pnoise3 SLRT_AA_SEL(pnoise3)
#define slrt_aa_pnoise4 SLRT_AA_SEL(pnoise4)
#define slrt_aa_vpnoise3 SLRT_AA_SEL(vpnoise3)
#define slrt_aa_cellnoise1 SLRT_AA_SEL(cellnoise1)
#define slrt_aa_cellnoise2 SLRT_AA_SEL(cellnoise2)
#define slrt_aa_cellnoise3 SLRT_AA_SEL(cellnoise3)
#define slrt_aa_cellnoise4 SLRT_AA_SEL(cellnoise4)
#define slrt_aa_vcellnoise3 SLRT_AA_SEL(vcellnoise3)
#endif /* SLRT_AA_K */

#endif /* SLRT_ABI_H */
