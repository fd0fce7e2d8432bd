// TOML case reader: defaults, parsing and errors that name the key.
#include "vlmfig/io/toml_reader.hpp"

#include "test_util.hpp"

using namespace vlmfig;
using vlmfig::io::CaseError;
using vlmfig::io::parse_case;

namespace {
std::string error_key(const std::string& toml) {
  try {
    parse_case(toml);
  } catch (const CaseError& e) {
    return e.key() + " | " + e.what();
  }
  return "<no error>";
}
}  // namespace

TEST(TomlReader, DefaultsAreThe1990Programs) {
  const Case c = parse_case("title = \"defaults\"\n");
  // The lattice left out: the variant's default when the case runs
  // (reference 24 x 24 cosine, measured; legacy PANEL.FOR's 5 x 4 uniform).
  EXPECT_EQ(c.lattice.chordwise, kLatticeVariantDefault);
  EXPECT_EQ(c.lattice.spanwise, kLatticeVariantDefault);
  EXPECT_TRUE(lattice_counts_defaulted(c));
  const LatticeOptions ref = effective_lattice(c);
  EXPECT_EQ(ref.chordwise, kReferenceLatticeChordwise);
  EXPECT_EQ(ref.spanwise, kReferenceLatticeSpanwise);
  EXPECT_EQ(ref.spacing, Spacing::cosine);
  Case legacy = c;
  legacy.model = model_preset(Variant::legacy);
  const LatticeOptions leg = effective_lattice(legacy);
  EXPECT_EQ(leg.chordwise, 5);  // PANEL.FOR
  EXPECT_EQ(leg.spanwise, 4);
  EXPECT_EQ(leg.spacing, Spacing::uniform);
  EXPECT_EQ(c.wake.nodes, 10);
  EXPECT_FALSE(c.wake.node_spacing.has_value());  // unset: the variant default
  EXPECT_EQ(wake_node_spacing(c), kReferenceWakeNodeSpacing);
  EXPECT_EQ(c.wake.tolerance_deg, 0.01);  // ZWAKEIN COD
  EXPECT_FALSE(c.wake.max_iterations.has_value());  // unset: the variant default
  EXPECT_EQ(wake_max_iterations(c), kReferenceWakeMaxIterations);
  EXPECT_EQ(c.planform.root_chord, 1.0);
  EXPECT_EQ(c.model.variant, Variant::reference);  // the default variant (docs/variants.md)
  EXPECT_TRUE(c.flight.height_over_span.empty());
}

TEST(TomlReader, ParsesScalarsAndArrays) {
  const Case c = parse_case(R"(
[planform]
leading_edge_sweep_deg = [75, 60.0]
leading_edge_crank_y = 0.15
[flight]
alpha_deg = [5, 10, 15]
height_over_span = 0.2
[lattice]
spacing = "cosine"
[[flaps]]
edge = "leading"
hinge = [[0.3, 0.0], [1.0, 0.3]]
deflection_deg = [0, 5]
[model]
exact_ground_image = true
)");
  ASSERT_EQ(c.planform.leading_edge_sweep_deg.size(), 2u);
  EXPECT_EQ(c.planform.leading_edge_sweep_deg[0], 75.0);
  EXPECT_EQ(c.flight.alpha_deg.size(), 3u);
  EXPECT_EQ(c.lattice.spacing, Spacing::cosine);
  ASSERT_EQ(c.flaps.size(), 1u);
  EXPECT_EQ(c.flaps[0].edge, FlapEdge::leading);
  EXPECT_EQ(c.flaps[0].hinge[1][0], 1.0);
  EXPECT_TRUE(c.model.exact_ground_image);
  EXPECT_EQ(operating_points(c).size(), 6u);  // 2 deflections x 1 h/b x 3 alpha
}

TEST(TomlReader, UnknownKeyIsNamedWithSuggestion) {
  const std::string e = error_key("[planform]\nleading_edge_sweep = 70\n");
  EXPECT_NE(e.find("planform.leading_edge_sweep |"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'planform.leading_edge_sweep_deg'"), std::string::npos) << e;
  EXPECT_NE(error_key("[lattise]\n").find("did you mean 'lattice'"), std::string::npos);
  EXPECT_NE(error_key("[[flaps]]\nhinge=[[0.8,0],[0.8,0.2]]\ndeflection=3\n").find("flaps[0].deflection"),
            std::string::npos);
}

TEST(TomlReader, TypeAndRangeErrorsNameTheKey) {
  EXPECT_EQ(error_key("[lattice]\nchordwise = 2.5\n").rfind("lattice.chordwise |", 0), 0u);
  EXPECT_EQ(error_key("[lattice]\nspanwise = 0\n").rfind("lattice.spanwise |", 0), 0u);
  EXPECT_EQ(error_key("[wake]\nmodel = \"free\"\n").rfind("wake.model |", 0), 0u);
  // alpha = 0 is outside the 1990 method only (QUIRKS.md Q2).
  EXPECT_EQ(error_key("[flight]\nalpha_deg = 0\n[model]\nvariant = \"legacy\"\n").rfind("flight.alpha_deg[0] |", 0), 0u);
  EXPECT_EQ(error_key("[flight]\nalpha_deg = 0\n"), "<no error>");
  EXPECT_EQ(error_key("[planform]\nleading_edge_sweep_deg = [70, 60]\n").rfind("planform.leading_edge_crank_y |", 0),
            0u);
  EXPECT_EQ(error_key("[[flaps]]\nedge = \"trailing\"\n").rfind("flaps[0].hinge |", 0), 0u);
  EXPECT_NE(error_key("[planform\n").find("TOML syntax error"), std::string::npos);
}

TEST(TomlReader, ReferenceVariantSetsEveryImplementedSwitch) {
  const Case c = parse_case("[model]\nvariant = \"reference\"\n");
  EXPECT_EQ(c.model.variant, Variant::reference);
  // Every implemented switch on, except the flap deflection model: the
  // reference deflects flaps by the linear model (model.cpp, issue 22).
  const Model preset = model_preset(Variant::reference);
  for (const auto& s : model_switches()) {
    EXPECT_EQ(c.model.*(s.member), preset.*(s.member)) << s.key;
    EXPECT_EQ(c.model.*(s.member), s.implemented_when_true && s.member != &Model::flap_rotation_exact) << s.key;
  }
  // A switch set back to the 1990 behaviour after the variant.
  EXPECT_FALSE(parse_case("[model]\nvariant = \"reference\"\nexact_ground_image = false\n").model.exact_ground_image);
}
