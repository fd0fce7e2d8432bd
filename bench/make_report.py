#!/usr/bin/env python3
"""Writes reports/performance.md (stdout) from the outputs of bench/run.sh."""
import json, math, os, platform, re, subprocess, sys

SECTION_BEGIN = "<!-- lifting-line-benchmarks: bench/run.sh --lifting-line rewrites from here -->"
SECTION_END = "<!-- lifting-line-benchmarks: end -->"


def lifting_line_section(gb):
    """The lifting-line and flapping benchmarks (issue 14 targets) as markdown lines."""
    def b(name):
        for x in gb["benchmarks"]:
            if x["name"] == name:
                return x
        return None

    def ms(x, key="real_time"):
        return x[key] * {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[x["time_unit"]]

    ctx = gb.get("context", {})
    load = ctx.get("load_avg") or []
    L = [SECTION_BEGIN, "", "## Lifting line and flapping (issue 14)", ""]
    L.append("Measured %s with `vlmfig_bench --benchmark_filter='BM_LiftingLine|BM_Flapping'` "
             "(bench/run.sh --lifting-line): time per call, the mean over Google Benchmark's iterations "
             "(at least 0.5 s per benchmark), the library's default threads. **The machine was shared**: "
             "load average %s on %s cores while measuring (other agents' builds and tests), so the wall "
             "times are upper bounds of the unloaded ones and vary between runs (by up to 4x seen); the "
             "CPU time is less affected." %
             (ctx.get("date", "?"), " / ".join("%.2f" % v for v in load) if load else "?",
              ctx.get("num_cpus", "?")))
    L.append("")
    L.append("| benchmark | what | wall time | CPU time | target | status |")
    L.append("|---|---|---|---|---|---|")
    rows = (("BM_LiftingLine/50/0", "rectangle A = 8, 100 sections, free air", 10.0),
            ("BM_LiftingLine/50/1", "the same at h/b = 0.2 (image horseshoes)", 10.0),
            ("BM_LiftingLine/100/0", "200 sections, free air", None),
            ("BM_FlappingCycle/0", "plunge cycle, N = 199, 100 steps", None),
            ("BM_FlappingCycle/1", "linear-washout cycle, fine grid", None),
            ("BM_FlappingCycle/2", "optimum-twist cycle (L-BFGS), fine grid", None),
            ("BM_FlappingTable", "the seed's whole table, fine grid (3 cycles)", 60000.0))
    for name, what, target in rows:
        x = b(name)
        if not x:
            continue
        t, c = ms(x), ms(x, "cpu_time")
        if target is None:
            L.append("| %s | %s | %.3g ms | %.3g ms | - | - |" % (name, what, t, c))
        else:
            L.append("| %s | %s | %.3g ms | %.3g ms | %s | %s |" % (name, what, t, c,
                     "well under 10 ms" if target == 10.0 else "under a minute",
                     ("met" if t < (0.5 * target if target == 10.0 else target) else "**not met**")))
    L.append("")
    L.append("\"Well under 10 ms\" is read as a wall time below 5 ms.")
    L.append("")
    L.append(SECTION_END)
    return L


if len(sys.argv) == 4 and sys.argv[1] == "--lifting-line":
    # Rewrite only the lifting-line section of an existing report.
    gb = json.load(open(sys.argv[2]))
    report = sys.argv[3]
    text = open(report).read()
    sec = "\n".join(lifting_line_section(gb))
    if SECTION_BEGIN in text and SECTION_END in text:
        i, j = text.index(SECTION_BEGIN), text.index(SECTION_END) + len(SECTION_END)
        text = text[:i] + sec + text[j:]
    else:
        text = text.rstrip("\n") + "\n\n" + sec + "\n"
    sys.stdout.write(text)
    sys.exit(0)

out, build = sys.argv[1], sys.argv[2]
rows = [json.loads(l) for l in open(os.path.join(out, "scaling.jsonl")) if l.strip()]
big = json.load(open(os.path.join(out, "big_flat.json")))
listed = json.load(open(os.path.join(out, "listed.json")))
th = [json.load(open(os.path.join(out, "threads_%d.json" % t))) for t in (1, 2)]
gb = json.load(open(os.path.join(out, "gbench.json")))
_lp = os.path.join(out, "listed_gbench.json")
lgb = json.load(open(_lp)) if os.path.exists(_lp) else {"benchmarks": []}

def sh(cmd):
    try:
        return subprocess.run(cmd, shell=True, capture_output=True, text=True).stdout.strip()
    except Exception:
        return ""

cpuinfo = open("/proc/cpuinfo").read()
def field(name):
    m = re.search(r"^%s\s*:\s*(.*)$" % re.escape(name), cpuinfo, re.M)
    return m.group(1).strip() if m else "?"
flags = field("flags").split()
nproc = os.cpu_count() or 1
model = field("model name")
family = field("cpu family")
mhz = sh("lscpu | awk -F: '/CPU max MHz/ {print $2}'") or field("cpu MHz")
ghz = float(mhz) / 1000.0
vendor = field("vendor_id")
# DP FLOP per cycle per core: FMA units x vector lanes x 2.
if "avx512f" in flags and (vendor == "GenuineIntel" or (vendor == "AuthenticAMD" and int(family) >= 26)):
    fpc, isa = 32, "AVX-512, 2 x 512-bit FMA pipes (Zen 5 / Intel server): 2 x 8 x 2"
elif "avx512f" in flags or ("avx2" in flags and "fma" in flags):
    fpc, isa = 16, "AVX2/AVX-512 on 256-bit datapaths, 2 FMA pipes: 2 x 4 x 2"
else:
    fpc, isa = 4, "SSE2, no FMA: 2 pipes x 2 lanes"
reported_ghz = ghz
# The effective clock of one busy core (BM_ClockProbe, dependent adds, the
# largest of its repetitions); the peak uses the larger of it and the
# reported clock, so a boost above the reported clock does not inflate the
# fractions of peak.
_probes = [b["adds/s"] for b in gb["benchmarks"]
           if b.get("name", "").startswith("BM_ClockProbe/repeats") and b.get("run_type") == "iteration"
           and "adds/s" in b and not b.get("error_occurred")]
measured_ghz = max(_probes) / 1e9 if _probes else None
_p2 = [b["adds/s"] for b in gb["benchmarks"] if b.get("name", "").startswith("BM_ClockProbe") and "threads:2" in b["name"]
       and "adds/s" in b and not b.get("error_occurred")]
measured_ghz_2 = _p2[0] / 1e9 if _p2 else None
ghz = max(reported_ghz, measured_ghz or 0.0)
peak = nproc * ghz * fpc * 1e9

cache = open(os.path.join(build, "CMakeCache.txt")).read()
def cvar(name):
    m = re.search(r"^%s:[A-Z]+=(.*)$" % name, cache, re.M)
    return m.group(1) if m else ""
btype = cvar("CMAKE_BUILD_TYPE")
compiler = sh(cvar("CMAKE_CXX_COMPILER") + " --version | head -1")
cflags = (cvar("CMAKE_CXX_FLAGS") + " " + cvar("CMAKE_CXX_FLAGS_" + btype.upper())).strip()

def bench(name):
    for b in gb["benchmarks"]:
        if b["name"] == name:
            return b
    return None

P = []
P.append("# Performance report")
P.append("")
P.append("Generated by `bash bench/run.sh` (bench/make_report.py); do not edit by hand. "
         "Method and discussion: [docs/performance.md](../docs/performance.md).")
P.append("")
P.append("## Machine and build")
P.append("")
P.append("| item | value |")
P.append("|---|---|")
P.append("| CPU | %s (family %s), %d cores (nproc), %.3f GHz reported, %s |" % (
    model, family, nproc, reported_ghz,
    ("%.3f GHz measured (one busy core, BM_ClockProbe)" % measured_ghz if measured_ghz else "clock not measured") +
    (", %.3f GHz a core with both busy" % measured_ghz_2 if measured_ghz_2 else "")))
P.append("| vector ISA | %s |" % isa)
P.append("| peak DP FLOP rate | %d cores x %.3f GHz x %d FLOP/cycle = %.1f GFLOP/s (the larger of the reported and the measured clock; with both cores busy the clock is at most the one-core measurement, so the fractions below are not overstated) |" % (nproc, ghz, fpc, peak / 1e9))
P.append("| compiler | %s |" % compiler)
P.append("| build | %s, flags `%s`; kernels: AVX-512 intrinsics chosen at run time (%s) |" %
         (btype, cflags, "used" if "avx512f" in flags else "not available: portable loop"))
P.append("| OS | %s |" % platform.platform())
lu_b = bench("BM_LuFactor/6400/1/real_time") or bench("BM_LuFactor/1600/1/real_time")
P.append("| LAPACK of the modern reference LU | %s |" % (lu_b.get("label", "?") if lu_b else "not measured"))
legacy_lapack = sh("ldd %s | awk '/liblapack|libopenblas/ {print $3; exit}'" % os.path.join(build, "bin", "vlmfig-legacy"))
P.append("| LAPACK of the Fortran port (DGESV) | %s -> %s |" % (legacy_lapack or "?", sh("readlink -f %s" % legacy_lapack) if legacy_lapack else "?"))
P.append("| load average while measuring | %s (bench/run.sh start) |" % open(os.path.join(out, "load.txt")).read().strip()
         if os.path.exists(os.path.join(out, "load.txt")) else "| load average while measuring | ? |")
P.append("")

P.append("## Issue 6 floors (earlier targets)")
P.append("")
def find(n, m):
    for r in rows:
        if r["chordwise"] == n and r["wake_model"] == m:
            return r
r40, f40, r80 = find(40, "relaxed"), find(40, "flat"), find(80, "relaxed")
kern = bench("BM_BatchKernel")
# The sqrt/div unit's bound on the batch kernel (segments/s, one core).
_sq, _dv = bench("BM_SqrtDivProbe/0"), bench("BM_SqrtDivProbe/1")
sd_bound = None
if kern and _sq and _dv and "sqrt_per_segment" in kern and not _sq.get("error_occurred") and not _dv.get("error_occurred"):
    n_sqrt, n_div = int(kern["sqrt_per_segment"]), int(kern["div_per_segment"])
    cyc_sqrt, cyc_div = ghz * 1e9 / _sq["ops/s"], ghz * 1e9 / _dv["ops/s"]
    sd_bound = 8.0 / (n_sqrt / _sq["ops/s"] + n_div / _dv["ops/s"])
sv = bench("BM_StationVelocities/40")
kfrac = sv["FLOP/s"] / peak if sv else float("nan")
ratio = listed["fortran_s"] / listed["modern_s"]
same = th[0]["CL"] == th[1]["CL"] and th[0]["residual_deg"] == th[1]["residual_deg"]
def ok(b):
    return "met" if b else "**not met**"
P.append("| floor | measured | status |")
P.append("|---|---|---|")
P.append("| 40 x 40 relaxed GE converged to 0.01 deg, <= 3 s | %.2f s, %d iterations, converged %s | %s |" %
         (r40["wall_s"], r40["iterations"], r40["converged"], ok(r40["converged"] and r40["wall_s"] <= 3)))
P.append("| 40 x 40 flat, <= 0.3 s | %.2f s | %s |" % (f40["wall_s"], ok(f40["wall_s"] <= 0.3)))
P.append("| 80 x 80 relaxed, <= 60 s and <= 2 GiB | %.1f s, %.2f GiB, %d iterations, converged %s | %s |" %
         (r80["wall_s"], r80["peak_rss_bytes"] / 2**30, r80["iterations"], r80["converged"],
          ok(r80["wall_s"] <= 60 and r80["peak_rss_bytes"] <= 2**31 and r80["converged"])))
P.append("| 50 x 120 flat, <= 15 s and <= 1 GiB | %.1f s, %.2f GiB | %s |" %
         (big["wall_s"], big["peak_rss_bytes"] / 2**30, ok(big["wall_s"] <= 15 and big["peak_rss_bytes"] <= 2**30)))
P.append("| kernel >= 25%% of peak (all cores, station velocities 40 x 40) | %.1f GFLOP/s = %.0f%% | %s |" %
         (sv["FLOP/s"] / 1e9, 100 * kfrac, ok(kfrac >= 0.25)))
P.append("| listed 1990 case (legacy) >= 5x faster than the Fortran port | modern %.3f s, Fortran %.3f s: %.1fx | %s |" %
         (listed["modern_s"], listed["fortran_s"], ratio, ok(ratio >= 5)))
P.append("| 1 and 2 threads identical (20 x 20 relaxed GE) | CL %r / %r | %s |" %
         (th[0]["CL"], th[1]["CL"], "bit-for-bit" if same else "**differ**"))
P.append("")

def fit(model, key, per_iteration):
    xs, ys = [], []
    for r in rows:
        if r["wake_model"] != model or r["chordwise"] < 10:
            continue
        t = r[key] / (r["iterations"] if per_iteration else 1)
        if t > 1e-4:
            xs.append(math.log(r["unknowns"])); ys.append(math.log(t))
    if len(xs) < 2:
        return float("nan")
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)

