// analysis.hpp - analyze(Case) -> Result: the one orchestrator.
//
// Data flow: case -> planform -> lattice (with flaps) -> wake -> influence
// -> solve -> loads (potential, suction analogy) -> result, iterated over
// the wake as TOO.FOR's main loop does (phase 1: assemble and solve; phase
// 2: wake velocities, relaxation, convergence test).
//
// Result axes and references: body axes (x aft from the apex along the root
// chord, y starboard, z up); coefficients on the planform area S; CM
// positive nose-up, on Result::reference_chord about x = Result::moment_x;
// geometry in the case's length unit; angles in degrees.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "vlmfig/case.hpp"
#include "vlmfig/lattice.hpp"
#include "vlmfig/lifting_line_record.hpp"
#include "vlmfig/loads.hpp"
#include "vlmfig/planform.hpp"
#include "vlmfig/wake.hpp"

namespace vlmfig {

class AnalysisError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A problem of the input found only while building the geometry (e.g. a wing
// that touches the ground at that height and alpha): the CLI exits with 2.
class InputError : public AnalysisError {
 public:
  using AnalysisError::AnalysisError;
};

struct GeometrySummary {
  double span = 0.0;
  double area = 0.0;
  double aspect_ratio = 0.0;
  double mean_chord = 0.0;  // S / b
};

struct Derivatives {
  std::optional<double> dCL_dalpha_per_deg;
  std::optional<double> dCM_dalpha_per_deg;
  std::vector<double> dCL_ddelta_per_deg;  // one per flap
  std::vector<double> dCM_ddelta_per_deg;
  // Per unit qhat = q c_ref / (2 V) ([derivatives] pitch_rate; AVL's CLq, Cmq).
  std::optional<double> dCL_dqhat;
  std::optional<double> dCM_dqhat;
};

struct PointResult {
  std::size_t index = 0;  // position in the case's sweep order (operating_points)
  OperatingPoint point;
  Loads loads;
  WakeConvergence wake;
  std::optional<Derivatives> derivatives;
  double rcond = 0.0;  // reciprocal 1-norm condition estimate of the last factorisation
  std::optional<LiftingLineRecord> lifting_line;  // [model] method = "lifting_line" only
};

// The lattice a vortex-lattice result ran on (effective_lattice) and
// whether its counts were the variant's default.
struct LatticeUsed {
  int chordwise = 0;
  int spanwise = 0;
  Spacing spacing = Spacing::uniform;
  bool variant_default = false;
};

struct Result {
  Variant variant = Variant::legacy;
  std::string solver = "modern";
  Method method = Method::vortex_lattice;  // the engine ([model] method)
  GeometrySummary geometry;
  double reference_area = 0.0;   // = geometry.area
  double reference_chord = 1.0;  // CBAR, case units
  double moment_x = 0.0;         // CMOM, case units
  std::optional<LatticeUsed> lattice;  // the vortex lattice's (not the lifting line's, not the Fortran port's)
  std::vector<PointResult> points;
};

// Wall time of each phase of one operating point, summed over its wake
// iterations (benchmarks, reports/performance.md).
struct PhaseTimes {
  double influence_s = 0.0;        // influence-matrix assembly
  double factorisation_s = 0.0;    // LU factorisations
  double solve_s = 0.0;            // triangular solves and refinement
  double wake_velocities_s = 0.0;  // induced velocities at the wake stations
  double wake_update_s = 0.0;      // node moves and the convergence test
  double loads_s = 0.0;            // suction-analogy velocities and loads
  int factorisations = 0;
  int refinement_steps = 0;        // preconditioned corrections (solver.hpp refine)
};

// Everything computed for one operating point (for tests and diagnostics).
struct PointSolution {
  PlanformGeometry planform;  // root chords
  Lattice lattice;            // root chords, deflected
  Wake wake;                  // final wake geometry
  Eigen::VectorXd gamma;      // circulation, flat index k + nchord*i
  Loads loads;
  WakeConvergence wake_record;
  double rcond = 0.0;         // of the last factorisation
  PhaseTimes times;
};

// Factorisations that can be reused between operating points. With a flat
// wake in free air (and no alpha-dependent wake closure) the influence
// matrix does not depend on alpha, so an alpha sweep, and the alpha
// derivative, factor once per flap setting and solve several right-hand
// sides against it.
class FactorizationCache;

// Called after every solve of a point's wake iteration (iteration = 1, 2,
// ...) with the geometry and wake the circulation was solved with.
using SolveObserver =
    std::function<void(int iteration, const Lattice& lattice, const Wake& wake, const Eigen::VectorXd& gamma)>;

// Called after every wake pass of a point with a relaxed wake (pass = 1,
// 2, ...; the pass's solve came first): the largest node-direction change of
// the pass in degrees (the residual WakeConvergence::residual_deg reports
// for the last pass) and whether the wake passed the convergence test.
using WakePassObserver = std::function<void(int pass, double residual_deg, bool converged)>;

// Optional hooks of analyze (sweeps: sharding, resume, progress, views).
struct AnalysisHooks {
  // Compute sweep point `index`? Unset: all. Points not selected are absent
  // from Result::points (each PointResult carries its index).
  std::function<bool(std::size_t index)> select;
  // After each computed point, in sweep order.
  std::function<void(const PointResult&)> on_point;
  // Every solve of point `index` (not of its derivative points).
  std::function<void(std::size_t index, int iteration, const Lattice&, const Wake&, const Eigen::VectorXd&)>
      on_solve;
  // Every wake pass of point `index` with a relaxed wake (WakePassObserver;
  // not of its derivative points).
  std::function<void(std::size_t index, int pass, double residual_deg, bool converged)> on_wake_pass;
};

// Throws AnalysisError on invalid input or numerical failure.
PointSolution solve_point(const Case& c, const OperatingPoint& op);
PointSolution solve_point(const Case& c, const OperatingPoint& op, FactorizationCache* cache,
                          const SolveObserver* observer = nullptr, const WakePassObserver* wake_observer = nullptr);
Result analyze(const Case& c);
Result analyze(const Case& c, const AnalysisHooks& hooks);
GeometrySummary geometry_summary(const Case& c);

}  // namespace vlmfig
