// lattice.cpp - GEOM points and FLAPLE/FLAPTE deflections.
#include "vlmfig/lattice.hpp"

#include "vlmfig/surface.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vlmfig {

void Lattice::allocate(int nc, int ns) {
  nchord = nc;
  nspan = ns;
  const std::size_t n = static_cast<std::size_t>(nc) * static_cast<std::size_t>(ns);
  control.resize(n);
  left.resize(n);
  right.resize(n);
  dzdx.assign(n, 0.0);  // SLOPE
  te_left.resize(static_cast<std::size_t>(ns));
  te_right.resize(static_cast<std::size_t>(ns));
  strip_width.resize(static_cast<std::size_t>(ns));
  strip_y.resize(static_cast<std::size_t>(ns));
  strip_chord.resize(static_cast<std::size_t>(ns));
}

Lattice build_lattice(const PlanformGeometry& g, const LatticeOptions& opt) {
  Lattice lat;
  const int nc = opt.chordwise;
  const int ns = opt.spanwise;
  lat.allocate(nc, ns);
  for (int k = 0; k < nc; ++k) {
    const double a = opt.spacing == Spacing::uniform
                         ? static_cast<double>(k) / nc
                         : 0.5 * (1.0 - std::cos(std::numbers::pi * static_cast<double>(k) / static_cast<double>(nc)));
    const double b = opt.spacing == Spacing::uniform
                         ? static_cast<double>(k + 1) / nc
                         : 0.5 * (1.0 - std::cos(std::numbers::pi * static_cast<double>(k + 1) / static_cast<double>(nc)));
    lat.vortex_chord_fraction.push_back(a + 0.25 * (b - a));
    lat.control_chord_fraction.push_back(a + 0.75 * (b - a));
  }
  // The same fractions on every strip.
  for (int i = 1; i < ns; ++i)
    for (int k = 0; k < nc; ++k) {
      lat.vortex_chord_fraction.push_back(lat.vortex_chord_fraction[static_cast<std::size_t>(k)]);
      lat.control_chord_fraction.push_back(lat.control_chord_fraction[static_cast<std::size_t>(k)]);
    }
  const double pi = std::numbers::pi;

  auto chord_at = [&](double y, double& xlost) {
    xlost = g.x_leading_edge(y);             // FOUND -> ALOSS
    const double extra = g.trailing_edge_extra(y);  // TEFIND -> EXTRA
    return 1.0 + extra - xlost;              // CRDATY = 1.0 + XEXTRA - XLOST
  };

  if (opt.spacing == Spacing::uniform) {
    // GEOM loops 900/910, transcribed (repeated additions included).
    const double dely = g.span / (2.0 * static_cast<double>(ns));
    std::vector<double> ycp_prev(static_cast<std::size_t>(nc), 0.0);
    for (int i = 0; i < ns; ++i) {
      double xcp = 0, xvl = 0, xvr = 0;
      for (int k = 0; k < nc; ++k) {
        const std::size_t kk = static_cast<std::size_t>(k);
        const double ycp = (i == 0) ? dely / 2.0 : ycp_prev[kk] + dely;
        ycp_prev[kk] = ycp;
        const double yl = ycp - dely / 2.0;
        const double yr = ycp + dely / 2.0;
        double xlost, xlostl, xlostr;
        const double crd = chord_at(ycp, xlost);
        const double crdl = chord_at(ycp - dely / 2.0, xlostl);
        const double crdr = chord_at(ycp + dely / 2.0, xlostr);
        const double delx = crd / static_cast<double>(nc);
        const double delxl = crdl / static_cast<double>(nc);
        const double delxr = crdr / static_cast<double>(nc);
        if (k == 0) {
          xcp = .75 * delx + xlost;
          xvl = .25 * delxl + xlostl;
          xvr = .25 * delxr + xlostr;
        } else {
          xcp = xcp + delx;
          xvl = xvl + delxl;
          xvr = xvr + delxr;
        }
        const std::size_t id = lat.index(k, i);
        lat.control[id] = {xcp, ycp, 0.0};
        lat.left[id] = {xvl, yl, 0.0};
        lat.right[id] = {xvr, yr, 0.0};
        const std::size_t ii = static_cast<std::size_t>(i);
        lat.te_left[ii] = {crdl + xlostl, yl, 0.0};
        lat.te_right[ii] = {crdr + xlostr, yr, 0.0};
        lat.strip_width[ii] = dely;
        if (k == 0) {
          lat.strip_y[ii] = ycp;
          lat.strip_chord[ii] = crd;
        }
      }
    }
    return lat;
  }

  // Cosine spacing.
  std::vector<double> edges(static_cast<std::size_t>(ns) + 1);
  for (int i = 0; i <= ns; ++i)
    edges[static_cast<std::size_t>(i)] =
        g.semi_span * std::sin(0.5 * pi * static_cast<double>(i) / static_cast<double>(ns));
  edges.back() = g.semi_span;
  std::vector<double> xi(static_cast<std::size_t>(nc) + 1);
  for (int k = 0; k <= nc; ++k)
    xi[static_cast<std::size_t>(k)] = 0.5 * (1.0 - std::cos(pi * static_cast<double>(k) / static_cast<double>(nc)));
  xi.back() = 1.0;
  for (int i = 0; i < ns; ++i) {
    const std::size_t ii = static_cast<std::size_t>(i);
    const double yl = edges[ii];
    const double yr = edges[ii + 1];
    // Control points at the strip's middle in the cosine (Glauert) angle,
    // y = s sin(pi/2 (i + 1/2)/N), not at the y-midpoint: near the tip the
    // strips are O(1/N^2) wide and the two differ by O(1) of a strip, which
    // cost the lattice its convergence (Kalman, Rodden and Giesing's
    // semicircle rule for cosine spacing).
    const double yc = opt.glauert_midpoint_control ? g.semi_span * std::sin(0.5 * pi * (static_cast<double>(i) + 0.5) /
                                                                            static_cast<double>(ns))
                                                  : 0.5 * (yl + yr);
    double xlost, xlostl, xlostr;
    const double crd = chord_at(yc, xlost);
    const double crdl = chord_at(yl, xlostl);
    const double crdr = chord_at(yr, xlostr);
    for (int k = 0; k < nc; ++k) {
      const std::size_t kk = static_cast<std::size_t>(k);
      const double a = xi[kk];
      const double d = xi[kk + 1] - xi[kk];
      const std::size_t id = lat.index(k, i);
      lat.control[id] = {xlost + crd * (a + 0.75 * d), yc, 0.0};
      lat.left[id] = {xlostl + crdl * (a + 0.25 * d), yl, 0.0};
      lat.right[id] = {xlostr + crdr * (a + 0.25 * d), yr, 0.0};
    }
    lat.te_left[ii] = {crdl + xlostl, yl, 0.0};
    lat.te_right[ii] = {crdr + xlostr, yr, 0.0};
    lat.strip_width[ii] = yr - yl;
    lat.strip_y[ii] = yc;
    lat.strip_chord[ii] = crd;
  }
  return lat;
}

