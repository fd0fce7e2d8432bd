// lifting_line.cpp - numerical lifting line (Phillips & Snyder 2000) with
// jointed horseshoes, Reid & Hunsaker's blended lifting line and Goates &
// Hunsaker's swept sections (the default formulation), Newton solve, ground
// images (Phillips & Hunsaker 2013).
#include "vlmfig/lifting_line.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "vlmfig/images.hpp"

namespace vlmfig {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kFourPi = 4.0 * kPi;

double norm(Vec3 a) { return std::sqrt(dot(a, a)); }

// Unit-strength straight segment a -> b at p (Biot-Savart, closed form).
// Zero on the segment's line (the self-induced bound segment is skipped by
// the caller; other points on the line get no velocity from it).
Vec3 segment_velocity(Vec3 p, Vec3 a, Vec3 b) {
  const Vec3 r1 = p - a, r2 = p - b;
  const double n1 = norm(r1), n2 = norm(r2);
  const double den = n1 * n2 * (n1 * n2 + dot(r1, r2));
  const Vec3 c = cross(r1, r2);
  // |r1 x r2| below 1e-12 of |r1||r2|: on the line (or at an end point).
  if (!(den > 0.0) || dot(c, c) <= 1e-24 * n1 * n1 * n2 * n2) return {};
  return ((n1 + n2) / (kFourPi * den)) * c;
}

// Unit-strength semi-infinite line from a to infinity along unit u.
Vec3 semi_infinite_velocity(Vec3 p, Vec3 a, Vec3 u) {
  const Vec3 r = p - a;
  const double n = norm(r);
  const double den = n * (n - dot(u, r));
  const Vec3 c = cross(u, r);
  if (!(den > 0.0) || dot(c, c) <= 1e-24 * n * n) return {};
  return (1.0 / (kFourPi * den)) * c;
}

// One horseshoe: infinity -> ja -> a -> b -> jb -> infinity (legs along u).
struct Horseshoe {
  Vec3 ja, a, b, jb;
};

Vec3 horseshoe_velocity(Vec3 p, const Horseshoe& h, Vec3 u, bool with_bound) {
  Vec3 v = semi_infinite_velocity(p, h.jb, u) - semi_infinite_velocity(p, h.ja, u);
  v += segment_velocity(p, h.ja, h.a);
  if (with_bound) v += segment_velocity(p, h.a, h.b);
  v += segment_velocity(p, h.b, h.jb);
  return v;
}

// Thin-airfoil flap of chord fraction cf/c: ideal effectiveness
// 1 - (theta_f - sin theta_f)/pi and the quarter-chord moment change per
// radian -sin(theta_f)(1 - cos(theta_f))/2, theta_f = acos(2 cf/c - 1)
// (Phillips, Mechanics of Flight, 2nd ed., Wiley 2010, sec. 1.7).
struct FlapEffect {
  double alpha = 0.0;  // d(alpha_effective)/d(delta)
  double cm = 0.0;     // d(cm_c/4)/d(delta)
};
FlapEffect flap_effect(double cf_over_c) {
  const double r = std::clamp(cf_over_c, 0.0, 1.0);
  const double th = std::acos(2.0 * r - 1.0);
  return {1.0 - (th - std::sin(th)) / kPi, -0.5 * std::sin(th) * (1.0 - std::cos(th))};
}

// Section lift: linear or the polar table (piecewise linear). Outside the
// table the end segment is extended; the caller refuses a converged state
// there.
struct SectionLift {
  const SectionOptions* s = nullptr;
  double cl(double a_rad, double* slope) const {
    if (!s->has_polar()) {
      if (slope) *slope = s->lift_slope_per_rad;
      return s->lift_slope_per_rad * a_rad;  // a_rad already measured from zero lift
    }
    const auto& A = s->polar_alpha_deg;
    const auto& C = s->polar_CL;
    const double ad = a_rad / kDeg;
    std::size_t k = static_cast<std::size_t>(std::upper_bound(A.begin(), A.end(), ad) - A.begin());
    k = std::clamp<std::size_t>(k, 1, A.size() - 1);
    const double m = (C[k] - C[k - 1]) / (A[k] - A[k - 1]);
    if (slope) *slope = m / kDeg;
    return C[k - 1] + m * (ad - A[k - 1]);
  }
  // The table's zero-lift angle (the first sign change of CL, linear
  // between rows); 0 when CL does not change sign in the table.
  double zero_lift_rad() const {
    const auto& A = s->polar_alpha_deg;
    const auto& C = s->polar_CL;
    for (std::size_t k = 1; k < A.size(); ++k)
      if ((C[k - 1] <= 0.0) != (C[k] <= 0.0)) return (A[k - 1] - C[k - 1] * (A[k] - A[k - 1]) / (C[k] - C[k - 1])) * kDeg;
    return 0.0;
  }
  double column(const std::vector<double>& col, double a_rad) const {
    if (col.empty()) return 0.0;
    const auto& A = s->polar_alpha_deg;
    const double ad = std::clamp(a_rad / kDeg, A.front(), A.back());
    std::size_t k = static_cast<std::size_t>(std::upper_bound(A.begin(), A.end(), ad) - A.begin());
    k = std::clamp<std::size_t>(k, 1, A.size() - 1);
    const double t = (ad - A[k - 1]) / (A[k] - A[k - 1]);
    return col[k - 1] + t * (col[k] - col[k - 1]);
  }
};

std::string fmt(double v) {
  std::ostringstream o;
  o.precision(6);
  o << v;
  return o.str();
}
}  // namespace

