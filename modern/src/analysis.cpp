// analysis.cpp - the orchestrator (TOO.FOR main program).
#include "vlmfig/analysis.hpp"

#include "vlmfig/surface.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

#include "vlmfig/images.hpp"
#include "vlmfig/influence.hpp"
#include "vlmfig/pitch_rate.hpp"
#include "vlmfig/solver.hpp"
#include "vlmfig/suction.hpp"

namespace vlmfig {

class FactorizationCache {
 public:
  struct Entry {
    std::vector<double> deflections;
    DenseSolver solver;
    double rcond = 0.0;
  };
  Entry* find(const std::vector<double>& d) {
    for (auto& e : entries_)
      if (e.deflections == d) return &e;
    return nullptr;
  }
  Entry& add(const std::vector<double>& d) {
    entries_.push_back({d, DenseSolver{}, 0.0});
    return entries_.back();
  }

 private:
  std::deque<Entry> entries_;
};

namespace {
constexpr double kPi = std::numbers::pi;

// Adds the wall time of its scope to `slot`.
class PhaseTimer {
 public:
  explicit PhaseTimer(double& slot) : slot_(slot), t0_(std::chrono::steady_clock::now()) {}
  ~PhaseTimer() { slot_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  double& slot_;
  std::chrono::steady_clock::time_point t0_;
};

void throw_if_invalid(const Case& c) {
  const auto issues = validate(c);
  if (issues.empty()) return;
  std::string msg = "invalid case:";
  for (const auto& i : issues) msg += "\n  " + describe(i);
  throw AnalysisError(msg);
}

// WI_j = -sum_k Gamma_kj w_kj / G_j (loads.hpp): the Gamma-weighted mean
// downwash on strip j; 0 for a strip without net circulation.
std::vector<double> mean_strip_downwash(const Lattice& lat, const Eigen::VectorXd& gamma, const std::vector<Vec3>& v) {
  std::vector<double> wi(static_cast<std::size_t>(lat.nspan), 0.0);
  for (int j = 0; j < lat.nspan; ++j) {
    double gsum = 0.0, gw = 0.0;
    for (int k = 0; k < lat.nchord; ++k) {
      const std::size_t q = lat.index(k, j);
      const double gm = gamma(static_cast<Eigen::Index>(q));
      gsum += gm;
      gw += gm * v[q].z;
    }
    wi[static_cast<std::size_t>(j)] = gsum != 0.0 ? -gw / gsum : 0.0;
  }
  return wi;
}

PlanformGeometry planform_of(const Case& c) {
  try {
    return make_planform(c.planform, c.model);
  } catch (const std::invalid_argument& e) {
    throw AnalysisError(e.what());
  }
}
}  // namespace

GeometrySummary geometry_summary(const Case& c) {
  const PlanformGeometry g = planform_of(c);
  const double cr = c.planform.root_chord;
  return {g.span * cr, g.area * cr * cr, g.aspect_ratio, g.mean_chord * cr};
}

PointSolution solve_point(const Case& c, const OperatingPoint& op) { return solve_point(c, op, nullptr); }

namespace {

// ---- Stages of solve_point -------------------------------------------------

void check_point(const Case& c, const OperatingPoint& op) {
  throw_if_invalid(c);
  if (op.flap_deflections_deg.size() != c.flaps.size())
    throw AnalysisError("operating point has " + std::to_string(op.flap_deflections_deg.size()) +
                        " flap deflections for " + std::to_string(c.flaps.size()) + " flaps");
}

// Planform, lattice, camber and twist, then the flaps (GEOM, ZWINGIN,
// SLOPE, the flap rotation), in root chords.
void build_geometry(const Case& c, const OperatingPoint& op, PointSolution& s) {
  const Model& m = c.model;
  s.planform = planform_of(c);
  const PlanformGeometry& g = s.planform;
  LatticeOptions lattice_options = effective_lattice(c);
  lattice_options.glauert_midpoint_control = m.cosine_control_points_glauert;
  const std::vector<FlapInput> flaps = flap_inputs(c, op.flap_deflections_deg);
  s.lattice = make_lattice(g, lattice_options, c.surface, flaps, m);
}

// The ground's image system at h/b (none in free air). Every point of the
// (cambered, flapped) wing must be above the ground: height above the plane
// through h below the root TE, inclined at alpha, is h + (1 - x) sin a +
// z cos a. The minimum h/b is given in the error.
ImageSet ground_images(const OperatingPoint& op, const PlanformGeometry& g, const Lattice& lat, double alpha,
                       const Model& m) {
  ImageSet images;
  if (!op.height_over_span) return images;
  double h_min = -std::numeric_limits<double>::infinity();
  auto need = [&](const Vec3& q) { h_min = std::max(h_min, (q.x - 1.0) * std::sin(alpha) - q.z * std::cos(alpha)); };
  for (std::size_t n = 0; n < lat.size(); ++n) {
    need(lat.control[n]);
    need(lat.left[n]);
    need(lat.right[n]);
  }
  for (const Vec3& q : lat.te_left) need(q);
  for (const Vec3& q : lat.te_right) need(q);
  for (const Vec3& q : lat.clearance) need(q);  // a linear-model flap where it really is
  need({1.0 + g.trailing_edge_extra(g.semi_span), g.semi_span, 0.0});  // tip trailing edge
  if (!(*op.height_over_span * g.span > h_min)) {
    std::ostringstream msg;
    msg.precision(6);
    msg << "flight.height_over_span = " << *op.height_over_span << " puts part of the wing at or below the ground at"
        << " alpha = " << op.alpha_deg << " deg: the minimum h/b for this planform, flaps and alpha is "
        << h_min / g.span;
    throw InputError(msg.str());
  }
  // The lattice must resolve the ground: the lowest point of the wing is
  // `clearance` above it and its image 2 clearance below that point. A
  // vortex lattice samples the image's near field only at its control
  // points; when that distance is a small fraction of the panel chord
  // (1/nchord root chords at the root) the discrete image is not resolved
  // and the answer is meaningless (reference 10 x 10 at alpha 2: CL 0.37 at
  // h/b 0.007, -0.12 at 0.003, -97 at 1e-6). Refused below a quarter of a
  // panel chord, naming the lattice that resolves it (distance >= a panel).
  const double clearance = *op.height_over_span * g.span - h_min, panel = 1.0 / std::max(1, lat.nchord);
  if (2.0 * clearance < 0.25 * panel) {
    std::ostringstream msg;
    msg.precision(3);
    msg << "flight.height_over_span = " << *op.height_over_span << " at alpha = " << op.alpha_deg
        << " deg: the wing's lowest point is " << clearance << " root chords above the ground, its image "
        << 2.0 * clearance << " below it, under a quarter of a panel chord (1/lattice.chordwise = " << panel
        << "): lattice.chordwise = " << lat.nchord << " cannot resolve the ground there; ";
    const double resolving = std::ceil(1.0 / (2.0 * clearance));
    if (resolving <= 1e6) msg << "lattice.chordwise >= " << static_cast<long long>(resolving) << " does, or ";
    msg << "h/b >= " << (h_min + 0.125 * panel) / g.span << " with this lattice";
    throw InputError(msg.str());
  }
  // GEOM: HOVB = HOVB*BCROP (height at the root TE), SECDIS = HOVB/sin a.
  images.ground = make_ground_plane(*op.height_over_span * g.span, alpha, m.exact_ground_image);
  return images;
}

// The semi-infinite closure runs along the free stream; a flat wake in the
// chord plane is closed in the chord plane (its legs stay straight).
WakeClosure wake_closure(const Case& c, double alpha) {
  const Model& m = c.model;
  const bool chord_plane = c.wake.model == WakeModel::flat && !m.flat_wake_along_freestream;
  return {m.wake_semi_infinite, chord_plane && m.wake_semi_infinite ? Vec3{1.0, 0.0, 0.0}
                                                                    : Vec3{std::cos(alpha), 0.0, std::sin(alpha)}};
}

// What one wake pass (phase 2) leaves for the loads.
struct WakePass {
  StationVelocities vel;  // at the wake stations, of the wake gamma was solved with
  Wake solved_wake;       // that wake (kept only when the loads need the near field)
  double max_angle = 0.0;  // largest node angle of the pass (rad)
  bool converged = false;
  bool last = false;  // NCOUNT reached NCMAX: no further pass
};

// One operating point from the flat starting wake to the loads: the
// listing's NCOUNT loop of phase 1 (influence matrix, factorisation,
// circulation) and phase 2 (wake velocities, node moves), then the loads.
class PointPipeline {
 public:
  PointPipeline(const Case& c, const OperatingPoint& op, FactorizationCache* cache, PointSolution& s)
      : c_(c), op_(op), m_(c.model), s_(s), g_(s.planform), lat_(s.lattice), times_(s.times),
        alpha_((kPi / 180.0) * op.alpha_deg), di_(s.planform.dihedral_rad),
        // The ground is inclined at alpha + gamma ([flight] flight_path_deg).
        images_(ground_images(op, s.planform, s.lattice, ground_inclination_rad(c, alpha_), c.model)),
        closure_(wake_closure(c, alpha_)), rotation_(pitch_rotation(c, op.pitch_rate_qhat)),
        // NCMAX: the listing's 19 = 2 * 10 - 1; a flat wake stops at NCOUNT = 2.
        ncmax_(c.wake.model == WakeModel::flat ? 2 : 2 * wake_max_iterations(c) - 1),
        // COD = (PI/180.0)*.01 with a default-REAL literal.
        relaxer_(s.lattice.nspan, c.wake.nodes,
                 (kPi / 180.0) * static_cast<double>(static_cast<float>(c.wake.tolerance_deg))),
        cache_(cache),
        // The matrix is alpha-independent for a flat wake in free air without
        // an alpha-dependent closure: reuse its factorisation across alphas.
        reusable_(cache && c.wake.model == WakeModel::flat && !images_.ground && !closure_.enabled),
        cached_(reusable_ ? cache->find(op.flap_deflections_deg) : nullptr),
        // Reference fast path (influence.hpp, solver.hpp refine): wing part
        // of the matrix kept, factor once, later wake iterations by refinement.
        fast_(c.model.variant == Variant::reference),
        core_(c.model.wake_vortex_core ? c.wake.core_radius : 0.0),  // root chords
        // Model::kernel_cutoffs_relative (Q23): scale-free kernel cut-offs.
        influence_cut_(c.model.kernel_cutoffs_relative ? kRelativeCutoffs : kInfluenceCutoffs),
        wake_cut_(c.model.kernel_cutoffs_relative ? kRelativeCutoffs : kWakeCutoffs) {
    double wakdel = wake_node_spacing(c) / c.planform.root_chord;
    // The reference wake node spacing follows the geometry: near the ground
    // at most half the lowest trailing-edge height above it (a deflected
    // flap's edge included), so that a traced step cannot reach the ground
    // (the safeguard would hold the node and the wake could not converge).
    if (c.model.variant == Variant::reference && !c.wake.node_spacing && images_.ground) {
      double lowest = std::numeric_limits<double>::infinity();
      for (const auto* side : {&lat_.te_left, &lat_.te_right})
        for (const Vec3& q : *side) lowest = std::min(lowest, height_above_ground(q, *images_.ground));
      if (lowest > 0.0 && std::isfinite(lowest)) wakdel = std::min(wakdel, 0.5 * lowest);
    }
    s_.wake = make_flat_wake(lat_, c.wake.nodes, wakdel, m_.flat_wake_along_freestream ? std::tan(alpha_) : 0.0);
    // CNDNS2: DELTS = atan(DZDX); DELTD is zero for the first assembly (legacy).
    slopes_.resize(lat_.size());
    for (std::size_t i = 0; i < lat_.size(); ++i) slopes_[i] = std::atan(lat_.dzdx[i]);
    deltd_ = m_.first_pass_deflected_normals ? slopes_ : std::vector<double>(lat_.size(), 0.0);
    // A fitted lattice with deflected flaps carries its normals (with the
    // spanwise part a swept hinge gives them): b = -V_inf . n, which is
    // sin(alpha - DELTS) cos(DI) for the listing's normal.
    rhs_ = lat_.normal.empty() ? right_hand_side(slopes_, alpha_, di_) : normal_rhs(alpha_);
    if (rotation_.active()) add_rotation_rhs(rhs_, lat_, slopes_, di_, rotation_);  // pitch_rate.hpp
    // Reference tracing (Model::wake_traced_node_to_node): arc-length steps,
    // ground safeguard, full steps (TraceOptions::relaxation = 1).
    trace_.arc_length = m_.wake_traced_node_to_node;
    trace_.ground = images_.ground ? &*images_.ground : nullptr;
  }

