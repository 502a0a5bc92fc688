/* slrt/affine.h -- rigorous affine arithmetic (AA) for emitted shaders.
 *
 * Two policies (docs/runtime-math.md section 4 and 5):
 *  bounded (fast default): types slrt_aa2, slrt_aa4, slrt_aa8 -- c + sum_{i<K} x[i] e_i
 *    + r e_err, passed by value, K slots fixed at compile time (slot i = compiler symbol
 *    i; slot 0 = e_u, slot 1 = e_v) and an AF1 error radius r for everything else.
 *    Triples: slrt_aa2_3, slrt_aa4_3, slrt_aa8_3.
 *  full (the paper's method): slrt_aaf, a sparse sorted list of (symbol, coefficient)
 *    with a fresh symbol per nonaffine operation, from slrt/affine_full.h.
 *  mixed: types slrt_am2, slrt_am4, slrt_am8 (triples slrt_amK_3) -- the bounded form
 *    of that K plus an interval hull, intersected in every range query and kept by
 *    interval arithmetic beside each operation (slrt/affine_mixed_impl.h): never wider
 *    than IA or the bounded form; same API as the bounded types, plus form(m) and
 *    from_form(f, h).
 *
 * API of the bounded family, shown for K = 4 (replace aa4 by aa2 / aa8):
 *   construction: slrt_aa4_const(c), _entire(), _input(c, h, slot), _from_interval(X)
 *   queries:      slrt_aa4_range(x) (hull), _range_within(x, X) (hull intersect X,
 *                 the mixed range), _radius(x)
 *   affine:       add sub neg addc(x,k) scale(x,k) divc(x,k) lin(x, slrt_lin)
 *   nonaffine:    mul sqr recip div sqrt inversesqrt exp log log_base(x,b) pow(x,y)
 *                 powr(x,double) powi(x,int) sin cos tan asin acos atan atan2(y,x)
 *                 abs sign floor ceil round max0 hermite mod(x,y) modc(x,k) min max
 *                 clamp(x,lo,hi) step(edge,x) smoothstep(e0,e1,x) mix(a,b,t)
 *                 radians degrees
 *   weights:      lt le gt ge eq ne (1/0 when the range of y - x decides, else
 *                 1/2 + 1/2 e_err), and or not, blend(w,a,b), weight(t,f)
 *   symbols:      condense(x, mask) (fold slots into r), fresh(x, slot) (r -> slot)
 *   triples:      slrt_aa4_3_make const comp add sub neg mul scale scalec dot cross
 *                 length normalize distance faceforward reflect xform_point
 *                 xform_vector xform_normal (slrt_mat4, see slrt/matrix.h)
 * slrt/affine_k.h maps slrt_aa / slrt_aa_NAME onto one of these types (SLRT_AA_K).
 * Every result encloses the true value for every value of the noise symbols, including
 * all rounding; a result that would be NaN or overflow is the entire line (r = inf).
 */
#ifndef SLRT_AFFINE_H
#define SLRT_AFFINE_H

#include "slrt/affine_approx.h"
#include "slrt/interval.h"
#include "slrt/matrix.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SLRT_AAK_K 2
#define SLRT_AAK_T slrt_aa2
#define SLRT_AAK(name) slrt_aa2_##name
#define SLRT_AAK_T3 slrt_aa2_3
#define SLRT_AAK3(name) slrt_aa2_3_##name
#include "slrt/affine_bounded_impl.h"
#include "slrt/affine_common_impl.h"
#include "slrt/affine3_bounded_impl.h"
#undef SLRT_AAK_K
#undef SLRT_AAK_T
#undef SLRT_AAK
#undef SLRT_AAK_T3
#undef SLRT_AAK3

#define SLRT_AMK_T slrt_am2
#define SLRT_AMK(name) slrt_am2_##name
#define SLRT_AMK_T3 slrt_am2_3
#define SLRT_AMK3(name) slrt_am2_3_##name
#define SLRT_AMB_T slrt_aa2
#define SLRT_AMB(name) slrt_aa2_##name
#include "slrt/affine_mixed_impl.h"
#undef SLRT_AMK_T
#undef SLRT_AMK
#undef SLRT_AMK_T3
#undef SLRT_AMK3
#undef SLRT_AMB_T
#undef SLRT_AMB

#define SLRT_AAK_K 4
#define SLRT_AAK_T slrt_aa4
#define SLRT_AAK(name) slrt_aa4_##name
#define SLRT_AAK_T3 slrt_aa4_3
#define SLRT_AAK3(name) slrt_aa4_3_##name
#include "slrt/affine_bounded_impl.h"
#include "slrt/affine_common_impl.h"
#include "slrt/affine3_bounded_impl.h"
#undef SLRT_AAK_K
#undef SLRT_AAK_T
#undef SLRT_AAK
#undef SLRT_AAK_T3
#undef SLRT_AAK3

#define SLRT_AMK_T slrt_am4
#define SLRT_AMK(name) slrt_am4_##name
#define SLRT_AMK_T3 slrt_am4_3
#define SLRT_AMK3(name) slrt_am4_3_##name
#define SLRT_AMB_T slrt_aa4
#define SLRT_AMB(name) slrt_aa4_##name
#include "slrt/affine_mixed_impl.h"
#undef SLRT_AMK_T
#undef SLRT_AMK
#undef SLRT_AMK_T3
#undef SLRT_AMK3
#undef SLRT_AMB_T
#undef SLRT_AMB

#define SLRT_AAK_K 8
#define SLRT_AAK_T slrt_aa8
#define SLRT_AAK(name) slrt_aa8_##name
#define SLRT_AAK_T3 slrt_aa8_3
#define SLRT_AAK3(name) slrt_aa8_3_##name
#include "slrt/affine_bounded_impl.h"
#include "slrt/affine_common_impl.h"
#include "slrt/affine3_bounded_impl.h"
#undef SLRT_AAK_K
#undef SLRT_AAK_T
#undef SLRT_AAK
#undef SLRT_AAK_T3
#undef SLRT_AAK3

#define SLRT_AMK_T slrt_am8
#define SLRT_AMK(name) slrt_am8_##name
#define SLRT_AMK_T3 slrt_am8_3
#define SLRT_AMK3(name) slrt_am8_3_##name
#define SLRT_AMB_T slrt_aa8
#define SLRT_AMB(name) slrt_aa8_##name
#include "slrt/affine_mixed_impl.h"
#undef SLRT_AMK_T
#undef SLRT_AMK
#undef SLRT_AMK_T3
#undef SLRT_AMK3
#undef SLRT_AMB_T
#undef SLRT_AMB

#ifdef __cplusplus
}
#endif

#include "slrt/affine_full.h"

#endif /* SLRT_AFFINE_H */
