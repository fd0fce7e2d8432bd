// ParaView views of the lattice and the wake (io/vtk.hpp, vlmfig run --vtk).
// The files are read back with the small parser below and compared with
// solve_point / analyze and with the planform's closed-form geometry.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "test_util.hpp"
#include "vlmfig/analysis.hpp"
#include "vlmfig/images.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/io/vtk.hpp"
#include "../support/scratch.hpp"

namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

// ------------------------------------------------------------ VTP reading
struct Vtp {
  long points = 0, verts = 0, lines = 0, polys = 0;
  std::vector<double> xyz;                          // Points, 3 per point
  std::vector<double> connectivity, offsets;
  std::map<std::string, std::vector<double>> data;  // PointData and CellData arrays by name
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<double> numbers(const std::string& text) {
  std::vector<double> v;
  std::istringstream in(text);
  double d;
  while (in >> d) v.push_back(d);
  return v;
}

Vtp parse_vtp(const std::string& s) {
  Vtp v;
  std::smatch m;
  auto count = [&](const char* name) {
    std::smatch q;
    return std::regex_search(s, q, std::regex(std::string(name) + "=\"([0-9]+)\"")) ? std::stol(q[1].str()) : -1L;
  };
  v.points = count("NumberOfPoints");
  v.verts = count("NumberOfVerts");
  v.lines = count("NumberOfLines");
  v.polys = count("NumberOfPolys");
  const std::regex arr("<DataArray type=\"[A-Za-z0-9]+\" Name=\"([^\"]+)\"[^>]*>([^<]*)</DataArray>");
  for (auto it = std::sregex_iterator(s.begin(), s.end(), arr); it != std::sregex_iterator(); ++it) {
    const std::string name = (*it)[1].str();
    const std::vector<double> vals = numbers((*it)[2].str());
    if (name == "Points") v.xyz = vals;
    else if (name == "connectivity") v.connectivity = vals;
    else if (name == "offsets") v.offsets = vals;
    else v.data[name] = vals;
  }
  return v;
}

// Cell c's point indices.
std::vector<std::size_t> cell(const Vtp& v, std::size_t c) {
  const std::size_t b = c == 0 ? 0 : static_cast<std::size_t>(v.offsets[c - 1]);
  const std::size_t e = static_cast<std::size_t>(v.offsets[c]);
  std::vector<std::size_t> out;
  for (std::size_t k = b; k < e; ++k) out.push_back(static_cast<std::size_t>(v.connectivity[k]));
  return out;
}
vlmfig::Vec3 point(const Vtp& v, std::size_t i) { return {v.xyz[3 * i], v.xyz[3 * i + 1], v.xyz[3 * i + 2]}; }

const char* kCase = R"(
[planform]
leading_edge_sweep_deg = 70.0
[lattice]
chordwise = 5
spanwise = 4
[wake]
model = "relaxed"
nodes = 6
max_iterations = 4
[flight]
alpha_deg = 12.0
height_over_span = [0.3]
[[flaps]]
edge = "trailing"
hinge = [[0.85, 0.05], [0.85, 0.28]]
deflection_deg = [10.0]
)";