LiftingLineSolution solve_lifting_line(const Case& c, const OperatingPoint& op) {
  for (const auto& issues : {validate(c)})
    if (!issues.empty()) throw AnalysisError(describe(issues.front()));
  if (op.flap_deflections_deg.size() != c.flaps.size())
    throw AnalysisError("operating point has " + std::to_string(op.flap_deflections_deg.size()) +
                        " flap deflections for " + std::to_string(c.flaps.size()) + " flaps");
  LiftingLineSolution out;
  try {
    out.planform = make_planform(c.planform, c.model);
  } catch (const std::invalid_argument& e) {
    throw AnalysisError(e.what());
  }
  const PlanformGeometry& g = out.planform;
  const double cr = c.planform.root_chord;
  const int nh = lifting_line_sections(c);
  const int n = 2 * nh;
  const double s = g.semi_span;
  const double alpha = op.alpha_deg * kDeg;
  const Vec3 uinf{std::cos(alpha), 0.0, std::sin(alpha)};
  const Vec3 ulift{-std::sin(alpha), 0.0, std::cos(alpha)};
  const double tdi = std::tan(g.dihedral_rad);
  const double cdih = std::cos(g.dihedral_rad), sdi = std::sin(g.dihedral_rad);

  // Locus of quarter-chord points, twist, section frame at y.
  auto locus = [&](double y) {
    const double ay = std::fabs(y);
    return Vec3{g.x_leading_edge(ay) + 0.25 * g.chord(ay), y, ay * tdi};
  };
  auto twist = [&](double y) { return c.surface.twist_tip_deg * kDeg * std::min(std::fabs(y) / s, 1.0); };
  auto chordwise = [&](double y) {  // u_a: nose-up twist tilts the chord line's aft end down
    const double th = twist(y), sg = y > 0.0 ? 1.0 : y < 0.0 ? -1.0 : 0.0;
    return Vec3{std::cos(th), std::sin(th) * sg * sdi, -std::sin(th) * (sg != 0.0 ? cdih : 1.0)};
  };
  auto normal = [&](double y) {
    const double th = twist(y), sg = y > 0.0 ? 1.0 : y < 0.0 ? -1.0 : 0.0;
    return Vec3{std::sin(th), -std::cos(th) * sg * sdi, std::cos(th) * (sg != 0.0 ? cdih : 1.0)};
  };

  // Nodes and control points: cosine in each half, y/s = (1 - cos t)/2.
  std::vector<double> ynode(static_cast<std::size_t>(n) + 1), ycp(static_cast<std::size_t>(n));
  for (int k = 0; k <= n; ++k) {
    const int i = k - nh;  // -nh .. nh
    const double eta = 0.5 * (1.0 - std::cos(kPi * std::abs(i) / nh));
    ynode[static_cast<std::size_t>(k)] = (i < 0 ? -1.0 : 1.0) * s * eta;
  }
  ynode.front() = -s;
  ynode.back() = s;
  for (int k = 0; k < n; ++k) {
    const int i = k < nh ? nh - k : k - nh + 1;  // 1..nh from the root
    const double eta = 0.5 * (1.0 - std::cos(kPi * (i - 0.5) / nh));
    ycp[static_cast<std::size_t>(k)] = (k < nh ? -1.0 : 1.0) * s * eta;
  }
  const bool gh = c.lifting_line.formulation == LiftingLineFormulation::goates_hunsaker;
  const std::size_t un = static_cast<std::size_t>(n);
  out.nodes.resize(un + 1);
  for (std::size_t k = 0; k <= un; ++k) out.nodes[k] = locus(ynode[k]);
  // Lifting-line tangent at the nodes (central differences; one-sided at the
  // tips): at the root node of a swept wing the mean of the two halves.
  std::vector<Vec3> tnode(un + 1);
  for (std::size_t k = 0; k <= un; ++k) {
    const Vec3 d = out.nodes[std::min(k + 1, un)] - out.nodes[k > 0 ? k - 1 : 0];
    tnode[k] = (1.0 / norm(d)) * d;
  }
  // Joint direction: Phillips-Snyder as written here: along the section
  // chord. Goates-Hunsaker: the chord's part normal to the lifting line
  // (Reid & Hunsaker; MachUpX "Place vortex joints").
  auto joint_direction = [&](Vec3 chord_dir, Vec3 tangent) {
    if (!gh) return chord_dir;
    const double k = dot(tangent, chord_dir);
    return (1.0 / std::sqrt(std::max(1.0 - k * k, 1e-300))) * (chord_dir - k * tangent);
  };
  std::vector<Vec3> joint(un + 1);
  std::vector<double> joint_len(un + 1);
  for (std::size_t k = 0; k <= un; ++k) {
    joint_len[k] = kJointChords * g.chord(std::fabs(ynode[k]));
    joint[k] = out.nodes[k] + joint_len[k] * joint_direction(chordwise(ynode[k]), tnode[k]);
  }
  out.control.resize(un);
  out.chord.resize(un);
  out.area.resize(un);
  std::vector<Vec3> dl(un), ua(un), unv(un), us(un);
  std::vector<double> cos_sweep(un, 1.0);
  std::vector<double> a_zero(un, 0.0), cm0(un, 0.0);  // alpha offset (rad) added to the geometric angle; cm
  const SectionOptions& sec = c.section;
  const SectionLift lift{&sec};
  const double zero_lift = sec.has_polar() ? 0.0 : sec.zero_lift_alpha_deg * kDeg - 2.0 * c.surface.camber_ratio;
  const double polar_zero_lift = sec.has_polar() ? lift.zero_lift_rad() : 0.0;
  for (std::size_t i = 0; i < un; ++i) {
    out.control[i] = locus(ycp[i]);
    out.chord[i] = g.chord(std::fabs(ycp[i]));
    dl[i] = out.nodes[i + 1] - out.nodes[i];
    us[i] = (1.0 / norm(dl[i])) * dl[i];
    // cos of the local sweep: the lifting line's y-z projection per length.
    cos_sweep[i] = std::sqrt(us[i].y * us[i].y + us[i].z * us[i].z);
    if (gh) {
      // Section frame normal to the lifting line; dS the planform area.
      ua[i] = joint_direction(chordwise(ycp[i]), us[i]);
      unv[i] = cross(ua[i], us[i]);
      out.area[i] = out.chord[i] * norm(dl[i]) * cos_sweep[i];
    } else {
      ua[i] = chordwise(ycp[i]);
      unv[i] = normal(ycp[i]);
      out.area[i] = out.chord[i] * norm(dl[i]);
    }
    double a_flap = 0.0;
    cm0[i] = -kPi * c.surface.camber_ratio;  // thin-airfoil parabolic camber
    // Trailing-edge flaps (hinge in the right half; mirrored).
    const double ay = std::fabs(ycp[i]);
    for (std::size_t f = 0; f < c.flaps.size(); ++f) {
      const Flap& fl = c.flaps[f];
      const double x1 = fl.hinge[0][0] / cr, y1 = fl.hinge[0][1] / cr, x2 = fl.hinge[1][0] / cr,
                   y2 = fl.hinge[1][1] / cr;
      if (ay < y1 || ay > y2) continue;
      const double xh = x1 + (x2 - x1) * (ay - y1) / (y2 - y1);
      const double xte = g.x_leading_edge(ay) + out.chord[i];
      if (!(out.chord[i] > 0.0)) continue;
      const FlapEffect e = flap_effect((xte - xh) / out.chord[i]);
      const double d = op.flap_deflections_deg[f] * kDeg * sec.flap_efficiency;
      a_flap += e.alpha * d;
      cm0[i] += e.cm * d;
    }
    a_zero[i] = a_flap - zero_lift;
    // Goates-Hunsaker swept section (thin-airfoil theory in the section
    // normal to the lifting line): the zero-lift angle becomes
    // alpha_L0 / cos(sweep), the lift slope is unchanged.
    if (gh) a_zero[i] = a_zero[i] / cos_sweep[i] + polar_zero_lift * (1.0 - 1.0 / cos_sweep[i]);
  }

  // The lifting line control point i sees. Phillips-Snyder: the true one.
  // Goates-Hunsaker (Reid & Hunsaker's blending, as MachUpX builds it): node
  // k moves towards the straight tangent line through control point i,
  //   P_eff = w (P_cp + tau_i ds) + (1 - w) P_k,  w = exp(-sigma_i ds^2),
  //   sigma_i = (2 / (b_seg blending cos(sweep_i)))^2,
  // ds the signed span-wise (y-z) distance from the control point to node k,
  // tau_i the tangent scaled to unit y-z length, b_seg the semi-span; tangent
  // and chord direction blended alike and the joints re-placed on the
  // effective line. Near its own control point the line is straight, so the
  // root kink induces no unbounded velocity there; far away it is the true
  // line. Forces use the true bound segments.
  const double arc = 1.0 / cdih;  // y-z length per unit |y| (dihedral)
  std::vector<Vec3> pe(un + 1), je(un + 1);
  auto seen_by = [&](std::size_t i) {
    if (!gh) {
      pe = out.nodes;
      je = joint;
      return;
    }
    const double sigma = std::pow(2.0 / (s * arc * c.lifting_line.blending_distance * cos_sweep[i]), 2);
    const Vec3 tau = (1.0 / cos_sweep[i]) * us[i];
    const Vec3 ca = chordwise(ycp[i]);
    for (std::size_t k = 0; k <= un; ++k) {
      const double ds = (ynode[k] - ycp[i]) * arc;
      const double w = std::exp(-sigma * ds * ds);
      pe[k] = w * (out.control[i] + ds * tau) + (1.0 - w) * out.nodes[k];
      Vec3 t = w * us[i] + (1.0 - w) * tnode[k];
      t = (1.0 / norm(t)) * t;
      Vec3 cd = w * ca + (1.0 - w) * chordwise(ynode[k]);
      cd = (1.0 / norm(cd)) * cd;
      je[k] = pe[k] + joint_len[k] * joint_direction(cd, t);
    }
  };

  // Influence of every horseshoe (and its ground image) at every control point.
  std::optional<GroundPlane> ground;
  if (op.height_over_span) {
    ground = make_ground_plane(*op.height_over_span * g.span, alpha, true);
    double lowest = std::numeric_limits<double>::infinity();
    for (const Vec3& p : out.nodes) lowest = std::min(lowest, height_above_ground(p, *ground));
    for (const Vec3& p : joint) lowest = std::min(lowest, height_above_ground(p, *ground));
    // The trailing edge of every section (its chord line) must be above too.
    for (std::size_t i = 0; i < un; ++i)
      lowest = std::min(lowest, height_above_ground(out.control[i] + (0.75 * out.chord[i]) * chordwise(ycp[i]), *ground));
    if (!(lowest > 0.0))
      throw InputError("flight.height_over_span = " + fmt(*op.height_over_span) +
                       " puts part of the wing at or below the ground at alpha = " + fmt(op.alpha_deg) + " deg");
  }
  std::vector<Vec3> v(un * un);  // v[i * n + j]: at control point i, horseshoe j
  for (std::size_t i = 0; i < un; ++i) {
    seen_by(i);
    for (std::size_t j = 0; j < un; ++j) {
      const Horseshoe h{je[j], pe[j], pe[j + 1], je[j + 1]};
      Vec3 w = horseshoe_velocity(out.control[i], h, uinf, i != j);
      if (ground) {  // mirrored, opposite sense: run it backwards
        const Horseshoe m{ground_map(h.jb, *ground), ground_map(h.b, *ground), ground_map(h.a, *ground),
                          ground_map(h.ja, *ground)};
        w += horseshoe_velocity(out.control[i], m, uinf, true);
      }
      v[i * un + j] = w;
    }
  }

  auto section_alpha = [&](std::size_t i, Vec3 V) { return std::atan2(dot(V, unv[i]), dot(V, ua[i])); };
  // The velocity that carries the section's dynamic pressure: Goates-
  // Hunsaker the part normal to the lifting line, Phillips-Snyder all of it.
  auto in_plane = [&](std::size_t i, Vec3 V) { return gh ? V - dot(V, us[i]) * us[i] : V; };

  // Linearised solution (Phillips & Snyder eq. 16 form): small angles,
  // |V| = V_inf, alpha_i = alpha_inf,i + sum_j (v_ij . u_n) Gamma_j / |V_inf,ip|.
  Eigen::MatrixXd a(n, n);
  Eigen::VectorXd b(n);
  for (std::size_t i = 0; i < un; ++i) {
    double slope = 0.0;
    const double cl0 = lift.cl(section_alpha(i, uinf) + a_zero[i], &slope);
    const Vec3 vip = in_plane(i, uinf);
    const double q2 = dot(vip, vip);
    b(static_cast<Eigen::Index>(i)) = q2 * cl0 * out.area[i];
    for (std::size_t j = 0; j < un; ++j)
      a(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          (i == j ? 2.0 * norm(cross(uinf, dl[i])) : 0.0) -
          std::sqrt(q2) * slope * out.area[i] * dot(v[i * un + j], unv[i]);
  }
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(a);
  Eigen::VectorXd gam = lu.solve(b);
  out.gamma_linear = gam;

  // Newton on R_i = 2 |V_i x dl_i| G_i - |V_ip,i|^2 CL_i(alpha_i) dS_i.
  std::vector<Vec3> V(un);
  auto velocities = [&](const Eigen::VectorXd& G) {
    for (std::size_t i = 0; i < un; ++i) {
      Vec3 w = uinf;
      for (std::size_t j = 0; j < un; ++j) w += G(static_cast<Eigen::Index>(j)) * v[i * un + j];
      V[i] = w;
    }
  };
  Eigen::VectorXd r(n);
  Eigen::MatrixXd jac(n, n);
  auto residual = [&](const Eigen::VectorXd& G, bool with_jacobian) {
    velocities(G);
    for (std::size_t i = 0; i < un; ++i) {
      const auto ii = static_cast<Eigen::Index>(i);
      const Vec3 w = cross(V[i], dl[i]);
      const Vec3 vip = in_plane(i, V[i]);
      const double wn = norm(w), v2 = dot(vip, vip);
      double slope = 0.0;
      const double ai = section_alpha(i, V[i]);
      const double cl = lift.cl(ai + a_zero[i], &slope);
      r(ii) = 2.0 * wn * G(ii) - v2 * cl * out.area[i];
      if (!with_jacobian) continue;
      const double va = dot(V[i], ua[i]), vn = dot(V[i], unv[i]);
      for (std::size_t j = 0; j < un; ++j) {
        const Vec3& vij = v[i * un + j];
        const double dwn = wn > 0.0 ? dot(w, cross(vij, dl[i])) / wn : 0.0;
        const double dalpha = (va * dot(vij, unv[i]) - vn * dot(vij, ua[i])) / (va * va + vn * vn);
        // d|V_ip|^2 / dGamma_j = 2 V_ip . v_ij (V_ip is normal to u_s).
        jac(ii, static_cast<Eigen::Index>(j)) = 2.0 * dwn * G(ii) + (i == j ? 2.0 * wn : 0.0) -
                                               (2.0 * dot(vip, vij) * cl + v2 * slope * dalpha) * out.area[i];
      }
    }
  };
  LiftingLineRecord& rec = out.record;
  rec.sections_per_half = nh;
  double rcond = lu.rcond();
  for (int it = 1; it <= kNewtonMaxIterations; ++it) {
    residual(gam, true);
    Eigen::PartialPivLU<Eigen::MatrixXd> jl(jac);
    rcond = jl.rcond();
    const Eigen::VectorXd step = jl.solve(r);
    gam -= step;
    rec.iterations = it;
    const double scale = std::max(gam.cwiseAbs().maxCoeff(), 1e-300);
    if (!step.allFinite() || !gam.allFinite()) break;
    if (step.cwiseAbs().maxCoeff() <= kNewtonTolerance * scale) {
      rec.converged = true;
      break;
    }
  }
  if (!gam.allFinite()) throw AnalysisError("lifting line: the Newton iteration diverged (non-finite circulation)");
  out.rcond = rcond;
  residual(gam, false);
  rec.residual = 0.0;
  for (std::size_t i = 0; i < un; ++i)
    if (out.area[i] > 0.0) rec.residual = std::max(rec.residual, std::fabs(r(static_cast<Eigen::Index>(i))) / out.area[i]);
  out.gamma = gam;

  // Section state; the polar's range.
  out.alpha_deg.resize(un);
  out.section_cl.resize(un);
  for (std::size_t i = 0; i < un; ++i) {
    const double ai = section_alpha(i, V[i]);
    out.alpha_deg[i] = ai / kDeg;
    out.section_cl[i] = lift.cl(ai + a_zero[i], nullptr);
    if (sec.has_polar()) {
      const double ad = (ai + a_zero[i]) / kDeg;
      if (ad < sec.polar_alpha_deg.front() || ad > sec.polar_alpha_deg.back())
        throw InputError("section.polar = '" + sec.polar_file + "': the section at y = " + fmt(ycp[i] * cr) +
                         " reaches alpha = " + fmt(ad) + " deg, outside the table's range [" +
                         fmt(sec.polar_alpha_deg.front()) + ", " + fmt(sec.polar_alpha_deg.back()) + "] deg");
    }
  }

  // Forces (rho = 1, V_inf = 1): F_i = Gamma_i V_i x dl_i; coefficients on S.
  const double S = g.area;
  const double cref = c.reference.chord.value_or(cr) / cr;
  const Vec3 rref{c.reference.moment_x / cr, 0.0, 0.0};
  double cl = 0.0, cdi = 0.0, cm = 0.0, cdp = 0.0;
  for (std::size_t i = 0; i < un; ++i) {
    const double G = gam(static_cast<Eigen::Index>(i));
    const Vec3 f = G * cross(V[i], dl[i]);
    cl += 2.0 * dot(f, ulift) / S;
    cdi += 2.0 * dot(f, uinf) / S;
    cm += 2.0 * cross(out.control[i] - rref, f).y / (S * cref);
    const double v2 = dot(V[i], V[i]);
    const double ai = section_alpha(i, V[i]) + a_zero[i];
    const double cmi = cm0[i] + lift.column(sec.polar_Cm, ai);
    const double ds_y = dl[i].y / std::max(norm(dl[i]), 1e-300);
    // Goates-Hunsaker: cm / cos(sweep) on the normal chord c cos(sweep) at
    // the in-plane dynamic pressure, i.e. q_ip cm c dS (dS planform area).
    const Vec3 vip = in_plane(i, V[i]);
    cm += dot(vip, vip) * cmi * out.chord[i] * out.area[i] * ds_y / (S * cref);
    if (!sec.polar_CD.empty()) {
      const double cd = lift.column(sec.polar_CD, ai);
      const Vec3 dhat = (1.0 / std::sqrt(v2)) * V[i];
      const Vec3 fd = (0.5 * v2 * cd * out.area[i]) * dhat;
      cdp += 2.0 * dot(fd, uinf) / S;
      cl += 2.0 * dot(fd, ulift) / S;
      cm += 2.0 * cross(out.control[i] - rref, fd).y / (S * cref);
    }
  }

  // Trefftz plane: the trailing legs as 2-D vortices (nodes projected along
  // u_inf), strength Gamma_{k-1} - Gamma_k at node k; ground images with the
  // opposite sign. CDi = sum_i Gamma_i w_i |ds_i| / S with w_i the downwash
  // (against the lift normal).
  auto project = [&](Vec3 p) { return p - dot(p, uinf) * uinf; };
  std::vector<Vec3> q(un + 1), qi;
  std::vector<double> strength(un + 1);
  for (std::size_t k = 0; k <= un; ++k) {
    q[k] = project(out.nodes[k]);
    strength[k] = (k > 0 ? gam(static_cast<Eigen::Index>(k - 1)) : 0.0) - (k < un ? gam(static_cast<Eigen::Index>(k)) : 0.0);
    if (ground) qi.push_back(project(ground_map(out.nodes[k], *ground)));
  }
  double cdt = 0.0;
  for (std::size_t i = 0; i < un; ++i) {
    // At the projected control point (where the lifting-line condition and
    // the near-field force are evaluated).
    const Vec3 m = project(out.control[i]), ds = q[i + 1] - q[i];
    const double len = norm(ds);
    if (!(len > 0.0)) continue;
    const Vec3 nhat = (1.0 / len) * cross(uinf, ds);
    Vec3 w{};
    for (std::size_t k = 0; k <= un; ++k) {
      const Vec3 d = m - q[k];
      w += (strength[k] / (2.0 * kPi * dot(d, d))) * cross(uinf, d);
      if (ground) {
        const Vec3 di = m - qi[k];
        w -= (strength[k] / (2.0 * kPi * dot(di, di))) * cross(uinf, di);
      }
    }
    cdt += gam(static_cast<Eigen::Index>(i)) * (-dot(w, nhat)) * len / S;
  }

  Loads& L = out.loads;
  L.CL = L.CL_potential = cl;
  L.CM = L.CM_potential = cm;
  rec.CDi = cdi;
  rec.CDi_trefftz = cdt;
  rec.CD_profile = cdp;
  {
    double clin = 0.0;
    for (std::size_t i = 0; i < un; ++i)
      clin += 2.0 * out.gamma_linear(static_cast<Eigen::Index>(i)) * dot(cross(uinf, dl[i]), ulift) / S;
    rec.CL_linear = clin;
  }
  for (std::size_t i = un / 2; i < un; ++i) {  // right half, root to tip
    StripLoad st;
    st.y = ycp[i];
    st.width = ynode[i + 1] - ynode[i];
    st.circulation = gam(static_cast<Eigen::Index>(i));
    st.downwash = -dot(V[i] - uinf, unv[i]);
    L.strips.push_back(st);
    rec.section_cl.push_back(out.section_cl[i]);
    rec.section_alpha_deg.push_back(out.alpha_deg[i]);
    rec.chord.push_back(out.chord[i] * cr);
  }
  return out;
}

Result analyze_lifting_line(const Case& c, const AnalysisHooks& hooks) {
  Result r;
  r.variant = c.model.variant;
  r.method = Method::lifting_line;
  r.solver = "modern";
  const PlanformGeometry g = [&] {
    try {
      return make_planform(c.planform, c.model);
    } catch (const std::invalid_argument& e) {
      throw AnalysisError(e.what());
    }
  }();
  const double cr = c.planform.root_chord;
  r.geometry = {g.span * cr, g.area * cr * cr, g.aspect_ratio, g.mean_chord * cr};
  r.reference_area = r.geometry.area;
  r.reference_chord = c.reference.chord.value_or(cr);
  r.moment_x = c.reference.moment_x;
  const std::vector<OperatingPoint> pts = operating_points(c);
  for (std::size_t k = 0; k < pts.size(); ++k) {
    if (hooks.select && !hooks.select(k)) continue;
    const LiftingLineSolution s = solve_lifting_line(c, pts[k]);
    PointResult p;
    p.index = k;
    p.point = pts[k];
    p.loads = s.loads;
    p.wake = {WakeModel::flat, 0, true, 0.0};  // straight legs along the free stream, not iterated
    p.rcond = s.rcond;
    p.lifting_line = s.record;
    if (hooks.on_point) hooks.on_point(p);
    r.points.push_back(std::move(p));
  }
  return r;
}

Result analyze_case(const Case& c, const AnalysisHooks& hooks) {
  if (c.method == Method::lifting_line) return analyze_lifting_line(c, hooks);
  return analyze(c, hooks);
}

void load_polar(const std::filesystem::path& file, SectionOptions& s) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument("cannot be read (" + file.string() + ")");
  std::string line;
  int lineno = 0;
  std::vector<std::string> cols;
  std::vector<double> A, CL, CD, CM;
  int ia = -1, icl = -1, icd = -1, icm = -1;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      const auto a = cell.find_first_not_of(" \t"), b = cell.find_last_not_of(" \t");
      f.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
    }
    if (cols.empty()) {
      cols = f;
      for (std::size_t k = 0; k < cols.size(); ++k) {
        if (cols[k] == "alpha_deg") ia = static_cast<int>(k);
        else if (cols[k] == "CL") icl = static_cast<int>(k);
        else if (cols[k] == "CD") icd = static_cast<int>(k);
        else if (cols[k] == "Cm") icm = static_cast<int>(k);
        else
          throw std::invalid_argument("line " + std::to_string(lineno) + ": unknown column '" + cols[k] +
                                      "' (allowed: alpha_deg, CL, CD, Cm)");
      }
      if (ia < 0 || icl < 0)
        throw std::invalid_argument("line " + std::to_string(lineno) +
                                    ": the header must name the columns alpha_deg and CL (CD, Cm optional)");
      continue;
    }
    if (f.size() != cols.size())
      throw std::invalid_argument("line " + std::to_string(lineno) + ": " + std::to_string(f.size()) +
                                  " values for " + std::to_string(cols.size()) + " columns");
    auto value = [&](int k) {
      const std::string& t = f[static_cast<std::size_t>(k)];
      std::size_t used = 0;
      double x = 0.0;
      try {
        x = std::stod(t, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != t.size() || t.empty() || !std::isfinite(x))
        throw std::invalid_argument("line " + std::to_string(lineno) + ": '" + t +
                                    "' is not a finite number (column " + cols[static_cast<std::size_t>(k)] + ")");
      return x;
    };
    A.push_back(value(ia));
    CL.push_back(value(icl));
    if (icd >= 0) CD.push_back(value(icd));
    if (icm >= 0) CM.push_back(value(icm));
    if (A.size() > 1 && !(A.back() > A[A.size() - 2]))
      throw std::invalid_argument("line " + std::to_string(lineno) + ": alpha_deg = " + fmt(A.back()) +
                                  " must be strictly greater than the previous row's " + fmt(A[A.size() - 2]));
  }
  if (A.size() < 2) throw std::invalid_argument("needs at least two rows of data (" + file.string() + ")");
  s.polar_alpha_deg = std::move(A);
  s.polar_CL = std::move(CL);
  s.polar_CD = std::move(CD);
  s.polar_Cm = std::move(CM);
}

