// pitch_rate.cpp - see pitch_rate.hpp.
#include "vlmfig/pitch_rate.hpp"

#include <cmath>
#include <numbers>

namespace vlmfig {

PitchRotation pitch_rotation(const Case& c, double qhat) noexcept {
  const double cr = c.planform.root_chord;
  const double c_ref = c.reference.chord.value_or(cr) / cr;
  return {2.0 * qhat / c_ref, c.reference.moment_x / cr, 0.0};
}

Vec3 rotation_velocity(const PitchRotation& r, Vec3 p) noexcept {
  return {-r.q * (p.z - r.z0), 0.0, r.q * (p.x - r.x0)};
}

void add_rotation_rhs(Eigen::VectorXd& b, const Lattice& lat, std::span<const double> slopes_rad,
                      double dihedral_rad, const PitchRotation& r) {
  for (std::size_t i = 0; i < lat.size(); ++i) {
    const double d = slopes_rad[i];
    const Vec3 n = lat.normal.empty() ? Vec3{std::cos(dihedral_rad) * std::sin(d), std::sin(dihedral_rad) * std::cos(d),
                                             -std::cos(dihedral_rad) * std::cos(d)}
                                      : lat.normal[i];
    b(static_cast<Eigen::Index>(i)) -= dot(rotation_velocity(r, lat.control[i]), n);
  }
}

void add_rotation_velocity(std::span<Vec3> v, std::span<const Vec3> pts, const PitchRotation& r) {
  for (std::size_t i = 0; i < v.size() && i < pts.size(); ++i) v[i] += rotation_velocity(r, pts[i]);
}

void add_rotation_to_stations(StationVelocities& vel, const Wake& w, const PitchRotation& r) {
  const std::size_t ns = w.left.size();
  for (std::size_t j = 0; j < vel.size() && ns > 0; ++j) {
    const WakeLine& line = j < ns ? w.left[j] : w.right[ns - 1];
    for (std::size_t l = 0; l < vel[j].size(); ++l)
      vel[j][l] += rotation_velocity(r, l == 0 ? line.te : line.nodes[l - 1]);
  }
}

double ground_inclination_rad(const Case& c, double alpha_rad) noexcept {
  return alpha_rad + (std::numbers::pi / 180.0) * c.flight.flight_path_deg;
}

void validate_motion(const Case& c, const std::function<void(std::string, std::string, std::string)>& bad) {
  const double g = c.flight.flight_path_deg;
  if (!std::isfinite(g) || !(std::fabs(g) < 90.0))
    bad("flight.flight_path_deg", format_number(g), "must be finite with |gamma| < 90 degrees");
  else if (g != 0.0 && c.model.variant == Variant::legacy)
    bad("flight.flight_path_deg", format_number(g),
        "must be 0 in the legacy variant (the 1990 program's ground is parallel to the flight path); use "
        "[model] variant = \"reference\"");
  else if (g != 0.0 && c.method == Method::lifting_line)
    bad("flight.flight_path_deg", format_number(g),
        "must be 0 with [model] method = \"lifting_line\" (the flight path is the vortex lattice's)");
  const double s = c.derivatives.pitch_rate_step;
  // qhat of a landing flare is O(0.01); 0.1 is a pull-up of 0.2 V / c_ref
  // rad/s, beyond which the quasi-steady linearisation means nothing.
  if (!(s > 0.0 && s <= 0.1))
    bad("derivatives.pitch_rate_step", format_number(s), "must be within (0, 0.1] (qhat = q c_ref / (2 V))");
  if (c.derivatives.pitch_rate && c.model.variant == Variant::legacy)
    bad("derivatives.pitch_rate", "true",
        "the legacy variant (the 1990 program) has no pitch rate; use [model] variant = \"reference\"");
  else if (c.derivatives.pitch_rate && c.method == Method::lifting_line)
    bad("derivatives.pitch_rate", "true",
        "not available with [model] method = \"lifting_line\" (the pitch rate is the vortex lattice's)");
}

}  // namespace vlmfig
