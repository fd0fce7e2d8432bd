// Issue 22: the lattice built around the flaps (lattice.hpp
// build_fitted_lattice, deflect_fitted_flaps; Model::flaps_in_lattice).
//
// Geometry: every hinge is a chordwise lattice line and every flap side
// edge a strip edge; without flaps the fitted cosine lattice is the
// listing's. Solutions: the flap increment does not move when the hinge
// moves by round-off (on the listing's lattice a point shared by two strips
// at a side edge moves for both or for neither, and the increment jumped:
// issue 22 measured 0.1732 -> 0.1886 on 20 x 80); the exact and the linear
// deflection differ by O(delta^2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <cstdio>
#include <string>

#include "vlmfig/analysis.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/lattice.hpp"
#include "vlmfig/planform.hpp"

using namespace vlmfig;

namespace {

// Round-off of the lattice's coordinates (a few ulps of O(1) lengths).
constexpr double kCoordinateRoundOff = 1e-12;
// The case validation's tolerance for a hinge point on the planform, which
// the builder also uses to merge breakpoints (fitted_lattice.cpp).
constexpr double kBreakTolerance = 1e-3;

struct Wing {
  const char* name;
  std::string toml;
};

const Wing kWings[] = {
    {"rectangle, part-span TE flap",
     "[planform]\nshape = \"trapezoid\"\nspan = 4.0\ntip_chord = 1.0\n[[flaps]]\nedge = \"trailing\"\n"
     "hinge = [[0.75, 0.5], [0.75, 1.5]]\ndeflection_deg = 10.0\n"},
    {"65 deg delta, full-span elevon at 80 % of the local chord",
     "[planform]\nleading_edge_sweep_deg = 65.0\n[[flaps]]\nedge = \"trailing\"\n"
     "hinge = [[0.8, 0.0], [1.0, 0.46631]]\ndeflection_deg = 10.0\n"},
    {"70 deg delta, part-span TE flap and LE flap",
     "[planform]\nleading_edge_sweep_deg = 70.0\n[[flaps]]\nedge = \"trailing\"\n"
     "hinge = [[0.85, 0.05], [0.85, 0.28]]\ndeflection_deg = 10.0\n[[flaps]]\nedge = \"leading\"\n"
     "hinge = [[0.25, 0.0], [0.75, 0.2]]\ndeflection_deg = 8.0\n"},
    {"cranked delta, LE flap",
     "[planform]\nleading_edge_sweep_deg = [75.0, 62.0]\nleading_edge_crank_y = [0.12]\n"
     "trailing_edge_sweep_deg = 10.0\ntip_chord = 0.1\n[[flaps]]\nedge = \"leading\"\n"
     "hinge = [[0.25, 0.0], [0.95, 0.28]]\ndeflection_deg = 8.0\n"},
};

Lattice fitted(const Case& c, int nc, int ns, Spacing sp, const PlanformGeometry& g) {
  LatticeOptions o{nc, ns, sp};
  o.glauert_midpoint_control = true;
  return build_fitted_lattice(g, o, flap_inputs(c, {}));
}

}  // namespace

