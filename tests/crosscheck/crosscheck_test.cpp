// The legacy variant of the modern solver against the Fortran port
// (vlmfig-legacy, driven by the namelist the modern io::write_namelist
// writes) on a matrix of cases within the port's limits: alpha, h/b, flaps,
// wake model, planforms, lattices and reference choices.
//
// Tolerance: 1e-9 relative (issue 3's contract) plus an absolute floor of
// 1e-12 for coefficients near zero. Both programs are double precision with
// the same formulas and the same order of the wake and load sums; they differ
// in the LU factorisation (LAPACK DGESV vs Eigen PartialPivLU) and in a few
// summation orders, i.e. in round-off of order 1e-15 relative, which the wake
// iteration (up to 10 passes, not always converged) may amplify by some
// orders of magnitude but not to 1e-9. A failure here is a difference in the
// model, never a tolerance to widen.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "../support/legacy_runner.hpp"
#include "vlmfig/analysis.hpp"
#include "vlmfig/io/namelist.hpp"
#include "vlmfig/io/toml_reader.hpp"

namespace {

constexpr double kRelTol = 1e-9;
constexpr double kAbsFloor = 1e-12;

struct XCase {
  std::string name;
  std::string toml;  // a complete case; one operating point
};

std::string delta70(const std::string& flight, const std::string& extra = "",
                    const std::string& lattice = "chordwise = 5\nspanwise = 4",
                    const std::string& wake = "model = \"relaxed\"") {
  return "[planform]\nleading_edge_sweep_deg = 70.0\n" + extra + "\n[lattice]\n" + lattice +
         "\n[wake]\n" + wake + "\n[flight]\n" + flight + "\n[model]\nvariant = \"legacy\"\n";
}

const std::string kTeFlap =
    "[[flaps]]\nedge = \"trailing\"\nhinge = [[0.88, 0.0], [0.88, 0.3203]]\n";
std::string te_flap(double d) { return kTeFlap + "deflection_deg = " + std::to_string(d) + "\n"; }
std::string le_flap(double d) {
  return "[[flaps]]\nedge = \"leading\"\nhinge = [[0.15, 0.0], [0.9, 0.27297767576]]\n"
         "deflection_deg = " + std::to_string(d) + "\n";
}

std::vector<XCase> case_matrix() {
  std::vector<XCase> v;
  std::ifstream listed(std::string(VLMFIG_EXAMPLES_DIR) + "/listed_1990.toml");
  v.push_back({"listed_1990", std::string(std::istreambuf_iterator<char>(listed), {})});
  // 70 deg delta, 5 x 4, free air and ground effect, relaxed and flat wake.
  v.push_back({"oge_a10_relaxed", delta70("alpha_deg = 10.0")});
  v.push_back({"oge_a24_relaxed_truncated", delta70("alpha_deg = 24.0")});
  v.push_back({"oge_a05_flat", delta70("alpha_deg = 5.0", "", "chordwise = 5\nspanwise = 4",
                                       "model = \"flat\"")});
  v.push_back({"oge_a24_flat", delta70("alpha_deg = 24.0", "", "chordwise = 5\nspanwise = 4",
                                       "model = \"flat\"")});
  v.push_back({"ge_h03_a10", delta70("alpha_deg = 10.0\nheight_over_span = 0.3")});
  v.push_back({"ge_h01_a16", delta70("alpha_deg = 16.0\nheight_over_span = 0.1")});
  v.push_back({"ge_h05_a24_flat", delta70("alpha_deg = 24.0\nheight_over_span = 0.5", "",
                                          "chordwise = 5\nspanwise = 4", "model = \"flat\"")});
  v.push_back({"ge_h10_a05", delta70("alpha_deg = 5.0\nheight_over_span = 1.0")});
  // Flaps.
  v.push_back({"te_flap_p85_oge_a08", delta70("alpha_deg = 8.0") + te_flap(8.5)});
  v.push_back({"te_flap_m5_ge_h02_a12", delta70("alpha_deg = 12.0\nheight_over_span = 0.2") +
                                            te_flap(-5.0)});
  v.push_back({"te_flap_p85_ge_h03_a20_flat",
               delta70("alpha_deg = 20.0\nheight_over_span = 0.3", "",
                       "chordwise = 5\nspanwise = 4", "model = \"flat\"") +
                   te_flap(8.5)});
  v.push_back({"le_flap_p10_oge_a10", delta70("alpha_deg = 10.0") + le_flap(10.0)});
  v.push_back({"le_te_flaps_ge_h03_a16",
               delta70("alpha_deg = 16.0\nheight_over_span = 0.3") + le_flap(10.0) + te_flap(5.0)});
  v.push_back({"te_flap_nchord4_oge_a10",
               delta70("alpha_deg = 10.0", "", "chordwise = 4\nspanwise = 4") + te_flap(8.5)});
  // Planforms.
  v.push_back({"delta_A1_6x5_oge_a15",
               "[planform]\nleading_edge_sweep_deg = 75.96375653207352\n[lattice]\nchordwise = 6\n"
               "spanwise = 5\n[flight]\nalpha_deg = 15.0\n[model]\nvariant = \"legacy\"\n"});
  v.push_back({"delta_A2_4x6_ge_h04_a10",
               "[planform]\nleading_edge_sweep_deg = 63.43494882292201\n[lattice]\nchordwise = 4\n"
               "spanwise = 6\n[flight]\nalpha_deg = 10.0\nheight_over_span = 0.4\n"
               "[model]\nvariant = \"legacy\"\n"});
  v.push_back({"arrow_notch02_oge_a10",
               delta70("alpha_deg = 10.0",
                       "trailing_edge_sweep_deg = 24.60365460202923\nnotch_chord = 0.2")});
  v.push_back({"cropped_tip02_oge_a12", delta70("alpha_deg = 12.0", "tip_chord = 0.2")});
  v.push_back({"cranked_le_80_60_oge_a10",
               "[planform]\nleading_edge_sweep_deg = [80.0, 60.0]\nleading_edge_crank_y = [0.1]\n"
               "[flight]\nalpha_deg = 10.0\n[model]\nvariant = \"legacy\"\n"});
  v.push_back({"dihedral_5_oge_a10", delta70("alpha_deg = 10.0", "dihedral_deg = 5.0")});
  // Lattices and wake discretisation.
  v.push_back({"lattice_3x3_oge_a10", delta70("alpha_deg = 10.0", "", "chordwise = 3\nspanwise = 3")});
  v.push_back({"lattice_10x9_19nodes_flat_a08",
               delta70("alpha_deg = 8.0", "", "chordwise = 10\nspanwise = 9",
                       "model = \"flat\"\nnodes = 19\nnode_spacing = 0.1")});
  // NSPAN > NCHORD: VPITCH's strip station YCP(1,J) (RESTORATION.md A-5; the
  // scan's YCP(I,J), with I = NSPAN, would read an unfilled row of YCP here).
  v.push_back({"nspan_gt_nchord_4x6_oge_a10",
               delta70("alpha_deg = 10.0", "", "chordwise = 4\nspanwise = 6")});
  v.push_back({"nspan_gt_nchord_3x6_ge_h02_a16_mx05",
               delta70("alpha_deg = 16.0\nheight_over_span = 0.2", "", "chordwise = 3\nspanwise = 6") +
                   "[reference]\nmoment_x = 0.5\n"});
  v.push_back({"wake_5nodes_04_ge_h02_a10",
               delta70("alpha_deg = 10.0\nheight_over_span = 0.2", "", "chordwise = 5\nspanwise = 4",
                       "model = \"relaxed\"\nnodes = 5\nnode_spacing = 0.4")});
  // Reference point and chord other than apex / root chord (PPITCH quirk).
  v.push_back({"moment_ref_x05_cbar0667_a10",
               delta70("alpha_deg = 10.0") + "[reference]\nmoment_x = 0.5\nchord = 0.6667\n"});
  return v;
}

// gtest prints parameters; a case is shown by its name, not its bytes.
[[maybe_unused]] void PrintTo(const XCase& c, std::ostream* os) { *os << c.name; }

class CrossCheck : public ::testing::TestWithParam<XCase> {};

std::ofstream& csv() {
  static std::ofstream out = [] {
    std::ofstream o(VLMFIG_CROSSCHECK_CSV);
    o << "case,coefficient,modern,fortran,rel_diff,wake_converged_fortran,ncount_fortran\n";
    return o;
  }();
  return out;
}

TEST_P(CrossCheck, LegacyVariantMatchesFortranPort) {
  const XCase& xc = GetParam();
  const vlmfig::Case c = vlmfig::io::parse_case(xc.toml, xc.name);
  const auto ops = vlmfig::operating_points(c);
  ASSERT_EQ(ops.size(), 1u);
  const std::string nml = vlmfig::io::write_namelist(c, ops[0]);
  const vlmfig_test::LegacyRun port = vlmfig_test::run_legacy(VLMFIG_LEGACY, nml, xc.name);
  ASSERT_EQ(port.exit_code, 0) << port.stderr_text << "\n" << nml;
  const vlmfig::PointSolution modern = vlmfig::solve_point(c, ops[0]);

  const std::map<std::string, double> m = {
      {"CL_potential", modern.loads.CL_potential}, {"CL_vortex", modern.loads.CL_vortex},
      {"CL", modern.loads.CL},                     {"CM_potential", modern.loads.CM_potential},
      {"CM_vortex", modern.loads.CM_vortex},       {"CM", modern.loads.CM},
      {"Kp", modern.loads.Kp},                     {"Kv", modern.loads.Kv}};
  double worst = 0.0;
  bool failed = false;
  for (const auto& [key, value] : m) {
    const double ref = port.num(key);
    const double diff = std::fabs(value - ref);
    const double scale = std::max(std::fabs(value), std::fabs(ref));
    const double rel = scale > 0.0 ? diff / scale : 0.0;
    worst = std::max(worst, rel);
    csv() << xc.name << "," << key << "," << std::setprecision(17) << value << "," << ref << ","
          << rel << "," << port.str("converged") << "," << port.str("ncount") << "\n";
    EXPECT_LE(diff, kRelTol * scale + kAbsFloor) << xc.name << " " << key << ": modern " << value << " fortran "
                                                 << ref << " (rel " << rel << ", contract " << kRelTol << ")";
    failed = failed || !(diff <= kRelTol * scale + kAbsFloor);
  }
  // The namelist once per failing case, not once per failing field.
  if (failed) ADD_FAILURE() << xc.name << ": the port ran this namelist:\n" << nml;
  EXPECT_EQ(modern.wake_record.converged, port.str("converged") == "yes") << xc.name;
  EXPECT_EQ(2 * modern.wake_record.iterations, static_cast<int>(port.num("ncount"))) << xc.name;
  std::printf("crosscheck %-32s max rel diff %.2e  (fortran ncount %s, converged %s)\n",
              xc.name.c_str(), worst, port.str("ncount").c_str(), port.str("converged").c_str());
}

INSTANTIATE_TEST_SUITE_P(CaseMatrix, CrossCheck, ::testing::ValuesIn(case_matrix()),
                         [](const ::testing::TestParamInfo<XCase>& info) { return info.param.name; });

}  // namespace