double quarter_chord_sweep_deg(const PlanformGeometry& g) {
  // Sampled finely enough for cranks (the locus is piecewise smooth).
  constexpr int kSamples = 400;
  double worst = 0.0;
  auto x = [&](double y) { return g.x_leading_edge(y) + 0.25 * g.chord(y); };
  for (int k = 0; k < kSamples; ++k) {
    const double y0 = g.semi_span * k / kSamples, y1 = g.semi_span * (k + 1) / kSamples;
    worst = std::max(worst, std::fabs(std::atan2(x(y1) - x(y0), y1 - y0)));
  }
  return worst / kDeg;
}

std::vector<std::string> lifting_line_warnings(const Case& c) {
  std::vector<std::string> w;
  if (c.method != Method::lifting_line) return w;
  if (lifting_line_sections(c) < kLiftingLineMinSections)
    w.push_back("lattice.spanwise = " + std::to_string(lifting_line_sections(c)) + ": the lifting line is coarse below " +
                std::to_string(kLiftingLineMinSections) +
                " sections per half span (CL error above about 0.1 %, docs/lifting-line.md)");
  PlanformGeometry g;
  try {
    g = make_planform(c.planform, c.model);
  } catch (const std::invalid_argument&) {
    return w;  // refused by the analysis with its own message
  }
  const double sweep = quarter_chord_sweep_deg(g);
  if (c.lifting_line.formulation == LiftingLineFormulation::phillips_snyder && sweep > kLiftingLineKinkDeg)
    w.push_back("model.lifting_line = \"phillips_snyder\" on a quarter-chord line swept " + fmt(sweep) +
                " deg: this formulation does not converge on swept wings (the root kink's induced velocity grows "
                "without bound as the sections are refined; CL and the root section change with "
                "lattice.spanwise); use \"goates_hunsaker\" (docs/lifting-line.md)");
  if (g.aspect_ratio < kLiftingLineMinAspectRatio || sweep > kLiftingLineMaxSweepDeg + 1e-9 ||
      c.planform.shape == PlanformKind::delta)
    w.push_back("aspect ratio " + fmt(g.aspect_ratio) + ", quarter-chord sweep " + fmt(sweep) +
                " deg: outside what the lifting line is verified for (aspect ratio >= " +
                fmt(kLiftingLineMinAspectRatio) + ", sweep <= " + fmt(kLiftingLineMaxSweepDeg) +
                " deg); a section theory does not hold on a low-aspect-ratio or strongly swept wing (delta wings: "
                "use method = \"vortex_lattice\")");
  return w;
}

