// report/validation.hpp - comparison of the engines with each data set.
//
// Experiments (kind "experiment", pointed deltas, CL vs alpha): every row is
// run at its own alpha on the DATA.FOR lattice (5 x 4, 10 wake nodes,
// relaxed wake = VLM-FIG's normal mode) and, as a lattice-sensitivity row,
// on the port's largest lattice (10 x 9). Per-point tolerance
//   tol = CL_abs + |dCL/dalpha|_data * alpha_deg_abs + kExperimentAllowance * |CL|
// (data uncertainty from the data set's [uncertainty], model allowance
// stated in kExperimentAllowanceReason).
// Peer programs (VLM-SA, AVL): code-to-code, same lattice as the peer where
// the engine allows it, flat wake, tol = stated uncertainty + allowance.
// Closed form: the rows that are meaningful for a finite lattice.
// Rows matched by [[report_separately]] are compared but counted apart;
// [[exclude]] rows are listed with the rule that dropped them.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "vlmfig/converge.hpp"
#include "vlmfig/report/dataset.hpp"
#include "vlmfig/report/sim.hpp"

namespace vlmfig::report {

// AVL's CL is the lift of its near-field (attached-flow) forces: the normal
// force CN and the chordwise force CT (forward +) of the bound vortices,
// CL = CN cos a + CT sin a; AVL's Cm is the moment of those forces about
// the apex, for the flat plate (z = 0) the normal force's alone, i.e. our
// CM_p. Our CL_p = CN cos a (the Polhamus potential lift, no suction). The
// Fortran port reports no CT: with the free stream alone (eq. 2.25, the
// legacy variant) CN = sum W G and CT = CN tan a, so the attached-flow lift
// is CL_p / cos^2 a.
double avl_lift(const Loads& l, double alpha_deg);

inline constexpr double kExperimentAllowance = 0.05;
inline constexpr const char* kExperimentAllowanceReason =
    "5 % of CL: the 5 x 4 lattice's potential slope is 2.7 % above AVL's converged 20 x 20 value "
    "(validation_data/avl_3p40_delta70: 1.7858 vs 1.7388 per rad for the same lattice type), and "
    "the suction-analogy Kv moves 1-2 % with the lattice in VLM-SA (validation_data/vlmsa_vlmpc_delta); "
    "together about 5 % (project choice). The suction analogy is an attached-vortex model, so points "
    "past vortex migration/breakdown are reported separately, not covered by this allowance.";
inline constexpr double kPeerAllowanceKp = 0.03;
inline constexpr double kPeerAllowanceOther = 0.05;
inline constexpr const char* kPeerAllowanceReason =
    "code-to-code allowance (project choice): 3 % on Kp / CL_alpha (lattice and wake-length differences: "
    "AVL's 5 x 4 vs 20 x 20 slope differs 2.7 %; the 1990 wake ends 2.2 c0 behind the TE, QUIRKS.md Q4); "
    "5 % on Kv, CL, CM and ratios (suction-analogy implementations differ in where the induced angle is "
    "taken, QUIRKS.md Q5/Q6; CM arms differ, Q7). Added to the data set's stated uncertainty.";

// Discretisation error of one compared row (issue 13): the row's own
// quantity (its alpha, h/b, flap, computed exactly as for the comparison) on
// a triple of geometrically similar lattices (row_lattice_triple), the
// estimate of converge.hpp (Celik's observed order, Richardson limit) and
// the error of the value on the run's lattice:
//   run lattice the finest of the triple: Roache's GCI_fine, Fs 1.25;
//   run lattice the coarsest: Fs 1.25 x |f_run - f_ext|;
// without a limit (oscillating or diverging triple) or with an observed
// order outside [kRowOrderMin, kRowOrderMax]: Roache's two-lattice
// estimate of the run lattice and its neighbour, Fs 3, first order assumed.
struct RowDiscretisation {
  std::vector<LatticeSize> lattices;  // coarse to fine
  std::vector<double> values;         // of the row's quantity, per lattice
  bool run_is_finest = false;
  QuantityConvergence q;
  std::optional<double> error_abs;  // on the run's lattice
  std::string scheme;               // how error_abs was obtained
};

// The triple of a row whose run lattice is nc x ns: below kRowTripleFinerBelow
// panels (n, 2n, 3n): the run lattice is the coarsest (the 5 x 4 lattice has
// no coarser similar lattice); otherwise (n/2, 3n/4, n) rounded to the
// nearest integers: the run lattice is the finest (Roache's GCI_fine of the
// run lattice itself, and the report's generation time stays ~ the run's).
inline constexpr int kRowTripleFinerBelow = 64;
// Observed orders accepted for the Fs 1.25 estimate (the criterion of Eca &
// Hoekstra, J. Comput. Phys. 262, 2014, for methods of formal order 1 to 2):
// a vortex lattice on a wing with a singular leading edge is about first
// order (kAssumedOrderReason); an observed p below 0.5 makes r^p - 1 small
// and the estimate unbounded, one above 2 is faster than the method can
// be. Out of the range: the two-lattice estimate with Fs 3, p 1.
inline constexpr double kRowOrderMin = 0.5;
inline constexpr double kRowOrderMax = 2.0;
std::vector<LatticeSize> row_lattice_triple(int nc, int ns);
// The estimate for the values (coarse to fine) on the triple; error_abs
// empty when a value is missing.
RowDiscretisation row_discretisation(const std::vector<LatticeSize>& lattices,
                                     const std::vector<std::optional<double>>& values, int run_nc, int run_ns);

struct ComparedPoint {
  std::string group;  // statistics group (series id or quantity)
  std::string label;  // row description
  double x = 0.0;     // alpha or aspect ratio (the independent variable)
  double data = 0.0, model = 0.0, tol = 0.0;
  double data_unc = 0.0;  // the data set's stated uncertainty at this row (part of tol)
  bool separate = false;
  std::string separate_rule;  // reason index text when separate
  bool ok = false;            // model computed
  // Method baseline at this point (experiments: the suction-analogy formula
  // with VLM-SA's Kp, Kv for the same wing), when one is available.
  std::optional<double> baseline;
  std::optional<double> baseline_potential;  // its potential part Kp sin a cos^2 a
  // Experiments: Roache's two-lattice GCI of the engine's CL at this point
  // (Fs 3, first order assumed: converge.hpp), from the same set-up on the
  // lattice refined 2 x in each direction; the RMS verdict's margin.
  std::optional<double> gci;
  // Every modern-engine row: its own discretisation error (see
  // RowDiscretisation); the port's rows carry the legacy variant's (equal to
  // 1e-9). Empty for rows without a lattice (geometry identities).
  std::optional<RowDiscretisation> disc;
  // Wake state of the row's run: "flat" or residual and solves.
  std::string wake;
  // Compared (not separate), computed and |model - data| > tol.
  bool miss() const { return ok && !separate && std::fabs(model - data) > tol; }
  std::string reason;  // why, for a miss (never empty for a miss)
};

struct Stats {
  int n = 0;
  double rms = 0.0, max_abs = 0.0, bias = 0.0, max_rel = 0.0;
  double xmin = 0.0, xmax = 0.0;
  int within = 0;
};
Stats stats(const std::vector<const ComparedPoint*>& pts);

// The margin of an experiment's RMS over the method baseline's RMS is the
// engine's own discretisation error: the RMS over the same points of
// ComparedPoint::gci (issue 13; issue 4's fixed 0.005 had no source).

struct EngineRun {
  Engine engine = Engine::legacy;
  std::string setup;  // e.g. "5 x 4, relaxed wake (as listed)"
  bool available = true;
  std::string note;  // why not available / not run
  std::vector<ComparedPoint> points;
  // One-line verdict for the summary, and whether it is a pass.
  std::string verdict;
  bool pass = false;
};

struct DataSetComparison {
  const DataSet* ds = nullptr;
  std::string method;     // how it is compared
  std::string tolerance;  // how the tolerance is built
  std::string x_name = "alpha (deg)";
  std::string not_compared;  // non-empty: why no numeric comparison
  int rows = 0, excluded = 0, separate = 0;
  std::vector<int> excluded_by_rule, separate_by_rule;
  std::vector<EngineRun> runs;
  // The method baseline (empty: none), its RMS per statistics group over the
  // compared points, and the rule the verdict applies.
  std::string baseline_name;
  std::string verdict_rule;
};

// Pure in the Runner: call once with runner.set_collect(true), run_pending(),
// then again to get the numbers. `all` (every discovered data set) supplies
// the method baseline of an experiment: a peer data set with Kp and Kv of the
// same pointed deltas (VLM-SA).
DataSetComparison compare_dataset(const DataSet& ds, Runner& runner, const std::vector<DataSet>& all = {});

// Verdict of an experiment run: per aspect ratio, RMS over the compared
// points <= the baseline's RMS over the same points + margin (RMS of the
// points' two-lattice GCI).
struct BaselineCheck {
  std::string group;  // "A=1.0"
  int n = 0;
  double rms = 0.0, baseline_rms = 0.0, margin = 0.0;
  bool pass = false;
};
std::vector<BaselineCheck> baseline_checks(const EngineRun& run);

}  // namespace vlmfig::report
