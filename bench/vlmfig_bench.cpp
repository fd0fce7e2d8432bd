// vlmfig_bench.cpp - Google Benchmark micro-benchmarks of the hot kernels
// (docs/performance.md). Counters: "seg/s" segment evaluations per second,
// "FLOP/s" with kBatchFlopsPerSegment floating-point operations each.
#include <benchmark/benchmark.h>

#include <random>

#include "vlmfig/analysis.hpp"
#include "vlmfig/flapping.hpp"
#include "vlmfig/lifting_line.hpp"
#include "vlmfig/influence.hpp"
#include "vlmfig/kernels.hpp"
#include "vlmfig/parallel.hpp"
#include "vlmfig/treecode.hpp"

namespace {

vlmfig::SegmentBatch random_batch(std::size_t n) {
  vlmfig::SegmentBatch b;
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) b.push({{u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}}, u(rng));
  return b;
}

// One core: the batch kernel over 4096 segments per point.
void BM_BatchKernel(benchmark::State& state) {
  const auto b = random_batch(4096);
  vlmfig::Vec3 p{0.1, 0.2, 0.3}, acc{};
  for (auto _ : state) {
    acc += vlmfig::batch_velocity(b, 0, b.size(), p, vlmfig::kWakeCutoffs);
    p.x += 1e-9;
    benchmark::DoNotOptimize(acc);
  }
  const double segs = static_cast<double>(state.iterations()) * static_cast<double>(b.size());
  state.counters["seg/s"] = benchmark::Counter(segs, benchmark::Counter::kIsRate);
  state.counters["FLOP/s"] = benchmark::Counter(segs * vlmfig::kBatchFlopsPerSegment, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BatchKernel);

// One core: the legacy scalar kernel (pow(x, .5), one segment per call).
void BM_LegacyKernel(benchmark::State& state) {
  const auto b = random_batch(4096);
  vlmfig::Vec3 p{0.1, 0.2, 0.3}, acc{};
  for (auto _ : state) {
    for (std::size_t j = 0; j < b.size(); ++j)
      acc += b.g[j] * vlmfig::segment_velocity({{b.ax[j], b.ay[j], b.az[j]}, {b.bx[j], b.by[j], b.bz[j]}}, p,
                                               vlmfig::kWakeCutoffs);
    p.x += 1e-9;
    benchmark::DoNotOptimize(acc);
  }
  const double segs = static_cast<double>(state.iterations()) * static_cast<double>(b.size());
  state.counters["seg/s"] = benchmark::Counter(segs, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LegacyKernel);

vlmfig::Case delta_case(int n, vlmfig::WakeModel wm) {
  vlmfig::Case c;
  c.planform.leading_edge_sweep_deg = {70.0};
  c.lattice.chordwise = n;
  c.lattice.spanwise = n;
  c.wake.model = wm;
  c.wake.nodes = 2 * n;
  c.wake.node_spacing = 1.0 / n;
  c.wake.max_iterations = 60;
  c.flight.alpha_deg = {15.0};
  c.flight.height_over_span = {0.3};
  return c;
}

// All cores: one flat-wake point in ground effect (assembly + LU + loads).
void BM_FlatPoint(benchmark::State& state) {
  vlmfig::set_thread_count(0);
  const auto c = delta_case(static_cast<int>(state.range(0)), vlmfig::WakeModel::flat);
  const auto op = vlmfig::operating_points(c).at(0);
  for (auto _ : state) benchmark::DoNotOptimize(vlmfig::solve_point(c, op).loads.CL);
  state.counters["unknowns"] = static_cast<double>(state.range(0) * state.range(0));
}
BENCHMARK(BM_FlatPoint)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);

// All cores: the station (wake-node) velocities of a flat wake, n x n lattice.
void BM_StationVelocities(benchmark::State& state) {
  vlmfig::set_thread_count(0);
  const auto c = delta_case(static_cast<int>(state.range(0)), vlmfig::WakeModel::flat);
  const auto s = vlmfig::solve_point(c, vlmfig::operating_points(c).at(0));
  vlmfig::ImageSet images;
  images.ground = vlmfig::make_ground_plane(0.3 * s.planform.span, 15.0 * 3.14159265358979 / 180.0, true);
  const vlmfig::WakeClosure closure{true, {0.9659258262890683, 0.0, 0.25881904510252074}};
  for (auto _ : state)
    benchmark::DoNotOptimize(
        vlmfig::station_velocities_fast(s.lattice, s.wake, images, s.gamma, true, closure, vlmfig::kWakeCoreRadius));
  const auto sys = vlmfig::make_vortex_system(s.lattice, s.wake, images, s.gamma, true, closure);
  const double points = static_cast<double>((s.lattice.nspan + 1) * (c.wake.nodes + 1));
  const double segs = static_cast<double>(state.iterations()) * points * static_cast<double>(sys.segments.size());
  state.counters["seg/s"] = benchmark::Counter(segs, benchmark::Counter::kIsRate);
  state.counters["FLOP/s"] = benchmark::Counter(segs * vlmfig::kBatchFlopsPerSegment, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StationVelocities)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);

// ---- Treecode (issue 17; treecode.hpp) ----
// All cores: the velocities at all wake stations of bench/cases/ge10.toml's
// flat wake at n x n (2n nodes at 1/n, h/b 0.3 ground images, no core, no
// closure), by the direct sum (second argument 0) or the treecode (1, at
// any size: the threshold is set to 0 for the run). Counters: the points,
// the segments, and "pairs/s" = points x segments per second (the direct
// sum's work; for the treecode an equivalent rate).
void BM_WakeVelocities(benchmark::State& state) {
  vlmfig::set_thread_count(0);
  const int n = static_cast<int>(state.range(0));
  const bool tree = state.range(1) != 0;
  const auto c = delta_case(n, vlmfig::WakeModel::flat);
  const auto s = vlmfig::solve_point(c, vlmfig::operating_points(c).at(0));
  vlmfig::ImageSet images;
  images.ground = vlmfig::make_ground_plane(0.3 * s.planform.span, 15.0 * 3.14159265358979 / 180.0, true);
  const vlmfig::WakeClosure closure{};
  const double before = vlmfig::treecode_min_pairs();
  vlmfig::set_treecode(tree);
  vlmfig::set_treecode_min_pairs(0.0);
  for (auto _ : state)
    benchmark::DoNotOptimize(vlmfig::station_velocities_fast(s.lattice, s.wake, images, s.gamma, true, closure));
  vlmfig::set_treecode(true);
  vlmfig::set_treecode_min_pairs(before);
  const auto sys = vlmfig::make_vortex_system(s.lattice, s.wake, images, s.gamma, true, closure);
  const double points = static_cast<double>((s.lattice.nspan + 1) * (c.wake.nodes + 1));
  state.counters["points"] = points;
  state.counters["segments"] = static_cast<double>(sys.segments.size());
  state.counters["pairs/s"] = benchmark::Counter(static_cast<double>(state.iterations()) * points *
                                                     static_cast<double>(sys.segments.size()),
                                                 benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WakeVelocities)
    ->ArgsProduct({{20, 40, 80}, {0, 1}})
    ->Unit(benchmark::kMillisecond);
// ---- end treecode ----

}  // namespace

// One lifting-line point (issue 14 target: a 100-section solve well under
// 10 ms): rectangle A = 8 at 4 deg, Arg = sections per half span (50 = 100
// sections), free air and h/b = 0.2.
void BM_LiftingLine(benchmark::State& state) {
  vlmfig::Case c;
  c.method = vlmfig::Method::lifting_line;
  c.planform.shape = vlmfig::PlanformKind::trapezoid;
  c.planform.span = 8.0;
  c.planform.tip_chord = 1.0;
  c.planform.leading_edge_sweep_deg = {0.0};
  c.lattice.spanwise = static_cast<int>(state.range(0));
  c.flight.alpha_deg = {4.0};
  vlmfig::OperatingPoint op = vlmfig::operating_points(c).front();
  if (state.range(1)) op.height_over_span = 0.2;
  for (auto _ : state) benchmark::DoNotOptimize(vlmfig::solve_lifting_line(c, op).loads.CL);
}
BENCHMARK(BM_LiftingLine)->Args({50, 0})->Args({50, 1})->Args({100, 0})->Unit(benchmark::kMillisecond);

// The flapping study on the fine grid (N = 199, M = 39, 100 steps), one
// cycle per benchmark (Arg: 0 plunge, 1 linear washout, 2 optimum twist), and
// the seed's whole table (issue 14 target: under a minute).
void BM_FlappingCycle(benchmark::State& state) {
  vlmfig::FlappingOptions o;
  o.cycle = static_cast<vlmfig::FlappingCycle>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(vlmfig::solve_flapping(o).ideal_propulsive_efficiency);
}
BENCHMARK(BM_FlappingCycle)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_FlappingTable(benchmark::State& state) {
  for (auto _ : state) {
    for (auto c : {vlmfig::FlappingCycle::plunge, vlmfig::FlappingCycle::linear_washout,
                   vlmfig::FlappingCycle::optimum_twist}) {
      vlmfig::FlappingOptions o;
      o.cycle = c;
      benchmark::DoNotOptimize(vlmfig::solve_flapping(o).ideal_propulsive_efficiency);
    }
  }
}
BENCHMARK(BM_FlappingTable)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
