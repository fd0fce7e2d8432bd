// vlmfig trim CASE.toml --cl TARGET [--height-over-span H...] [--flap INDEX|trailing|leading]
//                       [--format json|csv|table] [-o FILE] [--svg FILE] [--variant legacy|reference]
//                       [--quiet] [--progress]
//
// Exit codes: 0 trimmed at every height; 2 bad input, unwritable output, or a
// refusal (the flap cannot trim within its travel, alpha would leave the
// range, or the wing would touch the ground); 1 numerical failure (no
// convergence). No output file is written unless every height trims.
#include <cmath>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "case_command.hpp"
#include "output.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/plot/study_plots.hpp"
#include "vlmfig/trim.hpp"

namespace vlmfig::cli {
namespace {

struct TrimOptions {
  std::string case_file, svg, variant, flap;
  CommonOptions common;
  double cl = 0.0;
  double max_deflection = 60.0;
  std::vector<std::string> heights;
};

std::optional<double> parse_height(const std::string& s) {
  if (s == "free") return std::nullopt;
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || !std::isfinite(v) || !(v > 0.0))
    throw vlmfig::InputError("--height-over-span " + s + ": must be a number > 0 or \"free\" (free air)");
  return v;
}

std::pair<CLI::App*, Runner> add_trim(CLI::App& app, const Context&) {
  auto o = std::make_shared<TrimOptions>();
  CLI::App* cmd = app.add_subcommand(
      "trim", "alpha and flap deflection for CL = TARGET with CM = 0 about [reference] moment_x, per height");
  cmd->footer(
      "Newton on (alpha, delta) to |CL - TARGET| < 1e-6 and |CM| < 1e-6 (docs/tutorial.md, section 3). "
      "lift_lost = CL(trim alpha, flap at 0) - TARGET. Exit codes: 0 trimmed at every height; 2 bad input, "
      "unwritable output, or refused (flap travel exceeded, alpha outside (0, 45) deg, wing touches the ground); "
      "1 no convergence. No file is written unless every height trims.");
  cmd->add_option("case", o->case_file, "case file (TOML); its [flight] alpha_deg is not used")->required();
  cmd->add_option("--cl", o->cl, "target lift coefficient CL (on the planform area)")->required();
  cmd->add_option("--height-over-span", o->heights,
                  "heights h/b (h at the root-chord trailing edge), or \"free\"; default: the case's "
                  "[flight] height_over_span, free air if absent");
  cmd->add_option("--flap", o->flap,
                  "trim flap: index into [[flaps]] (0 = first) or \"trailing\"/\"leading\" if exactly one flap has "
                  "that edge; default: the only flap. Its deflection_deg is not used; other flaps stay at their first "
                  "deflection_deg");
  cmd->add_option("--max-deflection", o->max_deflection, "flap travel, deg (|delta| <= this)")
      ->check(CLI::Range(0.1, 89.0))
      ->capture_default_str();
  add_common_options(cmd, o->common, {"json", "csv", "table"}, true);
  cmd->add_option("--svg", o->svg, "also write the trim schedule (alpha, delta vs h/b) as SVG to this file");
  add_variant_option(cmd, o->variant);
  return {cmd, [o] {
            return run_case_command("trim", o->case_file, [&] {
              vlmfig::Case c = vlmfig::io::read_case_file(o->case_file, nullptr, variant_override(o->variant));
              vlmfig::TrimRequest req;
              req.target_CL = o->cl;
              req.max_deflection_deg = o->max_deflection;
              req.flap = vlmfig::select_flap(c, o->flap);
              req.heights.clear();
              if (!o->heights.empty()) {
                for (const std::string& h : o->heights) req.heights.push_back(parse_height(h));
              } else if (c.flight.height_over_span.empty()) {
                req.heights.push_back(std::nullopt);
              } else {
                for (double h : c.flight.height_over_span)
                  req.heights.push_back(std::isinf(h) ? std::nullopt : std::optional<double>(h));  // "free"
              }
              if (!std::isfinite(req.target_CL)) throw vlmfig::InputError("--cl: must be a finite number");
              Output out(o->common.output);
              out.refuse_input(o->case_file);
              std::unique_ptr<Output> svg;
              if (!o->svg.empty()) svg = std::make_unique<Output>(o->svg);
              if (!o->common.quiet)
                for (const auto& w : method_warnings(c)) std::cerr << "vlmfig trim: warning: " << w << "\n";
              // One height at a time (trim() does the same), with a progress line after each.
              vlmfig::TrimRequest none = req;
              none.heights.clear();
              vlmfig::TrimResult r = vlmfig::trim(c, none);
              const auto t0 = std::chrono::steady_clock::now();
              for (std::size_t i = 0; i < req.heights.size(); ++i) {
                r.points.push_back(vlmfig::trim_point(c, req, req.heights[i]));
                if (o->common.show_progress()) {
                  const auto& p = r.points.back();
                  char where[48], line[200];
                  if (p.height_over_span) std::snprintf(where, sizeof where, "h/b %g", *p.height_over_span);
                  else std::snprintf(where, sizeof where, "free air");
                  std::snprintf(line, sizeof line, "vlmfig trim: %zu/%zu trimmed (%s: alpha %.3f deg, delta %.3f deg), %.1f s\n",
                                i + 1, req.heights.size(), where, p.alpha_deg, p.deflection_deg,
                                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
                  std::cerr << line;
                }
              }
              const std::string text = o->common.format == "json"  ? vlmfig::write_trim_json(r)
                                       : o->common.format == "csv" ? vlmfig::write_trim_csv(r)
                                                            : vlmfig::write_trim_table(r);
              const std::string plot = svg ? vlmfig::plot::write_trim_svg(r) : std::string();
              out.commit(text);
              if (svg) svg->commit(plot);
              return 0;
            });
          }};
}
VLMFIG_REGISTER_COMMAND(40, add_trim);

}  // namespace
}  // namespace vlmfig::cli