  // Phase 1 (NCOUNT odd): the influence matrix of the current wake, its
  // factorisation (or a refinement of the last one), the circulation.
  void solve_circulation(int ncount) {
    solver_ = &local_solver_;
    if (cached_) {
      solver_ = &cached_->solver;
      s_.rcond = cached_->rcond;
    } else if (fast_) {
      {
        PhaseTimer t(times_.influence_s);
        if (!fast_assembler_ || !fast_assembler_->matches(deltd_)) {
          fast_assembler_.emplace(lat_, images_, deltd_, di_, influence_cut_);
          local_solver_ = DenseSolver{};  // new normals: factor again
        }
        fast_assembler_->matrix(s_.wake, closure_, a_fast_);
        // A flat wake is assembled once: free the kept wing part before the
        // LU copies the matrix (peak 2 N^2 doubles instead of 3).
        if (c_.wake.model == WakeModel::flat) fast_assembler_.reset();
      }
      bool refined = false;
      if (local_solver_.factorized() && !reusable_) {
        PhaseTimer t(times_.solve_s);
        Eigen::VectorXd x = s_.gamma;
        int steps = 0;
        if (local_solver_.refine(a_fast_, rhs_, x, steps).ok) {
          s_.gamma = std::move(x);
          refined = true;
        }
        times_.refinement_steps += steps;
      }
      if (!refined) {
        solver_ = factor(a_fast_, ncount);
        PhaseTimer t(times_.solve_s);
        const SolveStatus ss = solver_->solve(rhs_, s_.gamma);
        if (!ss.ok) throw AnalysisError("solve at NCOUNT " + std::to_string(ncount) + ": " + ss.message);
      }
    } else {
      if (!assembler_) assembler_.emplace(lat_, images_);
      Eigen::MatrixXd a;
      {
        PhaseTimer t(times_.influence_s);
        a = assembler_->matrix(s_.wake, deltd_, di_, closure_);
      }
      solver_ = factor(a, ncount);
    }
    deltd_ = slopes_;
    if (cached_ || !fast_) {
      PhaseTimer t(times_.solve_s);
      const SolveStatus ss = solver_->solve(rhs_, s_.gamma);
      if (!ss.ok) throw AnalysisError("solve at NCOUNT " + std::to_string(ncount) + ": " + ss.message);
    }
  }

