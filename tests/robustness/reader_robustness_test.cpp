// The case reader on hostile input: every outcome is either a valid Case or a
// CaseError whose message says what and where; never a crash or UB (the
// sanitizer build runs these).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "vlmfig/analysis.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/io/writers.hpp"

using vlmfig::io::CaseError;
using vlmfig::io::parse_case;

namespace {
std::string error_of(const std::string& text) {
  try {
    (void)parse_case(text, "test");
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ReaderRobustness, NonAsciiInCommentsAndBasicStringsIsKept) {
  const vlmfig::Case c = parse_case(
      "# Δ-Flügel, 70°\ntitle = \"Δ wing — 70°\"\n[planform]\nleading_edge_sweep_deg = 70.0 # Λ\n", "t");
  EXPECT_EQ(c.title, "Δ wing — 70°");  // rewritten as \u escapes and parsed back unchanged
  EXPECT_DOUBLE_EQ(c.planform.leading_edge_sweep_deg.at(0), 70.0);
}

TEST(ReaderRobustness, NonAsciiOutsideStringsNamesLineAndColumn) {
  const std::string e = error_of("[planform]\nleading_edge_sweep_deg = 7é\n");
  EXPECT_NE(e.find("non-ASCII"), std::string::npos) << e;
  EXPECT_NE(e.find("line 2, column 27"), std::string::npos) << e;
}

TEST(ReaderRobustness, InvalidUtf8AndBinaryAreRefused) {
  EXPECT_NE(error_of("title = \"a\xC3\x28\"\n").find("invalid UTF-8 at line 1"), std::string::npos);
  EXPECT_NE(error_of("title = \"\xED\xA0\x80\"\n").find("invalid UTF-8"), std::string::npos)
      << "a UTF-16 surrogate encoded in UTF-8 is not UTF-8";
  EXPECT_NE(error_of(std::string("x = 1\n\0\x01\x02", 9)).find("NUL byte at line 2"), std::string::npos);
}

TEST(ReaderRobustness, HugeFileIsRefusedBeforeParsing) {
  const std::string big(2u << 20, '#');
  EXPECT_NE(error_of(big).find("the limit is 1048576"), std::string::npos);
}

TEST(ReaderRobustness, EmptyFileIsRefused) {
  // Valid TOML, but an empty case file is a truncated or wrong file, not a request
  // for the defaults.
  EXPECT_NE(error_of("").find("holds no keys"), std::string::npos);
  EXPECT_NE(error_of("# only a comment\n\n").find("holds no keys"), std::string::npos);
}

TEST(ReaderRobustness, FuzzerFindingsStayFixed) {
  // Each file in fuzz/regressions once crashed or hit UB in the reader.
  int n = 0;
  for (const auto& f : std::filesystem::directory_iterator(VLMFIG_FUZZ_REGRESSIONS)) {
    std::ifstream in(f.path(), std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    try {
      (void)parse_case(ss.str(), f.path().string());
    } catch (const CaseError& e) {
      EXPECT_FALSE(std::string(e.what()).empty()) << f.path();
    }
    ++n;
  }
  EXPECT_GE(n, 1) << "the regression corpus is missing";
}

// ------------------------------------------------------------ writers

TEST(WriterRobustness, NonFiniteValueIsAnErrorNotOutput) {
  vlmfig::Result r;
  vlmfig::PointResult p;
  p.point.alpha_deg = 10.0;
  p.loads.CL = std::numeric_limits<double>::quiet_NaN();
  r.points.push_back(p);
  for (auto writer : {vlmfig::io::write_json, vlmfig::io::write_csv, vlmfig::io::write_table}) {
    try {
      (void)writer(r);
      ADD_FAILURE() << "a NaN CL was written";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("result.points[0].CL"), std::string::npos) << e.what();
    }
  }
  r.points[0].loads.CL = 0.5;
  r.points[0].wake.residual_deg = std::numeric_limits<double>::infinity();
  EXPECT_THROW((void)vlmfig::io::write_json(r), std::runtime_error);
}

TEST(WriterRobustness, StripLoadsAreInTheJson) {
  vlmfig::Result r;
  vlmfig::PointResult p;
  p.loads.strips.push_back({0.1, 0.2, 0.3, 0.01, 1.5, 0.05, 0.0, 0.0, 0.0});
  r.points.push_back(p);
  const auto j = nlohmann::json::parse(vlmfig::io::write_json(r));
  ASSERT_EQ(j["points"][0]["strips"].size(), 1u);
  EXPECT_DOUBLE_EQ(j["points"][0]["strips"][0]["circulation"].get<double>(), 0.3);
}

// ------------------------------------------------- geometry against the ground

namespace {
double semispan_arrow(double notch) { return (1.0 + notch) * std::tan(20.0 * std::numbers::pi / 180.0); }
std::string arrow_case(double h_over_b, const std::string& extra = "") {
  std::ostringstream s;
  s.precision(17);
  const double tweep = std::atan(0.2 / semispan_arrow(0.2)) * 180.0 / std::numbers::pi;
  s << "[planform]\nleading_edge_sweep_deg = 70.0\ntrailing_edge_sweep_deg = " << tweep
    << "\n[wake]\nmodel = \"flat\"\n[flight]\nalpha_deg = 24.0\nheight_over_span = " << h_over_b << "\n" << extra;
  return s.str();
}
}  // namespace

TEST(GroundClearance, NotchedWingBelowTheGroundIsRefusedWithTheMinimumHeight) {
  // Closed form (report p. 27, claim C2-10): the tip trailing edge, 0.2 c0 behind
  // the root TE, touches the ground when h = 0.2 sin(alpha): h/b_min = 0.2 sin(24)/b.
  const double b = 2.0 * semispan_arrow(0.2);
  const double hb_min = 0.2 * std::sin(24.0 * std::numbers::pi / 180.0) / b;
  const auto low = parse_case(arrow_case(0.9 * hb_min), "low");
  try {
    (void)vlmfig::solve_point(low, vlmfig::operating_points(low)[0]);
    ADD_FAILURE() << "a wing below the ground was analysed";
  } catch (const vlmfig::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("flight.height_over_span"), std::string::npos) << m;
    const double reported = std::stod(m.substr(m.rfind(' ') + 1));
    // Printed to 6 significant digits: half a unit of the 6th digit of a value
    // near 0.09 is 5e-8; 1e-7 covers it.
    EXPECT_NEAR(reported, hb_min, 1e-7) << m;
  }
  // Just above the minimum the wing clears the ground; 0.004 c0 above it a
  // 5-chordwise lattice cannot resolve the ground (issue 26, analysis.cpp),
  // and that refusal, not the ground contact, is what is said.
  const auto ok = parse_case(arrow_case(1.05 * hb_min), "ok");
  try {
    (void)vlmfig::solve_point(ok, vlmfig::operating_points(ok)[0]);
  } catch (const vlmfig::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cannot resolve the ground"), std::string::npos) << m;
    EXPECT_EQ(m.find("at or below the ground"), std::string::npos) << m;
  }
}

TEST(GroundClearance, ADeflectedFlapCountsToo) {
  // The plain delta clears h/b = 0.02 at alpha 4 deg (TE at h); a 30 deg
  // TE-down flap of 0.3 c0 drops its trailing edge by about 0.15 c0.
  // 10 panels chordwise resolve the ground at h/b 0.02 (analysis.cpp).
  const std::string base =
      "[lattice]\nchordwise = 10\n[wake]\nmodel = \"flat\"\n[flight]\nalpha_deg = 4.0\nheight_over_span = 0.02\n";
  const auto plain = parse_case(base, "plain");
  EXPECT_NO_THROW((void)vlmfig::solve_point(plain, vlmfig::operating_points(plain)[0]));
  const auto flapped = parse_case(
      base + "[[flaps]]\nedge = \"trailing\"\nhinge = [[0.7, 0.0], [0.7, 0.25]]\ndeflection_deg = 30.0\n", "flap");
  EXPECT_THROW((void)vlmfig::solve_point(flapped, vlmfig::operating_points(flapped)[0]), vlmfig::InputError);
}

TEST(LatticeSize, TooLargeForMemoryIsRefusedBeforeAllocating) {
  try {
    (void)parse_case("[lattice]\nchordwise = 100000\nspanwise = 100000\n", "big");
    ADD_FAILURE() << "a 1e10-panel lattice was accepted";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.key(), "lattice.chordwise");
    EXPECT_NE(std::string(e.what()).find("GiB"), std::string::npos) << e.what();
  }
}