namespace {

// FLAPTE/PERPTE variables of one trailing-edge flap (streamwise side edges:
// ILINTI = ILINTO = 1).
struct TeFlap {
  double tix, tiy, toy, toutx, touty, tan_f, cos_f, delta;
};

// FLAPLE/PERPLE variables of one leading-edge flap.
struct LeFlap {
  double flinx, fliny, foutx, fouty, tan_f, cos_f, tan_fl, funptx, funpty, flux, fluy, delta;
};

struct PointRef {
  Vec3* p;
  double* slope;  // non-null for control points (LOT/LOW == 1)
};

// How a flapped point is moved (Model::flap_rotation_exact, Q16).
struct FlapMotion {
  bool exact = false;
  // dz/dy of the wing's reference surface: tan(DI) when the dihedral is in
  // the geometry (Q17), else 0. The hinge lies in that surface.
  double tan_dihedral = 0.0;
};

// Q16 exact: rotate the point by theta about the hinge line through
// (hx, hy) with plan direction dx/dy = tan_f, lifted into the wing's
// reference surface z = y tan(DI) (or z = 0). theta > 0 lowers the points
// aft of the hinge. Rodrigues' formula keeps the distance to the hinge line.
// The control-point slope dz/dx (at fixed y) becomes that of the rotated
// surface: its normal is the rotated normal (-s, -tan(DI), 1) of the
// unrotated surface, s = dz/dx.
void rotate_about_hinge(PointRef pt, double hx, double hy, double tan_f, double theta, const FlapMotion& mo) {
  const Vec3 a{hx, hy, hy * mo.tan_dihedral};
  const Vec3 d{tan_f, 1.0, mo.tan_dihedral};
  const Vec3 u = (1.0 / std::sqrt(dot(d, d))) * d;
  const double c = std::cos(theta), s = std::sin(theta);
  auto rot = [&](Vec3 v) { return c * v + s * cross(u, v) + ((1.0 - c) * dot(u, v)) * u; };
  *pt.p = a + rot(*pt.p - a);
  if (pt.slope) {
    const Vec3 nrm = rot(Vec3{-*pt.slope, -mo.tan_dihedral, 1.0});
    // |theta| < 90 deg (case validation) keeps the rotated normal upward.
    *pt.slope = -nrm.x / nrm.z;
  }
}

void perpte(const TeFlap& f, PointRef pt, double di, const FlapMotion& mo) {
  if (mo.exact) {
    rotate_about_hinge(pt, f.toutx, f.touty, f.tan_f, f.delta, mo);
    return;
  }
  const double x = pt.p->x, y = pt.p->y;
  double perx = f.toutx + (y - f.touty) * f.tan_f;
  perx = perx + x * f.tan_f * f.tan_f;
  perx = perx / (1.0 + f.tan_f * f.tan_f);
  const double pery = y + (x - perx) * f.tan_f;
  const double distn = std::pow((x - perx) * (x - perx) + (y - pery) * (y - pery), .5);
  pt.p->z = pt.p->z - distn * std::cos(di) * std::sin(f.delta);
  if (pt.slope) *pt.slope = *pt.slope - std::tan(f.delta) * f.cos_f;
}

// The region tests use the undeflected plan position `at` (an exact
// rotation moves x and y; the lowering of the listing does not).
void flapte_point(const TeFlap& f, Vec3 at, PointRef pt, double di, const FlapMotion& mo) {
  const double x = at.x, y = at.y;
  const double xum = f.tix + (y - f.tiy) * f.tan_f;
  if (x >= xum && y >= f.tiy && y <= f.toy) perpte(f, pt, di, mo);
}

void perple(const LeFlap& f, PointRef pt, double di, const FlapMotion& mo) {
  if (mo.exact) {
    // Points ahead of the hinge go down for delta > 0.
    rotate_about_hinge(pt, f.flinx, f.fliny, f.tan_f, -f.delta, mo);
    return;
  }
  const double x = pt.p->x, y = pt.p->y;
  double perx = (y - f.funpty) * f.tan_f + f.funptx;
  perx = perx + x * f.tan_f * f.tan_f;
  perx = perx / (1.0 + f.tan_f * f.tan_f);
  const double pery = y + (x - perx) * f.tan_f;
  const double distn = std::pow((x - perx) * (x - perx) + (y - pery) * (y - pery), .5);
  pt.p->z = pt.p->z - distn * std::cos(di) * std::sin(f.delta);
  if (pt.slope) *pt.slope = *pt.slope + std::tan(f.delta) * f.cos_f;
}

// FLAPLE regions 1-3 for flap ja (1-based) of the sorted list.
void flaple_point(const std::vector<LeFlap>& fl, std::size_t ja, std::size_t numedgl, int ilign, Vec3 at,
                  PointRef pt, double di, const FlapMotion& mo) {
  const LeFlap& f = fl[ja - 1];
  const double x = at.x, y = at.y;
  // Region 1
  if (ilign == 1 && ja == 1 && x <= f.flinx) perple(f, pt, di, mo);
  if (ja != 1 || ilign != 1) {
    if (x <= f.flinx && x >= f.flux) {
      const double yum = f.fliny + (f.flinx - x) * f.tan_f;
      if (y >= yum) perple(f, pt, di, mo);
    }
  }
  // Region 2
  if (x >= f.flinx && x <= f.foutx) {
    const double yum = f.fliny + (x - f.flinx) / f.tan_f;
    if (y >= yum) perple(f, pt, di, mo);
  }
  // Region 3
  if (x >= f.foutx) {
    if (numedgl == ja) {
      const double xum = f.flinx + (f.fouty - f.fliny) * f.tan_f;
      if (x <= xum) {
        const double yum = f.fouty + (x - xum) / f.tan_f;
        if (y >= yum) perple(f, pt, di, mo);
      }
    } else if (x <= f.funptx && ja < fl.size()) {
      const LeFlap& n = fl[ja];
      const double yum = (x - f.flinx) / f.tan_f + f.fliny;
      if (y > yum) {
        if (x <= n.flux) {
          perple(f, pt, di, mo);
        } else {
          const double yum2 = n.fluy - (x - n.flux) * n.tan_f;
          if (y <= yum2) perple(f, pt, di, mo);
        }
      }
    }
  }
}

LeFlap make_le_flap(const FlapInput& in, const PlanformGeometry& g) {
  LeFlap f{};
  f.flinx = in.x1;
  f.fliny = in.y1;
  f.tan_f = (in.x2 - in.x1) / (in.y2 - in.y1);
  const double fang = std::atan(f.tan_f);
  f.cos_f = std::cos(fang);
  f.delta = in.deflection_rad;
  // FOUT: where the normal to the hinge through its outboard end meets the
  // leading edge (the hinge end itself when it lies on or ahead of the LE).
  auto gap = [&](double t) { return (in.x2 - t) - g.x_leading_edge(in.y2 + t * f.tan_f); };
  double t = 0.0;
  if (gap(0.0) > 0.0) {
    double lo = 0.0, hi = in.x2;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (gap(mid) > 0.0 ? lo : hi) = mid;
    }
    t = 0.5 * (lo + hi);
  }
  f.foutx = in.x2 - t;
  f.fouty = in.y2 + t * f.tan_f;
  f.tan_fl = std::tan(g.leading_edge_angle(f.fouty));  // FLASWE: LE angle from x axis
  // FLAPLE: foot of FOUT on the hinge (FUNPT) and inboard-edge corner (FLU).
  double funptx = (f.fouty - f.fliny) * f.tan_f + f.flinx;
  funptx = funptx + f.foutx * f.tan_f * f.tan_f;
  funptx = funptx / (1.0 + f.tan_f * f.tan_f);
  f.funptx = funptx;
  f.funpty = f.fliny + (funptx - f.flinx) / f.tan_f;
  double flux = f.fliny - f.fouty + f.flinx * f.tan_f;
  flux = flux + f.foutx * f.tan_fl;
  flux = flux / (f.tan_f + f.tan_fl);
  f.flux = flux;
  f.fluy = f.fliny + (f.flinx - flux) * f.tan_f;
  return f;
}

}  // namespace

