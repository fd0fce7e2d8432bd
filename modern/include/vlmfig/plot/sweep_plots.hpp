// plot/sweep_plots.hpp - SVG plots of a vlmfig-result/1 sweep
// (`vlmfig plot RESULT.json`, `vlmfig run CASE.toml --plot DIR`).
//
// Files (each only when the result supports it; PlotSet::skipped says why
// not):
//   cl_alpha.svg            CL, CL_potential, CL_vortex vs alpha (deg), one
//                           series per (h/b, flap setting); measured CL of a
//                           matching experimental data set as markers
//   cm_cl.svg               CM vs CL, same series
//   drag_polar.svg          CL vs CD and CL vs CDi_trefftz (two panels), same series
//   ground_effect.svg       Delta CL and Delta CM vs h/b, one series per
//                           (alpha, flap setting), relative to the free-air
//                           point of that alpha and setting, else to its
//                           largest h/b
//   lift_to_drag.svg        L/D = CL/CD vs alpha and vs CL (CL > 0, CD > 0)
//   control_derivatives.svg dCL/ddelta and dCM/ddelta (per deg) vs h/b, one
//                           series per (flap, alpha, flap setting)
// One visual channel per sweep variable: colour for h/b (alpha in the
// height plots), line pattern and marker for the flap setting; the legend
// title says which.
// Coefficients as in the result (planform area, CM about reference.moment_x
// on reference.chord, positive nose-up).
//
// Experimental overlay: a data set of validation_data/ (kind "experiment",
// geometry.planform "pointed_delta", conditions.ground "none ...") matches
// when the result's aspect ratio is within kAspectRatioTolerance (relative)
// of the data set's aspect-ratio column, the series is in free air with all
// flaps at zero, and - when the case is known (PlotOptions::shape) - the wing
// is a flat pointed delta (one leading-edge segment, straight unswept
// trailing edge, no tip chord, no camber or twist). Without the case only
// the aspect ratio and the flight conditions are checked (a note says so).
// Data rows are drawn as the data set's [[series]] say; [[exclude]]d rows are
// left out, [[report_separately]] rows are open markers. Numbers are never
// changed.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vlmfig/case.hpp"

namespace vlmfig::plot {

// 2 %: a pointed delta typed with a rounded sweep (76 deg for the 75.96 deg
// of A = 1) has A within 0.3 %, and 2 % of A is about 0.3 deg of sweep at
// A = 1 (dA/A = -dLambda / (sin Lambda cos Lambda)); the data sets' wings
// differ in A by factors of 2, so no two can both match.
inline constexpr double kAspectRatioTolerance = 0.02;

struct PlanformShape {
  bool flat_pointed_delta = false;
  std::string reason;  // why not, when false
};
PlanformShape planform_shape(const Case& c);

struct PlotOptions {
  // Repository root holding validation_data/ (empty: no overlay).
  std::filesystem::path data_root;
  std::optional<PlanformShape> shape;  // from the case, when known
  std::string title;                   // prefix of the figure titles (e.g. the case file name)
  // Subsets (`vlmfig plot --select`): "KEY=V[,V...]", every selection must
  // hold. KEY alpha (deg), h/b (or hb; value "free" for free air), delta
  // (every flap's deflection, deg) or delta#N (flap N's). A malformed
  // selection, or one that leaves no point, throws std::invalid_argument
  // naming it.
  std::vector<std::string> select;
};

struct PlotSet {
  std::map<std::string, std::string> files;  // file name -> SVG text
  std::vector<std::string> skipped;          // "name: reason"
  std::vector<std::string> notes;            // overlays used or refused, and why
};

// Throws std::runtime_error when the document is not a vlmfig-result/1
// result (message names the field).
PlotSet make_sweep_plots(const nlohmann::json& result, const PlotOptions& opt);

// Writes every file of `set` into `dir` (atomically, one by one); returns
// the paths written.
std::vector<std::filesystem::path> write_plot_set(const PlotSet& set, const std::filesystem::path& dir);

}  // namespace vlmfig::plot
