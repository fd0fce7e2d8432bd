// wake.hpp - flat wake; relaxation; convergence record.
//
// Source: ZWAKEIN of NASA CR-185572, App. B. Each strip i has a left and a
// right trailing line; each line has NWAKE+1 nodes behind its trailing-edge
// point, initially at x_TE + WAKDEL*k with the TE's y and z. Velocities are
// evaluated at NSPAN+1 stations: station j < NSPAN is the left line of strip
// j, station NSPAN the right line of the last strip; point 0 of a station is
// the trailing-edge point, point k (1..NWAKE) wake node k. Left line i is
// moved with station i, right line i with station i+1.
#pragma once

#include <string_view>
#include <vector>

#include "vlmfig/case.hpp"
#include "vlmfig/lattice.hpp"
#include "vlmfig/vec3.hpp"

namespace vlmfig {

struct WakeLine {
  Vec3 te;                      // trailing-edge point (fixed)
  std::vector<Vec3> nodes;      // nodes 1..NWAKE+1 (index k-1)
  std::vector<Vec3> original;   // their flat positions (XOWL ...)
};

struct Wake {
  std::vector<WakeLine> left;   // per strip
  std::vector<WakeLine> right;  // per strip
  double spacing = 0.2;         // WAKDEL
};

// ZWAKEIN, NCOUNT = 0: nodes at x_TE + spacing*k in the chord plane, or
// (dz_dx != 0, Model::flat_wake_along_freestream) rising with slope dz_dx
// = tan(alpha): along the free stream, parallel to the ground.
Wake make_flat_wake(const Lattice& lat, int nodes, double spacing, double dz_dx = 0.0);

struct GroundPlane;

// Options of the reference (traced) relaxation; ignored by the listing's
// one-step displacement.
struct TraceOptions {
  // Node k = node k-1 + relaxation-weighted step of length `spacing` along
  // the local velocity direction (arc-length steps: no division by the x
  // velocity, so reversed or vertical local flow cannot blow a node away).
  bool arc_length = false;
  // Under-relaxation of the step direction: d = normalise(d_old +
  // relaxation * (d_velocity - d_old)); node k = node k-1 + spacing * d
  // (relaxing positions instead breaks the arc-length structure and was
  // found to stall the reference iteration: docs/performance.md).
  double relaxation = 1.0;
  // Ground plane: a traced node may not come closer to the ground than
  // half the height of the node upstream of it (the image system makes the
  // ground a stream surface, so a streamline can only approach it
  // asymptotically; the finite step can overshoot).
  const GroundPlane* ground = nullptr;
};

// Induced velocity (no freestream) at station j, point l.
using StationVelocities = std::vector<std::vector<Vec3>>;

struct WakeConvergence {
  WakeModel model = WakeModel::relaxed;
  int iterations = 0;         // number of solves (NCOUNT / 2)
  bool converged = false;
  double residual_deg = 0.0;  // largest node angle of the last pass
  // Nodes the ground safeguard (TraceOptions::ground) held off the ground
  // in the last pass: nonzero means the traced streamline would have
  // crossed the ground within one step; such a node's angle (measured
  // against the unsafeguarded direction) keeps the wake unconverged.
  int ground_safeguard_nodes = 0;
};

std::string_view to_string(WakeModel m) noexcept;

// One ZWAKEIN phase-2 pass: measure angles on the current geometry, move
// the nodes, update sticky per-node flags. Returns the largest angle (rad).
class WakeRelaxer {
 public:
  WakeRelaxer(int nspan, int nodes, double tolerance_rad);
  // `check` = NCOUNT < NCMAX. Returns true when the listing's termination
  // test passes in this pass (all sticky flags set, tested at the last node).
  // all_nodes: Model::wake_convergence_all_nodes.
  bool pass(Wake& wake, const StationVelocities& vel, double alpha_rad, bool traced, bool check,
            double& max_angle_rad, bool all_nodes = false, const TraceOptions& trace = {});
  // Nodes the ground safeguard moved in the last pass.
  int ground_safeguard_nodes() const noexcept { return held_; }

 private:
  int nspan_;
  int nodes1_;  // NWAKE + 1
  double cod_;
  std::vector<int> nodel_, noder_;
  int held_ = 0;
};

}  // namespace vlmfig