# ---- Issue 17 floors ----------------------------------------------------------
def lbench(name):
    for b in lgb["benchmarks"]:
        if b["name"] == name:
            return b
    return None
def ms(b):
    return b["real_time"] * {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]]
def median_of(name):
    b = lbench(name + "_median") or lbench(name)
    return ms(b) if b and not b.get("error_occurred") else float("nan")
# The LU provider kernel's peak: OpenBLAS names its core type; Haswell and
# Zen kernels are AVX2 (2 FMA x 4 lanes x 2 = 16 FLOP/cycle), SkylakeX and
# later Intel kernels AVX-512 (32); anything else: the machine's peak.
lu6 = bench("BM_LuFactor/6400/1/real_time")
lu6e = bench("BM_LuFactor/6400/0/real_time")
core = re.search(r"core (\w+)", lu6.get("label", "")) if lu6 else None
core = core.group(1) if core else "?"
lu_fpc = 16 if core in ("Haswell", "Zen") else (32 if core in ("SkylakeX", "Cooperlake", "SapphireRapids") else fpc)
lu_peak = nproc * ghz * lu_fpc * 1e9
lu_frac = lu6["FLOP/s"] / lu_peak if lu6 else float("nan")
wake_k = None
port_ms, modern_ms = median_of("BM_ListedPort"), median_of("BM_ListedModern/threads:1/write:1")
inproc = port_ms / modern_ms if modern_ms == modern_ms and modern_ms > 0 else float("nan")
b50 = big
P.append("## Issue 17 floors")
P.append("")
P.append("| floor | measured | status |")
P.append("|---|---|---|")
P.append("| 40 x 40 flat, <= 0.15 s | %.3f s (influence %.3f, LU %.3f, wake velocities %.3f, loads %.3f) | %s |" %
         (f40["wall_s"], f40["influence_s"], f40["factorisation_s"], f40["wake_velocities_s"], f40["loads_s"], ok(f40["wall_s"] <= 0.15)))