  // Phase 2 (NCOUNT even): velocities at the wake stations, every node moved
  // along them, the convergence test.
  WakePass relax_wake(int ncount) {
    WakePass w;
    w.vel = stations(s_.wake, s_.gamma);
    const bool check = ncount < ncmax_;
    // The loads belong to the wake gamma was solved with (before this move).
    if (near_field()) w.solved_wake = s_.wake;
    {
      PhaseTimer t(times_.wake_update_s);
      // A pitching wing's wake leaves along the relative velocity
      // (pitch_rate.hpp); the loads keep the induced velocities alone.
      StationVelocities rotating;
      if (rotation_.active()) add_rotation_to_stations(rotating = w.vel, s_.wake, rotation_);
      w.converged = relaxer_.pass(s_.wake, rotation_.active() ? rotating : w.vel, alpha_, m_.wake_traced_node_to_node,
                                  check, w.max_angle, m_.wake_convergence_all_nodes, trace_);
    }
    // No automatic under-relaxation: with the vortex core the full step
    // converges; relaxing (positions or directions) was measured to slow
    // the iteration down or stall it (docs/performance.md).
    w.last = !check;
    return w;
  }

  // The loads of the last solve (LOADS, VORLIFT), the wake record and the
  // finiteness check. `ncount` = NCOUNT of the last wake pass.
  void compute_point_loads(const WakePass& w, int ncount) {
    NearField nf;
    if (near_field()) nf = near_field_velocities(w.solved_wake);
    std::vector<double> wi(static_cast<std::size_t>(lat_.nspan));
    if (m_.suction_from_near_field_thrust) {
      wi = mean_strip_downwash(lat_, s_.gamma, nf.bound_velocity);
    } else {
      for (std::size_t j = 0; j < wi.size(); ++j) wi[j] = -(w.vel[j][0].z + w.vel[j + 1][0].z) / 2.0;
    }
    std::optional<UnitSolution> unit;
    if (m_.zero_alpha_limits && std::sin(alpha_) == 0.0) unit = unit_alpha_solution(w, nf);
    const double cr = c_.planform.root_chord;
    MomentReference ref{c_.reference.moment_x / cr, c_.reference.chord.value_or(cr) / cr};
    {
      PhaseTimer t(times_.loads_s);
      // The force's velocity relative to the bound vortex: + the rotation's.
      std::vector<Vec3> force_velocity;
      if (rotation_.active() && m_.potential_force_near_field)
        add_rotation_velocity(force_velocity = nf.bound_velocity, nf.le_points, rotation_);
      s_.loads = compute_loads(lat_, g_, s_.gamma, wi, alpha_, ref, m_, unit ? &*unit : nullptr,
                               !m_.potential_force_near_field ? std::span<const Vec3>()
                               : rotation_.active()           ? std::span<const Vec3>(force_velocity)
                                                              : std::span<const Vec3>(nf.bound_velocity));
    }
    edge_force_stage(w, unit ? &*unit : nullptr, ref);
    s_.wake_record = {c_.wake.model, ncount / 2, w.converged, residual_deg(w), relaxer_.ground_safeguard_nodes()};
    for (double v : {s_.loads.CL, s_.loads.CM, s_.loads.Kp, s_.loads.Kv, s_.loads.CD, s_.loads.CDi_trefftz,
                     s_.loads.Kv_se})
      if (!std::isfinite(v)) throw AnalysisError("non-finite load coefficient");
  }

