// vlmfig CLI: parse, call analyze, write. No physics here.
//
//   vlmfig run CASE.toml [--format json|csv|table] [-o FILE]
//                        [--variant legacy|reference] [--solver modern|fortran]
//   vlmfig namelist CASE.toml [--point N] [-o FILE]
//   vlmfig diff OLD.json NEW.json [--rtol R] [--atol A] [--ignore PATH]...
//                        exit 0 equal within tolerance, 1 different, 2 bad input
//   vlmfig variants [--update docs/variants.md]
//   vlmfig report [--out DIR] [--root DIR] [--threads N]
//                        reports/accuracy.md + SVG plots (deterministic)
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "vlmfig/analysis.hpp"
#include "vlmfig/io/diff.hpp"
#include "vlmfig/io/fortran_runner.hpp"
#include "vlmfig/io/namelist.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/io/writers.hpp"
#include "vlmfig/report/report.hpp"
#include "vlmfig/variants.hpp"

namespace {

// An output file is written to a temporary file beside it and renamed over
// it, so a killed run leaves either the old file or the complete new one. The
// temporary is opened before any computation: an unwritable path is an error
// up front, not after a long sweep.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Output {
 public:
  explicit Output(std::string path) : path_(std::move(path)) {
    if (to_stdout()) return;
    tmp_ = path_ + ".tmp." + std::to_string(::getpid());
    file_.open(tmp_, std::ios::binary | std::ios::trunc);
    if (!file_) throw OutputError("cannot write the output file " + path_ + " (" + std::strerror(errno) + ")");
  }
  Output(const Output&) = delete;
  Output& operator=(const Output&) = delete;
  ~Output() {
    if (!tmp_.empty()) {
      file_.close();
      std::error_code ec;
      std::filesystem::remove(tmp_, ec);  // not committed: no partial output
    }
  }
  void commit(const std::string& text) {
    if (to_stdout()) {
      std::cout << text;
      return;
    }
    file_ << text;
    file_.close();
    if (!file_) throw std::runtime_error("writing " + tmp_ + " failed");
    std::filesystem::rename(tmp_, path_);
    tmp_.clear();
  }

 private:
  bool to_stdout() const { return path_.empty() || path_ == "-"; }
  std::string path_, tmp_;
  std::ofstream file_;
};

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

  std::string diff_old, diff_new;
  vlmfig::io::DiffOptions diff_opt;
  CLI::App* diff = app.add_subcommand("diff", "compare two vlmfig-result/1 JSON files field by field");
  diff->add_option("old", diff_old, "reference result (JSON)")->required();
  diff->add_option("new", diff_new, "result to check (JSON)")->required();
  diff->add_option("--rtol", diff_opt.rtol, "relative tolerance (default 1e-9)");
  diff->add_option("--atol", diff_opt.atol, "absolute tolerance (default 1e-12)");
  diff->add_option("--ignore", diff_opt.ignore, "field path to skip, e.g. solver (repeatable)");

  std::string report_out = "reports", report_root;
  int report_threads = 0;
  std::string variants_doc;
  CLI::App* variants = app.add_subcommand(
      "variants", "print the effect of each reference-variant correction alone (the table of docs/variants.md)");
  variants->add_option("--update", variants_doc, "rewrite the generated table inside this file (docs/variants.md)");
  CLI::App* report = app.add_subcommand("report", "regenerate reports/accuracy.md and its plots");
  report->add_option("--out", report_out, "output directory (default: reports, relative to the repository root)");
  report->add_option("--root", report_root, "repository root (default: found from the current directory)");
  report->add_option("--threads", report_threads, "worker threads (results do not depend on it)");

  CLI11_PARSE(app, argc, argv);

  if (*diff) {
    try {
      const auto a = vlmfig::io::read_result_file(diff_old);
      const auto b = vlmfig::io::read_result_file(diff_new);
      const auto d = vlmfig::io::diff_results(a, b, diff_opt);
      std::cout << vlmfig::io::format_diff(d, diff_old, diff_new, diff_opt);
      return d.equal() ? 0 : 1;
    } catch (const std::exception& e) {
      std::cerr << "vlmfig diff: " << e.what() << "\n";
      return 2;
    }
  }
  if (*report) {
    try {
      vlmfig::report::ReportOptions ro;
      ro.root = report_root.empty() ? vlmfig::report::find_repository_root(std::filesystem::current_path())
                                    : std::filesystem::path(report_root);
      if (ro.root.empty()) {
        std::cerr << "vlmfig report: repository root not found (run inside the repository or pass --root)\n";
        return 2;
      }
      ro.legacy_exe = vlmfig::io::locate_legacy_executable(self_path(argv[0]));
      ro.threads = report_threads;
      std::filesystem::path out = report_out;
      if (out.is_relative() && report_out == "reports") out = ro.root / out;
      const auto files = vlmfig::report::write_report(ro, out);
      for (const auto& f : files) std::cout << (out / f.first).string() << "\n";
      return 0;
    } catch (const std::exception& e) {
      std::cerr << "vlmfig report: " << e.what() << "\n";
      return 1;
    }
  }

  try {
    if (*variants) {
      const std::string table = vlmfig::variant_effect_table();
      if (variants_doc.empty()) {
        std::cout << table;
        return 0;
      }
      std::ifstream in(variants_doc, std::ios::binary);
      std::ostringstream ss;
      ss << in.rdbuf();
      const std::string doc = ss.str();
      const auto b = doc.find(vlmfig::kVariantTableBegin), e = doc.find(vlmfig::kVariantTableEnd);
      if (!in || b == std::string::npos || e == std::string::npos || e < b) {
        std::cerr << "vlmfig variants: " << variants_doc << " lacks the markers " << vlmfig::kVariantTableBegin
                  << " ... " << vlmfig::kVariantTableEnd << "\n";
        return 2;
      }
      const std::string head = doc.substr(0, b + vlmfig::kVariantTableBegin.size());
      Output out(variants_doc);
      out.commit(head + "\n" + table + doc.substr(e));
      return 0;
    }
    if (*run) {
      vlmfig::Case c = vlmfig::io::read_case_file(case_file);
      if (variant == "legacy") c.model = vlmfig::model_preset(vlmfig::Variant::legacy);
      if (variant == "reference") c.model = vlmfig::model_preset(vlmfig::Variant::reference);
      Output out(output);
      vlmfig::Result r;
      if (solver == "fortran")
        r = vlmfig::io::run_fortran(c, vlmfig::io::locate_legacy_executable(self_path(argv[0])));
      else
        r = vlmfig::analyze(c);
      const std::string text = format == "json"  ? vlmfig::io::write_json(r)
                               : format == "csv" ? vlmfig::io::write_csv(r)
                                                 : vlmfig::io::write_table(r);
      out.commit(text);
      return 0;
    }
    if (*nml) {
      const vlmfig::Case c = vlmfig::io::read_case_file(nml_case);
      const auto pts = vlmfig::operating_points(c);
      if (point >= pts.size()) {
        std::cerr << "vlmfig: --point " << point << " out of range (case has " << pts.size() << " points)\n";
        return 2;
      }
      Output out(nml_out);
      out.commit(vlmfig::io::write_namelist(c, pts[point]));
      return 0;
    }
  } catch (const vlmfig::InputError& e) {
    std::cerr << "vlmfig: " << case_file << ": " << e.what() << "\n";
    return 2;
  } catch (const OutputError& e) {
    std::cerr << "vlmfig: " << e.what() << "\n";
    return 2;
  } catch (const vlmfig::io::CaseError& e) {
    std::cerr << "vlmfig: " << case_file << nml_case << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vlmfig: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
