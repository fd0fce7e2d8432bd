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
  double circulation, near_field, images_only, full_normal;
};

struct Lift {
  double circulation, near_field;
  // VLM-FIG's reference potential lift (Model::potential_force_near_field,
  // loads.hpp), built here independently: sum over bound vortices of the
  // body-normal Kutta-Joukowski force Gamma ((V + v_ground) x l) . n, times
  // cos a, v_ground the velocity the ground images alone induce at the
  // bound-vortex midpoint (in free air eq. 2.25: Gamma l_y cos^2 a).
  double images_only;
  // The reference force of issue 12: the body-normal Kutta-Joukowski force
  // with every induced velocity (real wing, mirror, ground images), times
  // cos(alpha) (loads.hpp).
  double full_normal;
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
  // with_images order for planes {symmetry, ground}: [real, mirror, ground
  // image of real, ground image of mirror]; the last two are the ground's.
  std::vector<std::vector<std::pair<Horseshoe, double>>> sets;
  for (const Horseshoe& hs : sys.shoes) sets.push_back(vlmfig::test::with_images(hs, sys.planes));
  const Vec3 n{std::sin(a), 0.0, std::cos(a)};
  double images_only = 0.0, full_normal = 0.0;
  for (std::size_t k = 0; k < sys.shoes.size(); ++k) {
    const Horseshoe& hs = sys.shoes[k];
    const Vec3 pa = hs.p[hs.bound], pb = hs.p[hs.bound + 1];
    const Vec3 mid = 0.5 * (pa + pb);
    Vec3 vel = v;
    if (h_over_b > 0.0)
      for (std::size_t c = 0; c < sys.shoes.size(); ++c)
        for (std::size_t i = 2; i < sets[c].size(); ++i)
          vel += g(static_cast<Eigen::Index>(c)) * sets[c][i].second *
                 vlmfig::test::polyline_velocity(sets[c][i].first, mid, nullptr, kInfluenceCutoffs);
    images_only += g(static_cast<Eigen::Index>(k)) * dot(cross(vel, pb - pa), n) * std::cos(a);
    Vec3 all = v;
    for (std::size_t c = 0; c < sys.shoes.size(); ++c)
      all += g(static_cast<Eigen::Index>(c)) * vlmfig::test::imaged_velocity(sets[c], mid, kInfluenceCutoffs);
    full_normal += g(static_cast<Eigen::Index>(k)) * dot(cross(all, pb - pa), n) * std::cos(a);
  }
  return {circ, vlmfig::test::bound_force(sys, g, v).z, images_only, full_normal};
}

