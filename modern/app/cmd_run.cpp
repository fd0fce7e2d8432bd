// vlmfig run CASE.toml [--format json|csv|table] [-o FILE]
//                      [--variant legacy|reference] [--solver modern|fortran]
// vlmfig namelist CASE.toml [--point N] [-o FILE]
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "output.hpp"
#include "vlmfig/analysis.hpp"
#include "vlmfig/io/fortran_runner.hpp"
#include "vlmfig/io/namelist.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/io/writers.hpp"

namespace vlmfig::cli {
namespace {

// Errors of a case-reading subcommand, mapped to exit codes.
int guarded(const std::string& case_file, const std::function<int()>& body) {
  try {
    return body();
  } catch (const vlmfig::InputError& e) {
    std::cerr << "vlmfig: " << case_file << ": " << e.what() << "\n";
    return 2;
  } catch (const OutputError& e) {
    std::cerr << "vlmfig: " << e.what() << "\n";
    return 2;
  } catch (const vlmfig::io::CaseError& e) {
    std::cerr << "vlmfig: " << case_file << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vlmfig: " << e.what() << "\n";
    return 1;
  }
}

struct RunOptions {
  std::string case_file, format = "json", output, variant, solver = "modern";
};

std::pair<CLI::App*, Runner> add_run(CLI::App& app, const Context& ctx) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "analyse a TOML case (docs/case-format.md)");
  run->add_option("case", o->case_file, "case file (TOML)")->required();
  run->add_option("--format", o->format, "output format")
      ->check(CLI::IsMember({"json", "csv", "table"}))
      ->capture_default_str();
  run->add_option("-o,--output", o->output, "output file (default: stdout); written atomically");
  run->add_option("--variant", o->variant, "override [model] variant")
      ->check(CLI::IsMember({"legacy", "reference"}));
  run->add_option("--solver", o->solver, "modern (C++) or fortran (vlmfig-legacy beside this binary)")
      ->check(CLI::IsMember({"modern", "fortran"}))
      ->capture_default_str();
  const std::filesystem::path self = ctx.self;
  return {run, [o, self] {
            return guarded(o->case_file, [&] {
              vlmfig::Case c = vlmfig::io::read_case_file(o->case_file);
              if (o->variant == "legacy") c.model = vlmfig::model_preset(vlmfig::Variant::legacy);
              if (o->variant == "reference") c.model = vlmfig::model_preset(vlmfig::Variant::reference);
              Output out(o->output);
              vlmfig::Result r;
              if (o->solver == "fortran")
                r = vlmfig::io::run_fortran(c, vlmfig::io::locate_legacy_executable(self));
              else
                r = vlmfig::analyze(c);
              const std::string text = o->format == "json"  ? vlmfig::io::write_json(r)
                                       : o->format == "csv" ? vlmfig::io::write_csv(r)
                                                            : vlmfig::io::write_table(r);
              out.commit(text);
              return 0;
            });
          }};
}
VLMFIG_REGISTER_COMMAND(10, add_run);

}  // namespace
}  // namespace vlmfig::cli
