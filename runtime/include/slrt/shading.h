/* slrt/shading.h -- the lighting interface of point-mode shading.
 *
 * The host (the sampler, or a test) fills one slrt_light_list per shading point:
 * for every light that reaches the point, the vector L from the surface point to
 * the light (not normalised, as RSL's L inside illuminance) and the colour Cl it
 * delivers, with a flag for ambient lights (lights without illuminate/solar, which
 * have no direction and only contribute to ambient()). The builtins below are the
 * RenderMan Interface 3.2 definitions written as loops over that list; an
 * illuminance cone of half-angle PI/2 around N admits a light when dot(L, N) > 0.
 * See docs/point-runtime.md.
 */
#ifndef SLRT_SHADING_H
#define SLRT_SHADING_H

#include "slrt/point.h"

#ifdef __cplusplus
extern "C" {
#endif

/** One light as seen from one shading point. */
typedef struct slrt_light_sample {
  slrt_vec3 L;          /**< surface point to light; ignored for ambient lights */
  slrt_vec3 Cl;         /**< colour arriving at the surface point */
  int isAmbient;        /**< nonzero: ambient light (no direction) */
  const char *category; /**< the light's __category (comma-separated), or NULL */
  /** What Du(L), Dv(Cl), ... inside illuminance read, filled when the surface's
   *  descriptor has needs_derivs and L or Cl in globals_shifted: with deriv_mode
   *  0 (divided differences) the same light at the shifted points (u + du, v) and
   *  (u, v + dv) of the surface, its L (surface to light; 0 where the light does
   *  not reach the shifted point) and Cl there; with deriv_mode 1 (ad) the partial
   *  derivatives d/du, d/dv of L and Cl (NaN when the host has none). */
  slrt_vec3 at_du_L, at_du_Cl, at_dv_L, at_dv_Cl;
} slrt_light_sample;

/** All lights for one shading point. `lights` may be NULL when count is 0. */
typedef struct slrt_light_list {
  const slrt_light_sample *lights;
  int count;
} slrt_light_list;

/** RSL ambient(): the sum of Cl over ambient lights. */
slrt_vec3 slrt_ambient(const slrt_light_list *lights);
/** RSL diffuse(N): sum of Cl * dot(normalize(L), normalize(N)) over non-ambient
 *  lights with dot(L, N) > 0. */
slrt_vec3 slrt_diffuse(const slrt_light_list *lights, slrt_vec3 n);
/** RSL specular(N, V, roughness): sum of Cl * specularbrdf(normalize(L), N, V,
 *  roughness) over non-ambient lights with dot(L, N) > 0. N and V normalised by
 *  the caller (as in RSL's standard shaders). */
slrt_vec3 slrt_specular(const slrt_light_list *lights, slrt_vec3 n, slrt_vec3 v,
                        double roughness);
/** RSL specularbrdf(L, N, V, roughness) = pow(max(0, dot(N, normalize(L + V))),
 *  1 / roughness) (the RI 3.2 definition; L normalised by the caller). */
double slrt_specularbrdf(slrt_vec3 l, slrt_vec3 n, slrt_vec3 v, double roughness);
/** RSL phong(N, V, size): with R = reflect(-normalize(V), normalize(N)), the sum
 *  of Cl * pow(max(0, dot(R, normalize(L))), size) over non-ambient lights with
 *  dot(L, N) > 0. */
slrt_vec3 slrt_phong(const slrt_light_list *lights, slrt_vec3 n, slrt_vec3 v,
                     double size);
/** Whether the light belongs to an illuminance category selector: "name" needs
 *  the light's comma-separated category list to contain name; "-name" needs it
 *  not to; NULL or "" admits every light. */
int slrt_light_in_category(const slrt_light_sample *light, const char *selector);
/** The illuminance(P, axis, angle) admission test for a non-ambient light: the
 *  angle between L and axis is at most `angle`, tested as
 *  dot(L, axis) >= cos(angle) |L| |axis|; angle == PI/2 (the double nearest)
 *  tests dot(L, axis) > 0, and angle >= PI admits every light. */
int slrt_light_in_cone(const slrt_light_sample *light, slrt_vec3 axis, double angle);

#ifdef __cplusplus
}
#endif

#endif /* SLRT_SHADING_H */
