// vlmfig_bench.cpp - Google Benchmark micro-benchmarks of the hot kernels
// (docs/performance.md). Counters: "seg/s" segment evaluations per second,
// "FLOP/s" with kBatchFlopsPerSegment floating-point operations each.
#include <benchmark/benchmark.h>
#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include <stdlib.h>  // mkdtemp

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>

#include "vlmfig/analysis.hpp"
#include "vlmfig/flapping.hpp"
#include "vlmfig/lifting_line.hpp"
#include "vlmfig/influence.hpp"
#include "vlmfig/kernels.hpp"
#include "vlmfig/parallel.hpp"
#include "vlmfig/solver.hpp"
#include "vlmfig/treecode.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/io/writers.hpp"
#include "scaling_case.hpp"
#include "vlmlib.h"

namespace {

vlmfig::SegmentBatch random_batch(std::size_t n) {
  vlmfig::SegmentBatch b;
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) b.push({{u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}}, u(rng));
  return b;
}

// The effective clock of one busy core: a chain of dependent integer adds,
// one cycle of latency each on every x86-64 core, so adds per second are
// cycles per second. The report takes the peak FLOP rate from the larger of
// this and the clock the OS reports (a VM reports its nominal TSC rate, and
// a boost clock above it would overstate every fraction of peak). With both
// cores busy the clock is at most this, so the fractions stay conservative.
void BM_ClockProbe(benchmark::State& state) {
#if defined(__x86_64__)
  constexpr int kInner = 1000, kAddsPerBlock = 64;
  std::uint64_t x = 0;
  for (auto _ : state) {
    for (int i = 0; i < kInner; ++i) asm volatile(".rept 64\n\taddq $1, %0\n\t.endr" : "+r"(x));
    benchmark::DoNotOptimize(x);
  }
  // Per thread: with ->Threads(2) each core's own rate, averaged.
  state.counters["adds/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kInner * kAddsPerBlock,
                         benchmark::Counter::kIsRate | benchmark::Counter::kAvgThreads);
#else
  for (auto _ : state) {
  }
  state.SkipWithError("clock probe needs x86-64");
#endif
}
BENCHMARK(BM_ClockProbe)->Repetitions(3)->ReportAggregatesOnly(false);
BENCHMARK(BM_ClockProbe)->Threads(2)->UseRealTime();

