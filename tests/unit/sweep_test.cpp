// Sweeps: shard selection, case fingerprint, the exact JSON round trip that
// merge and resume rely on, the journal, merge refusals, non-finite values
// refused by every writer, the progress line.
#include "vlmfig/io/sweep.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <regex>
#include <sstream>

#include "test_util.hpp"
#include "vlmfig/analysis.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/io/writers.hpp"
#include "../support/scratch.hpp"

namespace io = vlmfig::io;

namespace {
// A small sweep: 2 flap settings x 2 heights x 3 alphas = 12 points, flat
// wake (fast), with alpha and flap derivatives (every optional JSON field).
const char* kSweepCase = R"(
title = "sweep test"
[planform]
leading_edge_sweep_deg = 70.0
[lattice]
chordwise = 4
spanwise = 4
[wake]
model = "flat"
[flight]
alpha_deg = [5.0, 10.0, 15.0]
height_over_span = [0.4, 0.8]
[[flaps]]
edge = "trailing"
hinge = [[0.8, 0.05], [0.8, 0.2]]
deflection_deg = [0.0, 10.0]
[derivatives]
alpha = true
flaps = true
)";

const vlmfig::Result& sweep_result() {
  static const vlmfig::Result r = vlmfig::analyze(io::parse_case(kSweepCase));
  return r;
}

// Every field set to a distinct, awkward double.
vlmfig::Result full_sample() {
  vlmfig::Result r;
  r.variant = vlmfig::Variant::reference;
  r.geometry = {0.7279404685324, 0.36397023426620234, 1.4558809370648, 0.1 + 0.2};
  r.reference_area = 0.36397023426620234;
  r.reference_chord = 1.0 / 3.0;
  r.moment_x = -0.0;
  vlmfig::PointResult p;
  p.index = 7;
  p.point = {24.0, 0.1, {10.0, -5.5}};
  vlmfig::Loads& L = p.loads;
  L.CL_potential = 1e-300;
  L.CL_vortex = 2.2250738585072014e-308;
  L.CL = 5e-324;
  L.CM_potential = -1.5;
  L.CM_vortex = 1e300;
  L.CM = 0.3;
  L.Kp = 2.5;
  L.Kv = 3.125;
  L.CN_potential = 0.25;
  L.CT_potential = -0.125;
  L.CD = 0.0625;
  L.CDi_trefftz = 0.03125;
  L.L_over_D = 1e-300 / 0.0625;
  L.e = 0.9375;
  L.CDi = 0.015625;
  L.CT_suction = 0.0078125;
  L.CT_chordwise = -0.00390625;
  L.CL_vortex_side = 0.5;
  L.CM_vortex_side = -0.25;
  L.Kv_se = 2.125;
  auto strip = [](double y, double w, double g, double wi, double kp, double clv) {
    vlmfig::StripLoad s;
    s.y = y;
    s.width = w;
    s.circulation = g;
    s.downwash = wi;
    s.kp = kp;
    s.cl_vortex = clv;
    return s;
  };
  L.strips.push_back(strip(0.05, 0.1, 0.123456789012345678, -0.01, 1.2, 0.02));
  L.strips.push_back(strip(0.15, 0.1, 0.2, -0.02, 1.3, 0.03));
  p.wake = {vlmfig::WakeModel::relaxed, 10, false, 97.54537571767179, 0};
  vlmfig::Derivatives d;
  d.dCL_dalpha_per_deg = 0.04;
  d.dCM_dalpha_per_deg = -0.02;
  d.dCL_ddelta_per_deg = {0.01, 0.011};
  d.dCM_ddelta_per_deg = {-0.005, -0.0051};
  p.derivatives = d;
  p.rcond = 3.4e-3;
  r.points.push_back(p);
  vlmfig::PointResult q = p;
  q.index = 9;
  q.point.height_over_span.reset();
  q.derivatives.reset();
  q.rcond = 0.0;  // not estimated (Fortran solver): JSON null
  q.wake.model = vlmfig::WakeModel::flat;
  r.points.push_back(q);
  return r;
}

int count_float_leaves(const nlohmann::json& j) {
  if (j.is_number_float()) return 1;
  int n = 0;
  if (j.is_structured())
    for (const auto& e : j) n += count_float_leaves(e);
  return n;
}
}  // namespace

