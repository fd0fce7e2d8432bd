// Issue 4: why VLM-FIG's ground-effect increments on the 70 deg delta are
// 1.3-1.5 x those of AVL 3.40's model T. Hypothesis: AVL's trailing legs
// leave every bound vortex horizontally at that vortex's own height, ours
// follow the surface to the trailing edge and leave at the TE height.
// Both horseshoe systems are built here from the public kernels
// (horseshoe_emulation.hpp) on the pitched plate of model T: plate pitched
// nose-up by alpha about the apex, root TE at h above a level ground, flow
// along the ground, ground image of opposite circulation.
//
// Result (alpha 10 deg, 20 x 20 cosine, increment / AVL T's increment at
// h/b 0.2, 0.3, 0.5): horizontal legs, near-field lift 1.037, 1.028, 1.025;
// surface legs, near-field 1.052, 1.046, 1.044; horizontal legs, lift from
// sum Gamma dy 1.344, 1.300, 1.276; surface legs, sum Gamma dy 1.384,
// 1.337, 1.309 (VLM-FIG 10 x 10: 1.374, 1.328, 1.300). The legs account for
// 0.02-0.04 of the 0.3-0.4 excess; the rest is the lift definition: AVL's
// CL is the Kutta-Joukowski force with the local velocity at the bound
// vortices, which in ground effect includes the image's induced streamwise
// velocity (it slows the flow at the wing), while VLM-FIG's potential lift
// (CR-185572 eq. 2.25) is sum W Gamma cos^2 a with the free stream alone.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "horseshoe_emulation.hpp"
#include "test_util.hpp"
#include "vlmfig/analysis.hpp"
#include "vlmfig/io/toml_reader.hpp"

using namespace vlmfig;
using vlmfig::test::Horseshoe;
using vlmfig::test::Plane;
using vlmfig::test::System;