void apply_dihedral(Lattice& lat, const PlanformGeometry& g) {
  const double t = std::tan(g.dihedral_rad);
  auto lift = [t](Vec3& p) { p.z += std::fabs(p.y) * t; };
  for (std::size_t n = 0; n < lat.size(); ++n) {
    lift(lat.control[n]);
    lift(lat.left[n]);
    lift(lat.right[n]);
  }
  for (auto& p : lat.te_left) lift(p);
  for (auto& p : lat.te_right) lift(p);
}

void deflect_flaps(Lattice& lat, const PlanformGeometry& g, std::span<const FlapInput> flaps,
                   const Model& m) {
  const double di = g.dihedral_rad;
  if (m.dihedral_in_geometry) apply_dihedral(lat, g);
  const FlapMotion mo{m.flap_rotation_exact, m.dihedral_in_geometry ? std::tan(di) : 0.0};
  // Undeflected positions for the region tests.
  const Lattice at = (mo.exact && !flaps.empty()) ? lat : Lattice{};
  const Lattice& orig = mo.exact ? at : lat;
  // ---- FLAPLE (inboard to outboard order) ----
  std::vector<FlapInput> le;
  for (const auto& f : flaps)
    if (f.edge == FlapEdge::leading) le.push_back(f);
  std::stable_sort(le.begin(), le.end(), [](const FlapInput& a, const FlapInput& b) { return a.y1 < b.y1; });
  if (!le.empty()) {
    std::vector<LeFlap> lf;
    for (const auto& f : le) lf.push_back(make_le_flap(f, g));
    std::size_t numedgl = 1;
    for (std::size_t j = 0; j < le.size(); ++j)
      if (le[j].y2 >= le[numedgl - 1].y2) numedgl = j + 1;
    // ILIGN = 1: the first flap starts at the root, its inboard part is
    // streamwise (region 1: everything ahead of the inboard hinge point).
    const int ilign = le.front().y1 == 0.0 ? 1 : 0;
    for (std::size_t ja = 1; ja <= lf.size(); ++ja)
      for (int i = 0; i < lat.nspan; ++i)
        for (int k = 0; k < lat.nchord; ++k) {
          const std::size_t id = lat.index(k, i);
          flaple_point(lf, ja, numedgl, ilign, orig.control[id], {&lat.control[id], &lat.dzdx[id]}, di, mo);
          flaple_point(lf, ja, numedgl, ilign, orig.left[id], {&lat.left[id], nullptr}, di, mo);
          flaple_point(lf, ja, numedgl, ilign, orig.right[id], {&lat.right[id], nullptr}, di, mo);
        }
  }
  // ---- FLAPTE ----
  for (const auto& in : flaps) {
    if (in.edge != FlapEdge::trailing) continue;
    TeFlap f{};
    f.tan_f = (in.x2 - in.x1) / (in.y2 - in.y1);
    f.cos_f = std::cos(std::atan(f.tan_f));
    f.toutx = in.x2;
    f.touty = in.y2;
    f.tix = (in.y1 - in.y2) * f.tan_f + in.x2;  // ILINTI = 1
    f.tiy = in.y1;
    f.toy = in.y2;  // ILINTO = 1
    f.delta = in.deflection_rad;
    // Legacy: the TE points are taken at K == 5 only (never when NCHORD < 5).
    const int k_te = m.te_points_move_for_any_nchord ? lat.nchord - 1 : 4;
    for (int i = 0; i < lat.nspan; ++i) {
      for (int k = 0; k < lat.nchord; ++k) {
        const std::size_t id = lat.index(k, i);
        flapte_point(f, orig.control[id], {&lat.control[id], &lat.dzdx[id]}, di, mo);
        flapte_point(f, orig.left[id], {&lat.left[id], nullptr}, di, mo);
        flapte_point(f, orig.right[id], {&lat.right[id], nullptr}, di, mo);
        if (k == k_te) {
          const std::size_t ii = static_cast<std::size_t>(i);
          flapte_point(f, orig.te_left[ii], {&lat.te_left[ii], nullptr}, di, mo);
          flapte_point(f, orig.te_right[ii], {&lat.te_right[ii], nullptr}, di, mo);
        }
      }
    }
  }
}