fs::path fresh_dir(const std::string& name) {
  const fs::path d = vlmfig_test::process_scratch() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(Vtk, LatticeHoldsMirroredPanelsWithTheSolvedCirculationAndFlapFlags) {
  const vlmfig::Case c = vlmfig::io::parse_case(kCase);
  const vlmfig::OperatingPoint op = vlmfig::operating_points(c).at(0);
  const vlmfig::PointSolution s = vlmfig::solve_point(c, op);
  const std::vector<int> ids = vlmfig::io::flap_panel_ids(c);
  const Vtp v = parse_vtp(vlmfig::io::vtp_lattice(s.lattice, s.gamma, ids, 1.0, true));
  const long n = 5 * 4;  // nchord * nspan per half
  ASSERT_EQ(v.polys, 2 * n);
  EXPECT_EQ(v.points, 4 * 2 * n);
  ASSERT_EQ(v.data.at("circulation").size(), static_cast<std::size_t>(2 * n));
  for (std::size_t q = 0; q < static_cast<std::size_t>(2 * n); ++q) {
    const std::size_t flat = q % static_cast<std::size_t>(n);  // starboard half, then the port mirror
    // %.17g round-trips a double exactly.
    EXPECT_EQ(v.data.at("circulation")[q], s.gamma(static_cast<Eigen::Index>(flat))) << q;
    EXPECT_EQ(v.data.at("side")[q], q < static_cast<std::size_t>(n) ? 0.0 : 1.0);
    // TE flap with a hinge at x = 0.85 from y = 0.05 to 0.28 (root chord 1):
    // its panels are those whose control point lies behind the hinge between
    // the hinge's ends.
    const vlmfig::Vec3 cp = s.lattice.control[flat];
    const bool on_flap = cp.x >= 0.85 && cp.y >= 0.05 && cp.y <= 0.28;
    EXPECT_EQ(v.data.at("flap_id")[q], on_flap ? 1.0 : 0.0) << "panel " << flat << " at " << cp.x << ", " << cp.y;
  }
  int flagged = 0;
  for (int id : ids) flagged += id;
  EXPECT_GT(flagged, 0);
  // Strip sums.
  for (int i = 0; i < 4; ++i) {
    double g = 0;
    for (int k = 0; k < 5; ++k) g += s.gamma(static_cast<Eigen::Index>(k + 5 * i));
    EXPECT_TRUE(vlmfig::test::near_rel(v.data.at("strip_circulation")[static_cast<std::size_t>(5 * i)], g, 1e-15, 1e-15));
  }
}

TEST(Vtk, UndeflectedPanelsTileThePlanform) {
  vlmfig::Case c = vlmfig::io::parse_case(kCase);
  c.flaps[0].deflection_deg = {0.0};
  const vlmfig::PointSolution s = vlmfig::solve_point(c, vlmfig::operating_points(c).at(0));
  const Vtp v = parse_vtp(vlmfig::io::vtp_lattice(s.lattice, s.gamma, {}, 1.0, true));
  // 70 deg pointed delta, root chord 1: x_LE = |y| tan 70, TE at x = 1, area
  // (both halves) = semi-span = 1 / tan 70.
  const double t = std::tan(70.0 * kPi / 180.0);
  double area = 0;
  for (std::size_t q = 0; q < static_cast<std::size_t>(v.polys); ++q) {
    const auto ix = cell(v, q);
    ASSERT_EQ(ix.size(), 4u);
    double a2 = 0;  // shoelace: positive = counter-clockwise seen from above (+z normal)
    for (std::size_t k = 0; k < 4; ++k) {
      const vlmfig::Vec3 p = point(v, ix[k]), r = point(v, ix[(k + 1) % 4]);
      a2 += p.x * r.y - r.x * p.y;
      EXPECT_EQ(p.z, 0.0);
      // Corners lie between the leading edge and the trailing edge; 1e-12:
      // round-off of the corner recursion over 5 panels (factors 4/3, 1/3).
      EXPECT_GE(p.x, std::fabs(p.y) * t - 1e-12);
      EXPECT_LE(p.x, 1.0 + 1e-12);
    }
    EXPECT_GT(a2, 0.0) << "cell " << q;
    area += a2 / 2;
  }
  // Straight edges: the quads tile the triangle exactly (round-off only).
  EXPECT_TRUE(vlmfig::test::near_rel(area, 1.0 / t, 1e-12));
  // Leading-edge corners of the first panel row are on the leading edge.
  const auto first = cell(v, 0);
  EXPECT_NEAR(point(v, first[0]).x, point(v, first[0]).y * t, 1e-12);  // as above
}

TEST(Vtk, WakeLinesAndTheirGroundImages) {
  const vlmfig::Case c = vlmfig::io::parse_case(kCase);
  const vlmfig::OperatingPoint op = vlmfig::operating_points(c).at(0);
  const vlmfig::PointSolution s = vlmfig::solve_point(c, op);
  const vlmfig::GroundPlane gp =
      vlmfig::make_ground_plane(*op.height_over_span * s.planform.span, op.alpha_deg * kPi / 180.0, c.model.exact_ground_image);
  const Vtp v = parse_vtp(vlmfig::io::vtp_wake(s.wake, &gp, 1.0, true));
  const long lines = 2 * 4 * 2 * 2;  // (left, right) x strips x (starboard, port) x (real, image)
  ASSERT_EQ(v.lines, lines);
  const long per_line = 6 + 2;  // trailing-edge point and NWAKE + 1 nodes
  ASSERT_EQ(v.points, lines * per_line);
  // First line: strip 0's left line, as solved.
  const auto l0 = cell(v, 0);
  ASSERT_EQ(l0.size(), static_cast<std::size_t>(per_line));
  EXPECT_EQ(point(v, l0[0]).x, s.wake.left[0].te.x);
  EXPECT_EQ(point(v, l0.back()).z, s.wake.left[0].nodes.back().z);
  // Images: the second half of the lines mirror the first half in the
  // ground plane: equal and opposite heights above it, same y.
  const std::size_t half = static_cast<std::size_t>(lines / 2);
  for (std::size_t q = 0; q < half; ++q) {
    EXPECT_EQ(v.data.at("image")[q], 0.0);
    EXPECT_EQ(v.data.at("image")[q + half], 1.0);
    const auto a = cell(v, q), b = cell(v, q + half);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      const vlmfig::Vec3 p = point(v, a[k]), r = point(v, b[k]);
      EXPECT_EQ(p.y, r.y);
      // Lengths of order 1 root chord; reflection round-off ~1e-15.
      EXPECT_NEAR(vlmfig::height_above_ground(r, gp), -vlmfig::height_above_ground(p, gp), 1e-12);
      EXPECT_GT(vlmfig::height_above_ground(p, gp), 0.0);
    }
  }
}

