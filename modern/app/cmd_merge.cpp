// vlmfig merge SHARD.json... [-o FILE] [--format json|csv|table]
//   joins the outputs of `vlmfig run --shard K/N` into the result the
//   unsharded run writes (byte-identical JSON). Exit 0 merged, 2 bad input
//   (not a shard output, different cases, overlapping or missing points).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "output.hpp"
#include "vlmfig/io/diff.hpp"
#include "vlmfig/io/sweep.hpp"
#include "vlmfig/io/writers.hpp"

namespace vlmfig::cli {
namespace {

struct MergeArgs {
  std::vector<std::string> inputs;
  std::string output, format = "json";
};

std::pair<CLI::App*, Runner> add_merge(CLI::App& app, const Context&) {
  auto o = std::make_shared<MergeArgs>();
  CLI::App* merge = app.add_subcommand(
      "merge", "join the JSON outputs of vlmfig run --shard K/N into the unsharded result (docs/sweeps.md)");
  merge->add_option("shards", o->inputs, "shard outputs (JSON), any order; all N of them")->required();
  merge->add_option("-o,--output", o->output, "output file (default: stdout); written atomically");
  merge->add_option("--format", o->format, "output format")
      ->check(CLI::IsMember({"json", "csv", "table"}))
      ->capture_default_str();
  return {merge, [o] {
            try {
              std::vector<std::pair<std::string, nlohmann::json>> docs;
              for (const auto& f : o->inputs) docs.emplace_back(f, vlmfig::io::read_result_file(f));
              Output out(o->output);
              for (const auto& f : o->inputs) out.refuse_input(f);
              const auto [r, meta] = vlmfig::io::merge_shards(docs);
              out.commit(o->format == "json"  ? vlmfig::io::write_json_meta(r, meta)
                         : o->format == "csv" ? vlmfig::io::write_csv(r)
                                              : vlmfig::io::write_table(r));
              return 0;
            } catch (const vlmfig::io::DiffInputError& e) {
              std::cerr << "vlmfig merge: " << e.what() << "\n";
              return 2;
            } catch (const vlmfig::io::SweepError& e) {
              std::cerr << "vlmfig merge: " << e.what() << "\n";
              return 2;
            } catch (const OutputError& e) {
              std::cerr << "vlmfig merge: " << e.what() << "\n";
              return 2;
            } catch (const std::exception& e) {
              std::cerr << "vlmfig merge: " << e.what() << "\n";
              return 1;
            }
          }};
}
VLMFIG_REGISTER_COMMAND(35, add_merge);

}  // namespace
}  // namespace vlmfig::cli
