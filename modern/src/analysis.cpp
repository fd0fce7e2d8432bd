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

#include "vlmfig/images.hpp"
#include "vlmfig/influence.hpp"
#include "vlmfig/solver.hpp"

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

PointSolution solve_point(const Case& c, const OperatingPoint& op, FactorizationCache* cache,
                          const SolveObserver* observer) {
  throw_if_invalid(c);
  if (op.flap_deflections_deg.size() != c.flaps.size())
    throw AnalysisError("operating point has " + std::to_string(op.flap_deflections_deg.size()) +
                        " flap deflections for " + std::to_string(c.flaps.size()) + " flaps");
  const Model& m = c.model;
  const double cr = c.planform.root_chord;
  PointSolution s;
  s.planform = planform_of(c);
  const PlanformGeometry& g = s.planform;
  LatticeOptions lattice_options = c.lattice;
  lattice_options.glauert_midpoint_control = m.cosine_control_points_glauert;
  s.lattice = build_lattice(g, lattice_options);
  apply_surface(s.lattice, g, c.surface);  // ZWINGIN + SLOPE: camber and twist, before the flaps
  std::vector<FlapInput> flaps;
  for (std::size_t f = 0; f < c.flaps.size(); ++f) {
    const Flap& fl = c.flaps[f];
    flaps.push_back({fl.edge, fl.hinge[0][0] / cr, fl.hinge[0][1] / cr, fl.hinge[1][0] / cr, fl.hinge[1][1] / cr,
                     (kPi / 180.0) * op.flap_deflections_deg[f]});
  }
  deflect_flaps(s.lattice, g, flaps, m);
  Lattice& lat = s.lattice;

  const double alpha = (kPi / 180.0) * op.alpha_deg;
  const double di = g.dihedral_rad;
  ImageSet images;
  if (op.height_over_span) {
    // Every point of the (cambered, flapped) wing must be above the ground:
    // height above the plane through h below the root TE, inclined at alpha,
    // is h + (1 - x) sin a + z cos a. The minimum h/b is given in the error.
    double h_min = -std::numeric_limits<double>::infinity();
    auto need = [&](const Vec3& q) { h_min = std::max(h_min, (q.x - 1.0) * std::sin(alpha) - q.z * std::cos(alpha)); };
    for (std::size_t n = 0; n < lat.size(); ++n) {
      need(lat.control[n]);
      need(lat.left[n]);
      need(lat.right[n]);
    }
    for (const Vec3& q : lat.te_left) need(q);
    for (const Vec3& q : lat.te_right) need(q);
    need({1.0 + g.trailing_edge_extra(g.semi_span), g.semi_span, 0.0});  // tip trailing edge
    if (!(*op.height_over_span * g.span > h_min)) {
      std::ostringstream msg;
      msg.precision(6);
      msg << "flight.height_over_span = " << *op.height_over_span << " puts part of the wing at or below the ground at"
          << " alpha = " << op.alpha_deg << " deg: the minimum h/b for this planform, flaps and alpha is "
          << h_min / g.span;
      throw InputError(msg.str());
    }
    // GEOM: HOVB = HOVB*BCROP (height at the root TE), SECDIS = HOVB/sin a.
    images.ground = make_ground_plane(*op.height_over_span * g.span, alpha, m.exact_ground_image);
  }
  // The semi-infinite closure runs along the free stream; a flat wake in
  // the chord plane is closed in the chord plane (its legs stay straight).
  const bool chord_plane = c.wake.model == WakeModel::flat && !m.flat_wake_along_freestream;
  const WakeClosure closure{m.wake_semi_infinite,
                            chord_plane && m.wake_semi_infinite ? Vec3{1.0, 0.0, 0.0}
                                                                : Vec3{std::cos(alpha), 0.0, std::sin(alpha)}};
  const double wakdel = wake_node_spacing(c) / cr;
  s.wake = make_flat_wake(lat, c.wake.nodes, wakdel, m.flat_wake_along_freestream ? std::tan(alpha) : 0.0);

  // CNDNS2: DELTS = atan(DZDX); DELTD is zero for the first assembly (legacy).
  std::vector<double> slopes(lat.size());
  for (std::size_t i = 0; i < lat.size(); ++i) slopes[i] = std::atan(lat.dzdx[i]);
  std::vector<double> deltd = m.first_pass_deflected_normals ? slopes : std::vector<double>(lat.size(), 0.0);
  const Eigen::VectorXd rhs = right_hand_side(slopes, alpha, di);

  // NCMAX: the listing's 19 = 2 * 10 - 1; a flat wake stops at NCOUNT = 2.
  const int ncmax = c.wake.model == WakeModel::flat ? 2 : 2 * wake_max_iterations(c) - 1;
  // COD = (PI/180.0)*.01 with a default-REAL literal.
  const double cod = (kPi / 180.0) * static_cast<double>(static_cast<float>(c.wake.tolerance_deg));
  WakeRelaxer relaxer(lat.nspan, c.wake.nodes, cod);
  // The matrix is alpha-independent for a flat wake in free air without an
  // alpha-dependent closure: reuse its factorisation across alphas.
  const bool reusable = cache && c.wake.model == WakeModel::flat && !images.ground && !closure.enabled;
  FactorizationCache::Entry* cached = reusable ? cache->find(op.flap_deflections_deg) : nullptr;
  std::optional<InfluenceAssembler> assembler;
  DenseSolver local_solver;
  // Reference fast path (influence.hpp, solver.hpp refine): wing part of the
  // matrix kept, factor once, later wake iterations by refinement.
  const bool fast = m.variant == Variant::reference;
  std::optional<FastInfluence> fast_assembler;
  Eigen::MatrixXd a_fast;
  const double core = m.wake_vortex_core ? c.wake.core_radius : 0.0;  // root chords
  // Model::kernel_cutoffs_relative (Q23): scale-free kernel cut-offs.
  const KernelCutoffs influence_cut = m.kernel_cutoffs_relative ? kRelativeCutoffs : kInfluenceCutoffs;
  const KernelCutoffs wake_cut = m.kernel_cutoffs_relative ? kRelativeCutoffs : kWakeCutoffs;
  PhaseTimes& times = s.times;
  auto stations = [&](const Wake& w, const Eigen::VectorXd& gam) {
    PhaseTimer t(times.wake_velocities_s);
    return fast ? station_velocities_fast(lat, w, images, gam, m.wake_velocity_all_bound_vortices, closure, core,
                                          wake_cut)
                : station_velocities(lat, w, images, gam, m.wake_velocity_all_bound_vortices, closure);
  };
  auto induced_by = [&](const ImageSet& set, const Wake& w, const Eigen::VectorXd& gam, std::span<const Vec3> pts,
                        std::span<const int> ex) {
    PhaseTimer t(times.loads_s);
    return fast ? induced_velocities_fast(lat, w, set, gam, closure, pts, ex, wake_cut)
                : induced_velocities(lat, w, set, gam, closure, pts, ex);
  };
  auto induced = [&](const Wake& w, const Eigen::VectorXd& gam, std::span<const Vec3> pts, std::span<const int> ex) {
    return induced_by(images, w, gam, pts, ex);
  };

  // Reference tracing (Model::wake_traced_node_to_node): arc-length steps,
  // ground safeguard, full steps (TraceOptions::relaxation = 1).
  TraceOptions trace;
  trace.arc_length = m.wake_traced_node_to_node;
  trace.ground = images.ground ? &*images.ground : nullptr;

  // Factor `a` into the cache entry (reusable) or the local solver; record
  // rcond and the factorisation time.
  auto factor = [&](const Eigen::MatrixXd& a, int ncount) -> const DenseSolver* {
    DenseSolver& target = reusable ? cache->add(op.flap_deflections_deg).solver : local_solver;
    {
      PhaseTimer t(times.factorisation_s);
      const SolveStatus fs = target.factorize(a, fast);  // the reference equilibrates (solver.hpp)
      if (!fs.ok) throw AnalysisError("solve at NCOUNT " + std::to_string(ncount) + ": " + fs.message);
      s.rcond = fs.rcond;
    }
    ++times.factorisations;
    if (reusable) cache->find(op.flap_deflections_deg)->rcond = s.rcond;
    return &target;
  };

  int ncount = 0;
  for (;;) {
    // Phase 1.
    ++ncount;
    const DenseSolver* solver = &local_solver;
    if (cached) {
      solver = &cached->solver;
      s.rcond = cached->rcond;
    } else if (fast) {
      {
        PhaseTimer t(times.influence_s);
        if (!fast_assembler || !fast_assembler->matches(deltd)) {
          fast_assembler.emplace(lat, images, deltd, di, influence_cut);
          local_solver = DenseSolver{};  // new normals: factor again
        }
        fast_assembler->matrix(s.wake, closure, a_fast);
        // A flat wake is assembled once: free the kept wing part before the
        // LU copies the matrix (peak 2 N^2 doubles instead of 3).
        if (c.wake.model == WakeModel::flat) fast_assembler.reset();
      }
      bool refined = false;
      if (local_solver.factorized() && !reusable) {
        PhaseTimer t(times.solve_s);
        Eigen::VectorXd x = s.gamma;
        int steps = 0;
        if (local_solver.refine(a_fast, rhs, x, steps).ok) {
          s.gamma = std::move(x);
          refined = true;
        }
        times.refinement_steps += steps;
      }
      if (!refined) {
        solver = factor(a_fast, ncount);
        PhaseTimer t(times.solve_s);
        const SolveStatus ss = solver->solve(rhs, s.gamma);
        if (!ss.ok) throw AnalysisError("solve at NCOUNT " + std::to_string(ncount) + ": " + ss.message);
      }
    } else {
      if (!assembler) assembler.emplace(lat, images);
      Eigen::MatrixXd a;
      {
        PhaseTimer t(times.influence_s);
        a = assembler->matrix(s.wake, deltd, di, closure);
      }
      solver = factor(a, ncount);
    }
    deltd = slopes;
    if (cached || !fast) {
      PhaseTimer t(times.solve_s);
      const SolveStatus ss = solver->solve(rhs, s.gamma);
      if (!ss.ok) throw AnalysisError("solve at NCOUNT " + std::to_string(ncount) + ": " + ss.message);
    }
    if (observer && *observer) (*observer)((ncount + 1) / 2, lat, s.wake, s.gamma);
    // Phase 2.
    ++ncount;
    const StationVelocities vel = stations(s.wake, s.gamma);
    const bool check = ncount < ncmax;
    double max_angle = 0.0;
    // The loads belong to the wake gamma was solved with (before this move).
    const bool full_force = m.potential_force_near_field;
    const bool near_field = m.suction_from_near_field_thrust || full_force;
    const Wake solved_wake = near_field ? s.wake : Wake{};
    bool done = false;
    {
      PhaseTimer t(times.wake_update_s);
      done = relaxer.pass(s.wake, vel, alpha, m.wake_traced_node_to_node, check, max_angle,
                          m.wake_convergence_all_nodes, trace);
    }
    // No automatic under-relaxation: with the vortex core the full step
    // converges; relaxing (positions or directions) was measured to slow
    // the iteration down or stall it (docs/performance.md).
    if (done || !check) {
      std::vector<double> wi(static_cast<std::size_t>(lat.nspan));
      std::vector<Vec3> le_points;
      std::vector<int> le_strip;
      std::vector<Vec3> bound_velocity;  // induced at the bound-vortex midpoints
      if (near_field) {
        // Midpoints of the bound vortices (the Kutta-Joukowski force points).
        for (std::size_t q = 0; q < lat.size(); ++q) {
          le_points.push_back(0.5 * (lat.left[q] + lat.right[q]));
          le_strip.push_back(-1);
        }
        bound_velocity = induced(solved_wake, s.gamma, le_points, le_strip);
      }
      if (m.suction_from_near_field_thrust) {
        wi = mean_strip_downwash(lat, s.gamma, bound_velocity);
      } else {
        for (std::size_t j = 0; j < wi.size(); ++j) wi[j] = -(vel[j][0].z + vel[j + 1][0].z) / 2.0;
      }
      std::optional<UnitSolution> unit;
      if (m.zero_alpha_limits && std::sin(alpha) == 0.0) {
        // Linearisation: d(rhs)/d(alpha) = cos(alpha - DELTS) cos(DI).
        Eigen::VectorXd drhs(rhs.size());
        for (std::size_t i = 0; i < slopes.size(); ++i)
          drhs(static_cast<Eigen::Index>(i)) = std::cos(alpha - slopes[i]) * std::cos(di);
        unit.emplace();
        SolveStatus us;
        if (fast && !cached) {
          // The factorisation may belong to an earlier wake iteration: solve
          // with the current matrix (refinement, else a fresh factorisation).
          int steps = 0;
          unit->gamma = Eigen::VectorXd();
          us = local_solver.refine(a_fast, drhs, unit->gamma, steps);
          if (!us.ok) {
            us = local_solver.factorize(a_fast, true);
            if (us.ok) us = local_solver.solve(drhs, unit->gamma);
          }
        } else {
          us = solver->solve(drhs, unit->gamma);
        }
        if (!us.ok) throw AnalysisError("unit-alpha solve: " + us.message);
        unit->wi.assign(wi.size(), 0.0);
        if (m.suction_from_near_field_thrust) {
          unit->wi = mean_strip_downwash(lat, unit->gamma, induced(solved_wake, unit->gamma, le_points, le_strip));
        } else {
          const StationVelocities v1 = stations(solved_wake.left.empty() ? s.wake : solved_wake, unit->gamma);
          for (std::size_t j = 0; j < wi.size(); ++j) unit->wi[j] = -(v1[j][0].z + v1[j + 1][0].z) / 2.0;
        }
      }
      MomentReference ref{c.reference.moment_x / cr, c.reference.chord.value_or(cr) / cr};
      {
        PhaseTimer t(times.loads_s);
        s.loads = compute_loads(lat, g, s.gamma, wi, alpha, ref, m, unit ? &*unit : nullptr,
                                full_force ? std::span<const Vec3>(bound_velocity) : std::span<const Vec3>());
      }
      s.wake_record = {c.wake.model, ncount / 2, done, max_angle * 180.0 / kPi, relaxer.ground_safeguard_nodes()};
      for (double v : {s.loads.CL, s.loads.CM, s.loads.Kp, s.loads.Kv})
        if (!std::isfinite(v)) throw AnalysisError("non-finite load coefficient");
      return s;
    }
  }
}

