// loads.cpp - see loads.hpp.
#include "vlmfig/loads.hpp"

#include <cmath>

namespace vlmfig {

Loads compute_loads(const Lattice& lat, const PlanformGeometry& g, const Eigen::VectorXd& gamma,
                    std::span<const double> wi, double alpha_rad, const MomentReference& ref,
                    const Model& m, const UnitSolution* unit, std::span<const Vec3> bound_velocity) {
  Loads out;
  const double ca = std::cos(alpha_rad);
  const double sa = std::sin(alpha_rad);
  double clift = 0.0, totkp = 0.0, csuck = 0.0, ppit = 0.0, vpit = 0.0, kv_limit = 0.0;
  const bool near_field = m.potential_force_near_field && bound_velocity.size() == lat.size();
  for (int j = 0; j < lat.nspan; ++j) {
    const std::size_t jj = static_cast<std::size_t>(j);
    const double weight = 4.0 * lat.strip_width[jj] / g.area;  // WEIGHT = 4.0*DELY/AIREA
    double clispn = 0.0, cl_strip = 0.0, pp_strip = 0.0, normal_strip = 0.0;
    for (int l = 0; l < lat.nchord; ++l) {
      const std::size_t id = lat.index(l, j);
      const double gam = gamma(static_cast<Eigen::Index>(id));
      clispn = gam + clispn;
      const double xarm = m.moment_arm_at_bound_vortex ? 0.5 * (lat.left[id].x + lat.right[id].x)
                                                       : lat.control[id].x;
      if (near_field) {
        const Vec3 seg = lat.right[id] - lat.left[id];
        const Vec3 v = bound_velocity[id];
        const double normal = gam * ((ca + v.x) * seg.y - v.y * seg.x) / seg.y;  // (V x l)_z / l_y
        normal_strip += normal;
        cl_strip += normal * ca;
        pp_strip += normal * (ref.moment_x - xarm);
      } else {
        cl_strip = gam * ca * ca + cl_strip;
        pp_strip = gam * ca * (ref.moment_x - xarm) + pp_strip;
      }
    }
    const double y = lat.strip_y[jj];  // CORE = YCP(1,J)
    const double xwee = g.leading_edge_angle(y);
    const double aloss = g.x_leading_edge(y);
    const double convrt = ca / std::sin(xwee);
    const double temvit = clispn * convrt * (sa - wi[jj]);
    StripLoad s;
    s.y = y;
    s.width = lat.strip_width[jj];
    s.circulation = clispn;
    s.downwash = wi[jj];
    const bool limit = unit && m.zero_alpha_limits && sa == 0.0;
    double g1 = 0.0;
    if (limit)
      for (int l = 0; l < lat.nchord; ++l) g1 += unit->gamma(static_cast<Eigen::Index>(lat.index(l, j)));
    s.kp = limit ? g1 * weight : near_field ? normal_strip * weight / (sa * ca) : clispn * weight / sa;
    s.cl_vortex = temvit * weight;
    out.strips.push_back(s);
    clift += cl_strip * weight;
    totkp = s.kp + totkp;
    csuck += temvit * weight;
    ppit += pp_strip * weight;
    // Vortex normal force Cs of the strip acts at the leading edge (p. 31).
    const double vforce = m.vortex_moment_from_normal_force ? clispn / std::sin(xwee) * (sa - wi[jj]) : temvit;
    vpit += vforce * (ref.moment_x - aloss) / ref.chord * weight;
    if (limit) kv_limit += g1 * (1.0 - unit->wi[jj]) / std::sin(xwee) * weight;
  }
  if (m.potential_moment_divided_by_chord) ppit /= ref.chord;
  out.CL_potential = clift;
  out.CL_vortex = csuck;
  out.CL = out.CL_vortex + out.CL_potential;
  out.Kp = totkp;
  out.Kv = (unit && m.zero_alpha_limits && sa == 0.0) ? kv_limit : out.CL_vortex / (sa * sa * ca);
  out.CM_potential = ppit;
  out.CM_vortex = vpit;
  out.CM = vpit + ppit;
  return out;
}

}  // namespace vlmfig