TEST(Shard, EveryPointBelongsToExactlyOneShard) {
  for (int n = 1; n <= 5; ++n)
    for (std::size_t total = 0; total <= 13; ++total) {
      std::size_t sum = 0;
      for (int k = 1; k <= n; ++k) sum += io::shard_size(total, {k, n});
      EXPECT_EQ(sum, total);
      for (std::size_t i = 0; i < total; ++i) {
        int owners = 0;
        for (int k = 1; k <= n; ++k) owners += io::in_shard(i, {k, n}) ? 1 : 0;
        EXPECT_EQ(owners, 1) << "point " << i << " of " << total << ", N = " << n;
      }
    }
  // The documented rule: index % N == K - 1.
  EXPECT_TRUE(io::in_shard(0, {1, 3}));
  EXPECT_TRUE(io::in_shard(4, {2, 3}));
  EXPECT_TRUE(io::in_shard(8, {3, 3}));
  EXPECT_FALSE(io::in_shard(8, {1, 3}));
}

TEST(Shard, SpecIsParsedOrRefusedWithTheRule) {
  const auto s = io::parse_shard("2/7");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 7);
  for (const char* bad : {"0/3", "4/3", "1/0", "3", "a/b", "1/3x", "-1/3", "/3", "1/", ""}) {
    try {
      (void)io::parse_shard(bad);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const io::SweepError& e) {
      EXPECT_NE(std::string(e.what()).find("--shard = '" + std::string(bad) + "'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("1 <= K <= N"), std::string::npos) << e.what();
    }
  }
}

TEST(Fingerprint, StableAndSensitiveToEachInput) {
  const std::string a = io::case_fingerprint("x = 1\n", vlmfig::Variant::legacy, "modern", "0.1.0");
  EXPECT_TRUE(std::regex_match(a, std::regex("fnv1a64:[0-9a-f]{16}"))) << a;
  EXPECT_EQ(a, io::case_fingerprint("x = 1\n", vlmfig::Variant::legacy, "modern", "0.1.0"));
  EXPECT_NE(a, io::case_fingerprint("x = 2\n", vlmfig::Variant::legacy, "modern", "0.1.0"));
  EXPECT_NE(a, io::case_fingerprint("x = 1\n", vlmfig::Variant::reference, "modern", "0.1.0"));
  EXPECT_NE(a, io::case_fingerprint("x = 1\n", vlmfig::Variant::legacy, "fortran", "0.1.0"));
  EXPECT_NE(a, io::case_fingerprint("x = 1\n", vlmfig::Variant::legacy, "modern", "0.2.0"));
  // Fields are separated: moving a byte between fields changes the hash.
  EXPECT_NE(io::case_fingerprint("ab", vlmfig::Variant::legacy, "c", "v"),
            io::case_fingerprint("a", vlmfig::Variant::legacy, "bc", "v"));
}

TEST(ResultJson, RoundTripIsExact) {
  for (const vlmfig::Result& r : {full_sample(), sweep_result()}) {
    io::ResultMeta meta;
    meta.case_fingerprint = "fnv1a64:0123456789abcdef";
    meta.shard = io::ShardInfo{2, 3, 12};
    const nlohmann::json j = io::to_json(r, meta);
    const nlohmann::json back = io::to_json(io::result_from_json(j), io::meta_from_json(j));
    EXPECT_EQ(back, j);
    // Through text, as the journal and the shard files go.
    const std::string text = io::write_json_meta(r, meta);
    const nlohmann::json parsed = nlohmann::json::parse(text);
    EXPECT_EQ(io::write_json_meta(io::result_from_json(parsed), io::meta_from_json(parsed)), text);
  }
}

TEST(ResultJson, RcondAndItsThresholdsAreReported) {
  const nlohmann::json j = io::to_json(full_sample());
  EXPECT_EQ(j.at("rcond_thresholds").at("warn_below").get<double>(), io::kRcondWarnBelow);
  EXPECT_EQ(j.at("rcond_thresholds").at("error_below").get<double>(), 1e-14);  // DenseSolver::kMinRcond
  EXPECT_EQ(j.at("points").at(0).at("rcond").get<double>(), 3.4e-3);
  EXPECT_TRUE(j.at("points").at(1).at("rcond").is_null());  // not estimated
  // A computed sweep: every point has an estimate above the rejection
  // threshold and at most 1 (rcond = 1 / (|A|_1 |A^-1|_1) <= 1).
  const nlohmann::json computed = io::to_json(sweep_result());  // kept alive for the loop (C++20 range-for)
  for (const auto& p : computed.at("points")) {
    EXPECT_GE(p.at("rcond").get<double>(), 1e-14);
    EXPECT_LE(p.at("rcond").get<double>(), 1.0);
  }
  const std::string csv = io::write_csv(full_sample());
  // The sample has derivatives: their columns follow index.
  EXPECT_NE(csv.find(",rcond,rcond_warn_below,index,dCL_dalpha_per_deg,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",0.0034,1e-10,7,"), std::string::npos) << csv;  // shortest round-trip text of 3.4e-3
}

TEST(Writers, NonFiniteAnywhereIsRefusedByEveryWriter) {
  using R = vlmfig::Result;
  // One setter per floating-point field of to_json (a new field without a
  // setter here fails the count below).
  const std::vector<std::pair<std::string, std::function<void(R&, double)>>> fields = {
      {"geometry.span", [](R& r, double v) { r.geometry.span = v; }},
      {"geometry.area", [](R& r, double v) { r.geometry.area = v; }},
      {"geometry.aspect_ratio", [](R& r, double v) { r.geometry.aspect_ratio = v; }},
      {"geometry.mean_chord", [](R& r, double v) { r.geometry.mean_chord = v; }},
      {"reference.area", [](R& r, double v) { r.reference_area = v; }},
      {"reference.chord", [](R& r, double v) { r.reference_chord = v; }},
      {"reference.moment_x", [](R& r, double v) { r.moment_x = v; }},
      {"points[0].alpha_deg", [](R& r, double v) { r.points[0].point.alpha_deg = v; }},
      {"points[0].height_over_span", [](R& r, double v) { r.points[0].point.height_over_span = v; }},
      {"points[0].flap_deflections_deg[1]", [](R& r, double v) { r.points[0].point.flap_deflections_deg[1] = v; }},
      {"points[0].flap_deflections_deg[0]", [](R& r, double v) { r.points[0].point.flap_deflections_deg[0] = v; }},
      {"points[0].CL_potential", [](R& r, double v) { r.points[0].loads.CL_potential = v; }},
      {"points[0].CL_vortex", [](R& r, double v) { r.points[0].loads.CL_vortex = v; }},
      {"points[0].CL", [](R& r, double v) { r.points[0].loads.CL = v; }},
      {"points[0].CM_potential", [](R& r, double v) { r.points[0].loads.CM_potential = v; }},
      {"points[0].CM_vortex", [](R& r, double v) { r.points[0].loads.CM_vortex = v; }},
      {"points[0].CM", [](R& r, double v) { r.points[0].loads.CM = v; }},
      {"points[0].Kp", [](R& r, double v) { r.points[0].loads.Kp = v; }},
      {"points[0].Kv", [](R& r, double v) { r.points[0].loads.Kv = v; }},
      {"points[0].CN_potential", [](R& r, double v) { r.points[0].loads.CN_potential = v; }},
      {"points[0].CT_potential", [](R& r, double v) { r.points[0].loads.CT_potential = v; }},
      {"points[0].CD", [](R& r, double v) { r.points[0].loads.CD = v; }},
      {"points[0].CDi", [](R& r, double v) { r.points[0].loads.CDi = v; }},
      {"points[0].CDi_trefftz", [](R& r, double v) { r.points[0].loads.CDi_trefftz = v; }},
      {"points[0].L_over_D", [](R& r, double v) { r.points[0].loads.L_over_D = v; }},
      {"points[0].e", [](R& r, double v) { r.points[0].loads.e = v; }},
      {"points[0].CT_suction", [](R& r, double v) { r.points[0].loads.CT_suction = v; }},
      {"points[0].CT_chordwise", [](R& r, double v) { r.points[0].loads.CT_chordwise = v; }},
      {"points[0].CL_vortex_side", [](R& r, double v) { r.points[0].loads.CL_vortex_side = v; }},
      {"points[0].CM_vortex_side", [](R& r, double v) { r.points[0].loads.CM_vortex_side = v; }},
      {"points[0].Kv_se", [](R& r, double v) { r.points[0].loads.Kv_se = v; }},
      {"points[0].rcond", [](R& r, double v) { r.points[0].rcond = v; }},
      {"points[0].strips[1].y", [](R& r, double v) { r.points[0].loads.strips[1].y = v; }},
      {"points[0].strips[1].width", [](R& r, double v) { r.points[0].loads.strips[1].width = v; }},
      {"points[0].strips[1].circulation", [](R& r, double v) { r.points[0].loads.strips[1].circulation = v; }},
      {"points[0].strips[1].downwash", [](R& r, double v) { r.points[0].loads.strips[1].downwash = v; }},
      {"points[0].strips[1].Kp", [](R& r, double v) { r.points[0].loads.strips[1].kp = v; }},
      {"points[0].strips[1].CL_vortex", [](R& r, double v) { r.points[0].loads.strips[1].cl_vortex = v; }},
      {"points[0].strips[1].normal_force", [](R& r, double v) { r.points[0].loads.strips[1].normal_force = v; }},
      {"points[0].strips[1].chordwise_force", [](R& r, double v) { r.points[0].loads.strips[1].thrust = v; }},
      {"points[0].strips[1].chordwise_force_kept",
       [](R& r, double v) { r.points[0].loads.strips[1].chordwise_force = v; }},
      {"points[0].strips[1].suction", [](R& r, double v) { r.points[0].loads.strips[1].suction = v; }},
      {"points[0].wake.residual_deg", [](R& r, double v) { r.points[0].wake.residual_deg = v; }},
      {"points[0].derivatives.dCL_dalpha_per_deg",
       [](R& r, double v) { r.points[0].derivatives->dCL_dalpha_per_deg = v; }},
      {"points[0].derivatives.dCM_dalpha_per_deg",
       [](R& r, double v) { r.points[0].derivatives->dCM_dalpha_per_deg = v; }},
      {"points[0].derivatives.dCL_ddelta_per_deg[1]",
       [](R& r, double v) { r.points[0].derivatives->dCL_ddelta_per_deg[1] = v; }},
      {"points[0].derivatives.dCM_ddelta_per_deg[0]",
       [](R& r, double v) { r.points[0].derivatives->dCM_ddelta_per_deg[0] = v; }},
  };
  // Coverage: the float leaves of the sample's point 0 (52: alpha, h/b, 2
  // flaps, 10 loads, 10 drag and edge-force coefficients, rcond, 2 strips x
  // 10, residual, 6 derivatives) minus the first strip's 10 and the 2
  // derivative array elements not listed, plus
  // geometry (4) and reference (3); the thresholds are constants.
  {
    const nlohmann::json j = io::to_json(full_sample());
    const nlohmann::json& p0 = j.at("points").at(0);
    EXPECT_EQ(count_float_leaves(p0), 52);
    EXPECT_EQ(count_float_leaves(p0) - count_float_leaves(p0.at("strips").at(0)) - 2 +
                  count_float_leaves(j.at("geometry")) + count_float_leaves(j.at("reference")),
              static_cast<int>(fields.size()))
        << "a result field is not covered by this test";
  }
  using Writer = std::string (*)(const R&);
  const std::vector<std::pair<const char*, Writer>> writers = {
      {"json", io::write_json}, {"csv", io::write_csv}, {"table", io::write_table}};
  for (const auto& [path, set] : fields)
    for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                       -std::numeric_limits<double>::infinity()}) {
      R r = full_sample();
      set(r, bad);
      for (const auto& [wname, w] : writers) {
        try {
          (void)w(r);
          ADD_FAILURE() << wname << " wrote " << bad << " at " << path;
        } catch (const io::NonFiniteError& e) {
          EXPECT_NE(std::string(e.what()).find("result." + path), std::string::npos) << e.what();
        }
      }
      // The journal refuses it too (no point line with null in it).
      if (path.rfind("points[0]", 0) == 0) {
        EXPECT_THROW((void)io::journal_point_line(r.points[0]), io::NonFiniteError);
      }
    }
}

TEST(Journal, ParsesDropsATornLastLineAndRefusesDamage) {
  const vlmfig::Result r = full_sample();
  io::JournalHeader h{"fnv1a64:00000000000000aa", io::ShardInfo{1, 2, 20}, 20};
  const std::string p0 = io::journal_point_line(r.points[0]), p1 = io::journal_point_line(r.points[1]);
  const std::string text = io::journal_header_line(h) + "\n" + p0 + "\n" + p1 + "\n";
  const io::Journal j = io::parse_journal(text, "j");
  EXPECT_EQ(j.header.case_fingerprint, h.case_fingerprint);
  ASSERT_TRUE(j.header.shard);
  EXPECT_EQ(j.header.shard->count, 2);
  EXPECT_EQ(j.header.total_points, 20u);
  ASSERT_EQ(j.points.size(), 2u);
  EXPECT_EQ(io::point_to_json(j.points[1]), io::point_to_json(r.points[1]));
  EXPECT_FALSE(j.dropped_incomplete_tail);
  // Killed while writing the third line: the torn line is dropped.
  const io::Journal t = io::parse_journal(text + p0.substr(0, p0.size() / 2), "j");
  EXPECT_EQ(t.points.size(), 2u);
  EXPECT_TRUE(t.dropped_incomplete_tail);
  // A damaged complete line is refused, naming the file and line.
  try {
    (void)io::parse_journal(io::journal_header_line(h) + "\n" + p0.substr(0, 20) + "\n" + p1 + "\n",
                            "run.json.partial");
    ADD_FAILURE() << "damaged journal accepted";
  } catch (const io::SweepError& e) {
    EXPECT_NE(std::string(e.what()).find("run.json.partial: line 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)io::parse_journal("{\"x\": 1}\n", "j"), io::SweepError);
  EXPECT_THROW((void)io::parse_journal("", "j"), io::SweepError);
}

TEST(Journal, WriterReplacesWholeAppendsAndRemoves) {
  const auto dir = vlmfig_test::process_scratch() / "journal";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "r.json.partial").string();
  std::ofstream(path) << "old content";
  {
    io::JournalWriter w(path, "head\n");
    w.append("line 1");
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_EQ(ss.str(), "head\nline 1\n");
    w.remove();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator{}), 0)
      << "a temporary journal was left behind";
  EXPECT_THROW(io::JournalWriter((dir / "no" / "such" / "j").string(), "h\n"), io::SweepError);
}

namespace {
// The shard documents of sweep_result(), as `vlmfig run --shard k/n` writes them.
std::vector<std::pair<std::string, nlohmann::json>> shard_docs(int n, const std::string& fp = "fnv1a64:1") {
  std::vector<std::pair<std::string, nlohmann::json>> docs;
  const vlmfig::Result& full = sweep_result();
  for (int k = 1; k <= n; ++k) {
    vlmfig::Result part = full;
    part.points.clear();
    for (const auto& p : full.points)
      if (io::in_shard(p.index, {k, n})) part.points.push_back(p);
    io::ResultMeta meta{fp, io::ShardInfo{k, n, full.points.size()}};
    docs.emplace_back("s" + std::to_string(k) + ".json", nlohmann::json::parse(io::write_json_meta(part, meta)));
  }
  return docs;
}

std::string merge_error(const std::vector<std::pair<std::string, nlohmann::json>>& docs) {
  try {
    (void)io::merge_shards(docs);
  } catch (const io::SweepError& e) {
    return e.what();
  }
  return "(accepted)";
}
}  // namespace

TEST(Merge, ShardsJoinToTheUnshardedDocument) {
  ASSERT_EQ(sweep_result().points.size(), 12u);
  const std::string whole = io::write_json_meta(sweep_result(), io::ResultMeta{"fnv1a64:1", std::nullopt});
  for (int n : {1, 3, 5, 12, 13}) {
    auto docs = shard_docs(n);
    std::reverse(docs.begin(), docs.end());  // order of the files does not matter
    const auto [r, meta] = io::merge_shards(docs);
    EXPECT_EQ(io::write_json_meta(r, meta), whole) << n << " shards";
  }
}

TEST(Merge, RefusesBadSets) {
  auto docs = shard_docs(3);
  EXPECT_NE(merge_error({docs[0], docs[2]}).find("4 of 12 points missing (indices 1 4 7 10); missing shards: 2/3"),
            std::string::npos)
      << merge_error({docs[0], docs[2]});
  EXPECT_NE(merge_error({docs[0], docs[1], docs[2], docs[1]}).find("shard 2/3 given twice"), std::string::npos);
  // Overlap without a repeated shard number: point 0 also in shard 2.
  auto overlap = docs;
  overlap[1].second["points"].push_back(docs[0].second["points"][0]);
  // (with its checksum made to match: past the record check, to the overlap check)
  overlap[1].second["points_checksum"] = io::record_checksum(overlap[1].second["points"].dump());
  EXPECT_NE(merge_error(overlap).find("point 0 overlaps with s1.json"), std::string::npos) << merge_error(overlap);
  auto other = shard_docs(3, "fnv1a64:2");
  EXPECT_NE(merge_error({docs[0], other[1], docs[2]}).find("case fingerprint fnv1a64:2 differs"), std::string::npos);
  auto n4 = shard_docs(4);
  EXPECT_NE(merge_error({docs[0], n4[1]}).find("does not match"), std::string::npos);
  auto unsharded = docs[0];
  unsharded.second.erase("shard");
  EXPECT_NE(merge_error({unsharded}).find("not a shard output"), std::string::npos);
  auto changed = docs;
  changed[2].second["geometry"]["span"] = 2.0;
  EXPECT_NE(merge_error(changed).find("header fields"), std::string::npos);
  EXPECT_NE(merge_error({}).find("nothing to merge"), std::string::npos);
}

TEST(Progress, LineHasCountRateAndTimeLeft) {
  // 12 of 40 done in 6 s, all in this run: 2 points/s, 28 left -> 14 s.
  EXPECT_EQ(io::format_progress(12, 40, 12, 6.0), "12/40 points (30%), 2 points/s, 0:00:14 left");
  // Resumed: 10 from the journal, 2 computed in 4 s -> 0.5 points/s, 28 left -> 56 s.
  EXPECT_EQ(io::format_progress(12, 40, 2, 4.0), "12/40 points (30%), 0.5 points/s, 0:00:56 left");
  EXPECT_EQ(io::format_progress(0, 40, 0, 0.0), "0/40 points (0%)");
  // 1 point in 4000 s, 1 left: 1:06:40.
  EXPECT_EQ(io::format_progress(1, 2, 1, 4000.0), "1/2 points (50%), 0.00025 points/s, 1:06:40 left");
}

TEST(Warnings, UnconvergedRelaxedWakeAndIllConditionedMatrixOnly) {
  vlmfig::WakeOptions wake;  // defaults: 10 solves, 0.01 deg
  vlmfig::PointResult p;
  p.index = 4;
  p.point = {15.0, 0.2, {10.0, -5.0}};
  p.rcond = 1e-3;
  p.wake = {vlmfig::WakeModel::relaxed, 10, true, 0.001};
  EXPECT_TRUE(io::point_warnings(p, wake).empty());
  p.wake.converged = false;
  auto w = io::point_warnings(p, wake);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(
      w[0].rfind("point 4 (alpha 15 deg, h/b 0.2, flaps 10/-5 deg): relaxed wake not converged in 10 iterations", 0),
      0u)
      << w[0];
  // A flat wake is never iterated: converged = false is not a failure.
  p.wake.model = vlmfig::WakeModel::flat;
  EXPECT_TRUE(io::point_warnings(p, wake).empty());
  // rcond just below the threshold warns, at it does not; 0 = not estimated.
  p.rcond = 0.99e-10;
  w = io::point_warnings(p, wake);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("ill-conditioned (rcond 9.9e-11 < 1e-10"), std::string::npos) << w[0];
  p.rcond = io::kRcondWarnBelow;
  EXPECT_TRUE(io::point_warnings(p, wake).empty());
  p.rcond = 0.0;
  EXPECT_TRUE(io::point_warnings(p, wake).empty());
  p.point = {5.0, std::nullopt, {}};
  p.wake = {vlmfig::WakeModel::relaxed, 3, false, 1.5};
  EXPECT_EQ(io::point_warnings(p, wake).at(0).rfind("point 4 (alpha 5 deg, h/b free air, flaps none)", 0), 0u);
}
