// Golden results: the current legacy variant vs tests/golden/expected/*.json
// (regression references, not validation - see README.md), and the exit-code
// contract of `vlmfig diff`.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

#include "vlmfig/analysis.hpp"
#include "vlmfig/io/diff.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/io/writers.hpp"
#include "../support/scratch.hpp"

namespace {

const std::filesystem::path kDir = VLMFIG_GOLDEN_DIR;

std::vector<std::string> case_names() {
  std::vector<std::string> v;
  for (const auto& e : std::filesystem::directory_iterator(kDir / "cases"))
    if (e.path().extension() == ".toml") v.push_back(e.path().stem().string());
  std::sort(v.begin(), v.end());
  return v;
}

class Golden : public ::testing::TestWithParam<std::string> {};

TEST_P(Golden, MatchesReference) {
  const std::string name = GetParam();
  const auto expected_path = kDir / "expected" / (name + ".json");
  ASSERT_TRUE(std::filesystem::exists(expected_path))
      << expected_path << " missing: run tests/golden/regenerate.sh \"reason\"";
  const vlmfig::Case c = vlmfig::io::read_case_file(kDir / "cases" / (name + ".toml"));
  const auto now = vlmfig::io::to_json(vlmfig::analyze(c));
  auto old = vlmfig::io::read_result_file(expected_path.string());
  old.erase("title");  // the case's title, stamped by the CLI (regenerate.sh): not a result
  vlmfig::io::DiffOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  // Written by regenerate.sh through the CLI, which stamps its provenance
  // (hash of the case file bytes, variant, solver and version): not a result.
  opt.ignore.push_back("case_fingerprint");
  const auto d = vlmfig::io::diff_results(old, now, opt);
  EXPECT_TRUE(d.equal()) << vlmfig::io::format_diff(d, "expected/" + name + ".json", "current build", opt)
                         << "If the change is intended: tests/golden/regenerate.sh \"why\"";
}

INSTANTIATE_TEST_SUITE_P(CaseMatrix, Golden, ::testing::ValuesIn(case_names()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

int run(const std::string& args) {
  const std::string cmd = std::string("'") + VLMFIG_CLI + "' diff " + args + " > /dev/null 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

TEST(DiffCli, ExitCodes) {
  const auto tmp = vlmfig_test::scratch_dir("diff");
  std::filesystem::create_directories(tmp);
  const std::string a = (kDir / "expected" / "listed_1990.json").string();
  ASSERT_TRUE(std::filesystem::exists(a));
  auto doc = vlmfig::io::read_result_file(a);
  doc["points"][0]["CL"] = doc["points"][0]["CL"].get<double>() * (1.0 + 1e-6);
  std::ofstream(tmp / "b.json") << doc.dump(2);
  std::ofstream(tmp / "bad.json") << "{ not json";
  std::ofstream(tmp / "other.json") << R"({"schema": "something-else/2"})";
  const std::string b = (tmp / "b.json").string();
  EXPECT_EQ(run("'" + a + "' '" + a + "'"), 0);
  EXPECT_EQ(run("'" + a + "' '" + b + "'"), 1);                  // 1e-6 relative > default 1e-9
  EXPECT_EQ(run("'" + a + "' '" + b + "' --rtol 1e-5"), 0);      // within tolerance
  EXPECT_EQ(run("'" + a + "' '" + b + "' --ignore points"), 0);  // path skipped
  EXPECT_EQ(run("'" + a + "' '" + (tmp / "missing.json").string() + "'"), 2);
  EXPECT_EQ(run("'" + a + "' '" + (tmp / "bad.json").string() + "'"), 2);
  EXPECT_EQ(run("'" + a + "' '" + (tmp / "other.json").string() + "'"), 2);
  std::filesystem::remove_all(tmp);
}

TEST(DiffLibrary, ReportsPathsAndMissingKeys) {
  nlohmann::json a = {{"schema", "vlmfig-result/1"}, {"points", {{{"CL", 1.0}, {"x", "a"}}}}};
  nlohmann::json b = {{"schema", "vlmfig-result/1"}, {"points", {{{"CL", 1.1}, {"y", true}}}}};
  const auto d = vlmfig::io::diff_results(a, b);
  ASSERT_EQ(d.differences.size(), 3u);
  EXPECT_EQ(d.differences[0].path, "points[0].CL");
  EXPECT_EQ(d.differences[1].path, "points[0].x");
  EXPECT_EQ(d.differences[1].new_value, "(missing)");
  EXPECT_EQ(d.differences[2].path, "points[0].y");
}

}  // namespace