TEST(Vtk, EveryIterationThroughTheSolveHook) {
  const vlmfig::Case c = vlmfig::io::parse_case(kCase);
  const fs::path d = fresh_dir("hook");
  vlmfig::Result r;
  {
    vlmfig::io::VtkViews views(c, d, {true, true});
    vlmfig::AnalysisHooks hooks;
    hooks.on_solve = [&](std::size_t i, int it, const vlmfig::Lattice& l, const vlmfig::Wake& w,
                         const Eigen::VectorXd& g) { views.on_solve(i, it, l, w, g); };
    r = vlmfig::analyze(c, hooks);
    views.finish();
  }
  ASSERT_EQ(r.points.size(), 1u);
  const int iterations = r.points[0].wake.iterations;
  ASSERT_GE(iterations, 2);  // a relaxed wake: several solves to watch
  // Per-point collection: 3 files per solve, timestep = iteration.
  const std::string pvd = slurp(d / "p0000.pvd");
  const std::regex ds("<DataSet timestep=\"([0-9.]+)\" group=\"\" part=\"([0-9])\" file=\"([^\"]+)\"/>");
  int entries = 0;
  std::string last_lattice;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), ds); it != std::sregex_iterator(); ++it) {
    ++entries;
    EXPECT_TRUE(fs::exists(d / (*it)[3].str())) << (*it)[3].str();
    if ((*it)[2].str() == "0") last_lattice = (*it)[3].str();
  }
  EXPECT_EQ(entries, 3 * iterations);
  char name[64];
  std::snprintf(name, sizeof name, "p0000_it%02d_lattice.vtp", iterations);
  EXPECT_EQ(last_lattice, name);
  // The last solve's circulation is the point's solution (solve_point: the
  // same code path without the hook; a relaxed wake in ground effect uses no
  // factorisation cache, so the arithmetic is identical up to round-off).
  const vlmfig::PointSolution s = vlmfig::solve_point(c, vlmfig::operating_points(c).at(0));
  const Vtp v = parse_vtp(slurp(d / last_lattice));
  for (Eigen::Index q = 0; q < s.gamma.size(); ++q)
    EXPECT_TRUE(vlmfig::test::near_rel(v.data.at("circulation")[static_cast<std::size_t>(q)], s.gamma(q), 1e-12, 1e-15));
  // views.pvd lists the final frame of the point.
  const std::string all = slurp(d / "views.pvd");
  EXPECT_NE(all.find(std::string("file=\"") + name + "\""), std::string::npos) << all;
  fs::remove_all(d);
}

