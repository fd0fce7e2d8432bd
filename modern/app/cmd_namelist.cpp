// vlmfig namelist CASE.toml [--point N] [-o FILE]
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "output.hpp"
#include "vlmfig/analysis.hpp"
#include "vlmfig/io/namelist.hpp"
#include "vlmfig/io/toml_reader.hpp"

namespace vlmfig::cli {
namespace {

struct NamelistOptions {
  std::string case_file, output;
  long long point = 0;
};

std::pair<CLI::App*, Runner> add_namelist(CLI::App& app, const Context&) {
  auto o = std::make_shared<NamelistOptions>();
  CLI::App* nml = app.add_subcommand("namelist", "write the Fortran port's namelist for one operating point");
  nml->add_option("case", o->case_file, "case file (TOML)")->required();
  nml->add_option("--point", o->point, "operating point index (sweep order, 0-based)")->capture_default_str();
  nml->add_option("-o,--output", o->output, "output file (default: stdout)");
  return {nml, [o] {
            try {
              const vlmfig::Case c = vlmfig::io::read_case_file(o->case_file);
              const auto pts = vlmfig::operating_points(c);
              if (o->point < 0 || static_cast<unsigned long long>(o->point) >= pts.size()) {
                std::cerr << "vlmfig: --point " << o->point << " out of range: must be within 0.." << pts.size() - 1
                          << " (the case has " << pts.size() << " points)\n";
                return 2;
              }
              Output out(o->output);
              out.refuse_input(o->case_file);
              out.commit(vlmfig::io::write_namelist(c, pts[static_cast<std::size_t>(o->point)]));
              return 0;
            } catch (const vlmfig::InputError& e) {
              std::cerr << "vlmfig: " << o->case_file << ": " << e.what() << "\n";
              return 2;
            } catch (const OutputError& e) {
              std::cerr << "vlmfig: " << e.what() << "\n";
              return 2;
            } catch (const vlmfig::io::CaseError& e) {
              std::cerr << "vlmfig: " << o->case_file << ": " << e.what() << "\n";
              return 2;
            } catch (const std::invalid_argument& e) {  // the case is outside what the port can take
              std::cerr << "vlmfig: " << o->case_file << ": " << e.what() << "\n";
              return 2;
            } catch (const std::exception& e) {
              std::cerr << "vlmfig: " << e.what() << "\n";
              return 1;
            }
          }};
}
VLMFIG_REGISTER_COMMAND(20, add_namelist);

}  // namespace
}  // namespace vlmfig::cli