TEST(FittedLattice, EveryHingeIsALatticeLineAndEverySideEdgeAStripEdge) {
  for (const Wing& w : kWings)
    for (Spacing sp : {Spacing::uniform, Spacing::cosine})
      for (auto [nc, ns] : {std::pair{6, 5}, std::pair{13, 17}, std::pair{8, 48}}) {
        SCOPED_TRACE(std::string(w.name) + (sp == Spacing::cosine ? ", cosine " : ", uniform ") +
                     std::to_string(nc) + " x " + std::to_string(ns));
        const Case c = io::parse_case(w.toml);
        const PlanformGeometry g = make_planform(c.planform, c.model);
        const Lattice lat = fitted(c, nc, ns, sp, g);
        const auto flaps = flap_inputs(c, {});
        for (std::size_t f = 0; f < flaps.size(); ++f) {
          const FlapInput& fl = flaps[f];
          // Side edges: each end of the hinge (inside the half span) is a
          // strip edge, to the merging tolerance.
          for (double ye : {fl.y1, fl.y2}) {
            if (ye < kBreakTolerance || ye > g.semi_span - kBreakTolerance) continue;
            double nearest = 1e9;
            for (int i = 0; i < lat.nspan; ++i)
              nearest = std::min(nearest, std::fabs(lat.te_right[static_cast<std::size_t>(i)].y - ye));
            EXPECT_LT(nearest, kCoordinateRoundOff) << "flap " << f << " side edge y = " << ye;
          }
          auto hinge_x = [&](double y) { return fl.x1 + (y - fl.y1) * (fl.x2 - fl.x1) / (fl.y2 - fl.y1); };
          for (int i = 0; i < lat.nspan; ++i) {
            const std::size_t ii = static_cast<std::size_t>(i);
            const double yl = lat.te_left[ii].y, yr = lat.te_right[ii].y;
            // On the flap: the strip lies within the flap's span. Its middle
            // decides, not its edges within the merge tolerance: a
            // cosine-clustered strip beside a side edge becomes narrower
            // than kBreakTolerance on fine lattices (the 70 deg delta's
            // 48-strip lattice), and such a strip is not on the flap.
            const double ym = 0.5 * (yl + yr);
            const bool spanned = fl.y1 < ym && fl.y2 > ym;
            int on = 0;
            for (int k = 0; k < lat.nchord; ++k) {
              const std::size_t id = lat.index(k, i);
              if (lat.panel_flap[id] != static_cast<int>(f)) continue;
              ++on;
              // The whole panel on its side of the hinge.
              const double xh = hinge_x(lat.control[id].y);
              if (fl.edge == FlapEdge::trailing) {
                EXPECT_GE(lat.corner_left[id].x, hinge_x(yl) - kCoordinateRoundOff);
                EXPECT_GT(lat.control[id].x, xh);
              } else {
                EXPECT_LT(lat.control[id].x, xh);
              }
            }
            EXPECT_EQ(on > 0, spanned) << "strip " << i;
            if (!spanned) continue;
            // The hinge is a panel edge on both strip edges (a knee).
            int knees = 0;
            for (int k = 1; k < lat.nchord; ++k) {
              const std::size_t id = lat.index(k, i);
              if (!lat.knee[id]) continue;
              if (std::fabs(lat.corner_left[id].x - std::clamp(hinge_x(yl), g.x_leading_edge(yl),
                                                                1.0 + g.trailing_edge_extra(yl))) <
                      kCoordinateRoundOff &&
                  std::fabs(lat.corner_right[id].x - std::clamp(hinge_x(yr), g.x_leading_edge(yr),
                                                                 1.0 + g.trailing_edge_extra(yr))) <
                      kCoordinateRoundOff)
                ++knees;
            }
            EXPECT_EQ(knees, 1) << "strip " << i << ": the hinge is not one chordwise lattice line";
          }
        }
      }
}

TEST(FittedLattice, WithoutFlapsItIsTheListingsCosineLattice) {
  // The same formulas for a wing with one part in each direction: the
  // fitted builder must reproduce the cosine lattice bit for bit, so plain
  // wings keep their reference results.
  for (const char* sweep : {"70.0", "[75.0, 62.0]\nleading_edge_crank_y = [0.12]"}) {
    Case c = io::parse_case(std::string("[planform]\nleading_edge_sweep_deg = ") + sweep + "\n");
    const PlanformGeometry g = make_planform(c.planform, c.model);
    LatticeOptions o{9, 11, Spacing::cosine};
    o.glauert_midpoint_control = true;
    const Lattice a = build_lattice(g, o);
    const Lattice b = build_fitted_lattice(g, o, {}, /*cranks_are_edges=*/false);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t n = 0; n < a.size(); ++n) {
      EXPECT_EQ(a.control[n].x, b.control[n].x);
      EXPECT_EQ(a.control[n].y, b.control[n].y);
      EXPECT_EQ(a.left[n].x, b.left[n].x);
      EXPECT_EQ(a.right[n].y, b.right[n].y);
    }
  }
}