TEST(Vtk, ResolvedSweepWritesOneFrameSetPerPoint) {
  vlmfig::Case c = vlmfig::io::parse_case(kCase);
  c.wake.model = vlmfig::WakeModel::flat;
  c.flight.height_over_span.clear();
  c.flight.alpha_deg = {5.0, 10.0};
  const vlmfig::Result r = vlmfig::analyze(c);
  const fs::path d = fresh_dir("sweep");
  const auto files = vlmfig::io::write_vtk_views(c, r, d);
  EXPECT_EQ(files.size(), 2u * 3u + 1u);  // 3 per point + views.pvd
  for (const char* f : {"p0000_lattice.vtp", "p0001_control.vtp", "p0001_wake.vtp", "views.pvd"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  const Vtp w = parse_vtp(slurp(d / "p0001_wake.vtp"));
  EXPECT_EQ(w.lines, 2 * 4 * 2);  // free air: no images
  const Vtp cp = parse_vtp(slurp(d / "p0001_control.vtp"));
  EXPECT_EQ(cp.verts, 2 * 5 * 4);
  EXPECT_EQ(cp.points, 2 * 5 * 4);
  const vlmfig::PointSolution s = vlmfig::solve_point(c, vlmfig::operating_points(c).at(1));
  for (Eigen::Index q = 0; q < s.gamma.size(); ++q)  // as above: same code path
    EXPECT_TRUE(vlmfig::test::near_rel(cp.data.at("circulation")[static_cast<std::size_t>(q)], s.gamma(q), 1e-12, 1e-15));
  fs::remove_all(d);
}

namespace {
int run_cli(const std::string& args, std::string* out = nullptr) {
  const std::string cmd = std::string(VLMFIG_CLI) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string o;
  std::array<char, 4096> buf{};
  while (p && fgets(buf.data(), buf.size(), p)) o += buf.data();
  const int st = p ? pclose(p) : -1;
  if (out) *out = o;
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}
}  // namespace

TEST(VtkCli, RunVtkWritesViewsAndRefusesABadDirectoryBeforeComputing) {
  const fs::path d = fresh_dir("cli");
  const std::string cs = std::string(VLMFIG_EXAMPLES_DIR) + "/free_air_sweep.toml";
  std::string out;
  ASSERT_EQ(run_cli("run " + cs + " -o " + (d / "r.json").string() + " --vtk " + (d / "v").string(), &out), 0) << out;
  EXPECT_TRUE(fs::exists(d / "v/views.pvd"));
  EXPECT_TRUE(fs::exists(d / "v/p0000_lattice.vtp"));
  std::ofstream(d / "file") << "x";
  EXPECT_EQ(run_cli("run " + cs + " -o " + (d / "s.json").string() + " --vtk " + (d / "file").string(), &out), 2) << out;
  EXPECT_NE(out.find("--vtk"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(d / "s.json"));
  EXPECT_FALSE(fs::exists(d / "s.json.partial"));
  EXPECT_EQ(run_cli("run " + cs + " -o " + (d / "t.json").string() + " --vtk-every-iteration", &out), 2) << out;
  EXPECT_FALSE(fs::exists(d / "t.json"));
  fs::remove_all(d);
}
