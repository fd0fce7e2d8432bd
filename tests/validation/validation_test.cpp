// Validation harness (label validation).
//
// What is asserted, and why only this:
//  - data sets are discovered from validation_data/*/dataset.toml and their
//    rules applied as the schema says (counts are facts of the data files);
//  - every paper claim has a verdict; the port and the legacy variant agree
//    to 1e-9 on every number a claim check computes (issue 3's contract);
//  - claims the port reproduces today are held as regression checks (a
//    change of verdict must be deliberate); claims it does not reproduce are
//    reported, not asserted either way, except C3-20, whose miss is explained
//    by RESTORATION.md A-1 and must stay explained;
//  - reports/accuracy.md and its plots equal what `vlmfig report` writes now.
// Agreement with each data set, per engine, is asserted in accuracy_test.cpp
// (RMS against the suction-analogy baseline, every miss explained and
// listed in the report).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "vlmfig/report/claims.hpp"
#include "vlmfig/report/dataset.hpp"
#include "vlmfig/report/report.hpp"
#include "vlmfig/report/sim.hpp"
#include "../support/stale.hpp"
#include "shared_runner.hpp"
#include "vlmfig/report/validation.hpp"

namespace vr = vlmfig::report;
namespace {

const std::filesystem::path kRoot = VLMFIG_SOURCE_DIR;

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(DataSets, AllFoldersAreDiscovered) {
  const auto ds = vr::discover_datasets(kRoot / "validation_data");
  std::set<std::string> ids;
  for (const auto& d : ds) ids.insert(d.id);
  for (const auto& e : std::filesystem::directory_iterator(kRoot / "validation_data"))
    if (std::filesystem::exists(e.path() / "dataset.toml")) {
      EXPECT_TRUE(ids.count(e.path().filename().string()));
    }
  EXPECT_GE(ds.size(), 6u);
  for (const auto& d : ds) EXPECT_FALSE(d.rows.empty()) << d.id;
}

TEST(DataSets, PolhamusRulesApplied) {
  const auto d = vr::load_dataset(kRoot / "validation_data/polhamus_tnd3767_fig12/dataset.toml");
  const auto cls = vr::classify(d);
  int excluded = 0, separate = 0;
  for (std::size_t i = 0; i < cls.size(); ++i) {
    if (cls[i].status == vr::RowStatus::excluded) {
      ++excluded;
      EXPECT_EQ(vr::cell(d.rows[i], "origin_anchor"), "1");
    }
    if (cls[i].status == vr::RowStatus::separate) {
      ++separate;
      const double a = *vr::number(d.rows[i], "alpha_deg"), A = *vr::number(d.rows[i], "AR");
      EXPECT_TRUE(a > 20.0 || (A == 2.0 && a > 15.0));
    }
  }
  EXPECT_EQ(excluded, 2);  // the two digitiser anchors
  EXPECT_EQ(separate, 7);  // alpha > 20 (both A), A = 2 alpha > 15
  EXPECT_EQ(d.series.size(), 3u);
}

TEST(DataSets, ConditionSemantics) {
  vr::Row r{{"a", "2.0"}, {"s", "Ref. 13"}, {"e", ""}};
  EXPECT_TRUE(vr::matches(vr::Condition{"a", "==", {"2"}}, r));  // numeric when both parse
  EXPECT_TRUE(vr::matches(vr::Condition{"s", "contains", {"13"}}, r));
  EXPECT_TRUE(vr::matches(vr::Condition{"e", "empty", {}}, r));
  EXPECT_TRUE(vr::matches(vr::Condition{"e", "!=", {"x"}}, r));  // empty matches only empty / !=
  EXPECT_FALSE(vr::matches(vr::Condition{"e", "<", {"1"}}, r));
  EXPECT_TRUE(vr::matches(vr::Condition{"a", "in", {"1", "2"}}, r));
}

TEST(PaperClaims, EveryClaimHasAVerdictAndPortAgreesWithLegacyVariant) {
  const auto ds = vr::discover_datasets(kRoot / "validation_data");
  const vr::DataSet* claims = nullptr;
  for (const auto& d : ds)
    if (d.kind == "paper_claim") claims = &d;
  ASSERT_NE(claims, nullptr);
  vr::Runner& runner = vlmfig_test::shared_runner();  // shared with the report and accuracy tests
  runner.set_collect(true);
  (void)vr::check_claims(*claims, ds, runner);
  runner.run_pending();
  runner.set_collect(false);
  const auto res = vr::check_claims(*claims, ds, runner);
  ASSERT_EQ(res.size(), claims->rows.size());
  EXPECT_EQ(res.size(), 68u);
  std::map<std::string, vr::Verdict> v;
  for (const auto& c : res) {
    v[c.id] = c.verdict;
    EXPECT_FALSE(c.explanation.empty() && c.verdict == vr::Verdict::not_reproduced) << c.id;
    if (c.checkable == "no") {
      EXPECT_EQ(c.verdict, vr::Verdict::not_checkable) << c.id;
    }
    const auto& p = c.engines[0];
    const auto& l = c.engines[1];
    if (!p.computed || !l.computed) continue;
    ASSERT_EQ(p.nums.size(), l.nums.size()) << c.id;
    for (std::size_t i = 0; i < p.nums.size(); ++i) {
      const double sc = std::max(std::fabs(p.nums[i]), std::fabs(l.nums[i]));
      EXPECT_LE(std::fabs(p.nums[i] - l.nums[i]), 1e-9 * sc + 1e-12)
          << c.id << " number " << i << ": port " << p.nums[i] << " legacy " << l.nums[i];
    }
    EXPECT_EQ(p.pass, l.pass) << c.id;
  }
  // C3-20 (ratio 3.7) is not reproduced by the chosen reading of ZWAKEIN's
  // WI (RESTORATION.md A-1: 3.75 with COSUMZ(I,II), 2.27 with COSUMZ(1,II)).
  EXPECT_EQ(v["C3-20"], vr::Verdict::not_reproduced);
  // Regression checks: claims the port reproduces today (see reports/accuracy.md
  // for the numbers). A change here is a change of the 1990 numerics.
  // C2-14 recomputes an identity loads.cpp builds in: by construction, not
  // evidence (issue 13).
  EXPECT_EQ(v["C2-14"], vr::Verdict::by_construction);
  for (const char* id : {"C2-07", "C2-15", "C2-16", "C2-18", "C3-02", "C3-16", "C3-23", "C3-27", "A-02",
                         "A-05", "A-07"})
    EXPECT_EQ(v[id], vr::Verdict::reproduced) << id;
}

TEST(Report, CommittedReportIsCurrent) {
  vr::ReportOptions o;
  o.root = kRoot;
  o.legacy_exe = VLMFIG_LEGACY;
  const auto files = vr::generate_report(o, vlmfig_test::shared_runner());
  ASSERT_TRUE(files.count("accuracy.md"));
  bool stale = false;
  for (const auto& [name, text] : files) {
    const std::string committed = slurp(kRoot / "reports" / name);
    if (committed != text) {
      stale = true;
      ADD_FAILURE() << vlmfig_test::stale_message("reports/" + name, committed, text,
                                                   "build/bin/vlmfig report (or cmake --build build --target report)");
    }
  }
  // No files in reports/ that the generator does not write (besides README).
  for (const auto& e : std::filesystem::directory_iterator(kRoot / "reports")) {
    const std::string n = e.path().filename().string();
    if (n.ends_with(".svg") || n == "accuracy.md") {
      EXPECT_TRUE(files.count(n)) << "reports/" << n << " not generated";
    }
  }
  EXPECT_FALSE(stale);
}

// README.md's Status quotes the committed report's at-a-glance block (one
// line per data set and the cross-check), markers included, so the README
// cannot claim a verdict the report does not give.
TEST(Report, ReadmeStatusQuotesTheReport) {
  const std::string report = slurp(kRoot / "reports" / "accuracy.md");
  const std::string readme = slurp(kRoot / "README.md");
  auto block = [](const std::string& text) {
    const auto b = text.find(vr::kGlanceBegin), e = text.find(vr::kGlanceEnd);
    return b == std::string::npos || e == std::string::npos || e < b ? std::string()
                                                                      : text.substr(b, e + vr::kGlanceEnd.size() - b);
  };
  const std::string want = block(report), have = block(readme);
  ASSERT_FALSE(want.empty()) << "reports/accuracy.md has no at-a-glance block (regenerate: build/bin/vlmfig report)";
  ASSERT_FALSE(have.empty()) << "README.md's Status lacks the markers " << vr::kGlanceBegin << " ... " << vr::kGlanceEnd;
  EXPECT_TRUE(want == have) << vlmfig_test::stale_message("README.md (Status: the accuracy block)", have, want,
                                                          "python3 scripts/readme_status.py");
}

TEST(Report, DeterministicAcrossThreadCounts) {
  // The data-set part alone (cheap): one and three threads give the same text.
  const auto ds = vr::discover_datasets(kRoot / "validation_data");
  auto render = [&](int threads) {
    vr::Runner r(VLMFIG_LEGACY, threads);
    std::ostringstream out;
    for (int pass = 0; pass < 2; ++pass) {
      r.set_collect(pass == 0);
      for (const auto& d : ds) {
        if (d.kind != "closed_form") continue;
        const auto c = vr::compare_dataset(d, r);
        if (pass == 1)
          for (const auto& run : c.runs)
            for (const auto& p : run.points) out << p.label << " " << p.model << "\n";
      }
      if (pass == 0) r.run_pending();
    }
    return out.str();
  };
  EXPECT_EQ(render(1), render(3));
}

}  // namespace