  static double residual_deg(const WakePass& w) { return w.max_angle * 180.0 / kPi; }

 private:
  // Drag, far-field suction, kept chordwise force, side edge (suction.hpp):
  // the stage after compute_loads. The side edge needs the velocity induced
  // at the tip legs' midpoints (of the wake gamma was solved with).
  void edge_force_stage(const WakePass& w, const UnitSolution* unit, const MomentReference& ref) {
    EdgeForceInput in;
    in.trefftz = trefftz_plane(lat_, g_, s_.gamma, alpha_, images_.ground);
    if (unit) {
      in.unit_gamma = &unit->gamma;
      in.unit_cdi_trefftz = trefftz_plane(lat_, g_, unit->gamma, alpha_, images_.ground).CDi;
    }
    std::vector<Vec3> side_velocity, unit_side_velocity;
    if (m_.side_edge_vortex_lift && m_.leading_edge == LeadingEdge::sharp) {
      const std::vector<Vec3> pts = side_edge_points(lat_);
      const std::vector<int> none(pts.size(), -1);
      const Wake& wake = near_field() ? w.solved_wake : s_.wake;
      side_velocity = induced(wake, s_.gamma, pts, none);
      if (rotation_.active()) add_rotation_velocity(side_velocity, pts, rotation_);
      if (unit) unit_side_velocity = induced(wake, unit->gamma, pts, none);
    }
    in.side_edge_velocity = side_velocity;
    in.unit_side_edge_velocity = unit_side_velocity;
    PhaseTimer t(times_.loads_s);
    apply_edge_forces(s_.loads, lat_, g_, s_.gamma, alpha_, ref, m_, in);
  }