P.append("| 50 x 120 flat, <= 5 s and <= 1 GiB | %.2f s, %.2f GiB (influence %.2f, LU %.2f) | %s |" %
         (b50["wall_s"], b50["peak_rss_bytes"] / 2**30, b50["influence_s"], b50["factorisation_s"],
          ok(b50["wall_s"] <= 5 and b50["peak_rss_bytes"] <= 2**30)))
P.append("| 80 x 80 relaxed, converged, <= 20 s | %.1f s, %d iterations, converged %s | %s |" %
         (r80["wall_s"], r80["iterations"], r80["converged"], ok(r80["wall_s"] <= 20 and r80["converged"])))
P.append("| kernel >= 60%% of peak (station velocities 40 x 40, all cores) | %.0f%% of the peak at the measured clock%s | %s |" %
         (100 * kfrac, (" (%.0f%% at the reported %.3f GHz); the sqrt/div unit allows at most %.0f%%" %
                        (100 * sv["FLOP/s"] / (nproc * reported_ghz * fpc * 1e9), reported_ghz,
                         100 * sd_bound * kern["flop_per_segment"] / (peak / nproc))) if sd_bound and sv else "",
          ok(kfrac >= 0.6)))
P.append("| LU >= 50%% of the provider kernel's peak (dgetrf, n = 6400) | %.1f GFLOP/s of %.1f (%s kernels, %d FLOP/cycle/core): %.0f%% | %s |" %
         (lu6["FLOP/s"] / 1e9 if lu6 else float("nan"), lu_peak / 1e9, core, lu_fpc, 100 * lu_frac, ok(lu_frac >= 0.5)))