std::vector<ValidationIssue> lifting_line_issues(const Case& c) {
  std::vector<ValidationIssue> out;
  auto bad = [&](std::string key, std::string value, std::string msg) {
    out.push_back({std::move(key), std::move(msg), std::move(value)});
  };
  const SectionOptions& s = c.section;
  if (!std::isfinite(s.lift_slope_per_rad) || !(s.lift_slope_per_rad > 0.0))
    bad("section.lift_slope_per_rad", format_number(s.lift_slope_per_rad), "must be finite and > 0");
  if (!std::isfinite(s.zero_lift_alpha_deg) || !(std::fabs(s.zero_lift_alpha_deg) < 90.0))
    bad("section.zero_lift_alpha_deg", format_number(s.zero_lift_alpha_deg), "must be finite with |value| < 90 degrees");
  if (!std::isfinite(s.flap_efficiency) || !(s.flap_efficiency > 0.0 && s.flap_efficiency <= 1.0))
    bad("section.flap_efficiency", format_number(s.flap_efficiency), "must be within (0, 1]");
  if (!s.polar_file.empty() && !s.has_polar()) bad("section.polar", "'" + s.polar_file + "'", "was not read");
  if (c.method != Method::lifting_line) return out;
  const double blend = c.lifting_line.blending_distance;
  if (!std::isfinite(blend) || !(blend > 0.0))
    bad("lifting_line.blending_distance", format_number(blend), "must be finite and > 0");
  if (lifting_line_sections(c) > 2000)
    bad("lattice.spanwise", std::to_string(lifting_line_sections(c)),
        "must be <= 2000 sections per half span for the lifting line (a dense 4000 x 4000 Newton system)");
  for (std::size_t f = 0; f < c.flaps.size(); ++f)
    if (c.flaps[f].edge == FlapEdge::leading)
      bad("flaps[" + std::to_string(f) + "].edge", "\"leading\"",
          "the lifting line takes trailing-edge flaps only (the section flap effectiveness is that of a trailing-edge "
          "flap); use method = \"vortex_lattice\"");
  if (!c.surface.table_z.empty())
    bad("surface.table_z", "",
        "the lifting line takes camber_ratio and twist_tip_deg only (a z table has no section zero-lift angle here)");
  if (s.has_polar() && c.surface.camber_ratio != 0.0)
    bad("surface.camber_ratio", format_number(c.surface.camber_ratio),
        "must be 0 with section.polar: the polar is the section's data and already holds its camber");
  return out;
}

}  // namespace vlmfig
