// loads.cpp - see loads.hpp.
#include "vlmfig/loads.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vlmfig {

double flat_plate_first_vortex(std::span<const double> vortex_fraction, std::span<const double> control_fraction) {
  const Eigen::Index n = static_cast<Eigen::Index>(vortex_fraction.size());
  if (n == 0 || control_fraction.size() != vortex_fraction.size())
    throw std::invalid_argument("flat_plate_first_vortex: one control point per vortex needed");
  // 2-D point vortices Gamma_k at x_k, normal velocity at the control
  // points Gamma_k / (2 pi (xc_l - x_k)) = alpha (= 1).
  Eigen::MatrixXd a(n, n);
  for (Eigen::Index l = 0; l < n; ++l)
    for (Eigen::Index k = 0; k < n; ++k)
      a(l, k) = 1.0 / (2.0 * std::numbers::pi *
                       (control_fraction[static_cast<std::size_t>(l)] - vortex_fraction[static_cast<std::size_t>(k)]));
  const Eigen::VectorXd g = a.partialPivLu().solve(Eigen::VectorXd::Ones(n));
  return g(0);
}

LeadingEdgeSingularity leading_edge_singularity(double gamma_first, double chord, double flat_plate_gamma_first) {
  LeadingEdgeSingularity s;
  // The flat plate at unit alpha has C = 4 (dCp = 4 alpha sqrt((c-x)/x)).
  s.C = chord > 0.0 && flat_plate_gamma_first != 0.0 ? 4.0 * gamma_first / (chord * flat_plate_gamma_first) : 0.0;
  return s;
}

