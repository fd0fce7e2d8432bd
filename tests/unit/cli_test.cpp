// The CLI contract: vlmfig run CASE.toml [--format] [-o] [--variant] [--solver].
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <iterator>

#include "test_util.hpp"
#include "../support/scratch.hpp"

namespace {
struct CliRun {
  int status;
  std::string out;  // stdout
  std::string err;  // stderr (warnings such as an unconverged wake go here, apart from the data)
};

CliRun run_cli(const std::string& args) {
  const auto err_file =
      vlmfig_test::process_scratch() / "stderr.txt";
  const std::string cmd = std::string(VLMFIG_CLI) + " " + args + " 2>" + err_file.string();
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (p && fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int st = p ? pclose(p) : -1;
  std::ifstream in(err_file);
  const std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(err_file);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out, err};
}

std::string example(const char* name) { return std::string(VLMFIG_EXAMPLES_DIR) + "/" + name; }

std::filesystem::path temp_file(const std::string& name, const std::string& text) {
  const auto p = vlmfig_test::process_scratch() / name;
  std::ofstream(p) << text;
  return p;
}
}  // namespace

TEST(Cli, RunListedCaseJson) {
  const CliRun r = run_cli("run " + example("listed_1990.toml") + " --variant legacy --format json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("schema"), "vlmfig-result/1");
  EXPECT_EQ(j.at("variant"), "legacy");
  // Fortran port value (see analysis_test.cpp); JSON keeps 17 digits.
  EXPECT_TRUE(vlmfig::test::near_rel(j.at("points").at(0).at("CL").get<double>(), 2.05846432038833216, 1e-9));
}

TEST(Cli, EveryExampleRuns) {
  for (const auto& e : std::filesystem::directory_iterator(VLMFIG_EXAMPLES_DIR)) {
    if (e.path().extension() != ".toml") continue;
    const CliRun r = run_cli("run " + e.path().string() + " --format csv");
    EXPECT_EQ(r.status, 0) << e.path() << "\n" << r.out;
    EXPECT_EQ(r.out.rfind("alpha_deg,", 0), 0u) << e.path();
  }
}

TEST(Cli, OutputFileAndTable) {
  const auto out = vlmfig_test::process_scratch() / "out.txt";
  const CliRun r = run_cli("run " + example("listed_1990.toml") + " --format table -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream in(out);
  std::string first;
  std::getline(in, first);
  EXPECT_NE(first.find("vlmfig (legacy"), std::string::npos);
}

TEST(Cli, UnknownKeyExitsWithItsName) {
  const auto p = temp_file("unknown.toml", "[wake]\nnode = 5\n");
  const CliRun r = run_cli("run " + p.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("wake.node"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean 'wake.nodes'"), std::string::npos) << r.err;
}

TEST(Cli, VariantOptionOverridesTheCaseFile) {
  // listed_1990.toml says variant = "legacy"; --variant reference overrides it.
  const CliRun r = run_cli("run " + example("listed_1990.toml") + " --variant reference --format json");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(nlohmann::json::parse(r.out).at("variant"), "reference");
  const CliRun l = run_cli("run " + example("listed_1990.toml") + " --format json");
  ASSERT_EQ(l.status, 0) << l.out;
  EXPECT_EQ(nlohmann::json::parse(l.out).at("variant"), "legacy");
}

TEST(Cli, UnwritableOutputIsRefusedBeforeComputing) {
  const std::string bad = "/nonexistent-dir-vlmfig/out.json";
  const CliRun r = run_cli("run " + example("listed_1990.toml") + " -o " + bad);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.err.find("cannot write the output file " + bad), std::string::npos) << r.err;
}

TEST(Cli, OutputFileIsWrittenWholeAndNoTemporaryIsLeft) {
  const auto dir = vlmfig_test::process_scratch() / "atomic";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto out = dir / "r.json";
  std::ofstream(out) << "old";
  const CliRun r = run_cli("run " + example("listed_1990.toml") + " -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);  // the complete new file
  EXPECT_EQ(j.at("schema"), "vlmfig-result/1");
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1) << "a temporary file was left behind";
  // A failing run (bad case) leaves the old file untouched.
  const auto bad_case = temp_file("bad.toml", "[lattice]\nchordwise = 0\n");
  const CliRun f = run_cli("run " + bad_case.string() + " -o " + out.string());
  EXPECT_EQ(f.status, 2) << f.out;
  std::ifstream again(out);
  EXPECT_EQ(nlohmann::json::parse(again).at("schema"), "vlmfig-result/1");
}

TEST(Cli, FortranSolverAgreesWithModern) {
  if (!std::filesystem::exists(std::string(VLMFIG_BIN_DIR) + "/vlmfig-legacy"))
    GTEST_SKIP() << "vlmfig-legacy not built";
  const CliRun f = run_cli("run " + example("listed_1990.toml") + " --solver fortran");
  ASSERT_EQ(f.status, 0) << f.out;
  const auto j = nlohmann::json::parse(f.out);
  EXPECT_EQ(j.at("solver"), "fortran");
  const auto& p = j.at("points").at(0);
  // The 1e-9 contract between the legacy variant and the port.
  EXPECT_TRUE(vlmfig::test::near_rel(p.at("CL").get<double>(), 2.05846432038833216, 1e-9));
  EXPECT_TRUE(vlmfig::test::near_rel(p.at("CM").get<double>(), -1.31254392994988045, 1e-9));
  EXPECT_EQ(p.at("wake").at("iterations"), 10);
}

TEST(Cli, NamelistSubcommand) {
  const CliRun r = run_cli("namelist " + example("listed_1990.toml"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("&PANEL"), std::string::npos);
  EXPECT_NE(r.out.find("NCMAX=19"), std::string::npos);
}
