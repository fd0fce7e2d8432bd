// vlmfig plot RESULT.json [--out DIR] [--data-root DIR] [--case CASE.toml] [--select KEY=V,...]...
//   SVG plots of a sweep (plot/sweep_plots.hpp, docs/views.md);
//   exit 0 written, 1 failed, 2 bad input or unwritable --out.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "vlmfig/io/diff.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/io/files.hpp"
#include "vlmfig/plot/sweep_plots.hpp"
#include "vlmfig/report/report.hpp"

namespace vlmfig::cli {
namespace {

struct PlotArgs {
  std::string result_file, out = "plots", data_root, case_file;
  std::vector<std::string> select;
  bool quiet = false;
};

std::pair<CLI::App*, Runner> add_plot(CLI::App& app, const Context& ctx) {
  auto o = std::make_shared<PlotArgs>();
  CLI::App* plot = app.add_subcommand(
      "plot", "SVG plots of a result: cl_alpha, cm_cl, ground_effect, control_derivatives (docs/views.md)");
  plot->add_option("result", o->result_file, "vlmfig-result/1 JSON file (vlmfig run --format json)")->required();
  plot->add_option("-o,--out", o->out, "output directory (created if needed)")->capture_default_str();
  plot->add_flag("--quiet", o->quiet, "no notes and no 'skipped' lines on stderr (errors still)");
  plot->add_option("--data-root", o->data_root,
                   "repository root holding validation_data/ for experimental overlays (default: found from the "
                   "current directory, then from this executable)");
  plot->add_option("--case", o->case_file,
                   "the case file of the result (TOML): enables the planform-shape check of the overlays");
  plot->add_option("--select", o->select,
                   "plot a subset: KEY=V[,V...] with KEY alpha, h/b (value free for free air), delta (every flap) "
                   "or delta#N (flap N); repeat to combine (e.g. --select h/b=0.1 --select delta=-5)");
  const std::filesystem::path self = ctx.self;
  return {plot, [o, self] {
            try {
              vlmfig::io::require_writable_directory(o->out);
            } catch (const std::exception& e) {
              std::cerr << "vlmfig plot: --out: " << e.what() << "\n";
              return 2;
            }
            nlohmann::json doc;
            vlmfig::plot::PlotOptions po;
            po.select = o->select;
            try {
              doc = vlmfig::io::read_result_file(o->result_file);
              if (!o->case_file.empty()) po.shape = vlmfig::plot::planform_shape(vlmfig::io::read_case_file(o->case_file));
            } catch (const std::exception& e) {
              std::cerr << "vlmfig plot: " << e.what() << "\n";
              return 2;
            }
            po.data_root = o->data_root.empty() ? vlmfig::report::find_repository_root(std::filesystem::current_path())
                                                : std::filesystem::path(o->data_root);
            if (po.data_root.empty()) po.data_root = vlmfig::report::find_repository_root(self.parent_path());
            if (!o->data_root.empty() && !std::filesystem::is_directory(po.data_root / "validation_data")) {
              std::cerr << "vlmfig plot: --data-root " << o->data_root << ": no validation_data/ directory there\n";
              return 2;
            }
            // The case's title (vlmfig run and trim write it), else the file name.
            po.title = doc.contains("title") && doc.at("title").is_string() && !doc.at("title").get<std::string>().empty()
                           ? doc.at("title").get<std::string>()
                           : std::filesystem::path(o->result_file).filename().string();
            try {
              const auto set = vlmfig::plot::make_sweep_plots(doc, po);
              if (!o->quiet) {
                for (const auto& n : set.notes) std::cerr << "vlmfig plot: " << n << "\n";
                for (const auto& s : set.skipped) std::cerr << "vlmfig plot: skipped " << s << "\n";
              }
              for (const auto& p : vlmfig::plot::write_plot_set(set, o->out)) std::cout << p.string() << "\n";
              return 0;
            } catch (const std::exception& e) {
              std::cerr << "vlmfig plot: " << o->result_file << ": " << e.what() << "\n";
              return 2;
            }
          }};
}
VLMFIG_REGISTER_COMMAND(35, add_plot);

}  // namespace
}  // namespace vlmfig::cli