namespace {
constexpr double kPi = std::numbers::pi;

enum class Legs { avl_horizontal, along_surface };

struct LatticeSpec {
  int nc, ns;
  bool cosine;  // AVL Cspace = Sspace = 1: full cosine chordwise and spanwise
};

// Lift ratios CL(h)/CL(inf) of the emulated system on the pointed 70 deg
// delta (semi-span tan 20 deg, root chord 1): {sum Gamma dy, near-field}.
struct Ratios {
  double circulation, near_field;
};

struct Lift {
  double circulation, near_field;
};

Lift emulate(const LatticeSpec& ls, Legs legs, double alpha_deg, double h_over_b) {
  const double a = alpha_deg * kPi / 180.0;
  const double s = std::tan(20.0 * kPi / 180.0);
  const double h = h_over_b * 2.0 * s;
  // Body point (x, y) of the plate -> ground frame (pitched about the apex,
  // root TE at height h; for free air the height is immaterial).
  auto place = [&](double x, double y) {
    return Vec3{x * std::cos(a), y, h + (1.0 - x) * std::sin(a)};
  };
  auto frac = [&](int k, int n) {
    return ls.cosine ? 0.5 * (1.0 - std::cos(kPi * k / n)) : static_cast<double>(k) / n;
  };
  std::vector<double> ye(static_cast<std::size_t>(ls.ns) + 1);
  for (int i = 0; i <= ls.ns; ++i) ye[static_cast<std::size_t>(i)] = s * frac(i, ls.ns);
  auto xle = [&](double y) { return y / s; };  // tan 70 deg = 1/tan 20 deg
  System sys;
  std::vector<double> dy;
  for (int i = 0; i < ls.ns; ++i) {
    const double yl = ye[static_cast<std::size_t>(i)], yr = ye[static_cast<std::size_t>(i) + 1], yc = 0.5 * (yl + yr);
    auto x_at = [&](double y, double f) { return xle(y) + (1.0 - xle(y)) * f; };
    for (int k = 0; k < ls.nc; ++k) {
      const double f0 = frac(k, ls.nc), f1 = frac(k + 1, ls.nc);
      const double fb = f0 + 0.25 * (f1 - f0), fc = f0 + 0.75 * (f1 - f0);
      Horseshoe hs;
      const Vec3 A = place(x_at(yl, fb), yl), B = place(x_at(yr, fb), yr);
      if (legs == Legs::avl_horizontal) {
        hs.p = {A, B};
        hs.bound = 0;
      } else {
        // Left line from the TE up to A, then B down to the TE: the bound
        // vortices' ends downstream of this one (VLM-FIG's on-wing legs).
        for (int m = ls.nc; m > k; --m) {
          const double fm = m == ls.nc ? 1.0 : frac(m, ls.nc) + 0.25 * (frac(m + 1, ls.nc) - frac(m, ls.nc));
          hs.p.push_back(place(x_at(yl, fm), yl));
        }
        hs.bound = hs.p.size();
        hs.p.push_back(A);
        hs.p.push_back(B);
        for (int m = k + 1; m <= ls.nc; ++m) {
          const double fm = m == ls.nc ? 1.0 : frac(m, ls.nc) + 0.25 * (frac(m + 1, ls.nc) - frac(m, ls.nc));
          hs.p.push_back(place(x_at(yr, fm), yr));
        }
      }
      sys.shoes.push_back(hs);
      sys.control.push_back(place(x_at(yc, fc), yc));
      sys.normal.push_back({std::sin(a), 0.0, std::cos(a)});
      dy.push_back(yr - yl);
    }
  }
  sys.planes.push_back({{0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}});  // symmetry plane y = 0
  if (h_over_b > 0.0) sys.planes.push_back({{0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}});  // level ground z = 0
  const Vec3 v{1.0, 0.0, 0.0};
  const Eigen::VectorXd g = vlmfig::test::solve(sys, v);
  double circ = 0.0;
  for (std::size_t q = 0; q < dy.size(); ++q) circ += g(static_cast<Eigen::Index>(q)) * dy[q];
  return {circ, vlmfig::test::bound_force(sys, g, v).z};
}

Ratios ratios(const LatticeSpec& ls, Legs legs, double alpha_deg, double h_over_b, const Lift& free) {
  const Lift l = emulate(ls, legs, alpha_deg, h_over_b);
  return {l.circulation / free.circulation, l.near_field / free.near_field};
}

std::map<double, double> avl_t_ratios() {
  std::ifstream in(VLMFIG_EXAMPLES_DIR "/../validation_data/avl_3p40_delta70/avl_delta70.csv");
  std::map<double, double> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    // quantity,model,ground,h_over_b,alpha_deg,flap_deg,lattice,value,ratio_to_oge
    if (f.size() == 9 && f[0] == "CL" && f[1] == "T" && f[2] == "GE" && f[4] == "10") out[std::stod(f[3])] = std::stod(f[8]);
  }
  return out;
}

// near_field: Model::potential_force_near_field (the reference default);
// false gives eq. 2.25 (sum Gamma dy with the free stream).
double vlmfig_ratio(double h_over_b, bool near_field) {
  auto clp = [near_field](const std::string& flight) {
    const std::string toml = "[planform]\nleading_edge_sweep_deg = 70.0\n[lattice]\nchordwise = 10\nspanwise = 10\n"
                             "[wake]\nmodel = \"flat\"\n[model]\npotential_force_near_field = " +
                             std::string(near_field ? "true" : "false") + "\n[flight]\n" + flight + "\n";
    const Case c = io::parse_case(toml);
    return solve_point(c, operating_points(c).at(0)).loads.CL_potential;
  };
  return clp("alpha_deg = 10.0\nheight_over_span = " + std::to_string(h_over_b)) / clp("alpha_deg = 10.0");
}
}  // namespace