P.append("| wake-velocity phase exponent <= 1.3 (relaxed, per iteration, n = 10..80) | k = %.2f | %s |" %
         (fit("relaxed", "wake_velocities_s", True), ok(fit("relaxed", "wake_velocities_s", True) <= 1.3)))
P.append("| listed case >= 5x the port, in one process (BM_ListedPort / BM_ListedModern/threads:1/write:1, medians) | port %.2f ms, modern %.2f ms: %.1fx | %s |" %
         (port_ms, modern_ms, inproc, ok(inproc >= 5)))
P.append("")
P.append("Same-run comparisons (ratios on this machine, this build):")
P.append("")
P.append("| comparison | A | B | A / B |")
P.append("|---|---|---|---|")
for n in (1600, 6400):
    e, l = bench("BM_LuFactor/%d/0/real_time" % n), bench("BM_LuFactor/%d/1/real_time" % n)
    if e and l:
        P.append("| LU n = %d: Eigen PartialPivLU (%s) / LAPACK dgetrf | %.1f ms (%.1f GFLOP/s) | %.1f ms (%.1f GFLOP/s) | %.1f |" %
                 (n, btype, ms(e), e["FLOP/s"] / 1e9, ms(l), l["FLOP/s"] / 1e9, ms(e) / ms(l)))
