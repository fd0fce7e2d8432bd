// suction.cpp - see suction.hpp.
#include "vlmfig/suction.hpp"

#include <cmath>
#include <numbers>

namespace vlmfig {

namespace {
constexpr double kPi = std::numbers::pi;
// Tip chords below this (root chords) are a pointed tip: round-off of the
// planform's closing point.
constexpr double kPointedTip = 1e-9;

// Tip strip's outboard line on the wing: the right ends of its bound
// vortices, bending through the panel corners at a hinge (Lattice::knee,
// as the trailing legs do: influence.hpp), then its trailing-edge point;
// carry[m] is the last chordwise panel whose circulation segment m carries.
struct EdgeLine {
  std::vector<Vec3> nodes;
  std::vector<int> carry;
};
EdgeLine side_edge_line(const Lattice& lat) {
  EdgeLine e;
  if (lat.nspan == 0) return e;
  const int tip = lat.nspan - 1;
  for (int k = 0; k < lat.nchord; ++k) {
    const std::size_t id = lat.index(k, tip);
    if (k > 0 && !lat.knee.empty() && lat.knee[id]) {
      e.nodes.push_back(lat.corner_right[id]);
      e.carry.push_back(k - 1);
    }
    e.nodes.push_back(lat.right[id]);
    e.carry.push_back(k);
  }
  e.nodes.push_back(lat.te_right[static_cast<std::size_t>(tip)]);
  return e;
}
std::vector<Vec3> side_edge_nodes(const Lattice& lat) { return side_edge_line(lat).nodes; }

struct SideEdgeForce {
  double cn = 0.0;  // normal-force coefficient of the side-edge vortex (both halves)
  double cm = 0.0;  // its moment, sum 4 F (CMOM - x) / S (not yet divided by CBAR)
};

// Lamar's side-edge suction (suction.hpp) with free stream `vinf` and
// induced velocity `vel` at the leg midpoints.
SideEdgeForce side_edge_force(const Lattice& lat, const PlanformGeometry& g, const Eigen::VectorXd& gamma,
                              Vec3 vinf, std::span<const Vec3> vel, double moment_x, bool sign_follows_loading) {
  SideEdgeForce out;
  // A pointed tip has no side edge (its legs meet in one point, where the
  // induced velocity is singular).
  if (!(g.chord(g.semi_span) > kPointedTip)) return out;
  const EdgeLine line = side_edge_line(lat);
  const std::vector<Vec3>& nodes = line.nodes;
  if (nodes.size() < 2 || vel.size() + 1 != nodes.size()) return out;
  const int tip = lat.nspan - 1;
  // Outward in the wing's surface: along the tip strip's first bound vortex.
  const Vec3 span_dir = lat.right[lat.index(0, tip)] - lat.left[lat.index(0, tip)];
  const double span_len = std::sqrt(dot(span_dir, span_dir));
  if (!(span_len > 0.0)) return out;
  const Vec3 outward = (1.0 / span_len) * span_dir;
  double g_net = 0.0;
  int done = -1;  // g_net holds the panels up to `done`
  for (std::size_t m = 0; m + 1 < nodes.size(); ++m) {
    for (; done < line.carry[m]; ++done) g_net += gamma(static_cast<Eigen::Index>(lat.index(done + 1, tip)));
    const Vec3 l = nodes[m + 1] - nodes[m];
    const Vec3 f = g_net * cross(vinf + vel[m], l);
    const double side = dot(f, outward);
    const double sign = sign_follows_loading && g_net < 0.0 ? -1.0 : 1.0;
    const double cn = sign * std::fabs(side) * 4.0 / g.area;
    const double xm = 0.5 * (nodes[m].x + nodes[m + 1].x);
    out.cn += cn;
    out.cm += cn * (moment_x - xm);
  }
  return out;
}
}  // namespace

TrefftzPlane trefftz_plane(const Lattice& lat, const PlanformGeometry& g, const Eigen::VectorXd& gamma,
                           double alpha_rad, const std::optional<GroundPlane>& ground) {
  TrefftzPlane out;
  const Vec3 u{std::cos(alpha_rad), 0.0, std::sin(alpha_rad)};
  auto project = [&](Vec3 p) { return p - dot(p, u) * u; };
  // Nodes from the port tip to the starboard tip: the strips' trailing-edge
  // midpoints with their G_j, the tips with 0.
  std::vector<Vec3> node;
  std::vector<double> circ;
  std::vector<double> g_strip(static_cast<std::size_t>(lat.nspan), 0.0);
  for (int j = 0; j < lat.nspan; ++j)
    for (int k = 0; k < lat.nchord; ++k) g_strip[static_cast<std::size_t>(j)] += gamma(static_cast<Eigen::Index>(lat.index(k, j)));
  if (lat.nspan == 0) return out;
  const std::size_t ns = static_cast<std::size_t>(lat.nspan);
  auto mirror = [](Vec3 p) { return Vec3{p.x, -p.y, p.z}; };
  const Vec3 tip = lat.te_right[ns - 1];
  node.push_back(project(mirror(tip)));
  circ.push_back(0.0);
  for (std::size_t j = ns; j-- > 0;) {
    node.push_back(project(mirror(0.5 * (lat.te_left[j] + lat.te_right[j]))));
    circ.push_back(g_strip[j]);
  }
  for (std::size_t j = 0; j < ns; ++j) {
    node.push_back(project(0.5 * (lat.te_left[j] + lat.te_right[j])));
    circ.push_back(g_strip[j]);
  }
  node.push_back(project(tip));
  circ.push_back(0.0);
  // Panels of constant vorticity gamma = -dG/ds between the nodes (the
  // piecewise-linear G(s) of the trailing sheet), ground images opposite.
  struct Panel {
    Vec3 a, t;
    double len, strength;
  };
  std::vector<Panel> panels;
  auto add_panel = [&](Vec3 a, Vec3 b, double strength) {
    const Vec3 d = b - a;
    const double len = std::sqrt(dot(d, d));
    if (!(len > 0.0) || strength == 0.0) return;
    panels.push_back({a, (1.0 / len) * d, len, strength});
  };
  for (std::size_t k = 0; k + 1 < node.size(); ++k) {
    const Vec3 d = node[k + 1] - node[k];
    const double len = std::sqrt(dot(d, d));
    if (!(len > 0.0)) continue;
    const double strength = -(circ[k + 1] - circ[k]) / len;
    add_panel(node[k], node[k + 1], strength);
    if (ground) add_panel(project(ground_map(node[k], *ground)), project(ground_map(node[k + 1], *ground)), -strength);
  }
  // Velocity of a constant-vorticity 2-D panel (about u) at p:
  //   v = gamma / (2 pi) [ -dtheta t + ln(r_a / r_b) n ],  n = u x t.
  auto panel_velocity = [&](const Panel& q, Vec3 p) {
    const Vec3 n = cross(u, q.t);
    const Vec3 r = p - q.a;
    const double xi = dot(r, q.t), eta = dot(r, n);
    const double s2 = xi, s1 = xi - q.len;
    const double ra2 = s2 * s2 + eta * eta, rb2 = s1 * s1 + eta * eta;
    const double dtheta = std::fabs(eta) > 1e-14 * q.len ? std::atan2(eta * (s2 - s1), eta * eta + s1 * s2) : 0.0;
    return (q.strength / (2.0 * kPi)) * ((-dtheta) * q.t + (0.5 * std::log(ra2 / rb2)) * n);
  };
  // D = (rho / 2) int G (-v . n) ds over the sheet, Gauss-Legendre per panel
  // (the log singularities at the nodes are integrable).
  static constexpr double kX[] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                                  0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
  static constexpr double kW[] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                                  0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  double drag = 0.0;
  for (std::size_t k = 0; k + 1 < node.size(); ++k) {
    const Vec3 d = node[k + 1] - node[k];
    const double len = std::sqrt(dot(d, d));
    if (!(len > 0.0)) continue;
    const Vec3 t = (1.0 / len) * d;
    const Vec3 n = cross(u, t);
    for (int q = 0; q < 8; ++q) {
      const double f = 0.5 * (kX[q] + 1.0);
      const Vec3 p = node[k] + (f * len) * t;
      const double gp = circ[k] + f * (circ[k + 1] - circ[k]);
      Vec3 v{};
      for (const Panel& pn : panels) v += panel_velocity(pn, p);
      drag += 0.5 * kW[q] * len * gp * (-dot(v, n));
    }
  }
  out.CDi = drag / g.area;
  for (std::size_t j = 0; j < ns; ++j) {
    const Vec3 ds = project(lat.te_right[j]) - project(lat.te_left[j]);
    out.CL += 4.0 * g_strip[j] * std::sqrt(dot(ds, ds)) / g.area;
  }
  return out;
}

std::vector<Vec3> side_edge_points(const Lattice& lat) {
  const std::vector<Vec3> n = side_edge_nodes(lat);
  std::vector<Vec3> p;
  for (std::size_t m = 0; m + 1 < n.size(); ++m) p.push_back(0.5 * (n[m] + n[m + 1]));
  return p;
}

void apply_edge_forces(Loads& L, const Lattice& lat, const PlanformGeometry& g, const Eigen::VectorXd& gamma,
                       double alpha_rad, const MomentReference& ref, const Model& m, const EdgeForceInput& in) {
  const double ca = std::cos(alpha_rad);
  const double sa = std::sin(alpha_rad);
  const bool far = m.suction_total_from_far_field;
  const bool keep_chordwise = m.chordwise_force_in_lift_and_moment;
  const bool sharp = m.leading_edge == LeadingEdge::sharp;
  const bool side = sharp && m.side_edge_vortex_lift && !in.side_edge_velocity.empty();
  const bool limit = far && in.unit_gamma && m.zero_alpha_limits && sa == 0.0;
  const bool rewrite = far || keep_chordwise || !sharp || side;
  L.CDi = L.CN_potential * sa - L.CT_potential * ca;
  L.CDi_trefftz = in.trefftz.CDi;

  // The tilted panels' chordwise pressure force T_k = N_k dz/dx_k and its
  // moment about the reference height.
  double ct_tilt = 0.0, cm_tilt = 0.0;
  for (int j = 0; j < lat.nspan; ++j) {
    const std::size_t jj = static_cast<std::size_t>(j);
    const double weight = 4.0 * lat.strip_width[jj] / g.area;
    double t_strip = 0.0;
    for (int k = 0; k < lat.nchord; ++k) {
      const std::size_t id = lat.index(k, j);
      const double t = L.panel_normal_force.empty() ? 0.0 : L.panel_normal_force[id] * lat.dzdx[id];
      const double z = 0.5 * (lat.left[id].z + lat.right[id].z);
      t_strip += t;
      cm_tilt += -t * z * weight;
    }
    if (keep_chordwise && jj < L.strips.size()) L.strips[jj].chordwise_force = t_strip;
    ct_tilt += t_strip * weight;
  }

  // The leading-edge suction: its chordwise (thrust) part per strip is
  // Cs cos(Lambda) = Cs sin(XWEE).
  double thrust_of_distribution = 0.0, thrust_of_unit = 0.0, unit_sum = 0.0;
  for (const StripLoad& s : L.strips) {
    const double weight = 4.0 * s.width / g.area;
    const double sx = std::sin(g.leading_edge_angle(s.y));
    thrust_of_distribution += s.suction * sx * weight;
    thrust_of_unit += s.suction_unit * sx * weight;
    unit_sum += s.suction_unit * weight;
  }
  double ct_suction = thrust_of_distribution;
  if (far) {
    ct_suction = (L.CN_potential * sa - in.trefftz.CDi) / ca - ct_tilt;
    const double scale = thrust_of_distribution != 0.0 ? ct_suction / thrust_of_distribution : 0.0;
    for (StripLoad& s : L.strips) s.suction *= scale;
  }
  L.CT_suction = ct_suction;
  if (!rewrite) {
    // Legacy bookkeeping: the vortex normal force is Cs, the chordwise force
    // none (CL_p = C_N cos a).
    double cn_vortex = 0.0;
    for (const StripLoad& s : L.strips) cn_vortex += s.suction_sign * s.suction * 4.0 * s.width / g.area;
    L.CD = (L.CN_potential + cn_vortex) * sa;
  } else {
    // Vortex force of the leading edge (sharp) or suction thrust (round).
    double cn_vortex = 0.0, cm_vortex = 0.0, cm_thrust = 0.0;
    for (std::size_t jj = 0; jj < L.strips.size(); ++jj) {
      StripLoad& s = L.strips[jj];
      const double weight = 4.0 * s.width / g.area;
      const double cs = sharp ? s.suction_sign * s.suction : 0.0;
      s.cl_vortex = cs * ca * weight;
      cn_vortex += cs * weight;
      const double vforce = m.vortex_moment_from_normal_force ? cs : cs * ca;
      cm_vortex += vforce * (ref.moment_x - g.x_leading_edge(s.y)) * weight;
      if (!sharp) {
        const std::size_t le = lat.index(0, static_cast<int>(jj));
        const double z_le = 0.5 * (lat.left[le].z + lat.right[le].z);
        const double thrust = s.suction * std::sin(g.leading_edge_angle(s.y));
        s.chordwise_force += thrust;
        cm_thrust += -thrust * z_le * weight;
      }
    }
    const double kv_den = m.vortex_lift_sign_follows_loading ? sa * std::fabs(sa) * ca : sa * sa * ca;
    const double cl_vortex_le = cn_vortex * ca;
    if (!sharp) L.Kv = 0.0;
    else if (limit) L.Kv = thrust_of_unit != 0.0 ? (L.Kp - in.unit_cdi_trefftz) * unit_sum / thrust_of_unit : 0.0;
    else if (far) L.Kv = cl_vortex_le / kv_den;  // otherwise compute_loads's (the same sum, or its limit)
    // The side edge.
    const Vec3 vinf{ca, 0.0, sa};
    SideEdgeForce se;
    if (side)
      se = side_edge_force(lat, g, gamma, vinf, in.side_edge_velocity, ref.moment_x,
                           m.vortex_lift_sign_follows_loading);
    L.CL_vortex_side = se.cn * ca;
    L.CM_vortex_side = (m.vortex_moment_from_normal_force ? se.cm : se.cm * ca) / ref.chord;
    if (side && sa == 0.0 && in.unit_gamma && m.zero_alpha_limits &&
        in.unit_side_edge_velocity.size() == in.side_edge_velocity.size()) {
      // d^2/da^2 / 2 of the side force at a = 0: the unit solution's legs in
      // the unit upwash (streamwise legs: the cos a part of V gives no
      // spanwise force).
      L.Kv_se = side_edge_force(lat, g, *in.unit_gamma, Vec3{0.0, 0.0, 1.0}, in.unit_side_edge_velocity,
                                ref.moment_x, m.vortex_lift_sign_follows_loading)
                    .cn;
    } else {
      L.Kv_se = side && kv_den != 0.0 ? L.CL_vortex_side / kv_den : 0.0;
    }
    // The chordwise force kept, and every part in CL, CD and CM.
    const double ct = (keep_chordwise ? ct_tilt : 0.0) + (sharp ? 0.0 : ct_suction);
    L.CT_chordwise = ct;
    const double cn_total = L.CN_potential + cn_vortex + se.cn;
    L.CL_potential = L.CN_potential * ca + ct * sa;
    L.CL_vortex = cl_vortex_le + L.CL_vortex_side;
    L.CL = L.CL_potential + L.CL_vortex;
    if (keep_chordwise) L.CM_potential += cm_tilt / ref.chord;
    L.CM_potential += cm_thrust / ref.chord;
    L.CM_vortex = cm_vortex / ref.chord + L.CM_vortex_side;
    L.CM = L.CM_potential + L.CM_vortex;
    L.CD = cn_total * sa - ct * ca;
  }
  L.L_over_D = L.CD != 0.0 ? std::optional<double>(L.CL / L.CD) : std::nullopt;
  L.e = in.trefftz.CDi > 0.0 ? std::optional<double>(in.trefftz.CL * in.trefftz.CL /
                                                     (kPi * g.aspect_ratio * in.trefftz.CDi))
                             : std::nullopt;
}

}  // namespace vlmfig