  // Velocities at the bound-vortex midpoints (the Kutta-Joukowski force
  // points), for the near-field suction and force.
  struct NearField {
    std::vector<Vec3> le_points;
    std::vector<int> le_strip;
    std::vector<Vec3> bound_velocity;  // induced at the bound-vortex midpoints
  };

  bool near_field() const {
    return m_.suction_from_near_field_thrust || m_.potential_force_near_field;
  }

  Eigen::VectorXd normal_rhs(double alpha) const {
    Eigen::VectorXd b(static_cast<Eigen::Index>(lat_.size()));
    for (std::size_t i = 0; i < lat_.size(); ++i)
      b(static_cast<Eigen::Index>(i)) = -(std::cos(alpha) * lat_.normal[i].x + std::sin(alpha) * lat_.normal[i].z);
    return b;
  }

  NearField near_field_velocities(const Wake& solved_wake) {
    NearField nf;
    for (std::size_t q = 0; q < lat_.size(); ++q) {
      nf.le_points.push_back(0.5 * (lat_.left[q] + lat_.right[q]));
      nf.le_strip.push_back(-1);
    }
    nf.bound_velocity = induced(solved_wake, s_.gamma, nf.le_points, nf.le_strip);
    return nf;
  }

  // Kp, Kv at sin a = 0 (Model::zero_alpha_limits): the circulation of unit
  // d(alpha) and its WI. Linearisation: d(rhs)/d(alpha) = cos(alpha - DELTS)
  // cos(DI).
  UnitSolution unit_alpha_solution(const WakePass& w, const NearField& nf) {
    Eigen::VectorXd drhs(rhs_.size());
    for (std::size_t i = 0; i < slopes_.size(); ++i)
      drhs(static_cast<Eigen::Index>(i)) =
          lat_.normal.empty() ? std::cos(alpha_ - slopes_[i]) * std::cos(di_)
                              : std::sin(alpha_) * lat_.normal[i].x - std::cos(alpha_) * lat_.normal[i].z;
    UnitSolution unit;
    SolveStatus us;
    if (fast_ && !cached_) {
      // The factorisation may belong to an earlier wake iteration: solve
      // with the current matrix (refinement, else a fresh factorisation).
      int steps = 0;
      unit.gamma = Eigen::VectorXd();
      us = local_solver_.refine(a_fast_, drhs, unit.gamma, steps);
      if (!us.ok) {
        us = local_solver_.factorize(a_fast_, true, reference_lu_backend());
        if (us.ok) us = local_solver_.solve(drhs, unit.gamma);
      }
    } else {
      us = solver_->solve(drhs, unit.gamma);
    }
    if (!us.ok) throw AnalysisError("unit-alpha solve: " + us.message);
    unit.wi.assign(static_cast<std::size_t>(lat_.nspan), 0.0);
    if (m_.suction_from_near_field_thrust) {
      unit.wi = mean_strip_downwash(lat_, unit.gamma, induced(w.solved_wake, unit.gamma, nf.le_points, nf.le_strip));
    } else {
      const StationVelocities v1 =
          stations(w.solved_wake.left.empty() ? s_.wake : w.solved_wake, unit.gamma, /*trailing_edge_only=*/true);
      for (std::size_t j = 0; j < unit.wi.size(); ++j) unit.wi[j] = -(v1[j][0].z + v1[j + 1][0].z) / 2.0;
    }
    return unit;
  }