for b in gb["benchmarks"]:
    m = re.match(r"BM_WakeVelocities/(\d+)/0", b["name"])
    if m:
        t = next((x for x in gb["benchmarks"] if x["name"] == b["name"].replace("/%s/0" % m.group(1), "/%s/1" % m.group(1), 1)), None)
        if t:
            P.append("| wake-station velocities %sx%s, no vortex core: direct / treecode | %.2f ms | %.2f ms | %.1f |" %
                     (m.group(1), m.group(1), ms(b), ms(t), ms(b) / ms(t)))
if port_ms == port_ms:
    P.append("| listed 1990 case in one process: port / modern legacy (1 thread, JSON written) | %.2f ms | %.2f ms | %.1f |" %
             (port_ms, modern_ms, inproc))
P.append("")

P.append("## Kernel throughput")
P.append("")
P.append("FLOP per segment evaluation: %d (kernels.hpp kBatchFlopsPerSegment; add, multiply, sqrt, division = 1, FMA = 2)." %
         int(kern["flop_per_segment"]) if kern and "flop_per_segment" in kern else "FLOP per segment evaluation: ?")
if sd_bound:
    P.append("")
    P.append("Square-root and division bound: the batch kernel takes %d square root%s and %d division%s per segment "
             "(kBatchSqrtPerSegment, kBatchDivPerSegment), 8 segments per AVX-512 instruction, and one unit does both "
             "(BM_SqrtDivProbe: %.2f cycles per 512-bit sqrt, %.2f per division, at the measured clock); so one core "
             "evaluates at most %.3g segments/s, %.0f%% of its FMA peak at %d FLOP a segment." %
             (n_sqrt, "" if n_sqrt == 1 else "s", n_div, "" if n_div == 1 else "s", cyc_sqrt, cyc_div, sd_bound,
              100 * sd_bound * kern["flop_per_segment"] / (peak / nproc), int(kern["flop_per_segment"])))
