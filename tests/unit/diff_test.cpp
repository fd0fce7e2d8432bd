// vlmfig diff: ignore patterns (wildcards, bare keys, unknown paths), the
// coefficients-only mode and the summary wording (modern/src/io/diff.cpp).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "vlmfig/io/diff.hpp"

namespace {

using nlohmann::json;

// Two results of two points with strips; `scale` multiplies the strip
// circulations and the wake residual of the second document only.
json doc(double cl0, double strip_scale, double residual) {
  json pts = json::array();
  for (int i = 0; i < 2; ++i) {
    json strips = json::array();
    for (int k = 0; k < 3; ++k) strips.push_back({{"y", 0.1 * k}, {"circulation", strip_scale * (1.0 + k)}});
    pts.push_back({{"index", i},
                   {"alpha_deg", 10.0 + i},
                   {"height_over_span", nullptr},
                   {"CL", cl0 + i},
                   {"CM", -0.1},
                   {"Kp", 1.8},
                   {"strips", strips},
                   {"wake", {{"iterations", 4}, {"residual_deg", residual}}},
                   {"rcond", 1e-3}});
  }
  return {{"schema", "vlmfig-result/1"}, {"solver", "modern"}, {"geometry", {{"span", 0.728}}}, {"points", pts}};
}

TEST(Diff, WildcardAndBareKeyPatternsSkipWholeSubtrees) {
  const json a = doc(0.5, 1.0, 0.001), b = doc(0.5, 1.1, 0.002);
  const auto all = vlmfig::io::diff_results(a, b);
  ASSERT_EQ(all.differences.size(), 2u * 3u + 2u);  // 3 circulations and a residual per point
  for (const std::string pat : {"strips", "points[*].strips"}) {
    vlmfig::io::DiffOptions o;
    o.ignore = {pat};
    const auto d = vlmfig::io::diff_results(a, b, o);
    ASSERT_EQ(d.differences.size(), 2u) << pat;
    EXPECT_EQ(d.differences[0].path, "points[0].wake.residual_deg") << pat;
  }
  vlmfig::io::DiffOptions o;
  o.ignore = {"points[*].strips[*].circulation", "points[*].*.residual_deg"};
  EXPECT_TRUE(vlmfig::io::diff_results(a, b, o).equal());
  o.ignore = {"points[1]"};  // one index: only point 0 remains
  EXPECT_EQ(vlmfig::io::diff_results(a, b, o).differences.size(), 4u);
}

TEST(Diff, PatternNamingNoFieldIsAnError) {
  const json a = doc(0.5, 1.0, 0.001);
  vlmfig::io::DiffOptions o;
  o.ignore = {"bogus.field"};
  try {
    vlmfig::io::diff_results(a, a, o);
    FAIL() << "an unknown path was accepted";
  } catch (const vlmfig::io::DiffInputError& e) {
    EXPECT_NE(std::string(e.what()).find("--ignore bogus.field: matches no field of either file"), std::string::npos)
        << e.what();
  }
  o.ignore = {"points[*].strip"};  // a typo of strips
  EXPECT_THROW(vlmfig::io::diff_results(a, a, o), vlmfig::io::DiffInputError);
  o.ignore = {"points[5]"};  // beyond both documents
  EXPECT_THROW(vlmfig::io::diff_results(a, a, o), vlmfig::io::DiffInputError);
}

TEST(Diff, CoefficientsOnlyComparesCoefficientsNotStripsOrWake) {
  const json a = doc(0.5, 1.0, 0.001), b = doc(0.5, 1.1, 0.002);
  vlmfig::io::DiffOptions o;
  o.coefficients_only = true;
  const auto d = vlmfig::io::diff_results(a, b, o);
  EXPECT_TRUE(d.equal());
  // index, alpha_deg, CL, CM, Kp per point (height_over_span is null)
  EXPECT_EQ(d.compared_numbers, 2 * 5);
  json moved = a;
  moved["points"][0]["CL"] = 0.5 * (1 + 1e-6);
  moved["points"][1]["strips"][0]["y"] = 7.0;
  const auto c = vlmfig::io::diff_results(a, moved, o);
  ASSERT_EQ(c.differences.size(), 1u);
  EXPECT_EQ(c.differences[0].path, "points[0].CL");
}

TEST(Diff, SummarySaysDifferentOrEqualPlainly) {
  const json a = doc(0.5, 1.0, 0.001), b = doc(0.5, 1.1, 0.001);
  const vlmfig::io::DiffOptions o;
  const std::string text = vlmfig::io::format_diff(vlmfig::io::diff_results(a, b, o), "a", "b", o);
  EXPECT_NE(text.find("DIFFERENT: 6 field(s) differ beyond rtol 1e-09, atol 1e-12 (6 of "), std::string::npos)
      << text;
  EXPECT_NE(text.find("largest relative difference 9.091e-02"), std::string::npos) << text;  // 0.1/1.1
  EXPECT_NE(text.find("numbers agree exactly"), std::string::npos) << text;
  EXPECT_EQ(text.find("equal"), std::string::npos) << "a differing result must not read as equal:\n" << text;
  const std::string same = vlmfig::io::format_diff(vlmfig::io::diff_results(a, a, o), "a", "a", o);
  EXPECT_NE(same.find("equal: all "), std::string::npos) << same;
  EXPECT_NE(same.find("(all identical)"), std::string::npos) << same;
}

TEST(Diff, SummaryFirstPerFieldWithLargestDifferenceAndWhere) {
  json a = doc(0.5, 1.0, 0.001), b = doc(0.6, 1.1, 0.002);
  b["points"][0]["Kp"] = 2.0;  // 11 differences: 2 CL, 1 Kp, 6 circulations, 2 residuals
  vlmfig::io::DiffOptions o;
  const std::string text = vlmfig::io::format_diff(vlmfig::io::diff_results(a, b, o), "a", "b", o);
  // One line per field, the largest relative difference first: residual
  // 0.001 -> 0.002 (0.5), CL 0.5 -> 0.6 at point 0 (0.1/0.6), Kp 1.8 -> 2.0
  // (0.2/2.0), circulation x1.1 (0.1/1.1): the values are the fixture's.
  const auto at = [&](const std::string& s) { return text.find(s); };
  const std::string res = "  points[*].wake.residual_deg: 2 differ, largest rel 5.000e-01 (abs 1.000e-03) at points[0].wake.residual_deg";
  const std::string cl = "  points[*].CL: 2 differ, largest rel 1.667e-01 (abs 1.000e-01) at points[0].CL: 0.5 -> 0.6\n";
  const std::string kp = "  points[*].Kp: 1 differ, largest rel 1.000e-01";
  const std::string circ = "  points[*].strips[*].circulation: 6 differ, largest rel 9.091e-02";
  ASSERT_NE(at(res), std::string::npos) << text;
  ASSERT_NE(at(cl), std::string::npos) << text;
  ASSERT_NE(at(kp), std::string::npos) << text;
  ASSERT_NE(at(circ), std::string::npos) << text;
  EXPECT_LT(at(res), at(cl)) << text;
  EXPECT_LT(at(cl), at(kp)) << text;
  EXPECT_LT(at(kp), at(circ)) << text;
  // Strip by strip only on request.
  EXPECT_EQ(at("\npoints[1].strips[2].circulation:"), std::string::npos) << text;
  EXPECT_EQ(at("  points[1].strips[2].circulation: 3.0 -> "), std::string::npos) << text;
  EXPECT_NE(at("(every differing field: --detail)"), std::string::npos) << text;
  o.detail = true;
  const std::string full = vlmfig::io::format_diff(vlmfig::io::diff_results(a, b, o), "a", "b", o);
  EXPECT_NE(full.find("  points[1].strips[2].circulation: 3.0 -> 3.3000000000000003"), std::string::npos) << full;
}

TEST(Diff, FoldersPairFilesByNameAndSummariseOverAllFiles) {
  const json a = doc(0.5, 1.0, 0.001);
  json b = a, c = a;
  b["points"][1]["CL"] = 1.5 * 1.01;  // 1 % in file b
  c["points"][0]["CL"] = 0.5 * 1.02;  // 2 % in file c: the largest, so named
  const std::vector<std::pair<std::string, json>> old_side = {{"b.json", a}, {"c.json", a}, {"gone.json", a}};
  const std::vector<std::pair<std::string, json>> new_side = {{"b.json", b}, {"c.json", c}, {"new.json", a}};
  vlmfig::io::DirDiff d;
  const vlmfig::io::DiffOptions o;
  for (std::size_t i = 0; i < 2; ++i)
    d.files.emplace_back(old_side[i].first, vlmfig::io::diff_results(old_side[i].second, new_side[i].second, o));
  d.only_old = {"gone.json"};
  d.only_new = {"new.json"};
  EXPECT_FALSE(d.equal());
  const std::string text = vlmfig::io::format_dir_diff(d, "base", "now", o);
  // 0.01 / 1.01 and 0.02 / 1.02 relative to the larger value.
  EXPECT_NE(text.find("  points[*].CL: 2 differ, largest rel 1.961e-02 (abs 1.000e-02) at c.json:points[0].CL"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("gone.json: only in base\n"), std::string::npos) << text;
  EXPECT_NE(text.find("new.json: only in now\n"), std::string::npos) << text;
  EXPECT_NE(text.find("b.json: DIFFERENT: 1 field(s)"), std::string::npos) << text;
  EXPECT_NE(text.find("DIFFERENT: 2 file(s) compared, 2 differ"), std::string::npos) << text;
  vlmfig::io::DirDiff same;
  same.files.emplace_back("b.json", vlmfig::io::diff_results(a, a, o));
  EXPECT_TRUE(same.equal());
  EXPECT_NE(vlmfig::io::format_dir_diff(same, "base", "now", o).find("equal: 1 file(s) compared, 0 differ"),
            std::string::npos);
}

}  // namespace