  // trailing_edge_only: the reference computes only the stations [j][0]
  // (station_velocities_fast); the legacy path computes all, as the listing.
  StationVelocities stations(const Wake& w, const Eigen::VectorXd& gam, bool trailing_edge_only = false) {
    PhaseTimer t(times_.wake_velocities_s);
    return fast_ ? station_velocities_fast(lat_, w, images_, gam, m_.wake_velocity_all_bound_vortices, closure_, core_,
                                           wake_cut_, trailing_edge_only)
                 : station_velocities(lat_, w, images_, gam, m_.wake_velocity_all_bound_vortices, closure_);
  }

  std::vector<Vec3> induced(const Wake& w, const Eigen::VectorXd& gam, std::span<const Vec3> pts,
                            std::span<const int> ex) {
    PhaseTimer t(times_.loads_s);
    return fast_ ? induced_velocities_fast(lat_, w, images_, gam, closure_, pts, ex, wake_cut_)
                 : induced_velocities(lat_, w, images_, gam, closure_, pts, ex);
  }

  // Factor `a` into the cache entry (reusable) or the local solver; record
  // rcond and the factorisation time.
  const DenseSolver* factor(const Eigen::MatrixXd& a, int ncount) {
    DenseSolver& target = reusable_ ? cache_->add(op_.flap_deflections_deg).solver : local_solver_;
    {
      PhaseTimer t(times_.factorisation_s);
      // The reference equilibrates and uses the LAPACK back-end when built
      // (solver.hpp); the legacy variant keeps Eigen's LU, unscaled.
      const SolveStatus fs = target.factorize(a, fast_, fast_ ? reference_lu_backend() : LuBackend::eigen);
      if (!fs.ok) throw AnalysisError("solve at NCOUNT " + std::to_string(ncount) + ": " + fs.message);
      s_.rcond = fs.rcond;
    }
    ++times_.factorisations;
    if (reusable_) cache_->find(op_.flap_deflections_deg)->rcond = s_.rcond;
    return &target;
  }

