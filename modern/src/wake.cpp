// wake.cpp - ZWAKEIN.
#include "vlmfig/wake.hpp"

#include <algorithm>
#include <cmath>

#include "vlmfig/images.hpp"

namespace vlmfig {

std::string_view to_string(WakeModel m) noexcept { return m == WakeModel::flat ? "flat" : "relaxed"; }

Wake make_flat_wake(const Lattice& lat, int nodes, double spacing, double dz_dx) {
  Wake w;
  w.spacing = spacing;
  auto line = [&](Vec3 te) {
    WakeLine l;
    l.te = te;
    for (int k = 1; k <= nodes + 1; ++k) {
      // XWVLLF(K,I)=XTEL(I)+WAKDEL*FLOAT(K)
      const Vec3 p{te.x + spacing * static_cast<double>(k), te.y,
                   dz_dx == 0.0 ? te.z : te.z + dz_dx * spacing * static_cast<double>(k)};
      l.nodes.push_back(p);
      l.original.push_back(p);
    }
    return l;
  };
  for (int i = 0; i < lat.nspan; ++i) {
    w.left.push_back(line(lat.te_left[static_cast<std::size_t>(i)]));
    w.right.push_back(line(lat.te_right[static_cast<std::size_t>(i)]));
  }
  return w;
}

WakeRelaxer::WakeRelaxer(int nspan, int nodes, double tolerance_rad)
    : nspan_(nspan), nodes1_(nodes + 1), cod_(tolerance_rad),
      nodel_(static_cast<std::size_t>(nspan * (nodes + 1)), 0),
      noder_(static_cast<std::size_t>(nspan * (nodes + 1)), 0) {}

namespace {
double mag(Vec3 v) { return std::pow(v.x * v.x + v.y * v.y + v.z * v.z, .5); }

// One side of ZWAKEIN for node k (1-based) of `line`; returns the angle.
double move_node(WakeLine& line, int k, Vec3 induced,
                 double alpha, double wakdel, bool traced, const std::vector<Vec3>& old,
                 const TraceOptions& opt, int& held) {
  const std::size_t kk = static_cast<std::size_t>(k - 1);
  Vec3 vec1;
  if (traced) {
    const Vec3 prev_old = k == 1 ? line.te : old[kk - 1];
    vec1 = old[kk] - prev_old;
  } else {
    vec1 = line.nodes[kk] - (k == 1 ? line.te : line.original[kk - 1]);
  }
  Vec3 vec2{std::cos(alpha) + induced.x, induced.y, std::sin(alpha) + induced.z};
  const double v1mag = mag(vec1);
  const double v2mag = mag(vec2);
  vec2 = {vec2.x / v2mag, vec2.y / v2mag, vec2.z / v2mag};
  // Reference: the angle is measured against the local velocity direction,
  // before the ground safeguard: a node the safeguard holds off the ground
  // is not aligned with the flow, and the wake is not converged while any
  // is (the holds are counted, WakeConvergence::ground_safeguard_nodes).
  const Vec3 measure = vec2;
  if (traced && opt.arc_length) {
    const Vec3 prev_new = k == 1 ? line.te : line.nodes[kk - 1];
    bool held_full = false, held_relaxed = false;
    auto safeguarded = [&](Vec3 dir, bool& was_held) {
      Vec3 target = prev_new + wakdel * dir;
      if (opt.ground) {
        const double hp = height_above_ground(prev_new, *opt.ground);
        const double ht = height_above_ground(target, *opt.ground);
        if (ht < 0.5 * hp) {
          target += (0.5 * hp - ht) * opt.ground->normal;
          was_held = true;
        }
      }
      return target;
    };
    const Vec3 full = safeguarded(vec2, held_full);
    bool relaxed = false;
    // Under-relaxation of the step DIRECTION (not of the position): the
    // node stays one arc-length step from its moved upstream neighbour, so
    // the traced line keeps its node spacing while its direction turns by
    // the fraction `relaxation` towards the local velocity.
    Vec3 target = full;
    if (opt.relaxation < 1.0 && v1mag > 0.0) {
      const Vec3 d1{vec1.x / v1mag, vec1.y / v1mag, vec1.z / v1mag};
      const Vec3 d = d1 + opt.relaxation * (vec2 - d1);
      const double dm = std::sqrt(dot(d, d));
      if (dm > 0.0) {
        target = safeguarded({d.x / dm, d.y / dm, d.z / dm}, held_relaxed);
        relaxed = true;
      }
    }
    line.nodes[kk] = target;
    if (relaxed ? held_relaxed : held_full) ++held;
  } else if (traced) {
    const Vec3 prev_new = k == 1 ? line.te : line.nodes[kk - 1];
    line.nodes[kk] = {prev_new.x + wakdel, prev_new.y + vec2.y * wakdel / vec2.x,
                      prev_new.z + vec2.z * wakdel / vec2.x};
  } else {
    const Vec3 o = line.original[kk];
    line.nodes[kk] = {o.x, o.y + vec2.y * wakdel / vec2.x, o.z + vec2.z * wakdel / vec2.x};
  }
  double check = (vec1.x * measure.x + vec1.y * measure.y + vec1.z * measure.z) / v1mag;
  if (opt.arc_length) check = std::clamp(check, -1.0, 1.0);  // rounding above 1 is not an angle
  const double chek = std::fabs(1.0 - check);
  return chek < static_cast<double>(0.000000001f) ? 0.0 : std::acos(check);
}
}  // namespace

bool WakeRelaxer::pass(Wake& wake, const StationVelocities& vel, double alpha_rad, bool traced,
                       bool check, double& max_angle_rad, bool all_nodes, const TraceOptions& trace) {
  max_angle_rad = 0.0;
  held_ = 0;
  bool done = false;
  for (int i = 0; i < nspan_; ++i) {
    const std::size_t ii = static_cast<std::size_t>(i);
    const std::vector<Vec3> old_left = wake.left[ii].nodes;
    const std::vector<Vec3> old_right = wake.right[ii].nodes;
    for (int k = 1; k <= nodes1_; ++k) {
      const std::size_t l = static_cast<std::size_t>(k - 1);  // station point: TE or node k-1
      const double tl =
          move_node(wake.left[ii], k, vel[ii][l], alpha_rad, wake.spacing, traced, old_left, trace, held_);
      const double tr =
          move_node(wake.right[ii], k, vel[ii + 1][l], alpha_rad, wake.spacing, traced, old_right, trace, held_);
      max_angle_rad = std::max({max_angle_rad, std::fabs(tl), std::fabs(tr)});
      if (!check) continue;
      const std::size_t id = l + static_cast<std::size_t>(nodes1_) * ii;
      if (std::fabs(tl) < cod_) {
        nodel_[id] = 1;
        if (std::fabs(tr) < cod_) {
          noder_[id] = 1;
          if (k == nodes1_ && i == nspan_ - 1) {
            int suml = 0, sumr = 0;
            for (std::size_t n = 0; n < nodel_.size(); ++n) {
              suml += nodel_[n];
              sumr += noder_[n];
            }
            const int nsum = nodes1_ * nspan_;
            if (suml == nsum && sumr == nsum) done = true;
          }
        }
      }
    }
  }
  // Reference: the last allowed pass counts too (the listing's NCOUNT <
  // NCMAX gate only limits its sticky flags).
  if (all_nodes) return max_angle_rad < cod_;
  return done;
}

}  // namespace vlmfig
