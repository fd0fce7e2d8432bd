// report/sim.hpp - runs of the three engines the validation compares:
//   port      the Fortran port (build/bin/vlmfig-legacy, through io::run_fortran)
//   legacy    the modern solver, legacy variant (all quirks kept)
//   reference the modern solver, reference variant (every correction on),
//             "not available" while validate() refuses it.
// A Spec is one wing/lattice/wake set-up with a sweep of points; a Runner
// caches results by Spec::key(), can collect the Specs a computation needs
// (dry run) and then run them concurrently. Results do not depend on the
// order or the number of threads.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "vlmfig/analysis.hpp"
#include "vlmfig/case.hpp"

namespace vlmfig::report {

enum class Engine { port, legacy, reference };
std::string engine_name(Engine e);

struct Spec {
  double le_sweep_deg = 70.0;
  double te_sweep_deg = 0.0;
  std::optional<double> notch_chord;
  double dihedral_deg = 0.0;
  int chordwise = 5, spanwise = 4;
  Spacing spacing = Spacing::uniform;
  // Unset: the engine's variant default (case.hpp: legacy 10 nodes x 0.2,
  // cap 10; reference 10 nodes x 0.1, cap 60).
  std::optional<int> wake_nodes;
  std::optional<double> wake_spacing;
  WakeModel wake = WakeModel::relaxed;
  std::optional<int> max_iterations;
  std::vector<double> alpha_deg;
  std::vector<double> heights;        // empty: free air
  bool te_flap = false;               // DATA.FOR flap: hinge (0.88, 0)-(0.88, 0.3203)
  // With te_flap: AVL's flap instead, full span, hinge at 88 % of the local
  // chord, (0.88, 0)-(0.88 + 0.12 * 0.95, 0.95 s) (validation_data/avl_3p40_delta70).
  bool flap_hinge_local_chord = false;
  std::vector<double> flap_deg{0.0};  // used when te_flap
  // Set: a flat rectangular wing of this aspect ratio (trapezoid, span = A,
  // both chords 1) instead of the delta family (Lamar & Gloss Table III).
  std::optional<double> rectangle_aspect_ratio;
  // Model switches flipped relative to the engine's preset (effect tables).
  std::vector<std::string> flip_switches;

  std::string key() const;
  Case to_case(Engine e) const;
};

struct Outcome {
  double alpha_deg = 0.0;
  std::optional<double> height_over_span;
  double flap_deg = 0.0;
  Loads loads;  // strips empty
  WakeConvergence wake;
  GeometrySummary geometry;
  bool ok = false;
  std::string error;
};

// Delta wing leading-edge sweep for aspect ratio A (tan sweep = 4/A), deg.
double delta_sweep_deg(double aspect_ratio);

// True when the modern solver accepts the reference variant (validate()).
bool reference_available();
// Why not, when it is not available (the validate() message).
std::string reference_unavailable_reason();

class Runner {
 public:
  explicit Runner(std::filesystem::path legacy_exe, int threads = 0);

  // Collect mode: get() records the Spec and returns placeholder outcomes
  // (ok = false, zeros) of the right count.
  void set_collect(bool on) { collect_ = on; }
  bool collecting() const { return collect_; }
  // Runs every recorded Spec not yet cached, concurrently.
  void run_pending();

  const std::vector<Outcome>& get(Engine e, const Spec& s);
  bool available(Engine e) const;
  const std::filesystem::path& legacy_exe() const { return exe_; }

 private:
  std::vector<Outcome> compute(Engine e, const Spec& s) const;
  std::filesystem::path exe_;
  int threads_;
  bool collect_ = false;
  std::map<std::string, std::vector<Outcome>> cache_;
  std::map<std::string, std::pair<Engine, Spec>> pending_;
  std::map<std::string, std::vector<Outcome>> placeholders_;
};

}  // namespace vlmfig::report