Result analyze(const Case& c) { return analyze(c, AnalysisHooks{}); }

Result analyze(const Case& c, const AnalysisHooks& hooks) {
  throw_if_invalid(c);
  Result r;
  r.variant = c.model.variant;
  r.geometry = geometry_summary(c);
  r.reference_area = r.geometry.area;
  r.reference_chord = c.reference.chord.value_or(c.planform.root_chord);
  r.moment_x = c.reference.moment_x;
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
    const PointSolution s = solve_point(c, op, &cache, &observer);
    pr.loads = s.loads;
    pr.wake = s.wake_record;
    pr.rcond = s.rcond;
    if (c.derivatives.alpha || c.derivatives.flaps) {
      Derivatives d;
      if (c.derivatives.alpha) {
        const double h = c.derivatives.alpha_step_deg;
        OperatingPoint lo = op, hi = op;
        lo.alpha_deg -= h;
        hi.alpha_deg += h;
        Loads l, u;
        try {
          l = solve_point(c, lo, &cache).loads;
          u = solve_point(c, hi, &cache).loads;
        } catch (const InputError& e) {
          std::ostringstream os;
          os << e.what() << " (that alpha is the sweep point's alpha " << op.alpha_deg
             << " deg -/+ the derivative step [derivatives] alpha_step_deg = " << h
             << " deg; a smaller step or a larger h/b avoids it)";
          throw InputError(os.str());
        }
        d.dCL_dalpha_per_deg = (u.CL - l.CL) / (2.0 * h);
        d.dCM_dalpha_per_deg = (u.CM - l.CM) / (2.0 * h);
      }
      if (c.derivatives.flaps) {
        const double h = c.derivatives.flap_step_deg;
        for (std::size_t f = 0; f < c.flaps.size(); ++f) {
          OperatingPoint lo = op, hi = op;
          lo.flap_deflections_deg[f] -= h;
          hi.flap_deflections_deg[f] += h;
          Loads l, u;
          try {
            l = solve_point(c, lo, &cache).loads;
            u = solve_point(c, hi, &cache).loads;
          } catch (const InputError& e) {
            std::ostringstream os;
            os << e.what() << " (at the flap deflection -/+ the derivative step [derivatives] flap_step_deg = " << h
               << " deg of flap #" << f << ")";
            throw InputError(os.str());
          }
          d.dCL_ddelta_per_deg.push_back((u.CL - l.CL) / (2.0 * h));
          d.dCM_ddelta_per_deg.push_back((u.CM - l.CM) / (2.0 * h));
        }
      }
      pr.derivatives = d;
    }
    if (hooks.on_point) hooks.on_point(pr);
    r.points.push_back(std::move(pr));
  }
  return r;
}

}  // namespace vlmfig
