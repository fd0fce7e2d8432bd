// report/budget.hpp - the accuracy budget of a data-set comparison
// (issue 13): the lattice it ran on, the data uncertainty as the data set's
// source states it, the discretisation error from a lattice-convergence
// study (vlmfig/converge.hpp, Roache's GCI) of a representative point, and
// the wake residual; and the derivative validation against AVL.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vlmfig/converge.hpp"
#include "vlmfig/report/dataset.hpp"
#include "vlmfig/report/sim.hpp"
#include "vlmfig/report/validation.hpp"

namespace vlmfig::report {

// Lattices of a study that starts from chordwise x spanwise: four
// geometrically similar lattices (factors 1, 2, 3, 4; smaller factors for
// large lattices, see budget.cpp), so that the asymptotic range can be tested.
std::vector<LatticeSize> refinement_of(int chordwise, int spanwise);

struct DiscretisationEstimate {
  bool computed = false;
  std::string quantity;  // e.g. "CL"
  std::string where;     // the representative point
  std::string lattices;  // "5x4, 8x6, 10x8, 13x10"
  QuantityConvergence q;
  std::string note;      // why not computed
};

struct Budget {
  std::string lattice;           // as run
  std::string data_uncertainty;  // as the source states it
  DiscretisationEstimate discretisation;
  std::string wake;              // wake residual over the run's points
};

// Budget of one engine run of a comparison (modern engines: a convergence
// study of the representative point; the port: the legacy variant's, which
// equals it to 1e-9).
Budget budget_of(const DataSetComparison& c, const EngineRun& run, Runner& runner);

// Text of a data set's [development] record for the report.
std::string development_text(const DataSet& ds);

// Derivatives against AVL (deliverable 3 of issue 13).
struct DerivativeCheck {
  std::string quantity;  // "dCL/dalpha at alpha 0, free air", ...
  std::string condition;
  double avl = 0.0;        // per deg
  std::string avl_origin;  // which rows, how derived
  double model = 0.0;      // per deg, reference variant
  // Flap rows against AVL model P: our value with AVL's wake (flat, in the
  // chord plane) on 20 x 20; |model_avl_wake - model| is the wake-model
  // term of tol.
  std::optional<double> model_avl_wake;
  double tol = 0.0;        // per deg
  std::string tol_text;    // its parts
  bool computed = false;
  bool pass = false;
  std::string note;
};
// `avl` is the avl_3p40_delta70 data set.
std::vector<DerivativeCheck> avl_derivative_checks(const DataSet& avl);

}  // namespace vlmfig::report
