// Accuracy against the data sets (issue 5): what is asserted per data set and
// engine, and why.
//  - Polhamus TN D-3767 Fig. 12 (experiment). The method's own accuracy is
//    the yardstick: the suction-analogy formula with VLM-SA's Kp and Kv
//    (validation_data/vlmsa_vlmpc_delta) on the same points. An engine passes
//    when its RMS per aspect ratio is at most that baseline's + its own
//    discretisation error (RMS of the points' two-lattice GCI of CL). Asserted on the 10 x 9 lattice for both variants; on the
//    PANEL.FOR 5 x 4 lattice both variants fail it, and the test asserts the
//    reason the report gives: the error shrinks on the finer lattice, and
//    every 5 x 4 point outside its per-point tolerance is either inside it on
//    10 x 9 (lattice resolution) or a point the potential lift alone already
//    overshoots (no suction-analogy model can meet it). Points past vortex
//    breakdown (report_separately) are compared and must lie below every
//    attached-vortex model (positive bias), not be dropped.
//  - Peer programs and closed forms: every point outside its tolerance has a
//    reason in the report; the reference variant meets VLM-SA everywhere;
//    the legacy variant's VLM-SA misses are quirks (the reference variant is
//    inside the tolerance at each of them).
// Tolerances are those of modern/include/vlmfig/report/validation.hpp
// (data uncertainty + stated model allowance); none is widened here.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "vlmfig/report/dataset.hpp"
#include "vlmfig/report/sim.hpp"
#include "vlmfig/report/validation.hpp"
#include "shared_runner.hpp"

