// converge.hpp - lattice-convergence study of one case: every coefficient
// and derivative of every operating point on a sequence of lattices, the
// Richardson limit, the observed order and Roache's grid-convergence index.
//
// converge(case, lattices) runs analyze() on the case once per lattice, with
// only [lattice] chordwise x spanwise overridden (spacing, wake, flight,
// model all as in the case) and [derivatives] switched on (alpha always,
// flaps when the case has flaps; the case's step sizes). Lattices are given
// in any order and sorted coarse to fine by panel count.
//
// Method (Roache, "Verification and Validation in Computational Science and
// Engineering", 1998; the procedure of Celik et al., J. Fluids Eng. 130,
// 078001, 2008). Representative cell size h = 1/sqrt(chordwise x spanwise)
// (a 2-D lattice on the planform); refinement ratios r21 = h2/h1, r32 =
// h3/h2 with 1 the finest of the three finest lattices. With e21 = f2 - f1,
// e32 = f3 - f2 and s = sign(e32/e21), the observed order p solves
//   p = | ln|e32/e21| + ln((r21^p - s)/(r32^p - s)) | / ln r21
// (fixed-point iteration from the constant-ratio value; for r21 = r32 = r it
// is p = ln|e32/e21| / ln r). Richardson limit f_ext = (r21^p f1 - f2) /
// (r21^p - 1); GCI_fine = Fs |e21/f1| / (r21^p - 1), Fs = 1.25 for three or
// more lattices. Two lattices: p is not observable; p = kAssumedOrder (stated
// in kAssumedOrderReason) and Fs = 3.0 (Roache's two-grid factor).
//
// Verdict "in the asymptotic range": with four or more lattices the order
// observed on the next-coarser triple (2, 3, 4) must predict the finest
// pair's change: R = GCI_32 / (r21^p GCI_21), p from the triple (2, 3, 4),
// within 1 +- (Fs - 1) = 1 +- 0.25 (the error the safety factor 1.25 is
// meant to absorb). For r constant and the same p on both triples R = 1 up
// to f1/f2; with three lattices this ratio is 1 by construction (p comes
// from the same three values), so three lattices give at most "monotone,
// asymptotic range not verified". Oscillating (s < 0) or diverging (p < 0
// would be needed) sequences are "not in the asymptotic range" and get no
// limit. Changes below kRoundOffRel x |f| are round-off: "converged to
// round-off" with GCI 0.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "vlmfig/analysis.hpp"
#include "vlmfig/case.hpp"

