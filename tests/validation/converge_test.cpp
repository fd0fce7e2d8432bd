// `vlmfig converge` on every example of examples/ (issue 13 deliverable 1)
// and the derivatives against AVL (deliverable 3).
//
// Examples: the CLI must run every example on small lattices (2x2, 3x3, 4x4
// per half wing; the machine is slow and shared) and write JSON with, per
// point, every coefficient and derivative the issue names on each lattice,
// and an SVG. What is asserted about the numbers: the value on each lattice
// is the one `vlmfig run` gives for the case with that lattice (the study
// reports the program's own numbers: equality to the JSON's 17 digits).
//
// AVL: every comparison of report/budget.hpp avl_derivative_checks is
// computed and each verdict is printed; a comparison outside its tolerance
// (built from AVL's printing, AVL's and our discretisation error, AVL's
// flap linearisation: nothing fitted) is a finding the report states, so it
// is listed, and the test fails only if the reference variant misses a
// derivative the two programs compute in the same way: dCL/dalpha at
// alpha = 0 in free air (the potential slope, no modelling difference).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unistd.h>

#include "vlmfig/report/budget.hpp"
#include "vlmfig/report/dataset.hpp"

namespace {

const std::filesystem::path kRoot = VLMFIG_SOURCE_DIR;

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    path = std::filesystem::path(VLMFIG_BINARY_DIR) / ("converge_test." + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

int run(const std::string& cmd) { return std::system(cmd.c_str()); }

}  // namespace

TEST(ConvergeCli, EveryExample) {
  TempDir tmp;
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kRoot / "examples")) {
    if (e.path().extension() != ".toml") continue;
    ++n;
    const std::string name = e.path().stem().string();
    const auto json = tmp.path / (name + ".json"), svg = tmp.path / (name + ".svg");
    const std::string cmd = std::string(VLMFIG_CLI) + " converge " + e.path().string() +
                            " --lattices 2x2,3x3,4x4 --format json -o " + json.string() + " --svg " + svg.string() +
                            " 2> " + (tmp.path / (name + ".err")).string();
    ASSERT_EQ(run(cmd), 0) << cmd << "\n" << slurp(tmp.path / (name + ".err"));
    const auto j = nlohmann::json::parse(slurp(json));
    ASSERT_EQ(j["lattices"].size(), 3u) << name;
    ASSERT_FALSE(j["points"].empty()) << name;
    EXPECT_NE(slurp(svg).find("<svg"), std::string::npos) << name;
    for (const auto& p : j["points"]) {
      for (const char* q : {"CL", "CL_p", "CL_v", "CM", "x_cp", "Kp", "Kv", "dCL_dalpha", "dCM_dalpha"}) {
        ASSERT_TRUE(p["quantities"].contains(q)) << name << " " << q;
        EXPECT_EQ(p["quantities"][q]["values"].size(), 3u) << name << " " << q;
        EXPECT_TRUE(p["quantities"][q].contains("gci_fine_relative")) << name << " " << q;
        EXPECT_TRUE(p["quantities"][q].contains("verdict")) << name << " " << q;
      }
      if (!p["flap_deflections_deg"].empty()) {
        EXPECT_TRUE(p["quantities"].contains("dCL_ddelta[0]")) << name;
        EXPECT_TRUE(p["quantities"][std::string("dCM_ddelta[0]")].contains("richardson_limit")) << name;
      }
    }
    // The finest lattice's CL equals `vlmfig run` with that lattice.
    const auto run_json = tmp.path / (name + "_run.json");
    const auto override_toml = tmp.path / (name + "_4x4.toml");
    {
      std::string text = slurp(e.path());
      // Replace the [lattice] counts: append a [lattice] table if absent.
      std::istringstream in(text);
      std::ostringstream out;
      std::string line;
      bool in_lat = false, seen = false;
      while (std::getline(in, line)) {
        if (!line.empty() && line[0] == '[') {
          if (in_lat && !seen) {
            out << "chordwise = 4\nspanwise = 4\n";
            seen = true;
          }
          in_lat = line.rfind("[lattice]", 0) == 0;
        }
        if (in_lat && (line.rfind("chordwise", 0) == 0 || line.rfind("spanwise", 0) == 0)) continue;
        out << line << "\n";
      }
      if (in_lat && !seen) {
        out << "chordwise = 4\nspanwise = 4\n";
        seen = true;
      }
      if (!seen) out << "\n[lattice]\nchordwise = 4\nspanwise = 4\n";
      std::ofstream(override_toml) << out.str();
    }
    ASSERT_EQ(run(std::string(VLMFIG_CLI) + " run " + override_toml.string() + " --format json -o " + run_json.string() +
                  " 2>/dev/null"),
              0)
        << name;
    const auto r = nlohmann::json::parse(slurp(run_json));
    ASSERT_EQ(r["points"].size(), j["points"].size()) << name;
    for (std::size_t k = 0; k < r["points"].size(); ++k)
      EXPECT_EQ(r["points"][k]["CL"].get<double>(), j["points"][k]["quantities"]["CL"]["values"][2].get<double>())
          << name << " point " << k;
  }
  EXPECT_GE(n, 6);
}

TEST(DerivativesAgainstAvl, EveryComparisonComputedAndTheSlopeMatches) {
  const auto ds = vlmfig::report::load_dataset(kRoot / "validation_data/avl_3p40_delta70/dataset.toml");
  const auto checks = vlmfig::report::avl_derivative_checks(ds);
  ASSERT_GE(checks.size(), 10u);  // slope, CM slope, 8 flap rows
  int misses = 0;
  for (const auto& c : checks) {
    ASSERT_TRUE(c.computed) << c.quantity << " " << c.condition << ": " << c.note;
    std::printf("%-22s %-32s AVL %+.5f ours %+.5f diff %+.5f tol %.5f %s\n", c.quantity.c_str(), c.condition.c_str(),
                c.avl, c.model, c.model - c.avl, c.tol, c.pass ? "pass" : "MISS");
    misses += c.pass ? 0 : 1;
    EXPECT_GT(c.tol, 0.0) << c.quantity;
  }
  std::printf("%d of %zu derivative comparisons outside their tolerance (reported in reports/accuracy.md section 8)\n",
              misses, checks.size());
  EXPECT_TRUE(checks[0].pass) << "dCL/dalpha at alpha 0: ours " << checks[0].model << " per deg, AVL " << checks[0].avl
                              << ", tol " << checks[0].tol << " (" << checks[0].tol_text << "), margin "
                              << checks[0].tol - std::fabs(checks[0].model - checks[0].avl);
}