std::vector<FlapInput> flap_inputs(const Case& c, std::span<const double> deflections_deg) {
  const double cr = c.planform.root_chord;
  std::vector<FlapInput> flaps;
  for (std::size_t f = 0; f < c.flaps.size(); ++f) {
    const Flap& fl = c.flaps[f];
    flaps.push_back({fl.edge, fl.hinge[0][0] / cr, fl.hinge[0][1] / cr, fl.hinge[1][0] / cr, fl.hinge[1][1] / cr,
                     f < deflections_deg.size() ? (std::numbers::pi / 180.0) * deflections_deg[f] : 0.0});
  }
  return flaps;
}

Lattice make_lattice(const PlanformGeometry& g, const LatticeOptions& opt, const SurfaceShape& surface,
                     std::span<const FlapInput> flaps, const Model& m) {
  if (!m.flaps_in_lattice) {
    Lattice lat = build_lattice(g, opt);
    apply_surface(lat, g, surface);  // ZWINGIN + SLOPE: camber and twist, before the flaps
    deflect_flaps(lat, g, flaps, m);
    return lat;
  }
  Lattice lat = build_fitted_lattice(g, opt, flaps);
  apply_surface(lat, g, surface);
  bool deflected = false;
  for (const FlapInput& f : flaps) deflected = deflected || f.deflection_rad != 0.0;
  if (deflected) {
    if (!m.flap_rotation_exact) {
      // The flap's real position, for the ground-clearance check.
      Lattice real = lat;
      deflect_fitted_flaps(real, g, flaps, true, m.dihedral_in_geometry);
      for (std::size_t n = 0; n < real.size(); ++n)
        if (real.panel_flap[n] >= 0) lat.clearance.push_back(real.control[n]);
      for (const auto* side : {&real.te_left, &real.te_right}) lat.clearance.insert(lat.clearance.end(), side->begin(), side->end());
    }
    deflect_fitted_flaps(lat, g, flaps, m.flap_rotation_exact, m.dihedral_in_geometry);
  } else if (m.dihedral_in_geometry) {
    apply_dihedral(lat, g);
    for (auto* v : {&lat.corner_left, &lat.corner_right})
      for (Vec3& p : *v) p.z += std::fabs(p.y) * std::tan(g.dihedral_rad);
  }
  return lat;
}

}  // namespace vlmfig
