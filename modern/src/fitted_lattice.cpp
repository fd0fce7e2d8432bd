// fitted_lattice.cpp - the lattice built around the flaps and its flap
// deflection (lattice.hpp, Model::flaps_in_lattice). Lengths in root chords.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>

#include "vlmfig/lattice.hpp"

namespace vlmfig {

namespace {

constexpr double kPi = std::numbers::pi;
// Breakpoints closer than this (root chords) are one: the tolerance within
// which the case validation accepts a hinge point on the planform, so a
// hinge end "at the tip" or "at the root" gives no sliver strip.
constexpr double kBreakTolerance = 1e-3;
constexpr double kShareTie = 1e-6;

// A hinge line in plan (root chords), inboard point first.
struct HingeLine {
  double x1, y1, x2, y2;
  double x_at(double y) const noexcept { return x1 + (y - y1) * (x2 - x1) / (y2 - y1); }
};

// n items shared out by weight, every share at least one (n >= w.size()):
// one item at a time to the share furthest below its ideal n w_j / sum w.
// Gaps within kShareTie of each other are a tie, won by the lowest index,
// so that a breakpoint moved by round-off (the ideal counts move by about
// n times the move) cannot flip a share: the lattice would jump by a strip
// (by 2^j strips after share_out_similar).
std::vector<int> share_out(int n, const std::vector<double>& w) {
  const std::size_t m = w.size();
  std::vector<int> out(m, 1);
  double tot = 0.0;
  for (double x : w) tot += x;
  if (!(tot > 0.0)) tot = 1.0;
  for (int left = n - static_cast<int>(m); left > 0; --left) {
    std::size_t best = 0;
    double gap = -1e300;
    for (std::size_t j = 0; j < m; ++j) {
      const double d = static_cast<double>(n) * w[j] / tot - static_cast<double>(out[j]);
      if (d > gap + kShareTie) {
        gap = d;
        best = j;
      }
    }
    ++out[best];
  }
  return out;
}

// Position in [0, 1] of station num/den of a part, clustered toward the
// ends that are edges (cosine spacing); the argument is formed as the
// listing's cosine lattice forms it (pi * num / den), so that a wing without
// flaps gets that lattice bit for bit.
double part_position(Spacing sp, bool cluster_lo, bool cluster_hi, double num, double den) {
  if (sp == Spacing::uniform || (!cluster_lo && !cluster_hi)) return num / den;
  if (cluster_lo && cluster_hi) return 0.5 * (1.0 - std::cos(kPi * num / den));
  if (cluster_hi) return std::sin(0.5 * kPi * num / den);
  return 1.0 - std::cos(0.5 * kPi * num / den);
}

// share_out on the odd core of n: n = m 2^j with m the smallest such
// count still at least four and twice the number of shares, the shares of
// m doubled j times. Lattices that double n then divide every part in the
// same proportion (similar lattices, which a convergence study needs); a
// share rounded afresh for each n jitters by up to half a panel.
std::vector<int> share_out_similar(int n, const std::vector<double>& w) {
  const int floor = std::max(4, 2 * static_cast<int>(w.size()));
  int m = n, scale = 1;
  while (m % 2 == 0 && m / 2 >= floor) {
    m /= 2;
    scale *= 2;
  }
  std::vector<int> out = share_out(m, w);
  for (int& x : out) x *= scale;
  return out;
}

// The spacing's parameter of a spanwise station and of a chord fraction:
// equal shares of it are what the listing's lattices give each strip/panel.
double span_parameter(Spacing sp, double y, double s) {
  const double r = std::clamp(y / s, 0.0, 1.0);
  return sp == Spacing::uniform ? r : std::asin(r) * 2.0 / kPi;
}
double chord_parameter(Spacing sp, double f) {
  const double r = std::clamp(f, 0.0, 1.0);
  return sp == Spacing::uniform ? r : std::acos(1.0 - 2.0 * r) / kPi;
}

// Sorted breakpoints, those within kBreakTolerance of a kept one dropped
// (the root and the tip are kept first).
std::vector<double> merge_breaks(double s, std::vector<double> v) {
  std::vector<double> out{0.0, s};
  std::sort(v.begin(), v.end());
  for (double y : v) {
    if (!(y > 0.0 && y < s)) continue;
    bool near = false;
    for (double k : out) near = near || std::fabs(k - y) < kBreakTolerance;
    if (!near) out.push_back(y);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

Lattice build_fitted_lattice(const PlanformGeometry& g, const LatticeOptions& opt, std::span<const FlapInput> flaps,
                             bool cranks_are_edges) {
  const double s = g.semi_span;
  std::vector<HingeLine> hinge;
  std::vector<double> raw;
  for (const FlapInput& f : flaps) {
    hinge.push_back({f.x1, f.y1, f.x2, f.y2});
    raw.push_back(f.y1);
    raw.push_back(f.y2);
  }
  if (cranks_are_edges) {
    if (g.cranks_used)
      for (double y : g.le_crank_y) raw.push_back(y);
    for (double y : g.te_crank_y) raw.push_back(y);
  }
  const std::vector<double> breaks = merge_breaks(s, raw);
  const std::size_t nparts = breaks.size() - 1;

  Lattice lat;
  // ---- spanwise: strips shared out between the parts ----
  std::vector<double> w;
  for (std::size_t j = 0; j < nparts; ++j)
    w.push_back(span_parameter(opt.spacing, breaks[j + 1], s) - span_parameter(opt.spacing, breaks[j], s));
  const int ns = std::max(opt.spanwise, static_cast<int>(nparts));
  if (ns > opt.spanwise) {
    std::ostringstream m;
    m << "lattice.spanwise = " << opt.spanwise << " raised to " << ns << ": the flap side edges and cranks divide the"
      << " half span into " << nparts << " parts, each needs a strip";
    lat.notes.push_back(m.str());
  }
  const std::vector<int> nstrip = share_out_similar(ns, w);
  std::vector<double> yl, yr, yc;
  for (std::size_t j = 0; j < nparts; ++j) {
    const double ya = breaks[j], yb = breaks[j + 1];
    const bool lo = ya > 0.0;  // a flap side edge or crank; the root is a symmetry plane
    const int n = nstrip[j];
    for (int i = 0; i < n; ++i) {
      const double a = i == 0 ? ya : ya + (yb - ya) * part_position(opt.spacing, lo, true, i, n);
      const double b = i + 1 == n ? yb : ya + (yb - ya) * part_position(opt.spacing, lo, true, i + 1, n);
      yl.push_back(a);
      yr.push_back(b);
      yc.push_back(opt.spacing == Spacing::cosine && opt.glauert_midpoint_control
                       ? ya + (yb - ya) * part_position(opt.spacing, lo, true, static_cast<double>(i) + 0.5, n)
                       : 0.5 * (a + b));
    }
  }

  // ---- chordwise: the flaps spanning each strip ----
  auto x_le = [&](double y) { return g.x_leading_edge(y); };
  auto x_te = [&](double y) { return 1.0 + g.trailing_edge_extra(y); };
  auto at_break = [&](double y) {
    for (double b : breaks)
      if (std::fabs(b - y) < kBreakTolerance) return b;
    return y;
  };
  std::vector<std::vector<int>> active(static_cast<std::size_t>(ns));
  std::size_t most = 0;
  for (std::size_t i = 0; i < active.size(); ++i) {
    // A strip is on a flap when its middle is: its edges lie on the part
    // breaks, so the middle is never within a merge tolerance of a flap's
    // side edge (a test on the edges with that tolerance took in the narrow
    // cosine-clustered strip beside a side edge once it was narrower than
    // kBreakTolerance: the 48-strip lattice of a part-span flap).
    // The side edges are taken at the breaks they were merged into.
    const double ym = 0.5 * (yl[i] + yr[i]);
    for (std::size_t f = 0; f < flaps.size(); ++f)
      if (at_break(flaps[f].y1) < ym && at_break(flaps[f].y2) > ym) active[i].push_back(static_cast<int>(f));
    most = std::max(most, active[i].size());
  }
  // A flap's hinge as a chord fraction at its mid-span: the share of
  // panels in front of and behind it, the same on all its strips.
  auto frac_mid = [&](int f) {
    const FlapInput& fl = flaps[static_cast<std::size_t>(f)];
    const double y = 0.5 * (fl.y1 + fl.y2);
    const double c = x_te(y) - x_le(y);
    return c > 0.0 ? std::clamp((hinge[static_cast<std::size_t>(f)].x_at(y) - x_le(y)) / c, 0.0, 1.0) : 0.5;
  };
  const int nc = std::max(opt.chordwise, static_cast<int>(most) + 1);
  if (nc > opt.chordwise) {
    std::ostringstream m;
    m << "lattice.chordwise = " << opt.chordwise << " raised to " << nc << ": " << most
      << " hinge lines cross one strip, each chordwise part needs a panel";
    lat.notes.push_back(m.str());
  }
  struct Parts {
    std::vector<int> order;  // active flaps, front to back by mid-span fraction
    std::vector<int> count;  // panels of each part (order.size() + 1 parts)
  };
  std::map<std::vector<int>, Parts> parts_of;
  for (const auto& act : active) {
    if (parts_of.count(act)) continue;
    Parts p;
    p.order = act;
    std::stable_sort(p.order.begin(), p.order.end(), [&](int a, int b) { return frac_mid(a) < frac_mid(b); });
    std::vector<double> cw;
    double prev = 0.0;
    for (int f : p.order) {
      const double q = chord_parameter(opt.spacing, frac_mid(f));
      cw.push_back(q - prev);
      prev = q;
    }
    cw.push_back(1.0 - prev);
    p.count = share_out_similar(nc, cw);
    parts_of[act] = p;
  }

  lat.allocate(nc, ns);
  const std::size_t n = lat.size();
  lat.corner_left.resize(n);
  lat.corner_right.resize(n);
  lat.knee.assign(n, 0);
  lat.panel_flap.assign(n, -1);
  lat.vortex_chord_fraction.assign(n, 0.0);
  lat.control_chord_fraction.assign(n, 0.0);
  for (int i = 0; i < ns; ++i) {
    const std::size_t ii = static_cast<std::size_t>(i);
    const Parts& p = parts_of.at(active[ii]);
    // Breakpoints at y: the leading edge, the hinges (on their lines,
    // kept in order and on the chord), the trailing edge.
    auto breaks_at = [&](double y) {
      std::vector<double> x{x_le(y)};
      for (int f : p.order)
        x.push_back(std::clamp(hinge[static_cast<std::size_t>(f)].x_at(y), x.back(), std::max(x.back(), x_te(y))));
      x.push_back(std::max(x.back(), x_te(y)));
      return x;
    };
    const std::vector<double> bl = breaks_at(yl[ii]), br = breaks_at(yr[ii]), bc = breaks_at(yc[ii]);
    const double crd = bc.back() - bc.front();
    int k = 0;
    for (std::size_t part = 0; part < p.count.size(); ++part) {
      const int np = p.count[part];
      // The flap this part belongs to: the nearest hinge in front of it if
      // that is a trailing-edge flap's, else the nearest behind it if that
      // is a leading-edge flap's.
      int owner = -1;
      if (part > 0 && flaps[static_cast<std::size_t>(p.order[part - 1])].edge == FlapEdge::trailing)
        owner = p.order[part - 1];
      else if (part < p.order.size() && flaps[static_cast<std::size_t>(p.order[part])].edge == FlapEdge::leading)
        owner = p.order[part];
      for (int q = 0; q < np; ++q, ++k) {
        const double a = part_position(opt.spacing, true, true, q, np);
        const double b = q + 1 == np ? 1.0 : part_position(opt.spacing, true, true, q + 1, np);
        const double d = b - a;
        auto at = [&](const std::vector<double>& x, double f) { return x[part] + (x[part + 1] - x[part]) * f; };
        const std::size_t id = lat.index(k, i);
        lat.corner_left[id] = {at(bl, a), yl[ii], 0.0};
        lat.corner_right[id] = {at(br, a), yr[ii], 0.0};
        lat.left[id] = {at(bl, a + 0.25 * d), yl[ii], 0.0};
        lat.right[id] = {at(br, a + 0.25 * d), yr[ii], 0.0};
        lat.control[id] = {at(bc, a + 0.75 * d), yc[ii], 0.0};
        lat.knee[id] = (q == 0 && part > 0) ? 1 : 0;
        lat.panel_flap[id] = owner;
        lat.vortex_chord_fraction[id] = crd > 0.0 ? (at(bc, a + 0.25 * d) - bc.front()) / crd : 0.0;
        lat.control_chord_fraction[id] = crd > 0.0 ? (lat.control[id].x - bc.front()) / crd : 0.0;
      }
    }
    lat.te_left[ii] = {bl.back(), yl[ii], 0.0};
    lat.te_right[ii] = {br.back(), yr[ii], 0.0};
    lat.strip_width[ii] = yr[ii] - yl[ii];
    lat.strip_y[ii] = yc[ii];
    lat.strip_chord[ii] = crd;
  }
  return lat;
}

void deflect_fitted_flaps(Lattice& lat, const PlanformGeometry& g, std::span<const FlapInput> flaps, bool exact,
                          bool dihedral_in_geometry) {
  const double di = g.dihedral_rad;
  const double tdi = dihedral_in_geometry ? std::tan(di) : 0.0;
  if (dihedral_in_geometry) {
    apply_dihedral(lat, g);
    for (auto* v : {&lat.corner_left, &lat.corner_right})
      for (Vec3& p : *v) p.z += std::fabs(p.y) * tdi;
  }
  const std::size_t n = lat.size();
  lat.normal.resize(n);
  for (std::size_t q = 0; q < n; ++q) {
    const double d = std::atan(lat.dzdx[q]);
    lat.normal[q] = {std::cos(di) * std::sin(d), std::sin(di) * std::cos(d), -std::cos(di) * std::cos(d)};
  }
  for (std::size_t f = 0; f < flaps.size(); ++f) {
    const FlapInput& in = flaps[f];
    if (in.deflection_rad == 0.0) continue;
    // The hinge in the reference surface z = y tan(DI) (or z = 0);
    // theta > 0 lowers the points behind it (a trailing-edge flap down),
    // a leading-edge flap down lowers the points in front.
    const Vec3 dir{in.x2 - in.x1, in.y2 - in.y1, (in.y2 - in.y1) * tdi};
    const Vec3 u = (1.0 / std::sqrt(dot(dir, dir))) * dir;
    const double theta = in.edge == FlapEdge::trailing ? in.deflection_rad : -in.deflection_rad;
    const double c = std::cos(theta), sn = std::sin(theta);
    auto rot = [&](Vec3 v) { return c * v + sn * cross(u, v) + ((1.0 - c) * dot(u, v)) * u; };
    // The rotated facet cut by a plane y = const is a line through the
    // hinge point of that plane at the section angle delta_s (tan delta_s
    // = tan delta / cos(hinge sweep) for a flat wing): each streamwise
    // section of the flap turns by delta_s about its hinge point, in its
    // own plane, so the flap lies on the rigid rotated facet while every
    // point keeps its span station (a rotation in 3-D would move the
    // points of a swept flap spanwise by (1 - cos delta) times their
    // distance to the hinge, off the symmetry plane at the root: a gap
    // between the flap and its mirror image).
    const Vec3 nref = rot(Vec3{0.0, tdi, -1.0});  // the reference surface's normal, rotated
    const double tx = -nref.z, tz = nref.x;       // e_y x n, pointing aft
    const double ds = std::atan2(-tz, tx);
    const double cs = std::cos(ds), ss = std::sin(ds);
    auto move = [&](Vec3& p) {
      const Vec3 h{in.x1 + (p.y - in.y1) * (in.x2 - in.x1) / (in.y2 - in.y1), p.y, p.y * tdi};
      const double dx = p.x - h.x, dz = p.z - h.z;
      p = {h.x + dx * cs + dz * ss, p.y, h.z - dx * ss + dz * cs};
    };
    // Sealed side edges (exact): where a strip of the flap borders a strip
    // that is not on it (not at the root, the symmetry plane, nor at the
    // tip), the flap's points on that strip edge stay on the fixed surface
    // and the control point moves by the section rotation's displacement
    // interpolated across the strip: the edge strip is warped over its
    // width, which vanishes under refinement (first order: the warped strip
    // carries about half the flap's effect), and the trailing legs of the
    // two strips stay together. Rotating the edge too opens a gap of the
    // flap's drop between two lines that each carry a whole strip's
    // circulation (two free edges): measured, the increment then fell
    // without limit (rectangle, part-span flap, 8.5 deg: 0.502, 0.447, 0.401
    // on 4 x 8, 10 x 20, 20 x 40); a trailing line kept on the fixed surface
    // with vertical links to the rigid flap's bound vortices converged, but
    // 4 % (2 deg) to 11 % (10 deg) above the linear model, not O(delta^2).
    auto on_flap = [&](int i) {
      for (int k = 0; k < lat.nchord; ++k)
        if (lat.panel_flap[lat.index(k, i)] == static_cast<int>(f)) return true;
      return false;
    };
    for (int i = 0; i < lat.nspan; ++i) {
      if (!on_flap(i)) continue;
      const std::size_t ii = static_cast<std::size_t>(i);
      const bool seal_l = i > 0 && !on_flap(i - 1);
      const bool seal_r = i + 1 < lat.nspan && !on_flap(i + 1);
      const double yl = lat.te_left[ii].y, yr = lat.te_right[ii].y;
      for (int k = 0; k < lat.nchord; ++k) {
        const std::size_t id = lat.index(k, i);
        if (lat.panel_flap[id] != static_cast<int>(f)) continue;
        lat.normal[id] = rot(lat.normal[id]);
        if (!exact) continue;
        if (!seal_l) move(lat.left[id]);
        if (!seal_r) move(lat.right[id]);
        // The knee corners lie on the hinge: they stay.
        if (!lat.knee[id]) {
          if (!seal_l) move(lat.corner_left[id]);
          if (!seal_r) move(lat.corner_right[id]);
        }
        Vec3& cp = lat.control[id];
        Vec3 moved = cp;
        move(moved);
        const double t = yr > yl ? (cp.y - yl) / (yr - yl) : 0.5;
        const double share = (seal_l ? t : 1.0) * (seal_r ? 1.0 - t : 1.0);
        cp = cp + share * (moved - cp);
      }
      const std::size_t last = lat.index(lat.nchord - 1, i);
      if (exact && lat.panel_flap[last] == static_cast<int>(f) && in.edge == FlapEdge::trailing) {
        if (!seal_l) move(lat.te_left[ii]);
        if (!seal_r) move(lat.te_right[ii]);
      }
      if (!exact || !(seal_l || seal_r)) continue;
      // The warped strip's normal is its panels' own, from the diagonals of
      // the four corners (d1 x d2 points down, the listing's orientation).
      for (int k = 0; k < lat.nchord; ++k) {
        const std::size_t id = lat.index(k, i);
        if (lat.panel_flap[id] != static_cast<int>(f)) continue;
        const bool end = k + 1 == lat.nchord;
        const Vec3 nl = end ? lat.te_left[ii] : lat.corner_left[lat.index(k + 1, i)];
        const Vec3 nr = end ? lat.te_right[ii] : lat.corner_right[lat.index(k + 1, i)];
        const Vec3 d = cross(nr - lat.corner_left[id], nl - lat.corner_right[id]);
        lat.normal[id] = (1.0 / std::sqrt(dot(d, d))) * d;
      }
    }
  }
  // |delta| < 90 deg (case validation) keeps n_z < 0.
  for (std::size_t q = 0; q < n; ++q) lat.dzdx[q] = -lat.normal[q].x / lat.normal[q].z;
}

}  // namespace vlmfig