namespace {

struct Increment {
  double dcl, dcm;
};

// Flap increment from 0 to the case's deflection (the case's second point).
Increment increment(const std::string& toml) {
  const Case c = io::parse_case(toml);
  const Result r = analyze(c);
  return {r.points.at(1).loads.CL - r.points.at(0).loads.CL, r.points.at(1).loads.CM - r.points.at(0).loads.CM};
}

std::string rectangle(double y1, double y2, const std::string& model) {
  char hinge[128];
  std::snprintf(hinge, sizeof hinge, "hinge = [[0.75, %.10f], [0.75, %.10f]]\n", y1, y2);
  return "[planform]\nshape = \"trapezoid\"\nspan = 4.0\ntip_chord = 1.0\n[lattice]\nchordwise = 20\n"
         "spanwise = 80\nspacing = \"uniform\"\n[wake]\nmodel = \"flat\"\n[flight]\nalpha_deg = 5.0\n"
         "[reference]\nmoment_x = 0.25\n[model]\n" +
         model + "[[flaps]]\nedge = \"trailing\"\n" + hinge + "deflection_deg = [0.0, 8.5]\n";
}

}  // namespace

TEST(FlapLattice, HingeMovedByRoundOffMovesNothing) {
  // Issue 22's case: span 4 rectangle, 20 x 80 uniform, the flap's side
  // edges on panel edges of the listing's lattice (y = 0.5, 1.5). The
  // increment is a continuous function of the hinge: a 1e-7 move may change
  // it by O(1e-7) relative; the bound 1e-6 leaves a factor 10 for the
  // conditioning. On the listing's lattice (flaps_in_lattice = false) the
  // same move changed dCL by 9 % (issue 22: 0.1732 -> 0.1886).
  const Increment a = increment(rectangle(0.5, 1.5, ""));
  const Increment b = increment(rectangle(0.5 + 1e-7, 1.5 - 1e-7, ""));
  std::printf("fitted: dCL %.8f -> %.8f, dCM %.8f -> %.8f\n", a.dcl, b.dcl, a.dcm, b.dcm);
  EXPECT_LT(std::fabs(b.dcl - a.dcl), 1e-6 * std::fabs(a.dcl));
  EXPECT_LT(std::fabs(b.dcm - a.dcm), 1e-6 * std::fabs(a.dcm));
}

TEST(FlapLattice, ExactAndLinearDeflectionDifferAtSecondOrder) {
  // The full-span elevon of a 65 deg delta (free air, flat wake): the exact
  // rotation displaces the flap's vortices by dz ~ c_f delta, which changes
  // the normal wash in the wing's plane by O(dz^2) (free air: the in-plane
  // wash of a vortex is even in its height), so the increments differ by
  // O(delta^2). Bound: |dCL_exact / dCL_linear - 1| < 1 - cos(delta), the
  // order of the chord foreshortening (measured 0.6 (1 - cos delta) on
  // 20 x 16 .. 60 x 48), and the ratio of the differences at 10 and 2 deg
  // above 12.5 (25 for O(delta^2), 5 for O(delta): half-way in log).
  auto run = [](double delta, bool exact) {
    char t[1024];
    std::snprintf(t, sizeof t,
                  "[planform]\nleading_edge_sweep_deg = 65.0\n[lattice]\nchordwise = 20\nspanwise = 16\nspacing = \"cosine\"\n"
                  "[wake]\nmodel = \"flat\"\n[flight]\nalpha_deg = 4.0\n[reference]\nmoment_x = 0.6\n[model]\n"
                  "flap_rotation_exact = %s\n[[flaps]]\nedge = \"trailing\"\nhinge = [[0.8, 0.0], [1.0, 0.46631]]\n"
                  "deflection_deg = [0.0, %.1f]\n",
                  exact ? "true" : "false", delta);
    return increment(t);
  };
  double diff[2];
  int q = 0;
  for (double delta : {2.0, 10.0}) {
    const Increment e = run(delta, true), l = run(delta, false);
    const double rel = std::fabs(e.dcl / l.dcl - 1.0);
    const double bound = 1.0 - std::cos(delta * std::numbers::pi / 180.0);
    std::printf("delta %.0f: dCL exact %.6f linear %.6f (rel %.2e, bound %.2e); dCM %.6f %.6f\n", delta, e.dcl,
                l.dcl, rel, bound, e.dcm, l.dcm);
    EXPECT_LT(rel, bound) << "delta " << delta;
    diff[q++] = std::fabs(e.dcl - l.dcl);
  }
  EXPECT_GT(diff[1] / diff[0], 12.5);
}