TEST(AvlEmulation, SurfaceLegsEmulationReproducesVlmfig) {
  // The emulation with VLM-FIG's legs on VLM-FIG's 10 x 10 uniform lattice
  // is the same discrete problem as the reference flat-wake run (the flat
  // wake's collinear segments plus the semi-infinite closure are one
  // semi-infinite line along the free stream), set up in the ground frame
  // instead of the body frame: the lift ratios agree to round-off of the
  // 100 x 100 solve (1e-9 leaves room for the two frames' rotations).
  const LatticeSpec ours{10, 10, false};
  const Lift free = emulate(ours, Legs::along_surface, 10.0, 0.0);
  for (double h : {0.2, 0.5}) {
    const Ratios r = ratios(ours, Legs::along_surface, 10.0, h, free);
    const double v = vlmfig_ratio(h, false);
    std::printf("h/b %.1f: vlmfig CLp ratio %.6f, emulation (surface legs, 10x10 uniform) %.6f\n", h, v, r.circulation);
    EXPECT_NEAR(r.circulation, v, 1e-9) << h;
    // With potential_force_near_field vlmfig adds only the ground images'
    // velocity to the free stream; the emulation's near-field force also
    // has the wing's own induced velocity, whose effect on CLp at 10 deg in
    // free air is second order (0.4 % of CLp on this wing, flat wake along
    // the free stream) and largely cancels in the ratio: agreement to 0.5 %
    // of the ratio (vs the 4-20 % increment differences this test is about).
    const double vn = vlmfig_ratio(h, true);
    std::printf("h/b %.1f: vlmfig near-field CLp ratio %.6f, emulation near-field %.6f\n", h, vn, r.near_field);
    EXPECT_NEAR(vn, r.near_field, 0.005 * r.near_field) << h;
  }
}

TEST(AvlEmulation, HorizontalLegsReproduceAvlModelT) {
  // AVL T's lattice: 20 x 20 per half span, full cosine spacing (AVL
  // Cspace = Sspace = 1.0: panel edges at (1 - cos)/2 chordwise and over
  // the half span), bound vortex at 1/4 and control point at 3/4 of each
  // panel (AVL's own placement of the vortex and control point inside a
  // cosine panel may differ slightly: a lattice effect, far smaller than
  // the 20 x 20 vs 5 x 4 one). AVL's CL is
  // the near-field force on the bound vortices: compared as such (the
  // sum Gamma dy ratio is printed beside it).
  // Band: issue 4's +-30 % of AVL's increment.
  constexpr double kBand = 0.30;
  const std::map<double, double> avl = avl_t_ratios();
  ASSERT_EQ(avl.size(), 5u);
  const LatticeSpec avl_lattice{20, 20, true};
  const Lift free_t = emulate(avl_lattice, Legs::avl_horizontal, 10.0, 0.0);
  const Lift free_s = emulate(avl_lattice, Legs::along_surface, 10.0, 0.0);
  for (double h : {0.2, 0.3, 0.5}) {
    const Ratios t = ratios(avl_lattice, Legs::avl_horizontal, 10.0, h, free_t);
    const Ratios sl = ratios(avl_lattice, Legs::along_surface, 10.0, h, free_s);
    const double avl_inc = avl.at(h) - 1.0;
    std::printf("h/b %.1f: AVL T %.3f | emulated horizontal legs: near-field %.4f (increment ratio %.3f), "
                "sum Gamma dy %.4f (%.3f) | surface legs: near-field %.4f (%.3f), sum Gamma dy %.4f (%.3f) | "
                "vlmfig 10x10 %.4f (%.3f)\n",
                h, avl.at(h), t.near_field, (t.near_field - 1.0) / avl_inc, t.circulation,
                (t.circulation - 1.0) / avl_inc, sl.near_field, (sl.near_field - 1.0) / avl_inc, sl.circulation,
                (sl.circulation - 1.0) / avl_inc, vlmfig_ratio(h, true), (vlmfig_ratio(h, true) - 1.0) / avl_inc);
    // Found (numbers in the comment at the top of the file): the emulation
    // reproduces AVL T with its near-field lift, and it does so with either
    // legs, so the hypothesis (horizontal legs) is NOT the cause; the sum
    // Gamma dy lift (VLM-FIG's CLp, eq. 2.25) with AVL's own legs is
    // outside the band: the cause is the lift definition. These two
    // assertions were written after seeing the numbers.
    EXPECT_NEAR((t.near_field - 1.0) / avl_inc, 1.0, kBand) << h;
    EXPECT_NEAR((sl.near_field - 1.0) / avl_inc, 1.0, kBand) << h;
    EXPECT_GT((t.circulation - 1.0) / avl_inc, 1.0 + 0.8 * kBand) << h;
  }
}
