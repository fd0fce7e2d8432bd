// images.hpp - symmetry and ground images as transformations of segment sets.
//
// BIGSUB's ILOC loop (NASA CR-185572, App. B):
//   ILOC = 1  real right half wing
//   ILOC = 2  left half wing: y -> -y, endpoints swapped
//   ILOC = 3  ground image of the right half: endpoints swapped, ground map
//   ILOC = 4  ground image of the left half: y -> -y, ground map (the two
//             swaps cancel)
// Ground map (legacy, listing):   x' = XSEC - R cos 2a
//                                 z' = -z - R sin 2a cos 2a
// Ground map (exact mirror in the ground plane through (XSEC, 0, 0) with
// tangent (cos a, 0, sin a)):     x' = XSEC - R cos 2a + z sin 2a
//                                 z' = -R sin 2a - z cos 2a
// with R = (1 - x) + SECDIS, SECDIS = h / sin a, XSEC = 1 + SECDIS
// (lengths in root chords, root trailing edge at x = 1).
// The exact mirror is evaluated without SECDIS (QUIRKS.md Q2: finite at
// alpha = 0): with the ground normal n = (-sin a, 0, cos a) (pointing up,
// away from the ground) and the ground point p0 = (1, 0, 0) - h n below the
// root trailing edge,  p' = p - 2 (n . (p - p0)) n.  Both forms are the same
// reflection for sin a != 0 (images_test, reference_ground_test).
#pragma once

#include <array>
#include <cstddef>
#include <optional>

#include "vlmfig/kernels.hpp"

namespace vlmfig {

struct GroundPlane {
  double alpha_rad = 0.0;
  double secdis = 0.0;  // distance along the chord line from root TE to ground
  double x_intersection = 1.0;  // XSEC
  bool exact = false;           // true: exact mirror; false: listing formula
  double cos2a = 1.0;           // DCOS(2.*ALPHA), evaluated once
  double sin2a = 0.0;           // DSIN(2.*ALPHA)
  double height = 0.0;          // h: distance of the root TE from the ground
  Vec3 normal{0.0, 0.0, 1.0};   // unit ground normal, pointing away from the ground
};

// Signed distance of p from the ground plane (positive on the wing's side).
double height_above_ground(Vec3 p, const GroundPlane& g) noexcept;

// Height h (root chords) is measured at the root trailing edge (x = 1).
GroundPlane make_ground_plane(double height, double alpha_rad, bool exact) noexcept;

Vec3 ground_map(Vec3 p, const GroundPlane& g) noexcept;
Segment mirror_left(const Segment& s) noexcept;
Segment ground_image(const Segment& s, const GroundPlane& g) noexcept;

struct ImageSet {
  bool left_mirror = true;            // ILOC = 2
  std::optional<GroundPlane> ground;  // ILOC = 3, 4
  std::size_t count() const noexcept { return ground ? 4 : (left_mirror ? 2 : 1); }
};

// The images of one segment in BIGSUB's ILOC order; only the first
// images.count() entries are meaningful.
std::array<Segment, 4> images_of(const Segment& s, const ImageSet& images) noexcept;

// Velocity at p of a unit-circulation segment and all its images.
Vec3 imaged_segment_velocity(const Segment& s, Vec3 p, const ImageSet& images,
                             KernelCutoffs cut) noexcept;

}  // namespace vlmfig