  const Case& c_;
  const OperatingPoint& op_;
  const Model& m_;
  PointSolution& s_;
  const PlanformGeometry& g_;
  Lattice& lat_;
  PhaseTimes& times_;
  const double alpha_, di_;
  const ImageSet images_;
  const WakeClosure closure_;
  const PitchRotation rotation_;  // [derivatives] pitch_rate's solves (pitch_rate.hpp)
  const int ncmax_;
  WakeRelaxer relaxer_;
  FactorizationCache* const cache_;
  const bool reusable_;
  FactorizationCache::Entry* const cached_;
  const bool fast_;
  const double core_;
  const KernelCutoffs influence_cut_, wake_cut_;
  std::vector<double> slopes_, deltd_;
  Eigen::VectorXd rhs_;
  TraceOptions trace_;
  std::optional<InfluenceAssembler> assembler_;
  DenseSolver local_solver_;
  std::optional<FastInfluence> fast_assembler_;
  Eigen::MatrixXd a_fast_;
  const DenseSolver* solver_ = nullptr;  // of the last phase 1
};

}  // namespace

// The pipeline of one operating point: geometry, then wake passes (solve
// the circulation with the current wake, move the wake along the velocities
// it induces) until the wake converges or the pass cap is reached, then the
// loads of the last solve.
PointSolution solve_point(const Case& c, const OperatingPoint& op, FactorizationCache* cache,
                          const SolveObserver* observer, const WakePassObserver* wake_observer) {
  check_point(c, op);
  PointSolution s;
  build_geometry(c, op, s);
  PointPipeline pipeline(c, op, cache, s);
  for (int pass = 1;; ++pass) {
    const int ncount = 2 * pass - 1;  // the listing's NCOUNT: phase 1 odd, phase 2 even
    pipeline.solve_circulation(ncount);
    if (observer && *observer) (*observer)(pass, s.lattice, s.wake, s.gamma);
    const WakePass w = pipeline.relax_wake(ncount + 1);
    if (wake_observer && *wake_observer && c.wake.model == WakeModel::relaxed)
      (*wake_observer)(pass, PointPipeline::residual_deg(w), w.converged);
    if (w.converged || w.last) {
      pipeline.compute_point_loads(w, ncount + 1);
      return s;
    }
  }
}

Result analyze(const Case& c) { return analyze(c, AnalysisHooks{}); }

namespace {

// d(CL)/dx and d(CM)/dx per degree by the central difference of the solves
// at `lo` and `hi`, `h` degrees either side of the point; an InputError
// there (the wing touching the ground) gets `context` appended.
std::pair<double, double> central_difference(const Case& c, const OperatingPoint& lo, const OperatingPoint& hi,
                                             double h, FactorizationCache& cache, const std::string& context) {
  Loads l, u;
  try {
    l = solve_point(c, lo, &cache).loads;
    u = solve_point(c, hi, &cache).loads;
  } catch (const InputError& e) {
    throw InputError(e.what() + context);
  }
  return {(u.CL - l.CL) / (2.0 * h), (u.CM - l.CM) / (2.0 * h)};
}

// Central differences of CL and CM in alpha and in each flap deflection
// ([derivatives]), each from two more solves of the point.
Derivatives point_derivatives(const Case& c, const OperatingPoint& op, FactorizationCache& cache) {
  Derivatives d;
  if (c.derivatives.alpha) {
    const double h = c.derivatives.alpha_step_deg;
    OperatingPoint lo = op, hi = op;
    lo.alpha_deg -= h;
    hi.alpha_deg += h;
    std::ostringstream why;
    why << " (that alpha is the sweep point's alpha " << op.alpha_deg
        << " deg -/+ the derivative step [derivatives] alpha_step_deg = " << h
        << " deg; a smaller step or a larger h/b avoids it)";
    const auto [dcl, dcm] = central_difference(c, lo, hi, h, cache, why.str());
    d.dCL_dalpha_per_deg = dcl;
    d.dCM_dalpha_per_deg = dcm;
  }
  if (c.derivatives.flaps) {
    const double h = c.derivatives.flap_step_deg;
    for (std::size_t f = 0; f < c.flaps.size(); ++f) {
      OperatingPoint lo = op, hi = op;
      lo.flap_deflections_deg[f] -= h;
      hi.flap_deflections_deg[f] += h;
      std::ostringstream why;
      why << " (at the flap deflection -/+ the derivative step [derivatives] flap_step_deg = " << h << " deg of flap #"
          << f << ")";
      const auto [dcl, dcm] = central_difference(c, lo, hi, h, cache, why.str());
      d.dCL_ddelta_per_deg.push_back(dcl);
      d.dCM_ddelta_per_deg.push_back(dcm);
    }
  }
  if (c.derivatives.pitch_rate) {
    // Per unit qhat (AVL's CLq, Cmq): the loads are smooth in qhat, the
    // central difference's error O(step^2) (pitch_rate.hpp).
    const double h = c.derivatives.pitch_rate_step;
    OperatingPoint lo = op, hi = op;
    lo.pitch_rate_qhat -= h;
    hi.pitch_rate_qhat += h;
    const auto [dcl, dcm] = central_difference(
        c, lo, hi, h, cache, " (at the pitch rate qhat = -/+ [derivatives] pitch_rate_step)");
    d.dCL_dqhat = dcl;
    d.dCM_dqhat = dcm;
  }
  return d;
}

}  // namespace

Result analyze(const Case& c, const AnalysisHooks& hooks) {
  throw_if_invalid(c);
  Result r;
  r.variant = c.model.variant;
  r.geometry = geometry_summary(c);
  r.reference_area = r.geometry.area;
  r.reference_chord = c.reference.chord.value_or(c.planform.root_chord);
  r.moment_x = c.reference.moment_x;
  {
    const LatticeOptions l = effective_lattice(c);
    r.lattice = LatticeUsed{l.chordwise, l.spanwise, l.spacing, lattice_counts_defaulted(c)};
  }
  FactorizationCache cache;
  const std::vector<OperatingPoint> ops = operating_points(c);
  for (std::size_t index = 0; index < ops.size(); ++index) {
    if (hooks.select && !hooks.select(index)) continue;
    const OperatingPoint& op = ops[index];
    PointResult pr;
    pr.index = index;
    pr.point = op;
    SolveObserver observer;
    if (hooks.on_solve)
      observer = [&](int it, const Lattice& l, const Wake& w, const Eigen::VectorXd& g) {
        hooks.on_solve(index, it, l, w, g);
      };
    WakePassObserver wake_observer;
    if (hooks.on_wake_pass)
      wake_observer = [&](int pass, double residual_deg, bool converged) {
        hooks.on_wake_pass(index, pass, residual_deg, converged);
      };
    const PointSolution s = solve_point(c, op, &cache, &observer, &wake_observer);
    pr.loads = s.loads;
    pr.wake = s.wake_record;
    pr.rcond = s.rcond;
    if (c.derivatives.alpha || c.derivatives.flaps || c.derivatives.pitch_rate)
      pr.derivatives = point_derivatives(c, op, cache);
    if (hooks.on_point) hooks.on_point(pr);
    r.points.push_back(std::move(pr));
  }
  return r;
}

}  // namespace vlmfig
