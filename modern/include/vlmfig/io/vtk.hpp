// io/vtk.hpp - ParaView views of the lattice and the wake (`vlmfig run
// CASE.toml --vtk DIR [--vtk-every-iteration]`), as VTK XML PolyData
// (.vtp, ASCII) and a .pvd collection.
//
// Coordinates: body axes of analysis.hpp (x aft from the apex along the root
// chord, y starboard, z up) in the case's length unit (root chords times
// planform.root_chord). The solver models the starboard half; with
// VtkViewOptions::mirror the port half is written too (y -> -y), so every
// count below doubles.
//
// Files per sweep point n (4-digit index in the case's sweep order) and
// solve iteration m (2 digits, only with every_iteration):
//   pNNNN[_itMM]_lattice.vtp  panels as quads (nchord*nspan per half); cell
//       data circulation (the panel's Gamma: PointSolution::gamma at the
//       flat index k + nchord*i, nondimensional as solved), strip_circulation
//       (G_j, the strip's sum), flap_id (0: no flap, f+1: [[flaps]] entry f
//       moves the panel), chordwise (k), strip (i), side (0 starboard, 1
//       port mirror), dzdx (control-point slope)
//   pNNNN[_itMM]_control.vtp  control points as vertices; point data
//       circulation, flap_id, side
//   pNNNN[_itMM]_wake.vtp     trailing wake lines as polylines (trailing-edge
//       point then the NWAKE+1 nodes): per strip a left and a right line;
//       in ground effect also their ground images; cell data strip, edge
//       (0 left line, 1 right line), side, image (0 real, 1 ground image)
//   pNNNN.pvd                 (every_iteration) the iterations of point n,
//       timestep = iteration
//   views.pvd                 the final frame of every point, timestep =
//       sweep index
// Panel corners are rebuilt from the bound-vortex ends (at the quarter of
// each panel) and the strip's trailing-edge points: c_n = TE,
// c_k = (b_k - c_(k+1)/4) / (3/4); exact for the undeflected lattice, and
// following the deflected bound vortices on flaps.
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "vlmfig/analysis.hpp"
#include "vlmfig/images.hpp"
#include "vlmfig/lattice.hpp"
#include "vlmfig/wake.hpp"

namespace vlmfig::io {

struct VtkViewOptions {
  bool every_iteration = false;
  bool mirror = true;  // also write the port half
};

// Per lattice flat index: 0, or f+1 when deflecting [[flaps]] entry f moves
// that panel's control point (found with deflect_flaps itself).
std::vector<int> flap_panel_ids(const Case& c);

// `scale` multiplies every coordinate (root chords -> case units).
std::string vtp_lattice(const Lattice& lat, const Eigen::VectorXd& gamma, const std::vector<int>& flap_id,
                        double scale, bool mirror, const std::string& comment = "");
std::string vtp_control_points(const Lattice& lat, const Eigen::VectorXd& gamma, const std::vector<int>& flap_id,
                               double scale, bool mirror, const std::string& comment = "");
std::string vtp_wake(const Wake& wake, const GroundPlane* ground, double scale, bool mirror,
                     const std::string& comment = "");

struct PvdEntry {
  double timestep = 0.0;
  int part = 0;
  std::string file;  // relative to the .pvd
};
std::string pvd_collection(const std::vector<PvdEntry>& entries);

// Collects frames from AnalysisHooks::on_solve and writes the files (each
// atomically) into `dir`. The constructor creates `dir` and checks it is
// writable (throws std::runtime_error naming it), before any computation.
class VtkViews {
 public:
  VtkViews(const Case& c, std::filesystem::path dir, VtkViewOptions opt = {});
  void on_solve(std::size_t index, int iteration, const Lattice& lat, const Wake& wake, const Eigen::VectorXd& gamma);
  // Writes the pending final frames and the .pvd files; returns every file
  // written, in order.
  std::vector<std::filesystem::path> finish();
  // Same, after re-solving (solve_point) every point of `r` that never
  // reached on_solve (resumed from a journal, or computed by another solver).
  std::vector<std::filesystem::path> finish(const Result& r);

 private:
  struct Frame {
    std::size_t index = 0;
    int iteration = 0;
    Lattice lattice;
    Wake wake;
    Eigen::VectorXd gamma;
  };
  void write_frame(const Frame& f, bool final_frame);
  void flush();
  std::string stem(std::size_t index, int iteration) const;

  const Case& case_;
  std::filesystem::path dir_;
  VtkViewOptions opt_;
  std::vector<OperatingPoint> ops_;
  std::vector<int> flap_id_;
  double span_rc_ = 0.0;  // span in root chords
  std::optional<Frame> pending_;
  std::map<std::size_t, std::vector<PvdEntry>> iterations_;  // every_iteration
  std::vector<PvdEntry> finals_;
  std::vector<std::filesystem::path> written_;
  std::vector<bool> seen_;
};

// Re-solves every point of `r` (by its index) with solve_point and writes
// the views; for results computed without the hook.
std::vector<std::filesystem::path> write_vtk_views(const Case& c, const Result& r, const std::filesystem::path& dir,
                                                   VtkViewOptions opt = {});

}  // namespace vlmfig::io
