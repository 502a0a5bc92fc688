//===- sampler/Displacement.h - a displacement shader before the surface -*- C++ -*-===//
//
// As in a RenderMan renderer, a displacement shader may run before the surface
// shader: it reads the surface's globals (P, N, Ng, s, t, u, v, dPdu, dPdv, du, dv,
// I, E, ...) and writes P and N, and the surface shader then sees the displaced P
// and N. slsample takes one with --displacement FILE (any arithmetic: it is built
// in the surface's). For each point (point mode) or cell (IA, AA) the host
//   1. fills the displacement's state as it would a surface's: the globals, and,
//      when the displacement's descriptor has needs_derivs, its at_du / at_dv
//      (the globals at the shifted points for deriv_mode 0, their partial
//      derivatives for deriv_mode 1), and for dd the host's differences of the
//      globals (delta_du, delta_dv: RangeShader.h) -- so calculatenormal(P) in the
//      displacement takes the divided differences (or derivatives) of the
//      displaced P it computes itself; no lights (RSL gives displacement shaders
//      none);
//   2. calls its entry point on a private copy of its parameter block;
//   3. takes back what it wrote of P and N: N always; P only under
//      DisplacementMode::Geometry (the surface moves: Ps = P and I = P - E follow
//      it), not under DisplacementMode::Bump (P is restored and only the normal
//      changes: bump mapping, what a renderer does with true displacement off, or
//      what dented.sl does on its own by writing only N).
//   Ng, dPdu and dPdv stay those of the undisplaced surface (the host has no
//   micropolygons to recompute a geometric normal from; a surface that needs the
//   displaced normal reads N).
// When the surface shader itself takes divided differences of globals the
// displacement changes (its globals_shifted has P, N, I or Ps and the
// displacement writes them), the displacement also runs at the shifted points
// (u + du, v) and (u, v + dv), each with its own shifted globals, so the surface's
// at_du / at_dv hold displaced values. The same under -deriv=ad would need the
// displacement's own derivatives, which compiled shaders do not export:
// displacementError refuses it, as it refuses geometry displacement with lights
// that read the surface point's derivatives (they evaluate the undisplaced
// surface at the shifted points).
//
// Range modes: the displacement is built in the surface's arithmetic (IA, or AA of
// the same policy, K and mixed flag, and the same loop cap). Bounded affine types
// give slots 2..K-1 to values of their own shader (DESIGN 11), so the P and N the
// displacement returns have those slots folded into their error radius
// (keepInputSymbols) before the surface, which gives the same slots to its own
// values, reads them; the full policy draws every symbol from one counter per
// sample and keeps them all. Loop-cap hits of the displacement count with the
// surface's.
//
//===----------------------------------------------------------------------===//

#ifndef SLC_SAMPLER_DISPLACEMENT_H
#define SLC_SAMPLER_DISPLACEMENT_H

#include "sampler/ShaderLoader.h"
#include "slrt/abi.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace slc::sampler {

struct Scene;

/// What the surface keeps of a displacement's outputs.
enum class DisplacementMode {
  Geometry, ///< P and N: the surface moves
  Bump,     ///< N only: P is restored
};

/// Parses "geometry" or "bump".
llvm::Expected<DisplacementMode> parseDisplacementMode(llvm::StringRef Text);

/// One build of a displacement shader with its parameters.
using DisplacementBuild = ShaderBuild;

/// A displacement shader of a scene (Scene::Displace): its point build (point
/// runs, and the point side of the soundness checks) and its build in the range
/// surface's arithmetic (range runs); either may be absent.
struct Displacement {
  DisplacementMode Mode = DisplacementMode::Geometry;
  std::optional<DisplacementBuild> Point, Range;
  /// The globals the surface sees changed: N, and P, I, Ps when P is kept.
  unsigned long changedGlobals(const slrt_shader_desc &Build) const;
};

/// Loads the displacement shader \p Path with the parameter assignments
/// \p Assignments ("name=value"): its point build when \p RangeSurface is null,
/// else its build in the arithmetic of the range surface of that descriptor (and
/// also the point build when \p AlsoPoint). Errors name the shader and the
/// arithmetic; a shader that is not a displacement shader is an error.
llvm::Expected<std::shared_ptr<const Displacement>>
loadDisplacement(const std::string &Path, const std::vector<std::string> &Assignments,
                 DisplacementMode Mode, const LoaderOptions &Base,
                 const slrt_shader_desc *RangeSurface, bool AlsoPoint = false);

/// Why the scene's displacement cannot feed the surface shader of descriptor
/// \p Surface ("" when it can, or when the scene has none): no build in the
/// surface's mode or arithmetic, derivatives of displaced globals under
/// -deriv=ad, or geometry displacement with lights that read the surface point's
/// derivatives (see the top of this file).
std::string displacementError(const Scene &Sc, const slrt_shader_desc &Surface);

/// Whether the surface of descriptor \p Surface reads, at its shifted points, a
/// global the displacement \p Build changes (then the displacement runs there too).
bool readsShiftedDisplaced(const Displacement &Disp, const DisplacementBuild &Build,
                           const slrt_shader_desc &Surface);

/// A value returned by a displacement, with the symbols only its own shader
/// knows folded into the error radius: bounded types keep slots 0 and 1 (e_u,
/// e_v); the full policy and intervals are returned unchanged.
inline slrt_interval keepInputSymbols(slrt_interval X) { return X; }
inline slrt_aaf keepInputSymbols(slrt_aaf X) { return X; }
inline slrt_aa2 keepInputSymbols(slrt_aa2 X) { return X; }
inline slrt_aa4 keepInputSymbols(slrt_aa4 X) { return slrt_aa4_condense(X, 0xCu); }
inline slrt_aa8 keepInputSymbols(slrt_aa8 X) { return slrt_aa8_condense(X, 0xFCu); }
inline slrt_am2 keepInputSymbols(slrt_am2 X) { return X; }
inline slrt_am4 keepInputSymbols(slrt_am4 X) { return slrt_am4_condense(X, 0xCu); }
inline slrt_am8 keepInputSymbols(slrt_am8 X) { return slrt_am8_condense(X, 0xFCu); }
template <class T3> T3 keepInputSymbols3(T3 V) {
  V.x = keepInputSymbols(V.x);
  V.y = keepInputSymbols(V.y);
  V.z = keepInputSymbols(V.z);
  return V;
}

/// A per-thread copy of a displacement's parameter block (the shader may write
/// output parameters; threads must not share them). Not the buffer the surface's
/// copy lives in.
void *displacementParamsCopy(const ParamBlock &Params);

} // namespace slc::sampler

#endif // SLC_SAMPLER_DISPLACEMENT_H
