// vlmfig report [--out DIR] [--root DIR] [--threads N]
//   reports/accuracy.md + SVG plots (deterministic)
// vlmfig variants [--update docs/variants.md]
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "output.hpp"
#include "vlmfig/io/fortran_runner.hpp"
#include "vlmfig/report/report.hpp"
#include "vlmfig/variants.hpp"

namespace vlmfig::cli {
namespace {

struct ReportArgs {
  std::string out = "reports", root;
  int threads = 0;
};

std::pair<CLI::App*, Runner> add_report(CLI::App& app, const Context& ctx) {
  auto o = std::make_shared<ReportArgs>();
  CLI::App* report = app.add_subcommand("report", "regenerate reports/accuracy.md and its plots");
  report->add_option("--out", o->out, "output directory (relative to the repository root)")->capture_default_str();
  report->add_option("--root", o->root, "repository root (default: found from the current directory)");
  report->add_option("--threads", o->threads, "worker threads, 0 = all cores (results do not depend on it)")
      ->capture_default_str();
  const std::filesystem::path self = ctx.self;
  return {report, [o, self] {
            try {
              vlmfig::report::ReportOptions ro;
              ro.root = o->root.empty() ? vlmfig::report::find_repository_root(std::filesystem::current_path())
                                        : std::filesystem::path(o->root);
              if (ro.root.empty()) {
                std::cerr << "vlmfig report: repository root not found (run inside the repository or pass --root)\n";
                return 2;
              }
              ro.legacy_exe = vlmfig::io::locate_legacy_executable(self);
              ro.threads = o->threads;
              std::filesystem::path out = o->out;
              if (out.is_relative() && o->out == "reports") out = ro.root / out;
              const auto files = vlmfig::report::write_report(ro, out);
              for (const auto& f : files) std::cout << (out / f.first).string() << "\n";
              return 0;
            } catch (const std::exception& e) {
              std::cerr << "vlmfig report: " << e.what() << "\n";
              return 1;
            }
          }};
}
VLMFIG_REGISTER_COMMAND(50, add_report);

std::pair<CLI::App*, Runner> add_variants(CLI::App& app, const Context&) {
  auto doc_path = std::make_shared<std::string>();
  CLI::App* variants = app.add_subcommand(
      "variants", "print the effect of each reference-variant correction alone (the table of docs/variants.md)");
  variants->add_option("--update", *doc_path, "rewrite the generated table inside this file (docs/variants.md)");
  return {variants, [doc_path] {
            try {
              const std::string table = vlmfig::variant_effect_table();
              const std::string sens = vlmfig::wake_sensitivity_table();
              if (doc_path->empty()) {
                std::cout << table << "\n" << sens;
                return 0;
              }
              std::ifstream in(*doc_path, std::ios::binary);
              std::ostringstream ss;
              ss << in.rdbuf();
              std::string doc = ss.str();
              auto replace = [&](std::string_view begin, std::string_view end, const std::string& body) {
                const auto b = doc.find(begin), e = doc.find(end);
                if (!in || b == std::string::npos || e == std::string::npos || e < b) return false;
                doc = doc.substr(0, b + begin.size()) + "\n" + body + doc.substr(e);
                return true;
              };
              if (!replace(vlmfig::kVariantTableBegin, vlmfig::kVariantTableEnd, table) ||
                  !replace(vlmfig::kWakeSensitivityBegin, vlmfig::kWakeSensitivityEnd, sens)) {
                std::cerr << "vlmfig variants: " << *doc_path << " lacks the markers " << vlmfig::kVariantTableBegin
                          << " ... " << vlmfig::kVariantTableEnd << " or " << vlmfig::kWakeSensitivityBegin << " ... "
                          << vlmfig::kWakeSensitivityEnd << "\n";
                return 2;
              }
              Output out(*doc_path);
              out.commit(doc);
              return 0;
            } catch (const OutputError& e) {
              std::cerr << "vlmfig: " << e.what() << "\n";
              return 2;
            } catch (const std::exception& e) {
              std::cerr << "vlmfig: " << e.what() << "\n";
              return 1;
            }
          }};
}
VLMFIG_REGISTER_COMMAND(60, add_variants);

}  // namespace
}  // namespace vlmfig::cli