#if defined(__x86_64__)
// One core: the throughput of 512-bit square roots (arg 0) and divisions
// (arg 1), 8 independent chains, in instructions per second. With the clock
// of BM_ClockProbe it gives cycles per instruction, and so the bound that the
// batch kernel's kBatchSqrtPerSegment and kBatchDivPerSegment put on segments/s.
__attribute__((target("avx512f"))) void sqrt_div_chains(benchmark::State& state, bool div) {
  __m512d a0 = _mm512_set1_pd(1.5), a1 = _mm512_set1_pd(1.6), a2 = _mm512_set1_pd(1.7), a3 = _mm512_set1_pd(1.8),
          a4 = _mm512_set1_pd(1.9), a5 = _mm512_set1_pd(2.0), a6 = _mm512_set1_pd(2.1), a7 = _mm512_set1_pd(2.2);
  const __m512d d = _mm512_set1_pd(1.0000001);
  constexpr int kInner = 256;
  const __mmask8 full = static_cast<__mmask8>(0xFF);
  for (auto _ : state) {
    for (int i = 0; i < kInner; ++i) {
      if (div) {
        a0 = _mm512_div_pd(a0, d); a1 = _mm512_div_pd(a1, d); a2 = _mm512_div_pd(a2, d); a3 = _mm512_div_pd(a3, d);
        a4 = _mm512_div_pd(a4, d); a5 = _mm512_div_pd(a5, d); a6 = _mm512_div_pd(a6, d); a7 = _mm512_div_pd(a7, d);
      } else {
        a0 = _mm512_maskz_sqrt_pd(full, a0); a1 = _mm512_maskz_sqrt_pd(full, a1); a2 = _mm512_maskz_sqrt_pd(full, a2);
        a3 = _mm512_maskz_sqrt_pd(full, a3); a4 = _mm512_maskz_sqrt_pd(full, a4); a5 = _mm512_maskz_sqrt_pd(full, a5);
        a6 = _mm512_maskz_sqrt_pd(full, a6); a7 = _mm512_maskz_sqrt_pd(full, a7);
      }
      asm volatile("" : "+v"(a0), "+v"(a1), "+v"(a2), "+v"(a3), "+v"(a4), "+v"(a5), "+v"(a6), "+v"(a7));
    }
  }
  state.counters["ops/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kInner * 8, benchmark::Counter::kIsRate);
}
void BM_SqrtDivProbe(benchmark::State& state) {
  if (!__builtin_cpu_supports("avx512f")) {
    for (auto _ : state) {
    }
    state.SkipWithError("no AVX-512F");
    return;
  }
  sqrt_div_chains(state, state.range(0) == 1);
}
BENCHMARK(BM_SqrtDivProbe)->Arg(0)->Arg(1);
#endif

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
  // The kernel's operation counts, for the report's bounds (kernels.hpp).
  state.counters["flop_per_segment"] = vlmfig::kBatchFlopsPerSegment;
  state.counters["sqrt_per_segment"] = vlmfig::kBatchSqrtPerSegment;
  state.counters["div_per_segment"] = vlmfig::kBatchDivPerSegment;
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

// The reference LU (solver.hpp) on an n x n matrix of the structure the
// influence matrix has (diagonally strong, dense, unsymmetric), back-end 0
// Eigen's PartialPivLU, 1 LAPACK (dgetrf + dgecon; the provider's default
// threads), equilibrated as the reference runs it. "FLOP/s" counts
// 2/3 n^3 for the factorisation.
void BM_LuFactor(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto backend = state.range(1) ? vlmfig::LuBackend::lapack : vlmfig::LuBackend::eigen;
  if (backend == vlmfig::LuBackend::lapack && !vlmfig::lapack_lu_available()) {
    state.SkipWithError("built without LAPACK");
    return;
  }
  vlmfig::set_thread_count(0);
  Eigen::MatrixXd a(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) a(i, j) = (i == j ? 4.0 : 0.0) + std::sin(1.0 + 0.37 * i + 0.71 * j) / std::sqrt(double(n));
  vlmfig::DenseSolver s;
  for (auto _ : state) {
    const auto st = s.factorize(a, true, backend);
    if (!st.ok) state.SkipWithError(st.message.c_str());
    benchmark::DoNotOptimize(st.rcond);
  }
  const double flop = 2.0 / 3.0 * double(n) * double(n) * double(n);
  state.counters["FLOP/s"] = benchmark::Counter(flop * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(backend == vlmfig::LuBackend::lapack ? vlmfig::lapack_provider() : "Eigen PartialPivLU");
}
BENCHMARK(BM_LuFactor)->Args({1600, 0})->Args({1600, 1})->Args({6400, 0})->Args({6400, 1})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

vlmfig::Case delta_case(int n, vlmfig::WakeModel wm) { return vlmfig::bench::scaling_delta_case(n, wm, 60); }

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

// ---- The listed 1990 case, modern vs the Fortran port, in one process
// (issue 17; docs/performance.md "The listed case in one process"). The
// floor's number is BM_ListedPort / BM_ListedModern/threads:1/write:1.
// Each side's timed work is one run of the
// case with its output formatted and written as its program writes it (the
// files in a fresh directory under the system temp directory, removed when
// the benchmark ends; not synced to disk):
//   BM_ListedPort: vlmfig_legacy_listed_run, the vlmfig-legacy-listed program
//     in-process (legacy_fortran/vlmlib.f; RESTORATION.md section 8): the
//     reset of its load-time state, the computation, its unit 6 progress
//     prints (to /dev/null, as bench/run.sh sent the executable's stdout), the
//     unit 9 OUT report (fort.9) and the result file, each opened, written and
//     closed. Its input is compiled in (listed/DATA.FOR).
//   BM_ListedModern/threads:T/write:W: the legacy variant's analyze() of
//     examples/listed_1990.toml (read and parsed once, outside the timed
//     loop; the case the port's listing carries), and with write:1 its JSON
//     result (io::write_json, the text `vlmfig run -o` writes) written to a
//     file; write:0 is the computation alone. threads:1 is one core like the
//     port; threads:0 all cores, the CLI's default.
namespace {

class BenchDir {
 public:
  BenchDir() {
    std::string t = (std::filesystem::temp_directory_path() / "vlmfig_bench_XXXXXX").string();
    if (::mkdtemp(t.data()) == nullptr) throw std::runtime_error("mkdtemp failed: " + t);
    path_ = t;
  }
  ~BenchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  BenchDir(const BenchDir&) = delete;
  BenchDir& operator=(const BenchDir&) = delete;
  std::string file(const char* name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

void BM_ListedPort(benchmark::State& state) {
  const BenchDir dir;
  // Unit 6 to a file of its own, not /dev/null: gfortran refuses to connect
  // a file that another unit (stdout, when it is /dev/null) already has.
  const std::string out6 = dir.file("fort.6"), out9 = dir.file("fort.9"), result = dir.file("result.txt");
  for (auto _ : state)
    if (vlmfig_legacy_listed_run(out6.c_str(), out9.c_str(), result.c_str()) != 0) {
      state.SkipWithError("vlmfig_legacy_listed_run failed");
      break;
    }
}
BENCHMARK(BM_ListedPort)->Unit(benchmark::kMillisecond);

void BM_ListedModern(benchmark::State& state) {
  vlmfig::set_thread_count(static_cast<int>(state.range(0)));
  const bool write = state.range(1) != 0;
  const vlmfig::Case c = vlmfig::io::read_case_file(VLMFIG_EXAMPLES_DIR "/listed_1990.toml");
  const BenchDir dir;
  const std::string out = dir.file("listed.json");
  for (auto _ : state) {
    const vlmfig::Result r = vlmfig::analyze(c);
    if (write) {
      const std::string text = vlmfig::io::write_json(r);
      std::FILE* f = std::fopen(out.c_str(), "w");
      const bool ok = f != nullptr && std::fwrite(text.data(), 1, text.size(), f) == text.size();
      if (f == nullptr || std::fclose(f) != 0 || !ok) {
        state.SkipWithError("writing the result failed");
        break;
      }
    } else {
      benchmark::DoNotOptimize(r.points.front().loads.CL);
    }
  }
  vlmfig::set_thread_count(0);
}
BENCHMARK(BM_ListedModern)
    ->ArgNames({"threads", "write"})
    ->Args({1, 1})
    ->Args({0, 1})
    ->Args({1, 0})
    ->Unit(benchmark::kMillisecond);

}  // namespace
// ---- end of the listed case

BENCHMARK_MAIN();