namespace vlmfig {

struct LatticeSize {
  int chordwise = 0;
  int spanwise = 0;
  int panels() const { return chordwise * spanwise; }
};

// "8x8,16x16,32x32" (also "8x8 16x16"); throws InputError naming the item.
std::vector<LatticeSize> parse_lattice_list(const std::string& text);

inline constexpr double kSafetyFactorThree = 1.25;  // Roache: three or more grids
inline constexpr double kSafetyFactorTwo = 3.0;     // Roache: two grids
inline constexpr double kAsymptoticBand = kSafetyFactorThree - 1.0;
inline constexpr double kAssumedOrder = 1.0;
inline constexpr const char* kAssumedOrderReason =
    "two lattices cannot give an observed order; first order is assumed (the inverse-square-root "
    "leading-edge singularity of a thin wing, and the suction analogy's use of it, limit a vortex "
    "lattice on a delta to about first order in h), with Roache's two-grid safety factor 3";
// Relative change treated as round-off: the solves' round-off is ~ N eps /
// rcond (N panels <= 1e4, rcond >= 1e-6 on ordinary cases: 1e-12 .. 1e-10).
inline constexpr double kRoundOffRel = 1e-10;

enum class ConvergenceStatus {
  asymptotic,        // 4+ lattices, |R - 1| <= kAsymptoticBand
  not_asymptotic,    // 4+ lattices: R outside the band, or the coarser triple not monotone
  not_verified,      // 3 lattices, monotone (or 2 lattices)
  oscillatory,       // e32 / e21 < 0
  diverging,         // |e32| < |e21|: the change grows with refinement
  round_off,         // changes below round-off
  not_computed,      // a lattice failed or the quantity is undefined there
};
std::string to_string(ConvergenceStatus s);
// True for the statuses that count as "in the asymptotic range".
inline bool in_asymptotic_range(ConvergenceStatus s) {
  return s == ConvergenceStatus::asymptotic || s == ConvergenceStatus::round_off;
}

struct QuantityConvergence {
  std::string name;                          // "CL", "dCL_ddelta[0]", ...
  std::vector<std::optional<double>> values;  // per lattice, coarse to fine
  std::optional<double> limit;               // Richardson limit
  std::optional<double> order;               // observed (or assumed) p
  bool order_assumed = false;
  std::optional<double> order_coarse;        // p of the triple (2, 3, 4)
  std::optional<double> gci_fine;            // relative, of the finest value
  std::optional<double> gci_abs;             // gci_fine x |f1|
  std::optional<double> asymptotic_ratio;    // R
  double safety_factor = kSafetyFactorThree;
  ConvergenceStatus status = ConvergenceStatus::not_computed;
};

struct PointConvergence {
  std::size_t index = 0;
  OperatingPoint point;
  std::vector<WakeConvergence> wake;  // per lattice
  std::vector<double> rcond;          // per lattice
  std::vector<QuantityConvergence> quantities;
  // Every quantity in the asymptotic range (or converged to round-off).
  bool all_asymptotic() const;
};

struct ConvergenceStudy {
  std::string title;
  Variant variant = Variant::reference;
  Spacing spacing = Spacing::uniform;
  WakeModel wake = WakeModel::flat;
  std::vector<LatticeSize> lattices;  // coarse to fine
  std::vector<double> h;              // 1/sqrt(panels)
  double reference_chord = 1.0, moment_x = 0.0;
  std::vector<PointConvergence> points;
};

// Analyses one case on each lattice (at least two, distinct panel counts).
// Throws InputError when a lattice is refused by validate() (naming the
// lattice) or fewer than two lattices are given.
ConvergenceStudy converge(const Case& c, std::vector<LatticeSize> lattices);
// The same, calling `on_point(lattice, point, points)` after each operating
// point of each lattice (lattice 0-based coarse to fine, as the study orders them, `point`
// 1-based of `points`): the CLI's progress line and time estimate.
using ConvergeProgress = std::function<void(std::size_t lattice, std::size_t point, std::size_t points)>;
ConvergenceStudy converge(const Case& c, std::vector<LatticeSize> lattices, const ConvergeProgress& on_point);

// The default study of `vlmfig converge`: four lattices (the fewest with
// which the asymptotic-range test can be made), refined by 2 each way.
inline constexpr const char* kDefaultConvergeLattices = "4x4,8x8,16x16,32x32";

// The estimate for one sequence of values (coarse to fine, all present) on
// cell sizes h (same order). Exposed for tests against hand-made sequences.
QuantityConvergence estimate(const std::string& name, const std::vector<double>& values,
                             const std::vector<double>& h);

// Centre of pressure x in case units from CL and CM (CM about moment_x on
// chord cref, nose-up positive): x_cp = moment_x - CM cref / CL; empty when
// CL = 0.
std::optional<double> centre_of_pressure(double CL, double CM, double moment_x, double cref);

std::string write_convergence_json(const ConvergenceStudy& s);
std::string write_convergence_table(const ConvergenceStudy& s);
// Unit of a study quantity by its name: "1/deg" (derivatives), "1/rad"
// (Kp), "case length unit" (x_cp), else "1". The figure:
// plot::write_convergence_svg (vlmfig/plot/study_plots.hpp).
std::string quantity_unit(const std::string& name);

}  // namespace vlmfig
