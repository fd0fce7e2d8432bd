// vlmfig diff OLD.json NEW.json [--rtol R] [--atol A] [--ignore PATTERN]... [--coefficients] [--detail]
// vlmfig diff OLD_DIR NEW_DIR [same options]   (*.json paired by name)
//   exit 0 equal within tolerance, 1 different, 2 bad input
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "vlmfig/io/diff.hpp"

namespace vlmfig::cli {
namespace {

struct DiffArgs {
  std::string old_file, new_file;
  vlmfig::io::DiffOptions opt;
};

std::pair<CLI::App*, Runner> add_diff(CLI::App& app, const Context&) {
  auto o = std::make_shared<DiffArgs>();
  CLI::App* diff = app.add_subcommand("diff", "compare two vlmfig-result/1 JSON files, or two folders of them (paired by name), field by "
                                          "field: a summary per field first");
  diff->add_option("old", o->old_file, "reference result (JSON), or a folder of them")->required();
  diff->add_option("new", o->new_file, "result to check (JSON), or a folder of them")->required();
  diff->add_option("--rtol", o->opt.rtol, "relative tolerance")->capture_default_str();
  diff->add_option("--atol", o->opt.atol, "absolute tolerance")->capture_default_str();
  diff->add_option("--ignore", o->opt.ignore,
                   "field to skip with everything under it (repeatable): a path such as solver or points[*].strips "
                   "([*] any index, * any key), or a bare key such as strips (at any depth); a pattern matching "
                   "no field is an error");
  diff->add_flag("--coefficients", o->opt.coefficients_only,
                 "compare only each point's operating point, CL/CM (potential, vortex, total), Kp, Kv and "
                 "derivatives: no strips, wake records, rcond or geometry");
  diff->add_flag("--detail", o->opt.detail,
                 "after the per-field summary, list every differing field (each strip, each point) on its own line");
  return {diff, [o] {
            try {
              std::error_code ec;
              const bool da = std::filesystem::is_directory(o->old_file, ec);
              const bool db = std::filesystem::is_directory(o->new_file, ec);
              if (da != db)
                throw vlmfig::io::DiffInputError((da ? o->old_file : o->new_file) +
                                                 ": a folder compared with a file (give two files or two folders)");
              if (da) {
                const auto d = vlmfig::io::diff_result_dirs(o->old_file, o->new_file, o->opt);
                std::cout << vlmfig::io::format_dir_diff(d, o->old_file, o->new_file, o->opt);
                return d.equal() ? 0 : 1;
              }
              const auto a = vlmfig::io::read_result_file(o->old_file);
              const auto b = vlmfig::io::read_result_file(o->new_file);
              const auto d = vlmfig::io::diff_results(a, b, o->opt);
              std::cout << vlmfig::io::format_diff(d, o->old_file, o->new_file, o->opt);
              return d.equal() ? 0 : 1;
            } catch (const std::exception& e) {
              std::cerr << "vlmfig diff: " << e.what() << "\n";
              return 2;
            }
          }};
}
VLMFIG_REGISTER_COMMAND(30, add_diff);

}  // namespace
}  // namespace vlmfig::cli
