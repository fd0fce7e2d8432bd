// pitch_rate.hpp - the quasi-steady pitch rotation and the flight path
// (issue 28; docs/pitch-rate.md).
//
// Pitch rotation. A wing pitching nose-up at the rate q about the reference
// point r0 = (x0, 0, z0) (x0 = [reference] moment_x, z0 = 0: the root chord
// plane) moves its point p with omega x (p - r0), omega = (0, q, 0) in the
// body axes (x aft, y starboard, z up: right-handed, nose-up is +y). The
// air's velocity relative to the point is
//   V_rel(p) = V_inf - omega x (p - r0) = V_inf + q (-(z - z0), 0, x - x0)
// (an aft point moves down, so the air comes up at it). Lengths in root
// chords, V = 1: q = 2 qhat / c_ref, c_ref in root chords (qhat = q c_ref /
// (2 V), AVL's convention; CLq, Cmq are d/dqhat). The rotation term enters:
//   - every control point's boundary condition, b_i = -V_rel(p_i) . n_i with
//     the normal the influence matrix uses;
//   - the Kutta-Joukowski force at every bound vortex, F = Gamma (V_rel + v)
//     x l (and at the side-edge legs);
//   - the wake's tracing (a relaxed wake leaves along V_rel + v: the flow is
//     steady in the body frame of a steady pull-up).
// In ground effect the image system is the mirror of the moving wing: its
// vortices are the mirrored vortices with the opposite circulation, so the
// image moves (rotates) the opposite way without a term of its own; the
// ground stays where it is at that instant (quasi-steady: the height's rate
// of change is the flight path's, below).
//
// Flight path. A wing on the flight-path angle gamma (positive climbing)
// at the angle of attack alpha has the pitch attitude theta = alpha + gamma
// to the ground: the ground plane is inclined at theta to the chord, the
// free stream (along which the wake leaves) at alpha. So a descending wing
// (gamma < 0) leaves its wake along its own (descending) path, i.e. above
// the ground-parallel line from its trailing edge; the image follows the
// ground. The rate of climb is hdot / V = sin(gamma) (a sink rate -sin(gamma)).
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "vlmfig/case.hpp"
#include "vlmfig/lattice.hpp"
#include "vlmfig/vec3.hpp"
#include "vlmfig/wake.hpp"

namespace vlmfig {

struct PitchRotation {
  double q = 0.0;   // rad per (root chord / V): 2 qhat / c_ref
  double x0 = 0.0;  // rotation point, root chords
  double z0 = 0.0;
  bool active() const noexcept { return q != 0.0; }
};

// The rotation of qhat about (x = moment_x, z = 0), with c_ref = [reference]
// chord (default the root chord), in the case's root chords.
PitchRotation pitch_rotation(const Case& c, double qhat) noexcept;

// The air's velocity relative to point p from the rotation alone,
// -omega x (p - r0) = q (-(z - z0), 0, x - x0).
Vec3 rotation_velocity(const PitchRotation& r, Vec3 p) noexcept;

// b_i -= V_rot(control_i) . n_i: the rotation's part of the right-hand
// side, with the normals the influence matrix uses (the lattice's, else the
// listing's (cos DI sin d, sin DI cos d, -cos DI cos d) from the slope
// d = slopes[i] and the dihedral DI).
void add_rotation_rhs(Eigen::VectorXd& b, const Lattice& lat, std::span<const double> slopes_rad,
                      double dihedral_rad, const PitchRotation& r);

// v[i] += V_rot(pts[i]).
void add_rotation_velocity(std::span<Vec3> v, std::span<const Vec3> pts, const PitchRotation& r);

// The wake stations' velocities (wake.hpp StationVelocities: station j <
// nspan the left line of strip j, station nspan the right line of the last
// strip; point 0 the trailing edge, point k node k) plus V_rot there.
void add_rotation_to_stations(StationVelocities& vel, const Wake& w, const PitchRotation& r);

// The ground plane's inclination to the chord: theta = alpha + gamma.
double ground_inclination_rad(const Case& c, double alpha_rad) noexcept;

// The rules of [flight] flight_path_deg and [derivatives] pitch_rate /
// pitch_rate_step (called by validate()).
void validate_motion(const Case& c, const std::function<void(std::string, std::string, std::string)>& bad);

}  // namespace vlmfig
