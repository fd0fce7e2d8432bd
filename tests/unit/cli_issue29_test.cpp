// The CLI's front ends of issue 29: --method lifting-line's sections,
// derivatives a lifting line does not compute, the common options of
// flapping and converge (progress, time estimate, four default lattices),
// plot --select, and Kp/Kv left out for deflected flaps.
#include <nlohmann/json.hpp>
#include <regex>

#include "../support/scratch.hpp"
#include "cli_process.hpp"
#include "test_util.hpp"
#include "vlmfig/lifting_line.hpp"

namespace fs = std::filesystem;
using vlmfig_test::q;
using vlmfig_test::run_sh;
using vlmfig_test::slurp;
using vlmfig_test::write;

namespace {
const std::string kCli = VLMFIG_CLI;
fs::path dir() {
  static const fs::path d = vlmfig_test::scratch_dir("cli29");
  return d;
}
// A rectangle of aspect ratio 8 without [lattice] and with alpha derivatives.
const char* kRectangle =
    "[planform]\nshape = \"trapezoid\"\nspan = 8.0\ntip_chord = 1.0\n[wake]\nmodel = \"flat\"\n"
    "[flight]\nalpha_deg = 4.0\n[derivatives]\nalpha = true\n";
}  // namespace

TEST(CliIssue29, MethodLiftingLineUsesTheDefaultSectionsAndWarnsOfDerivatives) {
  const fs::path c = write(dir() / "rect.toml", kRectangle);
  const auto r = run_sh(kCli + " run " + q(c) + " --method lifting-line --format json", dir());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("points").at(0).at("lifting_line").at("sections_per_half").get<int>(),
            vlmfig::kLiftingLineDefaultSections);
  EXPECT_NE(r.err.find("[derivatives] alpha = true: the lifting line computes no alpha derivatives"), std::string::npos)
      << r.err;
  // --quiet: no warning.
  const auto quiet = run_sh(kCli + " run " + q(c) + " --method lifting-line --quiet --format json", dir());
  EXPECT_EQ(quiet.status, 0);
  EXPECT_EQ(quiet.err, "");
}

TEST(CliIssue29, FlappingTakesTheCommonOptions) {
  const fs::path c = fs::path(VLMFIG_EXAMPLES_DIR).parent_path() / "docs/tutorial/cases/flapping_plunge.toml";
  const auto json = run_sh(kCli + " flapping " + q(c) + " --quiet", dir());
  ASSERT_EQ(json.status, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  const auto csv = run_sh(kCli + " flapping " + q(c) + " --format csv -o " + q(dir() / "f.csv"), dir());
  ASSERT_EQ(csv.status, 0) << csv.err;
  const std::string text = slurp(dir() / "f.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')), "t_over_tau,CL,CDi,CPf,alpha_root_deg,flapping_rate,washout_deg");
  // One row per time step, the JSON's values (%.17g: the same doubles).
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    const double cl = std::stod(line.substr(line.find(',') + 1));
    EXPECT_EQ(cl, j.at("time_steps_data").at(rows).at("CL").get<double>());
    ++rows;
  }
  EXPECT_EQ(rows, j.at("time_steps_data").size());
  const auto table = run_sh(kCli + " flapping " + q(c) + " --format table", dir());
  ASSERT_EQ(table.status, 0);
  EXPECT_NE(table.out.find("ideal propulsive efficiency"), std::string::npos);
  EXPECT_EQ(run_sh(kCli + " flapping " + q(c) + " --format xml", dir()).status, 2);
}

TEST(CliIssue29, ConvergeDefaultsToFourLatticesWithProgressAndEstimate) {
  const fs::path c = write(dir() / "conv.toml",
                           "[planform]\nleading_edge_sweep_deg = 70.0\n[wake]\nmodel = \"flat\"\n[flight]\n"
                           "alpha_deg = [10.0, 20.0]\n");
  const auto r = run_sh(kCli + " converge " + q(c) + " --format json --progress", dir());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.at("lattices").size(), 4u) << j.at("lattices").dump();
  // One progress line per point per lattice, the last with 0 s left.
  const std::regex line(R"(vlmfig converge: lattice (\d)/4 \((\d+)x(\d+)\), point (\d)/2; [0-9.]+ s so far, about (\d+) s left)");
  std::size_t n = 0;
  std::string last;
  for (std::sregex_iterator it(r.err.begin(), r.err.end(), line), end; it != end; ++it, ++n) last = (*it)[5];
  EXPECT_EQ(n, 8u) << r.err;
  EXPECT_EQ(last, "0");
  const auto quiet = run_sh(kCli + " converge " + q(c) + " --lattices 4x4,8x8 --quiet", dir());
  EXPECT_EQ(quiet.status, 0);
  EXPECT_EQ(quiet.err, "");
}

TEST(CliIssue29, PlotSelectWritesTheSubsetAndRefusesABadSelection) {
  const fs::path c = write(dir() / "sel.toml",
                           "[planform]\nleading_edge_sweep_deg = 65.0\n[wake]\nmodel = \"flat\"\n[flight]\n"
                           "alpha_deg = [4.0, 8.0]\nheight_over_span = [0.2, 0.4, \"free\"]\n[[flaps]]\n"
                           "chord_fraction = 0.8\ndeflection_deg = [-5.0, 5.0]\n");
  ASSERT_EQ(run_sh(kCli + " run " + q(c) + " -o " + q(dir() / "sel.json"), dir()).status, 0);
  const auto r = run_sh(kCli + " plot " + q(dir() / "sel.json") + " --select h/b=0.2,free --select delta=5 --out " +
                            q(dir() / "sel"),
                        dir());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string svg = slurp(dir() / "sel/cl_alpha.svg");
  // Two settings left: (h/b 0.2, delta 5) and (free air, delta 5).
  EXPECT_NE(svg.find("id=\"series-CL-hb0.2_f5\""), std::string::npos);
  EXPECT_NE(svg.find("id=\"series-CL-free_f5\""), std::string::npos);
  EXPECT_EQ(svg.find("id=\"series-CL-hb0.4"), std::string::npos);
  EXPECT_EQ(svg.find("_fm5\""), std::string::npos);
  for (const char* bad : {"h/b=0.3", "beta=1", "delta#3=5", "alpha=x", "alpha"}) {
    const auto b = run_sh(kCli + " plot " + q(dir() / "sel.json") + " --select '" + bad + "' --out " + q(dir() / "bad"),
                          dir());
    EXPECT_EQ(b.status, 2) << bad;
    EXPECT_NE(b.err.find(std::string("--select \"") + bad + "\""), std::string::npos) << b.err;
  }
  EXPECT_FALSE(fs::exists(dir() / "bad/cl_alpha.svg"));
  // Kp and Kv: n/a in the table where a flap is deflected (every point here).
  const auto t = run_sh(kCli + " run " + q(c) + " --format table", dir());
  ASSERT_EQ(t.status, 0);
  EXPECT_NE(t.out.find(" n/a "), std::string::npos) << t.out;
}
