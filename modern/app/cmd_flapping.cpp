// vlmfig flapping CASE.toml [-o FILE]: quasi-steady flapping study
// (flapping.hpp; docs/lifting-line.md).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "output.hpp"
#include "vlmfig/flapping.hpp"

namespace vlmfig::cli {
namespace {

struct FlappingCliOptions {
  std::string case_file, output;
};

std::pair<CLI::App*, Runner> add_flapping(CLI::App& app, const Context&) {
  auto o = std::make_shared<FlappingCliOptions>();
  CLI::App* cmd = app.add_subcommand("flapping", "quasi-steady flapping-wing propulsive efficiency ([flapping] case)");
  cmd->add_option("case", o->case_file, "flapping case file (TOML, a [flapping] table)")->required();
  cmd->add_option("-o,--output", o->output, "output file (JSON; default: stdout)");
  return {cmd, [o] {
            try {
              const vlmfig::FlappingOptions opt = vlmfig::read_flapping_file(o->case_file);
              const vlmfig::FlappingResult r = vlmfig::solve_flapping(opt);
              Output out(o->output);
              out.commit(vlmfig::flapping_json(opt, r));
              return 0;
            } catch (const std::invalid_argument& e) {
              std::cerr << "vlmfig: " << o->case_file << ": " << e.what() << "\n";
              return 2;
            } catch (const OutputError& e) {
              std::cerr << "vlmfig: " << e.what() << "\n";
              return 2;
            } catch (const std::exception& e) {
              std::cerr << "vlmfig: " << e.what() << "\n";
              return 1;
            }
          }};
}
VLMFIG_REGISTER_COMMAND(45, add_flapping);

}  // namespace
}  // namespace vlmfig::cli