namespace vr = vlmfig::report;
namespace {

const std::filesystem::path kRoot = VLMFIG_SOURCE_DIR;

struct Compared {
  std::vector<vr::DataSet> all;
  std::map<std::string, vr::DataSetComparison> by_id;
};

// Every data set compared once (shared by the tests of this file).
const Compared& compared() {
  static const Compared c = [] {
    Compared out;
    out.all = vr::discover_datasets(kRoot / "validation_data");
    vr::Runner& runner = vlmfig_test::shared_runner();  // the report's runs, when it ran first
    for (int pass = 0; pass < 2; ++pass) {
      runner.set_collect(pass == 0);
      out.by_id.clear();
      for (const auto& d : out.all) out.by_id[d.id] = vr::compare_dataset(d, runner, out.all);
      if (pass == 0) runner.run_pending();
    }
    return out;
  }();
  return c;
}

const vr::EngineRun* run_of(const vr::DataSetComparison& c, vr::Engine e, const std::string& setup_prefix) {
  for (const auto& r : c.runs)
    if (r.engine == e && r.setup.rfind(setup_prefix, 0) == 0) return &r;
  return nullptr;
}

const vr::ComparedPoint* point_of(const vr::EngineRun& r, const vr::ComparedPoint& p) {
  for (const auto& q : r.points)
    if (q.label == p.label && q.group == p.group) return &q;
  return nullptr;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(AccuracyPolhamus, PerPointToleranceIsBuiltFromItsStatedSources) {
  // The per-point tolerance is recomputed here from the data set's own
  // [uncertainty] (CL_abs, alpha_deg_abs, read from dataset.toml, not from
  // validation.cpp), the local data slope and the stated model allowance
  // kExperimentAllowance: any other term would be a tolerance nobody
  // stated. How many points the method baseline itself misses is printed,
  // not asserted (a tolerance chosen so that the baseline passes everywhere
  // would be fitted to the data: issue 13).
  const auto& c = compared().by_id.at("polhamus_tnd3767_fig12");
  ASSERT_FALSE(c.baseline_name.empty()) << "VLM-SA Kp/Kv not found for the baseline";
  const vr::DataSet* ds = c.ds;
  ASSERT_TRUE(ds->uncertainty.count("CL_abs") && ds->uncertainty.count("alpha_deg_abs"));
  const double cl_abs = ds->uncertainty.at("CL_abs"), a_abs = ds->uncertainty.at("alpha_deg_abs");
  const auto* r = run_of(c, vr::Engine::legacy, "5 x 4");
  ASSERT_NE(r, nullptr);
  int n = 0, baseline_out = 0;
  for (const auto& p : r->points) {
    ASSERT_TRUE(p.baseline.has_value()) << p.label;
    // tol - CL_abs - allowance |CL| is the alpha-reading part |slope|
    // alpha_abs: not negative (round-off 1e-12 of the sums).
    const double slope_part = p.tol - cl_abs - vr::kExperimentAllowance * std::fabs(p.data);
    EXPECT_GE(slope_part, -1e-12) << p.label << ": tol " << p.tol << " below its stated parts";
    EXPECT_GT(a_abs, 0.0);
    if (!p.separate) {
      ++n;
      baseline_out += std::fabs(*p.baseline - p.data) > p.tol ? 1 : 0;
    }
  }
  std::printf("Polhamus: the suction-analogy baseline is outside the per-point tolerance at %d of %d compared points\n",
              baseline_out, n);
  EXPECT_GT(n, 0);
}

TEST(AccuracyPolhamus, BothVariantsAsCloseAsTheSuctionAnalogyOnTheFinerLattice) {
  const auto& c = compared().by_id.at("polhamus_tnd3767_fig12");
  for (vr::Engine e : {vr::Engine::legacy, vr::Engine::reference}) {
    const auto* fine = run_of(c, e, "10 x 9");
    const auto* coarse = run_of(c, e, "5 x 4");
    ASSERT_TRUE(fine && coarse && fine->available && coarse->available) << vr::engine_name(e);
    const auto kf = vr::baseline_checks(*fine), kc = vr::baseline_checks(*coarse);
    ASSERT_EQ(kf.size(), 2u);  // A = 1.0 and A = 2.0
    ASSERT_EQ(kc.size(), 2u);
    for (std::size_t i = 0; i < kf.size(); ++i) {
      std::printf("%s %s: RMS 5 x 4 %.4f, 10 x 9 %.4f, baseline %.4f + GCI %.4f\n", vr::engine_name(e).c_str(),
                  kf[i].group.c_str(), kc[i].rms, kf[i].rms, kf[i].baseline_rms, kf[i].margin);
      EXPECT_TRUE(kf[i].pass) << vr::engine_name(e) << " " << kf[i].group << ": RMS " << kf[i].rms << " > "
                              << kf[i].baseline_rms << " + GCI " << kf[i].margin << ", margin "
                              << kf[i].baseline_rms + kf[i].margin - kf[i].rms;
      // The 5 x 4 result is worse than 10 x 9: the miss is the lattice's.
      EXPECT_LT(kf[i].rms, kc[i].rms) << vr::engine_name(e) << " " << kf[i].group;
    }
    EXPECT_TRUE(fine->pass) << fine->verdict;
  }
}

TEST(AccuracyPolhamus, EveryPointOutsideTheToleranceIsExplained) {
  const auto& c = compared().by_id.at("polhamus_tnd3767_fig12");
  int misses = 0;
  for (const auto& r : c.runs) {
    if (!r.available) continue;
    const auto* fine = run_of(c, r.engine, "10 x 9");
    for (const auto& p : r.points) {
      if (!p.miss()) continue;
      ++misses;
      ASSERT_TRUE(p.baseline && p.baseline_potential) << p.label;
      // Either the finer lattice is inside the tolerance (lattice
      // resolution), or the potential lift alone is above the measured CL
      // (no attached-flow model can reach the point).
      const vr::ComparedPoint* q = (fine && fine->available && fine != &r) ? point_of(*fine, p) : nullptr;
      const bool lattice = q && q->ok && std::fabs(q->model - q->data) <= q->tol;
      const bool below_potential = p.data < *p.baseline_potential;
      EXPECT_TRUE(lattice || below_potential) << vr::engine_name(r.engine) << " " << r.setup << " " << p.label << ": "
                                              << p.reason;
    }
  }
  std::printf("Polhamus: %d points outside the per-point tolerance over all runs, each explained\n", misses);
}

TEST(AccuracyPolhamus, PointsPastVortexBreakdownAreComparedAndBelowTheAttachedVortexModel) {
  const auto& c = compared().by_id.at("polhamus_tnd3767_fig12");
  EXPECT_EQ(c.separate, 7);
  for (const auto& r : c.runs) {
    if (!r.available) continue;
    int n = 0;
    double bias = 0.0, base_bias = 0.0;
    for (const auto& p : r.points)
      if (p.separate) {
        ASSERT_TRUE(p.ok) << p.label;
        bias += p.model - p.data;
        base_bias += *p.baseline - p.data;
        ++n;
      }
    EXPECT_EQ(n, 7) << vr::engine_name(r.engine) << " " << r.setup;
    // Past breakdown the measured lift falls below the suction-analogy
    // curve (CR-185572 p. 28): every attached-vortex model lies above it.
    EXPECT_GT(bias, 0.0) << vr::engine_name(r.engine) << " " << r.setup;
    EXPECT_GT(base_bias, 0.0);
  }
}

TEST(AccuracyPolhamus, PortEqualsLegacyVariantPointByPoint) {
  const auto& c = compared().by_id.at("polhamus_tnd3767_fig12");
  const auto* port = run_of(c, vr::Engine::port, "5 x 4");
  const auto* leg = run_of(c, vr::Engine::legacy, "5 x 4");
  ASSERT_TRUE(port && leg && port->available);
  ASSERT_EQ(port->points.size(), leg->points.size());
  for (std::size_t i = 0; i < port->points.size(); ++i)  // issue 3's contract: 1e-9 relative
    EXPECT_NEAR(port->points[i].model, leg->points[i].model, 1e-9 * std::fabs(leg->points[i].model) + 1e-12);
}

TEST(AccuracyPeers, VlmSaAndClosedForm) {
  const auto& v = compared().by_id.at("vlmsa_vlmpc_delta");
  const auto* ref = run_of(v, vr::Engine::reference, "");
  const auto* leg = run_of(v, vr::Engine::legacy, "");
  ASSERT_TRUE(ref && leg);
  if (ref->available) {
    EXPECT_TRUE(ref->pass) << ref->verdict;
    for (const auto& p : leg->points)
      if (p.miss()) {
        const auto* q = point_of(*ref, p);
        ASSERT_NE(q, nullptr);
        EXPECT_LE(std::fabs(q->model - q->data), q->tol) << p.label << ": legacy miss not a quirk";
        EXPECT_NE(p.reason.find("quirk"), std::string::npos) << p.reason;
      }
  }
  const auto& cf = compared().by_id.at("closed_form");
  for (const auto& r : cf.runs) EXPECT_TRUE(!r.available || r.pass) << vr::engine_name(r.engine) << ": " << r.verdict;
}

TEST(AccuracyAll, EveryMissIsListedInTheReport) {
  // (A miss's reason is never empty by construction, validation.cpp
  // miss_reason, and a run's pass without a baseline is misses == 0 by
  // construction: neither is asserted. What can fail: the committed report
  // must list every miss the engines give now.)
  const std::string md = slurp(kRoot / "reports/accuracy.md");
  for (const auto& [id, c] : compared().by_id) {
    for (const auto& r : c.runs) {
      if (!r.available) continue;
      for (const auto& p : r.points) {
        if (!p.miss()) continue;
        // The report's miss table row starts with the label and group.
        EXPECT_NE(md.find("| " + p.label + " | " + p.group + " |"), std::string::npos)
            << id << ": miss '" << p.label << "' not listed in reports/accuracy.md (regenerate it)";
      }
    }
  }
}
