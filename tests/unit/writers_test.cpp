// JSON/CSV/table writers and the namelist writer.
#include "vlmfig/io/writers.hpp"

#include "test_util.hpp"
#include "vlmfig/io/namelist.hpp"
#include "vlmfig/io/toml_reader.hpp"

using namespace vlmfig;

namespace {
Result sample() {
  Result r;
  r.geometry = {0.7, 0.35, 1.4, 0.5};
  PointResult p;
  p.point = {10.0, std::nullopt, {}};
  p.loads.CL = 0.5;
  r.points.push_back(p);
  p.point = {10.0, 0.2, {}};
  r.points.push_back(p);
  return r;
}
}  // namespace

TEST(Writers, JsonSchemaFields) {
  const nlohmann::json j = io::to_json(sample());
  EXPECT_EQ(j.at("schema"), "vlmfig-result/1");
  EXPECT_EQ(j.at("variant"), "legacy");
  EXPECT_EQ(j.at("solver"), "modern");
  for (const char* k : {"span", "area", "aspect_ratio", "mean_chord"}) EXPECT_TRUE(j.at("geometry").contains(k)) << k;
  const auto& p0 = j.at("points").at(0);
  for (const char* k : {"alpha_deg", "height_over_span", "flap_deflections_deg", "CL_potential", "CL_vortex", "CL",
                        "CM_potential", "CM_vortex", "CM", "Kp", "Kv", "wake"})
    EXPECT_TRUE(p0.contains(k)) << k;
  for (const char* k : {"model", "iterations", "converged", "residual_deg"}) EXPECT_TRUE(p0.at("wake").contains(k));
  EXPECT_TRUE(p0.at("height_over_span").is_null());  // free air
  EXPECT_EQ(j.at("points").at(1).at("height_over_span"), 0.2);
}

TEST(Writers, CsvAndTable) {
  const std::string csv = io::write_csv(sample());
  EXPECT_EQ(csv.rfind("alpha_deg,height_over_span,CL_potential", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);  // header + 2 points
  EXPECT_NE(io::write_table(sample()).find("free"), std::string::npos);
}

TEST(Namelist, ListedCase) {
  const Case c = io::read_case_file(VLMFIG_EXAMPLES_DIR "/listed_1990.toml");
  const std::string n = io::write_namelist(c, operating_points(c).at(0));
  for (const char* s : {"&PANEL", "NCHORD=5", "NSPAN=4", "NWAKE=10", "&DATA", "ALPHA=24.0", "IGE=4", "SWEEP(1)=70.0",
                        "NTEFL=1", "DELTE(1)=8.5", "TOUTX(1)=0.88", "NCMAX=19"})
    EXPECT_NE(n.find(s), std::string::npos) << s << "\n" << n;
  Case bad = c;
  bad.lattice.spacing = Spacing::cosine;
  EXPECT_THROW(io::write_namelist(bad, operating_points(c).at(0)), std::invalid_argument);
}

// GEOM divides by tan of every TE sweep outboard of the first: 0 there
// cannot be written, the outermost segment included (issue 26: the guard
// stopped one segment short and passed the outermost 0).
TEST(Namelist, OutboardTrailingEdgeSweepZeroIsRefusedOnEverySegment) {
  Case c = io::read_case_file(VLMFIG_EXAMPLES_DIR "/listed_1990.toml");
  c.flaps.clear();  // its hinge ends on the leading edge of this planform only
  c.planform.trailing_edge_sweep_deg = {0.0, 10.0, 0.0};
  c.planform.trailing_edge_crank_y = {0.1, 0.2};
  ASSERT_TRUE(validate(c).empty()) << describe(validate(c).front());
  try {
    (void)io::write_namelist(c, operating_points(c).at(0));
    ADD_FAILURE() << "an outermost TE sweep of 0 was written";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("planform.trailing_edge_sweep_deg[2]"), std::string::npos) << e.what();
  }
  c.planform.trailing_edge_sweep_deg = {0.0, 0.0, 10.0};
  ASSERT_TRUE(validate(c).empty()) << describe(validate(c).front());
  EXPECT_THROW((void)io::write_namelist(c, operating_points(c).at(0)), std::invalid_argument);
}
