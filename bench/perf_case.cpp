// perf_case.cpp - one operating point of a case, timed by phase; prints one
// JSON object (wall time, wake iterations, convergence, phase times, peak
// resident memory). Run in its own process per case so VmHWM is the case's.
//
//   vlmfig_perf_case CASE.toml [--threads N] [--set chordwise=40 ...]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "vlmfig/analysis.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/parallel.hpp"

namespace {
// Peak resident set (VmHWM) of this process, bytes; 0 when unavailable.
double peak_rss_bytes() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::atof(line.c_str() + 6) * 1024.0;
  return 0.0;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: vlmfig_perf_case CASE.toml [--threads N] [--chordwise N] [--spanwise N] [--nodes N] "
                 "[--spacing X] [--model flat|relaxed]\n";
    return 2;
  }
  try {
    vlmfig::Case c = vlmfig::io::read_case_file(argv[1]);
    int threads = 0;
    for (int i = 2; i + 1 < argc; i += 2) {
      const std::string k = argv[i], v = argv[i + 1];
      if (k == "--threads") threads = std::stoi(v);
      else if (k == "--chordwise") c.lattice.chordwise = std::stoi(v);
      else if (k == "--spanwise") c.lattice.spanwise = std::stoi(v);
      else if (k == "--nodes") c.wake.nodes = std::stoi(v);
      else if (k == "--spacing") c.wake.node_spacing = std::stod(v);
      else if (k == "--model") c.wake.model = v == "flat" ? vlmfig::WakeModel::flat : vlmfig::WakeModel::relaxed;
      else if (k == "--max-iterations") c.wake.max_iterations = std::stoi(v);
      else {
        std::cerr << "vlmfig_perf_case: unknown option " << k << "\n";
        return 2;
      }
    }
    vlmfig::set_thread_count(threads);
    const auto op = vlmfig::operating_points(c).at(0);
    const auto t0 = std::chrono::steady_clock::now();
    const vlmfig::PointSolution s = vlmfig::solve_point(c, op);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const vlmfig::PhaseTimes& t = s.times;
    nlohmann::json j{{"case", argv[1]},
                     {"chordwise", c.lattice.chordwise},
                     {"spanwise", c.lattice.spanwise},
                     {"unknowns", s.lattice.size()},
                     {"wake_nodes", c.wake.nodes},
                     {"wake_model", c.wake.model == vlmfig::WakeModel::flat ? "flat" : "relaxed"},
                     {"threads", vlmfig::thread_count()},
                     {"wall_s", wall},
                     {"iterations", s.wake_record.iterations},
                     {"converged", s.wake_record.converged},
                     {"residual_deg", s.wake_record.residual_deg},
                     {"CL", s.loads.CL},
                     {"CM", s.loads.CM},
                     {"influence_s", t.influence_s},
                     {"factorisation_s", t.factorisation_s},
                     {"solve_s", t.solve_s},
                     {"wake_velocities_s", t.wake_velocities_s},
                     {"wake_update_s", t.wake_update_s},
                     {"loads_s", t.loads_s},
                     {"factorisations", t.factorisations},
                     {"refinement_steps", t.refinement_steps},
                     {"peak_rss_bytes", peak_rss_bytes()}};
    std::cout << j.dump() << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "vlmfig_perf_case: " << e.what() << "\n";
    return 1;
  }
}
