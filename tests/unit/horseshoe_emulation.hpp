// A small, independent horseshoe-lattice solver for the unit tests
// (avl_emulation_test, dihedral_test): built only from the public kernels
// (kernels.hpp), not from the library's lattice, influence or loads code.
//
// A horseshoe is a polyline of vertices P0..Pm with unit circulation along
// it, closed by a semi-infinite vortex coming from infinity along +din into
// P0 and one leaving Pm to infinity along +dout. Images (symmetry plane,
// ground) are reflections: the reflected polyline in reversed order with
// the same circulation, i.e. minus the reflected polyline in its own order;
// the left half's ground image, reflected twice, has the plus sign.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <utility>
#include <vector>

#include "vlmfig/kernels.hpp"
#include "vlmfig/vec3.hpp"

namespace vlmfig::test {

struct Horseshoe {
  std::vector<Vec3> p;  // vertices; the bound vortex is p[bound] -> p[bound + 1]
  std::size_t bound = 0;
  Vec3 din{1.0, 0.0, 0.0};
  Vec3 dout{1.0, 0.0, 0.0};
};

struct Plane {
  Vec3 point;
  Vec3 normal;  // unit
  Vec3 reflect(Vec3 q) const { return q - (2.0 * dot(normal, q - point)) * normal; }
  Vec3 reflect_dir(Vec3 d) const { return d - (2.0 * dot(normal, d)) * normal; }
};

inline Vec3 polyline_velocity(const Horseshoe& h, Vec3 q, const Plane* refl, KernelCutoffs cut) {
  auto map = [&](Vec3 v) { return refl ? refl->reflect(v) : v; };
  auto mapd = [&](Vec3 v) { return refl ? refl->reflect_dir(v) : v; };
  Vec3 v = -semi_infinite_velocity(map(h.p.front()), mapd(h.din), q, cut);
  for (std::size_t i = 0; i + 1 < h.p.size(); ++i) v += segment_velocity({map(h.p[i]), map(h.p[i + 1])}, q, cut);
  v += semi_infinite_velocity(map(h.p.back()), mapd(h.dout), q, cut);
  return v;
}

// A horseshoe and its images as (polyline in its own order, sign): every
// combination of the reflections in `planes` (0, 1 or 2 planes); each
// reflection reverses the order, i.e. flips the sign.
inline std::vector<std::pair<Horseshoe, double>> with_images(const Horseshoe& h, const std::vector<Plane>& planes) {
  auto reflected = [](const Horseshoe& x, const Plane& pl) {
    Horseshoe r = x;
    for (Vec3& v : r.p) v = pl.reflect(v);
    r.din = pl.reflect_dir(r.din);
    r.dout = pl.reflect_dir(r.dout);
    return r;
  };
  std::vector<std::pair<Horseshoe, double>> out{{h, 1.0}};
  for (const Plane& pl : planes) {
    const std::size_t n = out.size();
    for (std::size_t i = 0; i < n; ++i) out.push_back({reflected(out[i].first, pl), -out[i].second});
  }
  return out;
}

inline Vec3 imaged_velocity(const std::vector<std::pair<Horseshoe, double>>& set, Vec3 q, KernelCutoffs cut) {
  Vec3 v{};
  for (const auto& [h, sign] : set) v += sign * polyline_velocity(h, q, nullptr, cut);
  return v;
}

struct System {
  std::vector<Horseshoe> shoes;
  std::vector<Vec3> control;
  std::vector<Vec3> normal;  // at the control points, unit
  std::vector<Plane> planes;  // symmetry and/or ground
};

// Flow tangency (V + v) . n = 0 at every control point.
inline Eigen::VectorXd solve(const System& s, Vec3 freestream) {
  const Eigen::Index n = static_cast<Eigen::Index>(s.shoes.size());
  Eigen::MatrixXd a(n, n);
  Eigen::VectorXd b(n);
  std::vector<std::vector<std::pair<Horseshoe, double>>> sets;
  for (const Horseshoe& h : s.shoes) sets.push_back(with_images(h, s.planes));
  for (Eigen::Index r = 0; r < n; ++r) {
    const std::size_t rr = static_cast<std::size_t>(r);
    b(r) = -dot(s.normal[rr], freestream);
    for (Eigen::Index c = 0; c < n; ++c)
      a(r, c) = dot(s.normal[rr], imaged_velocity(sets[static_cast<std::size_t>(c)], s.control[rr], kInfluenceCutoffs));
  }
  return a.partialPivLu().solve(b);
}

// Near-field Kutta-Joukowski force (per unit density) on the bound vortices
// of the real horseshoes: Gamma (V + v(midpoint)) x l, v from every
// horseshoe and image (a segment induces nothing on its own line).
inline Vec3 bound_force(const System& s, const Eigen::VectorXd& g, Vec3 freestream) {
  std::vector<std::vector<std::pair<Horseshoe, double>>> sets;
  for (const Horseshoe& h : s.shoes) sets.push_back(with_images(h, s.planes));
  Vec3 f{};
  for (std::size_t k = 0; k < s.shoes.size(); ++k) {
    const Horseshoe& h = s.shoes[k];
    const Vec3 a = h.p[h.bound], b = h.p[h.bound + 1];
    const Vec3 mid = 0.5 * (a + b);
    Vec3 v = freestream;
    for (std::size_t c = 0; c < s.shoes.size(); ++c)
      v += g(static_cast<Eigen::Index>(c)) * imaged_velocity(sets[c], mid, kInfluenceCutoffs);
    f += g(static_cast<Eigen::Index>(k)) * cross(v, b - a);
  }
  return f;
}

}  // namespace vlmfig::test
