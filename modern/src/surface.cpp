// surface.cpp - camber and twist of the mean surface (see surface.hpp).
#include "vlmfig/surface.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vlmfig {

namespace {
// Index of the table interval holding v (clamped), and the fraction in it.
std::pair<std::size_t, double> locate(const std::vector<double>& nodes, double v) noexcept {
  if (v <= nodes.front()) return {0, 0.0};
  if (v >= nodes.back()) return {nodes.size() - 2, 1.0};
  const auto it = std::upper_bound(nodes.begin(), nodes.end(), v);
  const std::size_t i = static_cast<std::size_t>(it - nodes.begin()) - 1;
  return {i, (v - nodes[i]) / (nodes[i + 1] - nodes[i])};
}
}  // namespace

SurfacePoint surface_at(const SurfaceShape& s, double xi, double eta, double chord) noexcept {
  SurfacePoint p;
  if (s.camber_ratio != 0.0) {
    p.z += 4.0 * s.camber_ratio * chord * xi * (1.0 - xi);
    p.dzdx += 4.0 * s.camber_ratio * (1.0 - 2.0 * xi);  // d/dx = (1/c) d/dxi
  }
  if (s.twist_tip_deg != 0.0) {
    const double t = std::tan(s.twist_tip_deg * eta * std::numbers::pi / 180.0);
    p.z -= xi * chord * t;
    p.dzdx -= t;
  }
  if (!s.table_z.empty() && chord > 0.0) {
    const auto [i, fx] = locate(s.table_xi, xi);
    const auto [j, fy] = locate(s.table_eta, eta);
    const auto& z0 = s.table_z[j];
    const auto& z1 = s.table_z[j + 1];
    const double a = z0[i] + fx * (z0[i + 1] - z0[i]);
    const double b = z1[i] + fx * (z1[i + 1] - z1[i]);
    p.z += a + fy * (b - a);
    const bool inside = xi > s.table_xi.front() && xi < s.table_xi.back();
    if (inside) {
      const double dxi = s.table_xi[i + 1] - s.table_xi[i];
      const double da = (z0[i + 1] - z0[i]) / dxi, db = (z1[i + 1] - z1[i]) / dxi;
      p.dzdx += (da + fy * (db - da)) / chord;
    }
  }
  return p;
}

void apply_surface(Lattice& lat, const PlanformGeometry& g, const SurfaceShape& s) {
  if (s.empty()) return;
  auto shift = [&](Vec3& p, double* slope) {
    const double xle = g.x_leading_edge(p.y);
    const double chord = 1.0 + g.trailing_edge_extra(p.y) - xle;
    const double xi = chord > 0.0 ? (p.x - xle) / chord : 0.0;
    const SurfacePoint sp = surface_at(s, xi, p.y / g.semi_span, chord);
    p.z += sp.z;
    if (slope) *slope += sp.dzdx;
  };
  for (std::size_t n = 0; n < lat.size(); ++n) {
    shift(lat.control[n], &lat.dzdx[n]);
    shift(lat.left[n], nullptr);
    shift(lat.right[n], nullptr);
  }
  for (auto& p : lat.te_left) shift(p, nullptr);
  for (auto& p : lat.te_right) shift(p, nullptr);
  for (auto& p : lat.corner_left) shift(p, nullptr);
  for (auto& p : lat.corner_right) shift(p, nullptr);
}

std::vector<std::pair<std::string, std::string>> surface_issues(const SurfaceShape& s) {
  std::vector<std::pair<std::string, std::string>> out;
  if (!std::isfinite(s.camber_ratio) || std::fabs(s.camber_ratio) > 0.2)
    out.push_back({"surface.camber_ratio", "must be finite with |m| <= 0.2 (thin-surface model)"});
  if (!std::isfinite(s.twist_tip_deg) || std::fabs(s.twist_tip_deg) >= 30.0)
    out.push_back({"surface.twist_tip_deg", "must be finite with |twist| < 30 deg"});
  const bool any = !s.table_xi.empty() || !s.table_eta.empty() || !s.table_z.empty();
  if (!any) return out;
  auto increasing_unit = [](const std::vector<double>& v) {
    if (v.size() < 2) return false;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!std::isfinite(v[i]) || v[i] < 0.0 || v[i] > 1.0) return false;
      if (i > 0 && !(v[i] > v[i - 1])) return false;
    }
    return true;
  };
  if (!increasing_unit(s.table_xi))
    out.push_back({"surface.table_xi", "needs at least 2 strictly increasing values in [0, 1]"});
  if (!increasing_unit(s.table_eta))
    out.push_back({"surface.table_eta", "needs at least 2 strictly increasing values in [0, 1]"});
  if (s.table_z.size() != s.table_eta.size()) {
    out.push_back({"surface.table_z", "needs one row per table_eta value (" + std::to_string(s.table_eta.size()) +
                                          "), has " + std::to_string(s.table_z.size())});
  } else {
    for (std::size_t j = 0; j < s.table_z.size(); ++j) {
      if (s.table_z[j].size() != s.table_xi.size()) {
        out.push_back({"surface.table_z[" + std::to_string(j) + "]",
                       "needs one value per table_xi value (" + std::to_string(s.table_xi.size()) + ")"});
        break;
      }
      for (double z : s.table_z[j])
        if (!std::isfinite(z) || std::fabs(z) > 0.5) {
          out.push_back({"surface.table_z[" + std::to_string(j) + "]", "values must be finite with |z| <= 0.5 root chords"});
          break;
        }
    }
  }
  return out;
}

}  // namespace vlmfig
