// case.hpp - the typed, validated input of one analysis.
//
// Lengths are in the user's unit (root chord defaults to 1); angles carry
// their unit in the name. Axes: x aft along the root chord from the apex,
// y starboard, z up.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "vlmfig/model.hpp"
#include "vlmfig/surface_shape.hpp"

namespace vlmfig {

// variant_default: a case file left it out (effective_lattice resolves it;
// the lattice builders never see it).
enum class Spacing { uniform, cosine, variant_default };
enum class WakeModel { flat, relaxed };
enum class FlapEdge { trailing, leading };
// [planform] shape: the 1990 program's delta family (edges with cranks, the
// span follows from where the edges meet), a straight-tapered wing of given
// span (a rectangle when tip_chord = root_chord), or an elliptic wing with a
// straight unswept quarter-chord line.
enum class PlanformKind { delta, trapezoid, elliptic };

struct Planform {
  PlanformKind shape = PlanformKind::delta;
  double root_chord = 1.0;
  // trapezoid, elliptic: the full span b (tip to tip). delta: unused (0);
  // the span follows from the edges.
  double span = 0.0;
  // Leading-edge sweep Lambda from the y axis, root segment first (<= 10).
  // trapezoid: exactly one value, the sweep of the straight leading edge
  // (the TOML reader sets 0 when the key is absent). elliptic: not used.
  std::vector<double> leading_edge_sweep_deg{70.0};
  // Spanwise stations of the LE cranks (size = sweeps - 1).
  std::vector<double> leading_edge_crank_y;
  // Trailing-edge sweep (positive: TE moves aft outboard), root first.
  std::vector<double> trailing_edge_sweep_deg{0.0};
  std::vector<double> trailing_edge_crank_y;
  // delta: the chord of a cropped tip (0: pointed). trapezoid: the tip chord
  // (>= 0; = root_chord gives a rectangle). elliptic: must stay 0.
  double tip_chord = 0.0;
  // x of the tip trailing edge behind the root trailing edge (the listing's
  // CN). Derived from the trailing-edge polyline when absent.
  std::optional<double> notch_chord;
  double dihedral_deg = 0.0;
};

struct Flap {
  FlapEdge edge = FlapEdge::trailing;
  // Hinge line, inboard point first: {{x1, y1}, {x2, y2}} (half span, y >= 0).
  std::array<std::array<double, 2>, 2> hinge{};
  // Deflection(s), positive trailing-edge down / leading-edge down.
  std::vector<double> deflection_deg{0.0};
};

struct LatticeOptions {
  // A case file that leaves a key out gets the variant's default
  // (effective_lattice): chordwise / spanwise 0 (kLatticeVariantDefault)
  // and Spacing::variant_default stand for it until then. A Case built in
  // code keeps the listing's 5 x 4 uniform unless it sets them.
  int chordwise = 5;  // NCHORD
  int spanwise = 4;   // NSPAN (per half span)
  Spacing spacing = Spacing::uniform;
  // Cosine spacing: control points at the strip's middle in the Glauert
  // angle instead of its y-midpoint (set from
  // Model::cosine_control_points_glauert by the analysis; lattice.cpp).
  bool glauert_midpoint_control = false;
};

struct WakeOptions {
  WakeModel model = WakeModel::relaxed;
  int nodes = 10;             // NWAKE (the line has NWAKE+1 nodes)
  // WAKDEL (case length unit). Unset: the variant's default,
  // wake_node_spacing(): the listing's 0.2 root chords for legacy, 0.1 for
  // the reference (docs/variants.md: with 0.2 the traced step is longer
  // than the trailing edge's height at h/b 0.1, the ground safeguard holds
  // nodes and the wake cannot converge; 0.1 converges at alpha 10-30 deg,
  // and 0.05 changes CL by < 0.05 %).
  std::optional<double> node_spacing;
  double tolerance_deg = 0.01;
  // Solves at most (legacy truncates at NCOUNT = 2*max). Unset: the
  // variant's default, wake_max_iterations().
  std::optional<int> max_iterations;
  // Vortex-core radius of the wake-node velocities, root chords
  // (Model::wake_vortex_core; kernels.hpp kWakeCoreRadius).
  double core_radius = 0.05;
};

struct FlightOptions {
  std::vector<double> alpha_deg{24.0};
  std::vector<double> height_over_span;  // empty: free air
  // Flight-path angle gamma (positive climbing; a descent is negative), the
  // quasi-steady sink rate hdot/V = sin(gamma): the ground is inclined at
  // theta = alpha + gamma to the chord, not at alpha, so the wake, which
  // leaves along the free stream, leaves along the flight path relative to
  // the ground (a descending wing's wake lies above its own path), and the
  // image follows the ground (docs/pitch-rate.md). No effect in free air.
  double flight_path_deg = 0.0;
};

struct ReferenceOptions {
  double moment_x = 0.0;        // CMOM, x of the moment reference point
  std::optional<double> chord;  // CBAR; default root chord
};

struct DerivativeOptions {
  bool alpha = false;
  double alpha_step_deg = 0.5;
  bool flaps = false;
  double flap_step_deg = 0.5;
  // dCL/dqhat, dCM/dqhat per unit qhat = q c_ref / (2 V) (AVL's CLq, Cmq),
  // the rotation about (x = [reference] moment_x, z = 0) by the central
  // difference of the solves at qhat = -/+ pitch_rate_step (reference
  // variant only; docs/pitch-rate.md).
  bool pitch_rate = false;
  double pitch_rate_step = 0.01;
};

// [model] method: the engine. vortex_lattice is the VLM-FIG lattice;
// lifting_line the numerical lifting line of Phillips & Snyder (2000)
// (lifting_line.hpp, docs/lifting-line.md).
enum class Method { vortex_lattice, lifting_line };

// [section]: the 2-D section data of the lifting line (unused by the lattice).
struct SectionOptions {
  double lift_slope_per_rad = 6.283185307179586;  // 2 pi, thin-airfoil theory
  double zero_lift_alpha_deg = 0.0;
  // Multiplies the ideal (thin-airfoil) flap effectiveness of [[flaps]]
  // (hinge gap, viscous losses); 1 = ideal.
  double flap_efficiency = 1.0;
  // polar = "FILE.csv" (alpha_deg, CL[, CD, Cm]): as given, and the table
  // read from it (relative paths from the case file's directory). When set
  // it replaces lift_slope_per_rad and zero_lift_alpha_deg.
  std::string polar_file;
  std::vector<double> polar_alpha_deg, polar_CL, polar_CD, polar_Cm;
  bool has_polar() const noexcept { return !polar_alpha_deg.empty(); }
};

// The lifting line's formulation ([model] lifting_line; docs/lifting-line.md).
//  goates_hunsaker: Reid & Hunsaker's jointed horseshoes and blended
//    effective lifting line per control point, with Goates & Hunsaker's
//    swept sections (section frame normal to the lifting line, in-plane
//    dynamic pressure, zero-lift angle / cos(sweep)), as MachUpX implements
//    them: converges on swept wings.
//  phillips_snyder: the bound vortices on the kinked quarter-chord locus, the
//    section in the streamwise plane: does not converge on swept wings.
enum class LiftingLineFormulation { goates_hunsaker, phillips_snyder };
struct LiftingLineOptions {
  LiftingLineFormulation formulation = LiftingLineFormulation::goates_hunsaker;
  // MachUpX's grid.blending_distance (its default): the width of the blend
  // from the straight tangent line a control point sees to the true line.
  double blending_distance = 1.0;
};

struct Case {
  std::string title;
  Method method = Method::vortex_lattice;
  SectionOptions section;
  LiftingLineOptions lifting_line;  // [model] lifting_line
  Planform planform;
  std::vector<Flap> flaps;
  LatticeOptions lattice;
  WakeOptions wake;
  FlightOptions flight;
  ReferenceOptions reference;
  DerivativeOptions derivatives;
  SurfaceShape surface;  // camber and twist ([surface]); planar by default
  // Default: the reference variant (docs/variants.md); the 1990 program is
  // model_preset(Variant::legacy).
  Model model = model_preset(Variant::reference);
};

// One operating point of a sweep.
struct OperatingPoint {
  double alpha_deg = 0.0;
  std::optional<double> height_over_span;
  std::vector<double> flap_deflections_deg;  // one per Case::flaps entry
  // Quasi-steady pitch rate qhat = q c_ref / (2 V), nose-up positive, about
  // (x = [reference] moment_x, z = 0): only the pitch-rate derivatives set it
  // (pitch_rate.hpp); a sweep's points have 0.
  double pitch_rate_qhat = 0.0;
};

struct ValidationIssue {
  std::string key;      // dotted TOML key, e.g. "lattice.chordwise"
  std::string message;  // the rule broken (and by how much)
  std::string value;    // the offending value as a TOML literal ("75", "nan", "[0.9, 0.4]"); may be empty
};

// "key = value: message" (or "key: message" without a value), the form every
// bad-input error takes: "flaps[0].deflection_deg[1] = 75: must be within
// [-60, 60] degrees".
std::string describe(const ValidationIssue& issue);

// Shortest text that reads back as v ("0.1", "75", "nan", "inf", "-inf").
std::string format_number(double v);

// Default cap of the relaxed-wake iteration: the listing's NCMAX = 19 (10
// solves) for the legacy variant; for the reference variant a safety limit
// well above what ordinary lattices need (20 x 20 converges in 12, 40 x 40
// in 24, 80 x 80 in 31 solves), so that reaching it is a loud exception.
inline constexpr int kLegacyWakeMaxIterations = 10;
inline constexpr int kReferenceWakeMaxIterations = 60;
// c.wake.max_iterations, or the variant's default.
int wake_max_iterations(const Case& c) noexcept;
inline constexpr double kLegacyWakeNodeSpacing = 0.2;     // root chords (PANEL.FOR WAKDEL)
inline constexpr double kReferenceWakeNodeSpacing = 0.1;  // root chords
// c.wake.node_spacing, or the variant's default (times the root chord).
double wake_node_spacing(const Case& c) noexcept;

// The lattice a case runs on: what it gives, the rest from its variant.
// Legacy: the listing's 5 x 4 uniform (DATA.FOR). Reference: 24 x 24
// cosine, chosen by measurement (docs/converge.md, "The reference's
// default lattice"): on the examples' wings CL within 0.5 % and the
// potential flap derivatives within 2 % of their Richardson limits, about
// 0.1-0.3 s a point; the vortex moment converges more slowly (CM within
// 0.002 needs moment references near the centroid; issue 23).
inline constexpr int kLatticeVariantDefault = 0;
inline constexpr int kReferenceLatticeChordwise = 24;
inline constexpr int kReferenceLatticeSpanwise = 24;
LatticeOptions effective_lattice(const Case& c) noexcept;
// Whether each count was the variant's default (not given by the case).
bool lattice_counts_defaulted(const Case& c) noexcept;

// All problems of a case, each naming its key, its value and the rule.
// Empty = valid. Besides the per-key rules it checks the planform as a whole
// (cranks inside the span, trailing edge not crossing the leading edge, tip
// constructible), that every flap hinge point lies on the planform, and that
// the dense lattice fits in memory.
std::vector<ValidationIssue> validate(const Case& c);

// Cartesian product of the sweeps: flap deflections (outermost, first flap
// slowest), then height_over_span, then alpha_deg (innermost).
std::vector<OperatingPoint> operating_points(const Case& c);

}  // namespace vlmfig
