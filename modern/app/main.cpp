// vlmfig CLI: parse, call analyze, write. No physics here.
//
//   vlmfig run CASE.toml [--format json|csv|table] [-o FILE]
//                        [--variant legacy|reference] [--solver modern|fortran]
//   vlmfig namelist CASE.toml [--point N] [-o FILE]
#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "vlmfig/analysis.hpp"
#include "vlmfig/io/fortran_runner.hpp"
#include "vlmfig/io/namelist.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/io/writers.hpp"

namespace {

int emit(const std::string& text, const std::string& out) {
  if (out.empty() || out == "-") {
    std::cout << text;
    return 0;
  }
  std::ofstream f(out, std::ios::binary);
  if (!f) {
    std::cerr << "vlmfig: cannot write " << out << "\n";
    return 1;
  }
  f << text;
  return 0;
}

std::filesystem::path self_path(const char* argv0) {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path(argv0) : p;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vlmfig - vortex-lattice method for delta wings with flaps in ground effect (NASA CR-185572)"};
  app.require_subcommand(1);

  std::string case_file, format = "json", output, variant, solver = "modern";
  CLI::App* run = app.add_subcommand("run", "analyse a TOML case");
  run->add_option("case", case_file, "case file (TOML)")->required();
  run->add_option("--format", format, "output format")->check(CLI::IsMember({"json", "csv", "table"}));
  run->add_option("-o,--output", output, "output file (default: stdout)");
  run->add_option("--variant", variant, "override [model] variant")->check(CLI::IsMember({"legacy", "reference"}));
  run->add_option("--solver", solver, "modern (C++) or fortran (build/bin/vlmfig-legacy)")
      ->check(CLI::IsMember({"modern", "fortran"}));

  std::string nml_case, nml_out;
  std::size_t point = 0;
  CLI::App* nml = app.add_subcommand("namelist", "write the Fortran port's namelist for one operating point");
  nml->add_option("case", nml_case, "case file (TOML)")->required();
  nml->add_option("--point", point, "operating point index (sweep order, 0-based)");
  nml->add_option("-o,--output", nml_out, "output file (default: stdout)");

  CLI11_PARSE(app, argc, argv);

  try {
    if (*run) {
      vlmfig::Case c = vlmfig::io::read_case_file(case_file);
      if (variant == "reference") {
        std::cerr << "vlmfig: --variant reference is not yet implemented (a later issue); use legacy\n";
        return 2;
      }
      if (variant == "legacy") c.model = vlmfig::model_preset(vlmfig::Variant::legacy);
      vlmfig::Result r;
      if (solver == "fortran")
        r = vlmfig::io::run_fortran(c, vlmfig::io::locate_legacy_executable(self_path(argv[0])));
      else
        r = vlmfig::analyze(c);
      const std::string text = format == "json"  ? vlmfig::io::write_json(r)
                               : format == "csv" ? vlmfig::io::write_csv(r)
                                                 : vlmfig::io::write_table(r);
      return emit(text, output);
    }
    if (*nml) {
      const vlmfig::Case c = vlmfig::io::read_case_file(nml_case);
      const auto pts = vlmfig::operating_points(c);
      if (point >= pts.size()) {
        std::cerr << "vlmfig: --point " << point << " out of range (case has " << pts.size() << " points)\n";
        return 2;
      }
      return emit(vlmfig::io::write_namelist(c, pts[point]), nml_out);
    }
  } catch (const vlmfig::io::CaseError& e) {
    std::cerr << "vlmfig: " << case_file << nml_case << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vlmfig: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
