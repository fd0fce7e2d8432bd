// plot/study_plots.hpp - figures of the studies built on the solver: the
// lattice-convergence study (converge.hpp) and the trim schedule
// (trim.hpp). Drawn with plot/svg.hpp (deterministic text); the studies
// themselves, and their JSON/CSV/table writers, belong to the solver
// library, which knows nothing of plotting.
#pragma once

#include <string>

#include "vlmfig/converge.hpp"
#include "vlmfig/trim.hpp"

namespace vlmfig::plot {

// One panel per quantity of the first point: value vs h with the Richardson
// limit at h = 0 and its GCI band.
std::string write_convergence_svg(const ConvergenceStudy& s);

// Trim schedule: alpha and delta (deg) against h/b; free air as dashed
// horizontal lines. Refuses a non-finite number as write_trim_json does.
std::string write_trim_svg(const TrimResult& r);

}  // namespace vlmfig::plot
