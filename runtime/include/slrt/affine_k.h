/* slrt/affine_k.h -- one affine type chosen by a macro, for emitted code.
 *
 * API: define SLRT_AA_K before including (2, 4 or 8 for the bounded types, 0 for the
 * full forms; default 4), and SLRT_AA_MIXED 1 for the mixed type slrt_amK of that K
 * (form plus interval hull; default 0). Then slrt_aa is the chosen type, slrt_aa3 its triple, and
 * slrt_aa_NAME / slrt_aa3_NAME are the functions of slrt/affine.h for that type, e.g.
 *   #define SLRT_AA_K 2
 *   #include "slrt/affine_k.h"
 *   slrt_aa z = slrt_aa_mul(x, y);          // slrt_aa2_mul
 * Only one K per translation unit; slrt/affine.h stays usable for the others.
 * slrt_aa_fresh exists for the bounded types only, and slrt_aa_condense takes a slot
 * mask there but a count of kept symbols for the full forms.
 * (Generated from the function list of affine_bounded_impl.h, affine_common_impl.h
 * and affine3_bounded_impl.h.)
 */
#ifndef SLRT_AFFINE_K_H
#define SLRT_AFFINE_K_H

#include "slrt/affine.h"

#ifndef SLRT_AA_K
#define SLRT_AA_K 4
#endif

#ifndef SLRT_AA_MIXED
#define SLRT_AA_MIXED 0
#endif

#if SLRT_AA_MIXED && SLRT_AA_K == 2
typedef slrt_am2 slrt_aa;
typedef slrt_am2_3 slrt_aa3;
#define SLRT_AA_SEL(name) slrt_am2_##name
#define SLRT_AA3_SEL(name) slrt_am2_3_##name
#elif SLRT_AA_MIXED && SLRT_AA_K == 4
typedef slrt_am4 slrt_aa;
typedef slrt_am4_3 slrt_aa3;
#define SLRT_AA_SEL(name) slrt_am4_##name
#define SLRT_AA3_SEL(name) slrt_am4_3_##name
#elif SLRT_AA_MIXED && SLRT_AA_K == 8
typedef slrt_am8 slrt_aa;
typedef slrt_am8_3 slrt_aa3;
#define SLRT_AA_SEL(name) slrt_am8_##name
#define SLRT_AA3_SEL(name) slrt_am8_3_##name
#elif SLRT_AA_MIXED
#error "SLRT_AA_MIXED needs SLRT_AA_K 2, 4 or 8"
#elif SLRT_AA_K == 2
typedef slrt_aa2 slrt_aa;
typedef slrt_aa2_3 slrt_aa3;
#define SLRT_AA_SEL(name) slrt_aa2_##name
#define SLRT_AA3_SEL(name) slrt_aa2_3_##name
#elif SLRT_AA_K == 4
typedef slrt_aa4 slrt_aa;
typedef slrt_aa4_3 slrt_aa3;
#define SLRT_AA_SEL(name) slrt_aa4_##name
#define SLRT_AA3_SEL(name) slrt_aa4_3_##name
#elif SLRT_AA_K == 8
typedef slrt_aa8 slrt_aa;
typedef slrt_aa8_3 slrt_aa3;
#define SLRT_AA_SEL(name) slrt_aa8_##name
#define SLRT_AA3_SEL(name) slrt_aa8_3_##name
#elif SLRT_AA_K == 0
typedef slrt_aaf slrt_aa;
typedef slrt_aaf_3 slrt_aa3;
#define SLRT_AA_SEL(name) slrt_aaf_##name
#define SLRT_AA3_SEL(name) slrt_aaf_3_##name
#else
#error "SLRT_AA_K must be 0 (full), 2, 4 or 8"
#endif

