// surface.hpp - camber and twist of the mean surface.
//
// The 1990 program takes a non-planar wing as z coordinates of every lattice
// point and slopes at the control points, typed in by hand (ZWINGIN, SLOPE;
// NASA CR-185572 App. A: "For non-planar wings, the slope at each control
// point must be entered manually"). Here the same z and dz/dx come from a
// function of the planform position: a parabolic mean line, a linear twist,
// and/or a table of z at (xi, eta) nodes, all summed.
//   xi  = (x - x_LE(y)) / c(y)    local chordwise fraction, 0 at the LE
//   eta = y / (b/2)               spanwise fraction
// Lengths in root chords. Applied before the flaps, as ZWINGIN/SLOPE run
// before FLAPLE/FLAPTE in TOO.FOR.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "vlmfig/lattice.hpp"
#include "vlmfig/surface_shape.hpp"
#include "vlmfig/planform.hpp"

namespace vlmfig {

struct SurfacePoint {
  double z = 0.0;     // root chords
  double dzdx = 0.0;  // slope along x
};

// z and dz/dx at local chordwise fraction xi, spanwise fraction eta, for a
// local chord c (root chords). Outside [0, 1] the table is held constant.
SurfacePoint surface_at(const SurfaceShape& s, double xi, double eta, double chord) noexcept;

// ZWINGIN + SLOPE: adds z to every point of the lattice (control points,
// bound-vortex ends, trailing-edge points) and dz/dx to the control-point
// slopes, with x_LE and the chord of the lattice's own planform functions.
void apply_surface(Lattice& lat, const PlanformGeometry& g, const SurfaceShape& s);

// Problems of a shape: (dotted TOML key, message).
std::vector<std::pair<std::string, std::string>> surface_issues(const SurfaceShape& s);

}  // namespace vlmfig
