// lattice.hpp - panels, bound/trailing points, control points, slopes; flaps.
//
// Source: GEOM (points), SLOPE (zero camber), FLAPLE/PERPLE and
// FLAPTE/PERPTE (flap deflection) of NASA CR-185572, App. B. Lengths in
// root chords. Index convention: panel (k, i), k chordwise 0..nchord-1 from
// the leading edge, i spanwise strip 0..nspan-1 from the root;
// flat index = k + nchord * i (the listing's CNDNS4/CNDNS2 order).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "vlmfig/case.hpp"
#include "vlmfig/planform.hpp"
#include "vlmfig/vec3.hpp"

namespace vlmfig {

struct Lattice {
  int nchord = 0;
  int nspan = 0;
  std::vector<double> strip_width;  // DELY per strip
  std::vector<double> strip_y;      // YCP(1, J): strip centre
  std::vector<double> strip_chord;  // streamwise chord at the strip centre
  // Chordwise positions, as fractions of the local chord from the leading
  // edge, of the bound vortices and control points, one per panel (flat
  // index): a lattice built around hinge lines has other fractions on each
  // strip. The reference suction (loads.hpp) reads the leading-edge
  // singularity from the first vortex relative to a 2-D flat plate on the
  // same chordwise lattice. Read them through the accessors below.
  std::vector<double> vortex_chord_fraction;
  std::vector<double> control_chord_fraction;
  std::vector<Vec3> control;        // XCP, YCP, ZCP
  std::vector<Vec3> left;           // XVLLFT, ...: bound vortex left end
  std::vector<Vec3> right;          // XVLRGT, ...: bound vortex right end
  std::vector<double> dzdx;         // DZDX at control points
  std::vector<Vec3> te_left;        // XTEL, YTEL, ZTEL per strip
  std::vector<Vec3> te_right;       // XTER, YTER, ZTER per strip

  std::size_t index(int k, int i) const noexcept {
    return static_cast<std::size_t>(k) + static_cast<std::size_t>(nchord) * static_cast<std::size_t>(i);
  }
  std::size_t size() const noexcept { return control.size(); }
  // Strip i's chordwise fractions, leading edge first (nchord entries).
  std::span<const double> vortex_fractions(int i) const noexcept {
    return {vortex_chord_fraction.data() + index(0, i), static_cast<std::size_t>(nchord)};
  }
  std::span<const double> control_fractions(int i) const noexcept {
    return {control_chord_fraction.data() + index(0, i), static_cast<std::size_t>(nchord)};
  }
};

// GEOM: undeflected planar lattice (uniform spacing reproduces the listing's
// repeated additions exactly; cosine spacing: chordwise 0.5(1-cos), spanwise
// strip edges at s*sin(pi/2 * i/nspan)).
Lattice build_lattice(const PlanformGeometry& g, const LatticeOptions& opt);

// A flap in root chords with its deflection (rad).
struct FlapInput {
  FlapEdge edge = FlapEdge::trailing;
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;  // hinge, inboard point first
  double deflection_rad = 0.0;
};

// Q17 (Model::dihedral_in_geometry): z += |y| tan(DI) for every point of
// the lattice (control points, bound-vortex ends, trailing-edge points).
// The plan positions, strip widths and slopes dz/dx stay: the sheared
// surface's normal is (-dz/dx, -tan DI, 1), the direction of the normal the
// influence assembly already uses (influence.hpp), so the dihedral is then
// consistently in the geometry, the images and the ground-height check.
void apply_dihedral(Lattice& lat, const PlanformGeometry& g);

// With m.dihedral_in_geometry, first apply_dihedral. Then FLAPLE, FLAPTE:
// legacy (Q16 false) lowers flapped points by (plan distance to hinge) *
// cos(DI) * sin(delta) and changes control-point slopes by
// -/+ tan(delta) cos(hinge sweep). m.flap_rotation_exact: each flapped point
// is rotated by delta about the hinge line (lying in the reference surface
// z = y tan DI with the dihedral in the geometry, z = 0 otherwise), so it
// keeps its distance to the hinge (it moves toward the hinge by
// DISTN (1 - cos delta) and down by DISTN sin delta); the control-point
// slope is that of the rotated surface (for a flat wing without dihedral
// the same -/+ tan(delta) cos(sweep); with dihedral tan(delta)/cos(DI) for
// an unswept hinge). Regions are tested on the undeflected plan positions.
// Trailing-edge points move only for nchord >= 5 unless the model says
// otherwise.
void deflect_flaps(Lattice& lat, const PlanformGeometry& g, std::span<const FlapInput> flaps,
                   const Model& m);

}  // namespace vlmfig
