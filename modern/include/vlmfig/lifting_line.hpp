// lifting_line.hpp - the numerical lifting line (Phillips & Snyder 2000;
// on swept wings Reid & Hunsaker 2020 / Goates & Hunsaker's corrections, the
// default), in and out of ground effect; the second, independent engine.
//
// Model (docs/lifting-line.md):
//  - 2N sections over the span (N = [lattice] spanwise per half span), nodes
//    on the locus of quarter-chord points clustered by cosine in each half,
//    y = (b/2)(1 - cos t), t = i pi / N... as MachUpX does (root and tip both
//    resolved); control points at t = (i - 1/2) pi / N on the same locus.
//  - One horseshoe per section: bound segment node i -> node i+1, jointed
//    trailing legs (aft for kJointChords local chords, then to infinity
//    along the free stream).
//  - [model] lifting_line = "goates_hunsaker" (default): each control point
//    sees a blended effective lifting line, straight through itself (no
//    root-kink singularity), joints normal to the lifting line, the section
//    frame normal to the lifting line with the in-plane dynamic pressure and
//    dS the planform area. "phillips_snyder": the true kinked line, the
//    streamwise section, dS = c |dl| (docs/lifting-line.md).
//  - Lifting-line condition at every control point, nonlinear in the local
//    velocity V_i = V_inf + sum_j v_ij Gamma_j:
//      R_i = 2 |V_i x dl_i| Gamma_i - |V_ip,i|^2 CL_i(alpha_i) dS_i = 0,
//      alpha_i = atan2(V_i . u_n, V_i . u_a)
//    solved by Newton's method (analytic Jacobian) from the linearised
//    solution. The section lift CL_i is linear (lift slope, zero-lift angle,
//    parabolic camber: alpha_L0 = -2 m), or the polar table interpolated;
//    trailing-edge flaps by the thin-airfoil flap effectiveness (Phillips,
//    Mechanics of Flight, 2nd ed. 2010, sec. 1.7), times flap_efficiency.
//  - Ground: every horseshoe mirrored in the same ground plane as the
//    lattice's (images.hpp: parallel to the free stream, h below the root
//    trailing edge), with the opposite circulation sense.
//  - Forces: Kutta-Joukowski dF_i = rho Gamma_i V_i x dl_i (near field);
//    induced drag also in the Trefftz plane.
// Lengths in root chords inside, case units in the output; V_inf = 1.
#pragma once

#include <Eigen/Dense>
#include <filesystem>
#include <string>
#include <vector>

#include "vlmfig/analysis.hpp"
#include "vlmfig/case.hpp"
#include "vlmfig/planform.hpp"
#include "vlmfig/vec3.hpp"

namespace vlmfig {

// Joint length of the trailing legs, in local chords behind the quarter
// chord (MachUpX's default; lifting_line README).
inline constexpr double kJointChords = 0.15;
// Newton stops when the largest circulation change is below this fraction
// of the largest circulation (round-off of the 2N x 2N solve is ~1e-14).
inline constexpr double kNewtonTolerance = 1e-12;
inline constexpr int kNewtonMaxIterations = 50;
// Fewer sections per half span than this draw a resolution warning (the
// discretisation error of CL is then above ~0.1 %, docs/lifting-line.md).
inline constexpr int kLiftingLineMinSections = 20;
// [lattice] spanwise when a lifting-line case does not give it.
inline constexpr int kLiftingLineDefaultSections = 40;
// The sections per half span a case runs with: lattice.spanwise, or
// kLiftingLineDefaultSections when the case leaves it to the default
// (also when the method is chosen on the command line).
inline int lifting_line_sections(const Case& c) noexcept {
  return c.lattice.spanwise == kLatticeVariantDefault ? kLiftingLineDefaultSections : c.lattice.spanwise;
}
// The range the Goates-Hunsaker formulation is verified in
// (tests/lifting_line: converged and within the stated band of the lattice):
// aspect ratio >= 4 (below it Prandtl's hypothesis of a section lift set by
// the local angle fails: the chordwise load is not that of a 2-D section;
// Phillips & Snyder's own limit) and quarter-chord sweep within +-45 deg.
inline constexpr double kLiftingLineMinAspectRatio = 4.0;
inline constexpr double kLiftingLineMaxSweepDeg = 45.0;
// A quarter-chord locus swept by more than this is "swept" for the
// Phillips-Snyder warning (its root kink).
inline constexpr double kLiftingLineKinkDeg = 0.5;

struct LiftingLineSolution {
  PlanformGeometry planform;  // root chords
  // Full span, left tip to right tip, root chords.
  std::vector<Vec3> nodes;         // 2N + 1 on the quarter-chord locus
  std::vector<Vec3> control;       // 2N
  std::vector<double> chord;       // at the control points
  std::vector<double> area;        // dS_i = chord * |dl_i|
  std::vector<double> alpha_deg;   // effective section angle of attack
  std::vector<double> section_cl;  // at the local dynamic pressure
  std::vector<Vec3> velocity;      // V_i at the control points (V_inf = 1)
  Eigen::VectorXd gamma;           // circulation / (V_inf c_root)
  Eigen::VectorXd gamma_linear;    // the linearised solution
  Loads loads;
  LiftingLineRecord record;
  double rcond = 0.0;  // of the last Newton Jacobian (1-norm estimate)
};

// Throws AnalysisError / InputError like solve_point.
LiftingLineSolution solve_lifting_line(const Case& c, const OperatingPoint& op);

// The whole sweep with the lifting line (hooks: select and on_point).
Result analyze_lifting_line(const Case& c, const AnalysisHooks& hooks = {});

// Dispatch on c.method: analyze() for the vortex lattice, else the above.
Result analyze_case(const Case& c, const AnalysisHooks& hooks = {});

// Reads polar = FILE.csv into s (polar_alpha_deg, polar_CL, ...): a header
// line naming the columns alpha_deg, CL[, CD, Cm] (any order), '#'
// comments, at least two rows with alpha strictly increasing. Throws
// std::invalid_argument with the rule broken ("line 4: ..."), the caller
// names the key and value.
void load_polar(const std::filesystem::path& file, SectionOptions& s);

// The largest |sweep| of the quarter-chord locus over the span, degrees
// (the lifting line's bound vortices lie on it).
double quarter_chord_sweep_deg(const PlanformGeometry& g);

// Warnings for a lifting-line case (vlmfig run prints them on stderr): too
// few sections, the Phillips-Snyder formulation on a swept quarter-chord line
// (it does not converge there), and a wing outside the range the
// formulation is verified in (aspect ratio below 4, sweep beyond 45 deg:
// e.g. the delta wings, where the lattice is the engine to use). Empty for a
// vortex-lattice case.
std::vector<std::string> lifting_line_warnings(const Case& c);

// The rules of [section] and of the lifting line's inputs (validate()
// includes them): key, value, rule.
std::vector<ValidationIssue> lifting_line_issues(const Case& c);

}  // namespace vlmfig