Loads compute_loads(const Lattice& lat, const PlanformGeometry& g, const Eigen::VectorXd& gamma,
                    std::span<const double> wi, double alpha_rad, const MomentReference& ref,
                    const Model& m, const UnitSolution* unit, std::span<const Vec3> bound_velocity) {
  Loads out;
  const double ca = std::cos(alpha_rad);
  const double sa = std::sin(alpha_rad);
  constexpr double kPi = std::numbers::pi;
  double clift = 0.0, totkp = 0.0, csuck = 0.0, ppit = 0.0, vpit = 0.0, kv_limit = 0.0;
  double cn_total = 0.0, ct_total = 0.0;
  const bool near_field = m.potential_force_near_field && bound_velocity.size() == lat.size();
  const bool singularity = m.suction_from_leading_edge_singularity;
  if (singularity && (lat.strip_chord.size() != static_cast<std::size_t>(lat.nspan) ||
                      lat.vortex_chord_fraction.size() != lat.size() ||
                      lat.control_chord_fraction.size() != lat.size()))
    throw std::invalid_argument("compute_loads: the lattice has no strip chords for the leading-edge singularity");
  // Free stream in body axes (x aft, z up), unit speed.
  const Vec3 vinf{ca, 0.0, sa};
  out.panel_normal_force.assign(lat.size(), 0.0);
  for (int j = 0; j < lat.nspan; ++j) {
    const std::size_t jj = static_cast<std::size_t>(j);
    const double weight = 4.0 * lat.strip_width[jj] / g.area;  // WEIGHT = 4.0*DELY/AIREA
    double clispn = 0.0, cl_strip = 0.0, pp_strip = 0.0, normal_strip = 0.0, thrust_strip = 0.0;
    for (int l = 0; l < lat.nchord; ++l) {
      const std::size_t id = lat.index(l, j);
      const double gam = gamma(static_cast<Eigen::Index>(id));
      clispn = gam + clispn;
      const double xarm = m.moment_arm_at_bound_vortex ? 0.5 * (lat.left[id].x + lat.right[id].x)
                                                       : lat.control[id].x;
      if (near_field) {
        // One Kutta-Joukowski force per bound vortex, F = Gamma (V + v) x l,
        // per unit span l_y: its body-z part is the normal force, minus its
        // body-x part the chordwise (forward) force.
        const Vec3 seg = lat.right[id] - lat.left[id];
        const Vec3 f = gam * cross(vinf + bound_velocity[id], seg);
        const double normal = f.z / seg.y;
        out.panel_normal_force[id] = normal;
        normal_strip += normal;
        thrust_strip += -f.x / seg.y;
        cl_strip += normal * ca;
        pp_strip += normal * (ref.moment_x - xarm);
      } else {
        cl_strip = gam * ca * ca + cl_strip;
        pp_strip = gam * ca * (ref.moment_x - xarm) + pp_strip;
        normal_strip += gam * ca;
        out.panel_normal_force[id] = gam * ca;
        thrust_strip += gam * sa;
      }
    }
    const double y = lat.strip_y[jj];  // CORE = YCP(1,J)
    const double xwee = g.leading_edge_angle(y);
    const double aloss = g.x_leading_edge(y);
    // Vortex normal force per unit span, Cs (Polhamus: the leading-edge
    // suction turned normal to the surface), before its sign.
    double cs = 0.0;
    double sign = 1.0;
    double plate_g1 = 0.0;
    LeadingEdgeSingularity les;
    if (singularity) {
      // Streamwise strip, LE swept by (90 deg - XWEE): suction per unit span
      // normal to the LE s = c (pi/16) C^2 / cos^2(Lambda) in units of
      // rho V^2 (thin-aerofoil suction c_t = 2 pi A0^2 with the normal-plane
      // independence principle; loads.hpp).
      plate_g1 = flat_plate_first_vortex(lat.vortex_fractions(j), lat.control_fractions(j));
      les = leading_edge_singularity(gamma(static_cast<Eigen::Index>(lat.index(0, j))), lat.strip_chord[jj], plate_g1);
      cs = kPi * lat.strip_chord[jj] / 16.0 * les.C * les.C / (std::sin(xwee) * std::sin(xwee));
      sign = les.C < 0.0 ? -1.0 : 1.0;
    } else {
      cs = clispn / std::sin(xwee) * (sa - wi[jj]);
      sign = clispn < 0.0 ? -1.0 : 1.0;
    }
    if (!m.vortex_lift_sign_follows_loading) sign = 1.0;
    const double temvit = sign * cs * ca;
    StripLoad s;
    s.y = y;
    s.width = lat.strip_width[jj];
    s.circulation = clispn;
    s.downwash = wi[jj];
    s.normal_force = normal_strip;
    s.thrust = thrust_strip;
    s.le_singularity = les.C;
    s.suction = cs;
    s.suction_sign = sign;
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
    cn_total += normal_strip * weight;
    ct_total += thrust_strip * weight;
    // Vortex normal force Cs of the strip acts at the leading edge (p. 31).
    const double vforce = m.vortex_moment_from_normal_force ? sign * cs : temvit;
    vpit += vforce * (ref.moment_x - aloss) / ref.chord * weight;
    if (limit) {
      if (singularity) {
        const LeadingEdgeSingularity u = leading_edge_singularity(
            unit->gamma(static_cast<Eigen::Index>(lat.index(0, j))), lat.strip_chord[jj], plate_g1);
        out.strips.back().suction_unit = kPi * lat.strip_chord[jj] / 16.0 * u.C * u.C / (std::sin(xwee) * std::sin(xwee));
      } else {
        out.strips.back().suction_unit = g1 * (1.0 - unit->wi[jj]) / std::sin(xwee);
      }
      kv_limit += out.strips.back().suction_unit * weight;
    }
  }
  if (m.potential_moment_divided_by_chord) ppit /= ref.chord;
  out.CL_potential = clift;
  out.CL_vortex = csuck;
  out.CL = out.CL_vortex + out.CL_potential;
  out.Kp = totkp;
  const double kv_den = m.vortex_lift_sign_follows_loading ? sa * std::fabs(sa) * ca : sa * sa * ca;
  out.Kv = (unit && m.zero_alpha_limits && sa == 0.0) ? kv_limit : out.CL_vortex / kv_den;
  out.CM_potential = ppit;
  out.CM_vortex = vpit;
  out.CM = vpit + ppit;
  out.CN_potential = cn_total;
  out.CT_potential = ct_total;
  return out;
}

}  // namespace vlmfig
