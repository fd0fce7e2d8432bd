// vlmfig converge CASE.toml [--lattices 4x4,8x8,16x16,32x32] [--format table|json] [-o FILE]
//                 [--svg FILE] [--variant legacy|reference] [--quiet] [--progress]
//
// Lattice-convergence study of any case (modern/include/vlmfig/converge.hpp):
// per operating point, every coefficient and derivative on each lattice, the
// Richardson limit, observed order, Roache's GCI and the asymptotic-range
// verdict. Exit codes: 0 done; 2 bad input or unwritable output (no file
// written); 1 computation failed.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "case_command.hpp"
#include "output.hpp"
#include "vlmfig/converge.hpp"
#include "vlmfig/io/sweep.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/plot/study_plots.hpp"

namespace vlmfig::cli {
namespace {

struct ConvergeOptions {
  std::string case_file, lattices = vlmfig::kDefaultConvergeLattices, svg, variant;
  CommonOptions common;
};

// Progress on stderr: after each point of each lattice, the lattice, the
// point and an estimate of the time left. A lattice's cost per point is
// taken as panels^p, p from the last two finished lattices (clamped to
// [1, 3]: assembly ~N^2, factorisation ~N^3), 2 before that.
class ConvergeReporter {
 public:
  ConvergeReporter(std::vector<vlmfig::LatticeSize> l) : lattices_(std::move(l)) {
    std::stable_sort(lattices_.begin(), lattices_.end(),
                     [](const auto& a, const auto& b) { return a.panels() < b.panels(); });
    per_point_.assign(lattices_.size(), 0.0);
    start_ = last_ = lattice_start_ = std::chrono::steady_clock::now();
  }
  void operator()(std::size_t li, std::size_t point, std::size_t points) {
    const auto now = std::chrono::steady_clock::now();
    if (li != current_) lattice_start_ = last_, current_ = li;
    last_ = now;
    const double in_lattice = std::chrono::duration<double>(now - lattice_start_).count();
    per_point_[li] = in_lattice / static_cast<double>(point);
    double p = 2.0;
    if (li >= 1 && per_point_[li - 1] > 0.0 && point == points) {
      const double r = static_cast<double>(lattices_[li].panels()) / static_cast<double>(lattices_[li - 1].panels());
      p = std::clamp(std::log(per_point_[li] / per_point_[li - 1]) / std::log(r), 1.0, 3.0);
      exponent_ = p;
    } else if (exponent_) {
      p = *exponent_;
    }
    double left = per_point_[li] * static_cast<double>(points - point);
    for (std::size_t j = li + 1; j < lattices_.size(); ++j)
      left += per_point_[li] * static_cast<double>(points) *
              std::pow(static_cast<double>(lattices_[j].panels()) / static_cast<double>(lattices_[li].panels()), p);
    const double total = std::chrono::duration<double>(now - start_).count();
    char line[200];
    std::snprintf(line, sizeof line, "vlmfig converge: lattice %zu/%zu (%dx%d), point %zu/%zu; %.1f s so far, about %.0f s left\n",
                  li + 1, lattices_.size(), lattices_[li].chordwise, lattices_[li].spanwise, point, points, total, left);
    std::cerr << line;
  }

 private:
  std::vector<vlmfig::LatticeSize> lattices_;
  std::vector<double> per_point_;
  std::size_t current_ = 0;
  std::optional<double> exponent_;
  std::chrono::steady_clock::time_point start_, last_, lattice_start_;
};

std::pair<CLI::App*, Runner> add_converge(CLI::App& app, const Context&) {
  auto o = std::make_shared<ConvergeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "converge", "lattice-convergence study: coefficients and derivatives per lattice, Richardson limit, GCI");
  cmd->footer(
      "Each lattice overrides [lattice] chordwise x spanwise only; [derivatives] alpha (and flaps, if any) are "
      "switched on, pitch_rate as the case has it (dCL_dqhat, dCM_dqhat). h = 1/sqrt(panels); observed order from the three finest lattices; Roache's GCI with safety "
      "factor 1.25 (3.0 and an assumed first order with two lattices); 'in the asymptotic range' needs four "
      "lattices (the default): |GCI_32/(r^p GCI_21) - 1| <= 0.25. Progress and a time estimate go to stderr (on a "
      "terminal, or with --progress; never with --quiet). Exit codes: 0 done; 2 bad input or unwritable output; 1 failed.");
  cmd->add_option("case", o->case_file, "case file (TOML)")->required();
  cmd->add_option("--lattices", o->lattices, "comma-separated CHORDWISExSPANWISE lattices (2 or more)")
      ->capture_default_str();
  add_common_options(cmd, o->common, {"table", "json"}, true);
  cmd->add_option("--svg", o->svg, "also write value vs h per quantity (first point) as SVG to this file");
  add_variant_option(cmd, o->variant);
  return {cmd, [o] {
            return run_case_command("converge", o->case_file, [&] {
              vlmfig::Case c = vlmfig::io::read_case_file(o->case_file, nullptr, variant_override(o->variant));
              const auto lattices = vlmfig::parse_lattice_list(o->lattices);
              Output out(o->common.output);
              out.refuse_input(o->case_file);
              std::unique_ptr<Output> svg;
              if (!o->svg.empty()) svg = std::make_unique<Output>(o->svg);
              if (!o->common.quiet) {
                for (const auto& w : method_warnings(c)) std::cerr << "vlmfig converge: warning: " << w << "\n";
                // A hinge cutting panels mid-chord on any of the lattices (the
                // listing's per-point flap scheme): the increments jump.
                for (const auto& l : lattices) {
                  vlmfig::Case at = c;
                  at.lattice.chordwise = l.chordwise;
                  at.lattice.spanwise = l.spanwise;
                  for (const auto& w : vlmfig::io::hinge_cut_warnings(at))
                    std::cerr << "vlmfig converge: warning: " << w << "\n";
                }
              }
              vlmfig::ConvergeProgress progress;
              if (o->common.show_progress()) progress = ConvergeReporter(lattices);
              const vlmfig::ConvergenceStudy s = vlmfig::converge(c, lattices, progress);
              out.commit(o->common.format == "json" ? vlmfig::write_convergence_json(s) : vlmfig::write_convergence_table(s));
              if (svg) svg->commit(vlmfig::plot::write_convergence_svg(s));
              return 0;
            });
          }};
}
VLMFIG_REGISTER_COMMAND(45, add_converge);

}  // namespace
}  // namespace vlmfig::cli
