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
#include <string>
#include <vector>

#include "vlmfig/case.hpp"
#include "vlmfig/planform.hpp"
#include "vlmfig/surface_shape.hpp"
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

  // ---- A lattice built around the flaps (build_fitted_lattice) ----------
  // Empty for the listing's lattice (build_lattice).
  // Leading corners of each panel on its strip's left and right edges: the
  // panel spans [corner(k), corner(k+1)] (the trailing-edge point after the
  // last), its bound vortex at 1/4 of that, its control point at 3/4.
  std::vector<Vec3> corner_left, corner_right;
  // 1 where the panel's leading edge line is a hinge line (k > 0): the
  // trailing legs from bound vortex k-1 to k bend there, through the
  // panel's leading corners, so that every leg segment lies on one facet
  // of the deflected surface (influence.hpp).
  std::vector<unsigned char> knee;
  // Index (in the case's flap order) of the flap whose surface the panel is
  // part of, -1 for none.
  std::vector<int> panel_flap;
  // Unit normals at the control points (the listing's orientation,
  // (cos DI sin d, sin DI cos d, -cos DI cos d) for an undeflected panel),
  // set by deflect_fitted_flaps: a rotated flap's normal is the rotated
  // normal, with its spanwise part (a swept hinge). Empty: the assembly
  // forms the listing's normals from dzdx.
  std::vector<Vec3> normal;
  // Points of the physically deflected wing that the lattice does not
  // place there (the linear model keeps a flap in the wing's plane): the
  // exact rotation's trailing-edge and control points of every flapped
  // strip, for the ground-clearance check. Empty otherwise.
  std::vector<Vec3> clearance;
  // What the builder changed from the requested lattice (e.g. more strips
  // than asked, to give every spanwise part one); empty when nothing.
  std::vector<std::string> notes;

  std::size_t index(int k, int i) const noexcept {
    return static_cast<std::size_t>(k) + static_cast<std::size_t>(nchord) * static_cast<std::size_t>(i);
  }
  std::size_t size() const noexcept { return control.size(); }
  // Sets nchord, nspan and sizes the listing's arrays (points, slopes zero).
  void allocate(int nc, int ns);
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

// ---- The lattice built around the flaps (Model::flaps_in_lattice) --------
//
// Spanwise: a strip edge at the root, the tip, every flap side edge (y1,
// y2: streamwise side edges for trailing- and leading-edge flaps) and every
// planform crank the lattice follows; the `spanwise` strips are shared out
// between these parts in proportion to their width in the spacing's
// parameter (y/s uniform; asin(y/s) 2/pi cosine), each part at least one
// strip. Within a part: uniform, or cosine clustered toward each end that is
// a wing or flap edge (the root is a symmetry plane: sine clustering toward
// the outer end only, the listing's cosine lattice when there are no
// flaps), control points at the Glauert-angle midpoints
// (opt.glauert_midpoint_control) or the y-midpoints.
// Chordwise: on each strip the hinge lines of the flaps that span it divide
// the chord into parts; the `chordwise` panels are shared out between the
// parts in proportion to their chord fraction in the spacing's parameter
// (x/c uniform; acos(1 - 2x/c)/pi cosine), taken at the flap's mid-span so
// that every strip of a flap has the same count, each part at least one
// panel; within a part uniform, or full cosine (clustered at the leading
// edge, the hinge and the trailing edge). A panel's edges at the strip's
// side edges lie on the hinge line, so no panel straddles a hinge and no
// strip a side edge. A strip spanned by no flap has one part.
Lattice build_fitted_lattice(const PlanformGeometry& g, const LatticeOptions& opt, std::span<const FlapInput> flaps,
                             bool cranks_are_edges = true);

// Deflection on a fitted lattice: every panel of flap f (Lattice::panel_flap)
// has its normal rotated by the deflection about the hinge line (lying in
// the reference surface z = y tan_dihedral); with `exact` its points
// (control point, bound-vortex ends, leading corners; the strip's
// trailing-edge points when its last panel is on a trailing-edge flap) are
// rotated with it (a rigid plane facet; the wake leaves the deflected
// trailing edge), otherwise they stay (the linear model, AVL's). Each
// streamwise section turns about its hinge point in its own plane y =
// const, so that points keep their span station (on the rigid facet). A
// side edge bordering a strip off the flap is sealed (exact): the flap's
// points on that strip edge stay on the fixed surface, so the edge strip is
// warped across its width (its normal from its corners); the warp narrows
// with the strips. dzdx is
// set to -n_x / n_z of the normal. Free air, flat wing: the two models
// differ by O(delta^2) (a displacement dz of a vortex in the wing's plane
// changes the normal wash in that plane by O(dz^2)); in ground effect by
// O(delta c_f / h) through the image.
void deflect_fitted_flaps(Lattice& lat, const PlanformGeometry& g, std::span<const FlapInput> flaps, bool exact,
                          bool dihedral_in_geometry);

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

// The case's flaps in root chords with one deflection each (degrees).
std::vector<FlapInput> flap_inputs(const Case& c, std::span<const double> deflections_deg);

// The lattice stage: the listing's lattice (build_lattice, camber and twist,
// deflect_flaps) or, with m.flaps_in_lattice, the fitted one
// (build_fitted_lattice, camber and twist, deflect_fitted_flaps).
Lattice make_lattice(const PlanformGeometry& g, const LatticeOptions& opt, const SurfaceShape& surface,
                     std::span<const FlapInput> flaps, const Model& m);

}  // namespace vlmfig