#define slrt_aa_abs SLRT_AA_SEL(abs)
#define slrt_aa_acos SLRT_AA_SEL(acos)
#define slrt_aa_add SLRT_AA_SEL(add)
#define slrt_aa_addc SLRT_AA_SEL(addc)
#define slrt_aa_and SLRT_AA_SEL(and)
#define slrt_aa_asin SLRT_AA_SEL(asin)
#define slrt_aa_atan SLRT_AA_SEL(atan)
#define slrt_aa_atan2 SLRT_AA_SEL(atan2)
#define slrt_aa_blend SLRT_AA_SEL(blend)
#define slrt_aa_ceil SLRT_AA_SEL(ceil)
#define slrt_aa_clamp SLRT_AA_SEL(clamp)
#define slrt_aa_condense SLRT_AA_SEL(condense)
#define slrt_aa_const SLRT_AA_SEL(const)
#define slrt_aa_cos SLRT_AA_SEL(cos)
#define slrt_aa_degrees SLRT_AA_SEL(degrees)
#define slrt_aa_div SLRT_AA_SEL(div)
#define slrt_aa_divc SLRT_AA_SEL(divc)
#define slrt_aa_entire SLRT_AA_SEL(entire)
#define slrt_aa_eq SLRT_AA_SEL(eq)
#define slrt_aa_exp SLRT_AA_SEL(exp)
#define slrt_aa_floor SLRT_AA_SEL(floor)
#define slrt_aa_fresh SLRT_AA_SEL(fresh)
#define slrt_aa_from_interval SLRT_AA_SEL(from_interval)
#define slrt_aa_ge SLRT_AA_SEL(ge)
#define slrt_aa_gt SLRT_AA_SEL(gt)
#define slrt_aa_hermite SLRT_AA_SEL(hermite)
#define slrt_aa_input SLRT_AA_SEL(input)
#define slrt_aa_inversesqrt SLRT_AA_SEL(inversesqrt)
#define slrt_aa_le SLRT_AA_SEL(le)
#define slrt_aa_lin SLRT_AA_SEL(lin)
#define slrt_aa_log SLRT_AA_SEL(log)
#define slrt_aa_log_base SLRT_AA_SEL(log_base)
#define slrt_aa_lt SLRT_AA_SEL(lt)
#define slrt_aa_max SLRT_AA_SEL(max)
#define slrt_aa_max0 SLRT_AA_SEL(max0)
#define slrt_aa_min SLRT_AA_SEL(min)
#define slrt_aa_mix SLRT_AA_SEL(mix)
#define slrt_aa_mod SLRT_AA_SEL(mod)
#define slrt_aa_modc SLRT_AA_SEL(modc)
#define slrt_aa_mul SLRT_AA_SEL(mul)
#define slrt_aa_ne SLRT_AA_SEL(ne)
#define slrt_aa_neg SLRT_AA_SEL(neg)
#define slrt_aa_not SLRT_AA_SEL(not)
#define slrt_aa_or SLRT_AA_SEL(or)
#define slrt_aa_pow SLRT_AA_SEL(pow)
#define slrt_aa_powi SLRT_AA_SEL(powi)
#define slrt_aa_powr SLRT_AA_SEL(powr)
#define slrt_aa_radians SLRT_AA_SEL(radians)
#define slrt_aa_radius SLRT_AA_SEL(radius)
#define slrt_aa_range SLRT_AA_SEL(range)
#define slrt_aa_range_within SLRT_AA_SEL(range_within)
#define slrt_aa_recip SLRT_AA_SEL(recip)
#define slrt_aa_round SLRT_AA_SEL(round)
#define slrt_aa_scale SLRT_AA_SEL(scale)
#define slrt_aa_sign SLRT_AA_SEL(sign)
#define slrt_aa_sin SLRT_AA_SEL(sin)
#define slrt_aa_smoothstep SLRT_AA_SEL(smoothstep)
#define slrt_aa_sqr SLRT_AA_SEL(sqr)
#define slrt_aa_sqrt SLRT_AA_SEL(sqrt)
#define slrt_aa_step SLRT_AA_SEL(step)
#define slrt_aa_sub SLRT_AA_SEL(sub)
#define slrt_aa_tan SLRT_AA_SEL(tan)
#define slrt_aa_weight SLRT_AA_SEL(weight)

#define slrt_aa3_add SLRT_AA3_SEL(add)
#define slrt_aa3_comp SLRT_AA3_SEL(comp)
#define slrt_aa3_const SLRT_AA3_SEL(const)
#define slrt_aa3_cross SLRT_AA3_SEL(cross)
#define slrt_aa3_distance SLRT_AA3_SEL(distance)
#define slrt_aa3_dot SLRT_AA3_SEL(dot)
#define slrt_aa3_faceforward SLRT_AA3_SEL(faceforward)
#define slrt_aa3_length SLRT_AA3_SEL(length)
#define slrt_aa3_make SLRT_AA3_SEL(make)
#define slrt_aa3_mul SLRT_AA3_SEL(mul)
#define slrt_aa3_neg SLRT_AA3_SEL(neg)
#define slrt_aa3_normalize SLRT_AA3_SEL(normalize)
#define slrt_aa3_reflect SLRT_AA3_SEL(reflect)
#define slrt_aa3_row SLRT_AA3_SEL(row)
#define slrt_aa3_scale SLRT_AA3_SEL(scale)
#define slrt_aa3_scalec SLRT_AA3_SEL(scalec)
#define slrt_aa3_sub SLRT_AA3_SEL(sub)
#define slrt_aa3_xform_normal SLRT_AA3_SEL(xform_normal)
#define slrt_aa3_xform_point SLRT_AA3_SEL(xform_point)
#define slrt_aa3_xform_vector SLRT_AA3_SEL(xform_vector)

#define slrt_aa3_splat SLRT_AA3_SEL(splat)
#define slrt_aa3_div SLRT_AA3_SEL(div)
#define slrt_aa3_min SLRT_AA3_SEL(min)
#define slrt_aa3_max SLRT_AA3_SEL(max)
#define slrt_aa3_clamp SLRT_AA3_SEL(clamp)
#define slrt_aa3_mix SLRT_AA3_SEL(mix)
#define slrt_aa3_mixv SLRT_AA3_SEL(mixv)

/* The emitter's point-mode names with the "slrt_aa_" prefix (slrt_v3_add ->
   slrt_aa_v3_add, slrt_dot -> slrt_aa_dot). */
#define slrt_aa_v3 slrt_aa3_make
#define slrt_aa_v3_splat slrt_aa3_splat
#define slrt_aa_v3_add slrt_aa3_add
#define slrt_aa_v3_sub slrt_aa3_sub
#define slrt_aa_v3_mul slrt_aa3_mul
#define slrt_aa_v3_div slrt_aa3_div
#define slrt_aa_v3_neg slrt_aa3_neg
#define slrt_aa_v3_scale slrt_aa3_scale
#define slrt_aa_v3_min slrt_aa3_min
#define slrt_aa_v3_max slrt_aa3_max
#define slrt_aa_v3_clamp slrt_aa3_clamp
#define slrt_aa_v3_mix slrt_aa3_mix
#define slrt_aa_v3_mixv slrt_aa3_mixv
#define slrt_aa_dot slrt_aa3_dot
#define slrt_aa_cross slrt_aa3_cross
#define slrt_aa_length slrt_aa3_length
#define slrt_aa_normalize slrt_aa3_normalize
#define slrt_aa_distance slrt_aa3_distance
#define slrt_aa_faceforward slrt_aa3_faceforward
#define slrt_aa_reflect slrt_aa3_reflect

#endif /* SLRT_AFFINE_K_H */
