// Golden results: the current build's legacy variant vs
// tests/golden/expected/*.json and its reference variant vs
// expected_reference/*.json (regression references, not validation - see
// README.md), and the contract of `vlmfig diff` (files and folders).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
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

// One golden reference: a case of cases/ run with one variant (the CLI's
// --variant: the preset, then the case's own [model] switches).
struct GoldenCase {
  std::string variant, name;
};

// "reference/listed_1990", not the struct's bytes, in gtest's and ctest's lists.
void PrintTo(const GoldenCase& g, std::ostream* os) { *os << g.variant << "/" << g.name; }

std::vector<GoldenCase> golden_cases() {
  std::vector<GoldenCase> v;
  for (const char* variant : {"legacy", "reference"})
    for (const auto& n : case_names()) v.push_back({variant, n});
  return v;
}

// expected/ holds the legacy variant's references (as before issue 24),
// expected_reference/ the reference variant's.
std::filesystem::path expected_dir(const std::string& variant) {
  return kDir / (variant == "legacy" ? "expected" : "expected_" + variant);
}

class Golden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, MatchesReference) {
  const auto& [variant, name] = GetParam();
  const auto expected_path = expected_dir(variant) / (name + ".json");
  ASSERT_TRUE(std::filesystem::exists(expected_path))
      << expected_path << " missing: run tests/golden/regenerate.sh \"reason\"";
  const vlmfig::Variant v = variant == "legacy" ? vlmfig::Variant::legacy : vlmfig::Variant::reference;
  const vlmfig::Case c = vlmfig::io::read_case_file(kDir / "cases" / (name + ".toml"), nullptr, v);
  vlmfig::io::ResultMeta meta;
  meta.model = vlmfig::io::model_json(c.model);  // as the CLI records it: the switches are compared too
  const auto now = vlmfig::io::to_json(vlmfig::analyze(c), meta);
  auto old = vlmfig::io::read_result_file(expected_path.string());
  old.erase("title");  // the case's title, stamped by the CLI (regenerate.sh): not a result
  vlmfig::io::DiffOptions opt;
  // Regression references from the same code on the same machine: a
  // refactor that reorders floating-point sums moves the last digits only
  // (1e-13 relative has been seen), a change of physics far more.
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  // Written by regenerate.sh through the CLI, which stamps its provenance
  // (hash of the case file bytes, variant, solver and version): not a result.
  opt.ignore.push_back("case_fingerprint");
  const auto d = vlmfig::io::diff_results(old, now, opt);
  EXPECT_TRUE(d.equal()) << vlmfig::io::format_diff(d, expected_path.lexically_relative(kDir).string(),
                                                    "current build (" + variant + " variant)", opt)
                         << "If the change is intended: tests/golden/regenerate.sh \"why\" (both variants; "
                            "tests/golden/regenerate.sh --check lists what would change)";
}

INSTANTIATE_TEST_SUITE_P(CaseMatrix, Golden, ::testing::ValuesIn(golden_cases()),
                         [](const ::testing::TestParamInfo<GoldenCase>& i) {
                           return i.param.variant + "_" + i.param.name;
                         });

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

// stdout of `vlmfig diff ARGS` and its exit code.
std::pair<int, std::string> run_out(const std::string& args, const std::filesystem::path& out_file) {
  const std::string cmd = std::string("'") + VLMFIG_CLI + "' diff " + args + " > '" + out_file.string() + "' 2>&1";
  const int st = std::system(cmd.c_str());
  std::ifstream in(out_file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, text};
}

TEST(DiffCli, FoldersArePairedByNameWithASummaryFirst) {
  const auto tmp = vlmfig_test::scratch_dir("diff_dirs");
  std::filesystem::create_directories(tmp / "old");
  std::filesystem::create_directories(tmp / "new");
  for (const char* n : {"listed_1990", "ge_h03_a10"}) {
    const auto src = kDir / "expected" / (std::string(n) + ".json");
    std::filesystem::copy_file(src, tmp / "old" / src.filename());
    std::filesystem::copy_file(src, tmp / "new" / src.filename());
  }
  const std::string dirs = "'" + (tmp / "old").string() + "' '" + (tmp / "new").string() + "'";
  const auto [same_rc, same] = run_out(dirs, tmp / "out.txt");
  EXPECT_EQ(same_rc, 0) << same;
  EXPECT_NE(same.find("equal: 2 file(s) compared, 0 differ"), std::string::npos) << same;
  auto doc = vlmfig::io::read_result_file((tmp / "new" / "ge_h03_a10.json").string());
  doc["points"][0]["CL"] = doc["points"][0]["CL"].get<double>() * 1.01;  // a 1 % change of one coefficient
  std::ofstream(tmp / "new" / "ge_h03_a10.json") << doc.dump(2);
  const auto [rc, text] = run_out(dirs, tmp / "out.txt");
  EXPECT_EQ(rc, 1) << text;
  // 0.01 / 1.01 relative to the larger value.
  EXPECT_NE(text.find("  points[*].CL: 1 differ, largest rel 9.901e-03"), std::string::npos) << text;
  EXPECT_NE(text.find("at ge_h03_a10.json:points[0].CL"), std::string::npos) << text;
  EXPECT_NE(text.find("DIFFERENT: 2 file(s) compared, 1 differ"), std::string::npos) << text;
  std::filesystem::remove(tmp / "old" / "listed_1990.json");
  const auto [rc2, text2] = run_out(dirs + " --detail", tmp / "out.txt");
  EXPECT_EQ(rc2, 1) << text2;
  EXPECT_NE(text2.find("listed_1990.json: only in "), std::string::npos) << text2;
  EXPECT_NE(text2.find("\n  points[0].CL: "), std::string::npos) << text2;  // --detail: the field itself
  EXPECT_EQ(run("'" + (tmp / "old").string() + "' '" + (tmp / "new" / "ge_h03_a10.json").string() + "'"), 2)
      << "a folder against a file is bad input";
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
