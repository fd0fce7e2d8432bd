// The CLI contract: vlmfig run CASE.toml [--format] [-o] [--variant] [--solver].
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <iterator>
#include <sstream>
#include <string>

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

// Issue 22 item 4: a case that leaves [lattice] out runs on the variant's
// default (reference 24 x 24 cosine, measured in docs/converge.md; legacy
// the 1990 5 x 4 uniform), --variant moves it with the variant, the result
// says which lattice it ran on, and a coarser reference lattice warns.
TEST(Cli, LatticeDefaultFollowsTheVariantAndIsReported) {
  const std::string wing = "[planform]\nleading_edge_sweep_deg = 70.0\n[wake]\nmodel = \"flat\"\n[flight]\nalpha_deg = 10.0\n";
  const auto bare = temp_file("default_lattice.toml", wing);
  const CliRun ref = run_cli("run " + bare.string() + " --variant reference --format json");
  ASSERT_EQ(ref.status, 0) << ref.err;
  const auto jr = nlohmann::json::parse(ref.out);
  EXPECT_EQ(jr.at("lattice").at("chordwise"), 24);
  EXPECT_EQ(jr.at("lattice").at("spanwise"), 24);
  EXPECT_EQ(jr.at("lattice").at("spacing"), "cosine");
  EXPECT_EQ(jr.at("lattice").at("variant_default"), true);
  EXPECT_EQ(ref.err.find("coarser"), std::string::npos) << ref.err;
  // The default is that lattice: the same case with it written out gives
  // the same CL to the last bit (same arithmetic).
  const auto spelled = temp_file("spelled_lattice.toml", wing + "[lattice]\nchordwise = 24\nspanwise = 24\nspacing = \"cosine\"\n");
  const CliRun sp = run_cli("run " + spelled.string() + " --variant reference --format json");
  ASSERT_EQ(sp.status, 0) << sp.err;
  const auto js = nlohmann::json::parse(sp.out);
  EXPECT_EQ(js.at("points").at(0).at("CL").get<double>(), jr.at("points").at(0).at("CL").get<double>());
  EXPECT_EQ(js.at("lattice").at("variant_default"), false);
  // --variant legacy: the 1990 lattice, no warning.
  const CliRun leg = run_cli("run " + bare.string() + " --variant legacy --format json");
  ASSERT_EQ(leg.status, 0) << leg.err;
  const auto jl = nlohmann::json::parse(leg.out);
  EXPECT_EQ(jl.at("lattice").at("chordwise"), 5);
  EXPECT_EQ(jl.at("lattice").at("spanwise"), 4);
  EXPECT_EQ(jl.at("lattice").at("spacing"), "uniform");
  EXPECT_EQ(leg.err.find("coarser"), std::string::npos) << leg.err;
  // A reference lattice coarser than the default warns, naming the keys.
  const auto coarse = temp_file("coarse_lattice.toml", wing + "[lattice]\nchordwise = 12\nspanwise = 12\n");
  const CliRun co = run_cli("run " + coarse.string() + " --variant reference --format json");
  ASSERT_EQ(co.status, 0) << co.err;
  EXPECT_NE(co.err.find("lattice.chordwise x lattice.spanwise = 12 x 12 is coarser"), std::string::npos) << co.err;
  EXPECT_EQ(nlohmann::json::parse(co.out).at("lattice").at("spacing"), "cosine");  // spacing left out: the default
  // 0 is not a way to ask for the default.
  const auto zero = temp_file("zero_lattice.toml", wing + "[lattice]\nchordwise = 0\n");
  const CliRun z = run_cli("run " + zero.string());
  EXPECT_EQ(z.status, 2);
  EXPECT_NE(z.err.find("lattice.chordwise"), std::string::npos) << z.err;
  EXPECT_NE(z.err.find(">= 1"), std::string::npos) << z.err;
  for (const auto& f : {bare, spelled, coarse, zero}) std::filesystem::remove(f);
}

// Issue 29 item 5: the listing's per-point flap scheme (legacy) warns when
// a hinge cuts panels mid-chord; a hinge on the panel edges (x = 0.8 on 5
// uniform panels of a rectangle) and the reference's fitted lattice do not.
TEST(Cli, HingeCuttingPanelsMidChordWarnsOnTheListingsLattice) {
  auto rect = [](double xh) {
    std::ostringstream s;
    s << "[planform]\nshape = \"trapezoid\"\nspan = 4.0\ntip_chord = 1.0\n[lattice]\nchordwise = 5\nspanwise = 4\n"
      << "spacing = \"uniform\"\n[wake]\nmodel = \"flat\"\n[flight]\nalpha_deg = 5.0\n[[flaps]]\nedge = \"trailing\"\n"
      << "hinge = [[" << xh << ", 0.0], [" << xh << ", 2.0]]\ndeflection_deg = 5.0\n";
    return s.str();
  };
  const auto on_edge = temp_file("hinge_on_edge.toml", rect(0.8));
  const auto mid = temp_file("hinge_mid_panel.toml", rect(0.7));
  const std::string cut = "its hinge cuts 4 of the 4 strips it spans mid-panel on the 5 x 4 lattice";
  const CliRun a = run_cli("run " + on_edge.string() + " --variant legacy --format csv");
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.err.find("hinge cuts"), std::string::npos) << a.err;
  const CliRun b = run_cli("run " + mid.string() + " --variant legacy --format csv");
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_NE(b.err.find("flaps[0]: " + cut), std::string::npos) << b.err;
  const CliRun r = run_cli("run " + mid.string() + " --variant reference --format csv");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("hinge cuts"), std::string::npos) << r.err;  // built around the flap
  // converge names it for each lattice that cuts the hinge (10 panels: 0.7 is an edge).
  const CliRun c = run_cli("converge " + mid.string() + " --variant legacy --lattices 5x4,10x8 --format json");
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_NE(c.err.find(cut), std::string::npos) << c.err;
  EXPECT_EQ(c.err.find("on the 10 x 8 lattice"), std::string::npos) << c.err;
  for (const auto& f : {on_edge, mid}) std::filesystem::remove(f);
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