P.append("")
P.append("| benchmark | time | segments/s | GFLOP/s | fraction of peak | fraction of the sqrt/div bound |")
P.append("|---|---|---|---|---|---|")
for name, cores in (("BM_BatchKernel", 1), ("BM_LegacyKernel", 1), ("BM_StationVelocities/20", nproc),
                    ("BM_StationVelocities/40", nproc)):
    b = bench(name)
    if not b:
        continue
    fl = b.get("FLOP/s")
    P.append("| %s (%d core%s) | %.3g %s | %.3g | %s | %s | %s |" %
             (name, cores, "s" if cores > 1 else "", b["real_time"], b["time_unit"], b["seg/s"],
              "%.1f" % (fl / 1e9) if fl else "-", "%.0f%% (of %d-core peak)" % (100 * fl / peak, nproc) if fl else "-",
              "%.0f%%" % (100 * b["seg/s"] / (cores * sd_bound)) if fl and sd_bound else "-"))
P.append("")

P.append("## Scaling: 70 deg delta, n x n, 2n wake nodes at 1/n, alpha 15 deg, h/b 0.3, reference")
P.append("")
P.append("| n | unknowns | wake | wall s | iterations | converged | residual deg | peak MiB | influence s | LU s (count) | solve+refine s (steps) | wake velocities s | wake update s | loads s |")
P.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for r in rows + [big]:
    P.append("| %s | %d | %s | %.3f | %d | %s | %.4g | %.0f | %.3f | %.3f (%d) | %.3f (%d) | %.3f | %.3f | %.3f |" % (
        "%dx%d" % (r["chordwise"], r["spanwise"]), r["unknowns"], r["wake_model"], r["wall_s"], r["iterations"],
        r["converged"], r["residual_deg"], r["peak_rss_bytes"] / 2**20, r["influence_s"], r["factorisation_s"],
        r["factorisations"], r["solve_s"], r["refinement_steps"], r["wake_velocities_s"], r["wake_update_s"],
        r["loads_s"]))
P.append("")

P.append("## Fitted cost exponents (time ~ N^k, least squares over n = 10..80, N = unknowns)")
P.append("")
P.append("Per wake iteration for the iterated phases of the relaxed wake; per point otherwise.")
P.append("")
P.append("| phase | relaxed k | flat k | expected |")
P.append("|---|---|---|---|")
for key, per, exp in (("influence_s", True, "wing part once: N^2; wake part per iteration: N^1.5 (N x lines x nodes)"),
                      ("factorisation_s", False, "N^3 (one LU per point)"),
                      ("solve_s", True, "N^2 (refinement: matrix-vector products and triangular solves)"),
                      ("wake_velocities_s", True, "N^2 (wake nodes ~ N times segments ~ N)"),
                      ("wake_update_s", True, "N (one pass over the nodes)"),
                      ("wall_s", False, "-")):
    P.append("| %s | %.2f | %.2f | %s |" % (key, fit("relaxed", key, per), fit("flat", key, False), exp))
P.append("")
if r80:
    phases = {k: r80[k] for k in ("influence_s", "factorisation_s", "solve_s", "wake_velocities_s", "wake_update_s", "loads_s")}
    top = max(phases, key=phases.get)
    P.append("At n = 80 (relaxed) the largest phase is `%s` (%.0f%% of the wall time)." % (top, 100 * phases[top] / r80["wall_s"]))
    P.append("")
P.append("Listed case timings: modern `vlmfig run` %.3f s, Fortran port %.3f s (best of 5 process runs, "
         "same namelist).\n" % (listed["modern_s"], listed["fortran_s"]))
P.extend(lifting_line_section(gb))
P.append("")
sys.stdout.write("\n".join(P) + "\n")