Ratios ratios(const LatticeSpec& ls, Legs legs, double alpha_deg, double h_over_b, const Lift& free) {
  const Lift l = emulate(ls, legs, alpha_deg, h_over_b);
  return {l.circulation / free.circulation, l.near_field / free.near_field, l.images_only / free.images_only,
          l.full_normal / free.full_normal};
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
    const std::string toml = "[planform]\nleading_edge_sweep_deg = 70.0\n[lattice]\nchordwise = 10\nspanwise = 10\nspacing = \"uniform\"\n"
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
    // With potential_force_near_field (issue 12) vlmfig's normal force is
    // the body-normal Kutta-Joukowski force with every induced velocity
    // (loads.hpp). The emulation builds that force independently
    // (Lift::full_normal) on the same discrete problem: agreement to the
    // same round-off as the circulation ratio.
    const double vn = vlmfig_ratio(h, true);
    std::printf("h/b %.1f: vlmfig near-field CLp ratio %.9f, emulation (every velocity, body normal) %.9f, ground "
                "images only %.9f, full near-field lift %.6f\n",
                h, vn, r.full_normal, r.images_only, r.near_field);
    EXPECT_NEAR(vn, r.full_normal, 1e-9) << h << ": vlmfig's potential force is not the body-normal "
                                         << "Kutta-Joukowski force with every induced velocity";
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
  // Issue 13: no band chosen after seeing the numbers. Measured here:
  //  - the lift definition's effect (sum Gamma dy vs near-field, same legs,
  //    same lattice), the legs' effect (horizontal vs surface legs, same
  //    force), and what the near-field emulation of AVL's own model (its
  //    legs, its lattice) leaves unexplained against AVL T (printed: at
  //    h/b 0.1 about 0.015 in the ratio, several times AVL's printing plus
  //    the emulation's 20 x 20 vs 14 x 14 change, so AVL's model T differs
  //    from this emulation in some detail not identified here);
  //  - asserted: the definition's effect exceeds the legs' effect and the
  //    unexplained residual (the file's finding), and VLM-FIG's reference
  //    ratio is as close to AVL T as the emulation of AVL's own model, up to
  //    the links between them (lattice, force definition, legs), each
  //    computed here: the tolerance of the reference variant against AVL T.
  const std::map<double, double> avl = avl_t_ratios();
  ASSERT_EQ(avl.size(), 5u);
  const LatticeSpec avl_lattice{20, 20, true}, coarser{14, 14, true}, ours{10, 10, false};
  const Lift free_t = emulate(avl_lattice, Legs::avl_horizontal, 10.0, 0.0);
  const Lift free_s = emulate(avl_lattice, Legs::along_surface, 10.0, 0.0);
  const Lift free_c = emulate(coarser, Legs::avl_horizontal, 10.0, 0.0);
  const Lift free_o = emulate(ours, Legs::along_surface, 10.0, 0.0);
  for (double h : {0.1, 0.2, 0.3, 0.5}) {
    const Ratios t = ratios(avl_lattice, Legs::avl_horizontal, 10.0, h, free_t);
    const Ratios sl = ratios(avl_lattice, Legs::along_surface, 10.0, h, free_s);
    const Ratios tc = ratios(coarser, Legs::avl_horizontal, 10.0, h, free_c);
    const Ratios so = ratios(ours, Legs::along_surface, 10.0, h, free_o);
    const double avl_inc = avl.at(h) - 1.0;
    const double vr = vlmfig_ratio(h, true);
    std::printf("h/b %.1f: AVL T %.3f | emulated horizontal legs: near-field %.4f (increment ratio %.3f), "
                "sum Gamma dy %.4f (%.3f) | surface legs: near-field %.4f (%.3f), sum Gamma dy %.4f (%.3f) | "
                "vlmfig 10x10 %.4f (%.3f)\n",
                h, avl.at(h), t.near_field, (t.near_field - 1.0) / avl_inc, t.circulation,
                (t.circulation - 1.0) / avl_inc, sl.near_field, (sl.near_field - 1.0) / avl_inc, sl.circulation,
                (sl.circulation - 1.0) / avl_inc, vr, (vr - 1.0) / avl_inc);
    const double lattice_detail = 0.0005 + std::fabs(t.near_field - tc.near_field);
    const double unexplained = std::fabs(t.near_field - avl.at(h));
    std::printf("  emulation of AVL T vs AVL: %.4f (printing + 20x20 vs 14x14: %.4f)\n", unexplained, lattice_detail);
    const double definition = std::fabs(t.circulation - t.near_field);
    const double legs = std::fabs(sl.near_field - t.near_field);
    EXPECT_GT(definition, legs) << "h/b " << h << ": lift-definition effect " << definition << " vs legs effect " << legs;
    EXPECT_GT(definition, unexplained + lattice_detail)
        << "h/b " << h << ": lift-definition effect " << definition << " not above what the emulation leaves "
        << "unexplained (" << unexplained << ") plus printing and lattice detail (" << lattice_detail << ")";
    // Chain from VLM-FIG to AVL, each link computed here: lattice (10 x 10
    // uniform -> 20 x 20 cosine, VLM-FIG's force and legs), force (ground
    // images only -> every induced velocity), legs, and the emulation's own
    // residual against AVL.
    const double lattice = std::fabs(so.images_only - sl.images_only);
    const double own_velocity = std::fabs(sl.near_field - sl.images_only);
    const double tol = unexplained + lattice_detail + legs + lattice + own_velocity;
    EXPECT_LE(std::fabs(vr - avl.at(h)), tol)
        << "h/b " << h << ": reference ratio " << vr << " vs AVL T " << avl.at(h) << ", tol " << tol
        << " (emulation's residual " << unexplained << " + printing/lattice detail " << lattice_detail << " + legs "
        << legs << " + lattice 10x10 -> 20x20 " << lattice << " + own induced velocity " << own_velocity << "), margin "
        << tol - std::fabs(vr - avl.at(h));
  }
}
