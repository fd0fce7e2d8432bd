// report/sim.cpp - Spec -> Case, cached and concurrent runs of the engines.
#include "vlmfig/report/sim.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <numbers>
#include <thread>

#include "vlmfig/io/fortran_runner.hpp"

namespace vlmfig::report {

std::string engine_name(Engine e) {
  switch (e) {
    case Engine::port: return "port";
    case Engine::legacy: return "legacy variant";
    case Engine::reference: return "reference variant";
  }
  return "?";
}

double delta_sweep_deg(double a) { return std::atan(4.0 / a) * 180.0 / std::numbers::pi; }

namespace {
std::string g17(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
std::string list(const std::vector<double>& v) {
  std::string s = "[";
  for (double x : v) s += g17(x) + ",";
  return s + "]";
}
}  // namespace

std::string Spec::key() const {
  std::string k = "sw=" + g17(le_sweep_deg) + ";te=" + g17(te_sweep_deg) +
                  ";notch=" + (notch_chord ? g17(*notch_chord) : "-") + ";di=" + g17(dihedral_deg) +
                  ";lat=" + std::to_string(chordwise) + "x" + std::to_string(spanwise) +
                   (spacing == Spacing::cosine ? "c" : "u") + ";wake=" + (wake_nodes ? std::to_string(*wake_nodes) : "-") + "/" +
                  (wake_spacing ? g17(*wake_spacing) : "-") + (wake == WakeModel::flat ? "flat" : "relaxed") +
                  ";it=" + (max_iterations ? std::to_string(*max_iterations) : "-") + ";a=" + list(alpha_deg) + ";h=" + list(heights) +
                  ";flap=" + (te_flap ? list(flap_deg) + (flap_hinge_local_chord ? "local" : "") : "none") + ";flip=";
  for (const auto& f : flip_switches) k += f + ",";
  if (rectangle_aspect_ratio) k += ";rect=" + g17(*rectangle_aspect_ratio);
  return k;
}

Case Spec::to_case(Engine e) const {
  Case c;
  c.title = "validation run";
  c.planform.leading_edge_sweep_deg = {le_sweep_deg};
  c.planform.trailing_edge_sweep_deg = {te_sweep_deg};
  c.planform.notch_chord = notch_chord;
  c.planform.dihedral_deg = dihedral_deg;
  c.lattice.chordwise = chordwise;
  c.lattice.spanwise = spanwise;
  c.lattice.spacing = spacing;
  c.wake.model = wake;
  if (wake_nodes) c.wake.nodes = *wake_nodes;
  c.wake.node_spacing = wake_spacing;
  c.wake.max_iterations = max_iterations;
  c.flight.alpha_deg = alpha_deg;
  c.flight.height_over_span = heights;
  c.reference.chord = 1.0;
  if (rectangle_aspect_ratio) {
    c.planform.shape = PlanformKind::trapezoid;
    c.planform.span = *rectangle_aspect_ratio;
    c.planform.tip_chord = c.planform.root_chord;
    c.planform.leading_edge_sweep_deg = {0.0};
    c.planform.trailing_edge_sweep_deg = {0.0};
  }
  if (te_flap) {
    Flap f;
    f.edge = FlapEdge::trailing;
    const double semi_span = std::tan((90.0 - le_sweep_deg) * std::numbers::pi / 180.0);
    // AVL's hinge ends at 95 % of the semi-span (a hinge point must lie
    // inside the planform; the last 5 % carries 0.25 % of the area).
    f.hinge = flap_hinge_local_chord
                  ? std::array<std::array<double, 2>, 2>{{{0.88, 0.0}, {0.88 + 0.12 * 0.95, 0.95 * semi_span}}}
                                     : std::array<std::array<double, 2>, 2>{{{0.88, 0.0}, {0.88, 0.3203}}};
    f.deflection_deg = flap_deg;
    c.flaps.push_back(f);
  }
  c.model = model_preset(e == Engine::reference ? Variant::reference : Variant::legacy);
  for (const auto& name : flip_switches)
    for (const auto& s : model_switches())
      if (s.key == name) c.model.*(s.member) = !(c.model.*(s.member));
  return c;
}

namespace {
Case probe_reference_case() {
  Spec s;
  s.alpha_deg = {10.0};
  return s.to_case(Engine::reference);
}
}  // namespace

bool reference_available() { return validate(probe_reference_case()).empty(); }

std::string reference_unavailable_reason() {
  std::string out;
  for (const auto& i : validate(probe_reference_case())) out += (out.empty() ? "" : "; ") + i.key + ": " + i.message;
  return out;
}

Runner::Runner(std::filesystem::path legacy_exe, int threads) : exe_(std::move(legacy_exe)), threads_(threads) {
  if (threads_ <= 0) threads_ = std::max(2u, std::thread::hardware_concurrency());
}

bool Runner::available(Engine e) const {
  if (e == Engine::reference) return reference_available();
  if (e == Engine::port) return std::filesystem::exists(exe_);
  return true;
}

std::vector<Outcome> Runner::compute(Engine e, const Spec& s) const {
  const Case c = s.to_case(e);
  std::vector<Outcome> out;
  const auto ops = operating_points(c);
  for (const auto& op : ops) {
    Outcome o;
    o.alpha_deg = op.alpha_deg;
    o.height_over_span = op.height_over_span;
    o.flap_deg = op.flap_deflections_deg.empty() ? 0.0 : op.flap_deflections_deg[0];
    out.push_back(o);
  }
  try {
    if (!validate(c).empty()) throw std::runtime_error("case refused: " + validate(c).front().key + ": " + validate(c).front().message);
    const Result r = e == Engine::port ? io::run_fortran(c, exe_) : analyze(c);
    for (std::size_t i = 0; i < out.size() && i < r.points.size(); ++i) {
      out[i].loads = r.points[i].loads;
      out[i].loads.strips.clear();
      out[i].wake = r.points[i].wake;
      out[i].geometry = r.geometry;
      out[i].ok = true;
    }
  } catch (const std::exception& ex) {
    for (auto& o : out) o.error = ex.what();
  }
  return out;
}

const std::vector<Outcome>& Runner::get(Engine e, const Spec& s) {
  const std::string key = engine_name(e) + "|" + s.key();
  if (auto it = cache_.find(key); it != cache_.end()) return it->second;
  if (collect_) {
    pending_.emplace(key, std::make_pair(e, s));
    auto& ph = placeholders_[key];
    if (ph.empty()) {
      Case c = s.to_case(Engine::legacy);
      ph.resize(operating_points(c).size());
    }
    return ph;
  }
  return cache_[key] = compute(e, s);
}

void Runner::run_pending() {
  std::vector<std::pair<std::string, std::pair<Engine, Spec>>> work(pending_.begin(), pending_.end());
  pending_.clear();
  std::vector<std::vector<Outcome>> results(work.size());
  std::atomic<std::size_t> next{0};
  const bool timing = std::getenv("VLMFIG_REPORT_TIMING") != nullptr;
  auto worker = [&] {
    for (std::size_t i; (i = next++) < work.size();) {
      const auto t0 = std::chrono::steady_clock::now();
      results[i] = compute(work[i].second.first, work[i].second.second);
      if (timing)
        std::fprintf(stderr, "%8.3f s  %s\n",
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), work[i].first.c_str());
    }
  };
  std::vector<std::thread> pool;
  const int n = std::min<int>(threads_, static_cast<int>(work.size()));
  for (int t = 0; t < n; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  for (std::size_t i = 0; i < work.size(); ++i) cache_[work[i].first] = std::move(results[i]);
}

}  // namespace vlmfig::report
