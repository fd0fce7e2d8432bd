// vlmfig converge CASE.toml --lattices 8x8,16x16,32x32[,64x64] [--format json|table] [-o FILE]
//                 [--svg FILE] [--variant legacy|reference]
//
// Lattice-convergence study of any case (modern/include/vlmfig/converge.hpp):
// per operating point, every coefficient and derivative on each lattice, the
// Richardson limit, observed order, Roache's GCI and the asymptotic-range
// verdict. Exit codes: 0 done; 2 bad input or unwritable output (no file
// written); 1 computation failed.
#include <iostream>
#include <memory>

#include "case_command.hpp"
#include "output.hpp"
#include "vlmfig/converge.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/plot/study_plots.hpp"

namespace vlmfig::cli {
namespace {

struct ConvergeOptions {
  std::string case_file, lattices = "8x8,16x16,32x32", format = "table", output, svg, variant;
};

std::pair<CLI::App*, Runner> add_converge(CLI::App& app, const Context&) {
  auto o = std::make_shared<ConvergeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "converge", "lattice-convergence study: coefficients and derivatives per lattice, Richardson limit, GCI");
  cmd->footer(
      "Each lattice overrides [lattice] chordwise x spanwise only; [derivatives] alpha (and flaps, if any) are "
      "switched on, pitch_rate as the case has it (dCL_dqhat, dCM_dqhat). h = 1/sqrt(panels); observed order from the three finest lattices; Roache's GCI with safety "
      "factor 1.25 (3.0 and an assumed first order with two lattices); 'in the asymptotic range' needs four "
      "lattices: |GCI_32/(r^p GCI_21) - 1| <= 0.25. Exit codes: 0 done; 2 bad input or unwritable output; 1 failed.");
  cmd->add_option("case", o->case_file, "case file (TOML)")->required();
  cmd->add_option("--lattices", o->lattices, "comma-separated CHORDWISExSPANWISE lattices (2 or more)")
      ->capture_default_str();
  cmd->add_option("--format", o->format, "output format")
      ->check(CLI::IsMember({"json", "table"}))
      ->capture_default_str();
  cmd->add_option("-o,--output", o->output, "output file (default: stdout); written atomically");
  cmd->add_option("--svg", o->svg, "also write value vs h per quantity (first point) as SVG to this file");
  add_variant_option(cmd, o->variant);
  return {cmd, [o] {
            return run_case_command("converge", o->case_file, [&] {
              vlmfig::Case c = vlmfig::io::read_case_file(o->case_file);
              apply_variant(c, o->variant);
              const auto lattices = vlmfig::parse_lattice_list(o->lattices);
              Output out(o->output);
              out.refuse_input(o->case_file);
              std::unique_ptr<Output> svg;
              if (!o->svg.empty()) svg = std::make_unique<Output>(o->svg);
              const vlmfig::ConvergenceStudy s = vlmfig::converge(c, lattices);
              out.commit(o->format == "json" ? vlmfig::write_convergence_json(s) : vlmfig::write_convergence_table(s));
              if (svg) svg->commit(vlmfig::plot::write_convergence_svg(s));
              return 0;
            });
          }};
}
VLMFIG_REGISTER_COMMAND(45, add_converge);

}  // namespace
}  // namespace vlmfig::cli
