// case.cpp - validation in one place; every message names its key.
#include "vlmfig/case.hpp"

#include "vlmfig/lifting_line.hpp"
#include "vlmfig/pitch_rate.hpp"
#include "vlmfig/planform.hpp"
#include "vlmfig/surface.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <numbers>
#include <sstream>
#include <sys/resource.h>
#include <unistd.h>

#include <fstream>

namespace vlmfig {

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string describe(const ValidationIssue& issue) {
  std::string out = issue.key;
  if (!issue.value.empty()) out += (out.empty() ? "" : " = ") + issue.value;
  return out.empty() ? issue.message : out + ": " + issue.message;
}

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
// Hinge points may sit this far (root chords) outside the planform: the 1990
// inputs carry 3-4 digits (DATA.FOR's outboard hinge end (.88, .3203) lies
// 2e-5 ahead of the 70 deg leading edge), so 1e-3 accepts every point meant
// to be on an edge and refuses every point visibly off the wing.
constexpr double kHingeTolerance = 1e-3;
// Flap deflection limit (degrees). Beyond about 60 deg the small-angle flap
// model (z lowered by d sin(delta), slope changed by tan(delta)) and an
// attached-flow vortex lattice say nothing useful; tan(90) is infinite.
constexpr double kMaxFlapDeg = 60.0;

bool finite(double v) { return std::isfinite(v); }

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && size > 0 ? static_cast<double>(pages) * static_cast<double>(size) : 0.0;
}

// The memory this process may really use: the least of the machine's
// memory, the address-space and data rlimits (ulimit -v, -d) and the
// cgroup's memory.max (v2) or memory.limit_in_bytes (v1); `what` names it,
// as "this machine's" or "the ... limit of".
double memory_limit_bytes(std::string& what) {
  double have = physical_memory_bytes();
  what = "this machine's";
  for (const auto& [res, name] : {std::pair{RLIMIT_AS, "the address-space limit (ulimit -v) of"},
                                  std::pair{RLIMIT_DATA, "the data-segment limit (ulimit -d) of"}}) {
    struct rlimit rl {};
    if (::getrlimit(res, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY &&
        (have <= 0.0 || static_cast<double>(rl.rlim_cur) < have)) {
      have = static_cast<double>(rl.rlim_cur);
      what = name;
    }
  }
  std::ifstream groups("/proc/self/cgroup");
  std::string line;
  while (std::getline(groups, line)) {
    const auto first = line.find(':'), second = line.find(':', first + 1);
    if (first == std::string::npos || second == std::string::npos) continue;
    const std::string controllers = line.substr(first + 1, second - first - 1), path = line.substr(second + 1);
    std::string file;
    if (line.compare(0, 2, "0:") == 0 && controllers.empty()) file = "/sys/fs/cgroup" + path + "/memory.max";
    else if (controllers.find("memory") != std::string::npos)
      file = "/sys/fs/cgroup/memory" + path + "/memory.limit_in_bytes";
    if (file.empty()) continue;
    std::ifstream in(file);
    double v = 0.0;
    if (in >> v && v > 0.0 && (have <= 0.0 || v < have)) {  // "max" reads as no number: no limit
      have = v;
      what = "the cgroup's memory limit of";
    }
  }
  return have;
}

// "" when `need` bytes fit in 80 % of what the process may use
// (memory_limit_bytes), else "the limit is 80% of ... GiB".
std::string over_memory(double need) {
  std::string what;
  const double have = memory_limit_bytes(what);
  if (!(have > 0.0 && need > 0.8 * have)) return "";
  std::ostringstream m;
  m.precision(3);
  m << "the limit is 80% of " << what << " " << have / 1073741824.0 << " GiB";
  return m.str();
}

std::string idx(const std::string& key, std::size_t i) {
  return key + "[" + std::to_string(i) + "]";
}

std::string num(double v) { return format_number(v); }
std::string num(long long v) { return std::to_string(v); }
// Derived numbers (span, local chord, ...) to 6 significant digits.
std::string brief(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

std::string list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}
// Appended piecewise: GCC 12 at -O3 flags `"[" + num(..) + ...` with a false
// -Wrestrict (GCC bug 105329), which -Werror makes an error.
std::string point(const std::array<double, 2>& p) {
  std::string s = "[";
  s += num(p[0]);
  s += ", ";
  s += num(p[1]);
  s += "]";
  return s;
}

// x(y) of a piecewise-linear edge: slopes[i] applies between breaks[i-1] and
// breaks[i] (breaks[-1] = 0); the last slope continues outboard.
double piecewise(double y, const std::vector<double>& breaks, const std::vector<double>& slopes) {
  double x = 0.0, y0 = 0.0;
  for (std::size_t i = 0; i < slopes.size(); ++i) {
    if (i + 1 == slopes.size() || i >= breaks.size() || y <= breaks[i]) return x + (y - y0) * slopes[i];
    x += (breaks[i] - y0) * slopes[i];
    y0 = breaks[i];
  }
  return x;
}

// Flap hinges: both points on the planform (edges x_le, x_te in root chords,
// semi-span semi).
void check_flap_hinges(const Case& c, double semi, const std::function<double(double)>& x_le,
                       const std::function<double(double)>& x_te,
                       const std::function<void(std::string, std::string, std::string)>& bad) {
  const double cr = c.planform.root_chord;
  // Flap hinges: both points on the planform.
  for (std::size_t f = 0; f < c.flaps.size(); ++f) {
    const auto& h = c.flaps[f].hinge;
    bool finite_hinge = true;
    for (const auto& pt : h) finite_hinge = finite_hinge && finite(pt[0]) && finite(pt[1]);
    if (!finite_hinge || h[0][1] < 0.0 || !(h[1][1] > h[0][1])) continue;  // reported above
    for (std::size_t k = 0; k < 2; ++k) {
      const double x = h[k][0] / cr, y = h[k][1] / cr;
      const std::string key = "flaps[" + std::to_string(f) + "].hinge[" + std::to_string(k) + "]";
      if (y < -kHingeTolerance || y > semi + kHingeTolerance) {
        bad(key, point(h[k]),
            "must lie on the planform: y must be within [0, b/2 = " + brief(semi * cr) + "] (tolerance " +
                num(kHingeTolerance) + " root chords)");
        continue;
      }
      const double yy = std::clamp(y, 0.0, semi);
      const double lo = x_le(yy), hi = x_te(yy);
      if (x < lo - kHingeTolerance || x > hi + kHingeTolerance)
        bad(key, point(h[k]),
            "must lie on the planform: at y = " + num(h[k][1]) + " x must be between the leading edge (" +
                brief(lo * cr) + ") and the trailing edge (" + brief(hi * cr) + "), tolerance " +
                num(kHingeTolerance) + " root chords");
    }
  }
}

// shape = "trapezoid" | "elliptic": the per-key rules, and the delta-only
// keys refused (the TOML reader refuses them by name before this).
void check_closed_form_keys(const Planform& p,
                            const std::function<void(std::string, std::string, std::string)>& bad) {
  const bool trap = p.shape == PlanformKind::trapezoid;
  const std::string shape = trap ? "shape = \"trapezoid\"" : "shape = \"elliptic\"";
  if (!finite(p.span) || !(p.span > 0.0))
    bad("planform.span", num(p.span), "must be finite and > 0 (the full span, tip to tip) for " + shape);
  if (!p.leading_edge_crank_y.empty())
    bad("planform.leading_edge_crank_y", list(p.leading_edge_crank_y), "is a key of shape = \"delta\" only, not of " + shape);
  if (!p.trailing_edge_crank_y.empty())
    bad("planform.trailing_edge_crank_y", list(p.trailing_edge_crank_y), "is a key of shape = \"delta\" only, not of " + shape);
  if (!(p.trailing_edge_sweep_deg.size() == 1 && p.trailing_edge_sweep_deg[0] == 0.0))
    bad("planform.trailing_edge_sweep_deg", list(p.trailing_edge_sweep_deg),
        "is a key of shape = \"delta\" only: the trailing edge of " + shape + " follows from the chords and the span");
  if (p.notch_chord) bad("planform.notch_chord", num(*p.notch_chord), "is a key of shape = \"delta\" only, not of " + shape);
  if (trap) {
    if (p.leading_edge_sweep_deg.size() != 1)
      bad("planform.leading_edge_sweep_deg", list(p.leading_edge_sweep_deg),
          "needs exactly one value for shape = \"trapezoid\" (a straight leading edge)");
    else if (!finite(p.leading_edge_sweep_deg[0]) || !(std::fabs(p.leading_edge_sweep_deg[0]) < 90.0))
      bad("planform.leading_edge_sweep_deg", num(p.leading_edge_sweep_deg[0]),
          "must be within (-90, 90) degrees (exclusive) for shape = \"trapezoid\"");
    if (!finite(p.tip_chord) || p.tip_chord < 0.0)
      bad("planform.tip_chord", num(p.tip_chord),
          "must be finite and >= 0 for shape = \"trapezoid\" (tip_chord = root_chord: a rectangular wing)");
  } else if (p.tip_chord != 0.0) {
    bad("planform.tip_chord", num(p.tip_chord), "is not a key of shape = \"elliptic\" (the chord is 0 at the tip)");
  }
}

// The planform as a whole (in root chords, edges with their cranks), checked
// only when every per-key planform rule holds. Span: GEOM's construction
// (the tip is where the last LE segment reaches x = 1 + CN - CT), the same as
// make_planform.
void check_planform_shape(const Case& c,
                          const std::function<void(std::string, std::string, std::string)>& bad) {
  const Planform& p = c.planform;
  const double cr = p.root_chord;
  std::vector<double> le_slope, te_slope, le_y, te_y;
  for (double lam : p.leading_edge_sweep_deg) le_slope.push_back(std::tan(lam * kDeg));
  for (double t : p.trailing_edge_sweep_deg) te_slope.push_back(std::tan(t * kDeg));
  for (double y : p.leading_edge_crank_y) le_y.push_back(y / cr);
  for (double y : p.trailing_edge_crank_y) te_y.push_back(y / cr);
  const double ct = p.tip_chord / cr;
  const double lam_tip = p.leading_edge_sweep_deg.back();
  const double tw_tip = p.trailing_edge_sweep_deg.back();
  auto x_le = [&](double y) { return piecewise(y, le_y, le_slope); };
  auto x_te = [&](double y) { return 1.0 + piecewise(y, te_y, te_slope); };
  // Virtual root chord of the tip segment: x_le(y) = y tan(Lambda_last) + (1 - co).
  double co = 1.0;
  for (std::size_t i = 0; i + 1 < le_slope.size(); ++i) co -= (le_slope[i] - le_slope[i + 1]) * le_y[i];
  auto semi_for = [&](double cn) { return (co + cn - ct) / le_slope.back(); };

  // Chord 1 + TE(y) - LE(y) is linear between the breaks (cranks): a crank
  // where it is already down to the tip chord lies at or beyond the tip
  // (the edges meet, or cross, inboard of it). Above the tip chord at every
  // crank, the chord stays positive out to the tip.
  auto check_breaks = [&](const std::vector<double>& ys, const std::vector<double>& given, const char* key) {
    for (std::size_t i = 0; i < ys.size(); ++i) {
      const double chord = x_te(ys[i]) - x_le(ys[i]);
      if (!(chord > ct)) {
        bad(idx(key, i), num(given[i]),
            "must lie inboard of the tip: the leading and trailing edges meet inboard of this station (local "
            "chord there " + brief(chord * cr) + " <= tip chord " + num(p.tip_chord) + ")");
        return false;
      }
    }
    return true;
  };
  if (!check_breaks(le_y, p.leading_edge_crank_y, "planform.leading_edge_crank_y")) return;
  if (!check_breaks(te_y, p.trailing_edge_crank_y, "planform.trailing_edge_crank_y")) return;

  double cn = 0.0;
  if (p.notch_chord) {
    cn = *p.notch_chord / cr;
  } else {
    // CN = TE offset at the tip is a fixed point that exists and is reached
    // only while the tip TE segment is less swept than the tip LE segment.
    if (!(std::fabs(tw_tip) < lam_tip)) {
      bad(idx("planform.trailing_edge_sweep_deg", p.trailing_edge_sweep_deg.size() - 1), num(tw_tip),
          "must satisfy |trailing-edge sweep| < leading-edge sweep of the tip segment (" + num(lam_tip) +
              " deg): otherwise the trailing edge never meets the leading edge to close the tip (the notch "
              "makes the planform self-intersect)");
      return;
    }
    for (int it = 0; it < 400; ++it) {
      const double next = x_te(semi_for(cn)) - 1.0;
      if (!finite(next)) break;
      const bool done = std::fabs(next - cn) <= 1e-15 * (1.0 + std::fabs(cn));
      cn = next;
      if (done) break;
    }
  }
  const double semi = semi_for(cn);
  if (!finite(semi) || !(semi > 0.0)) {
    bad("planform.tip_chord", num(p.tip_chord),
        "the leading edge never reaches the tip (semi-span " + brief(semi * cr) +
            " <= 0): tip chord too large for the sweeps, cranks and notch");
    return;
  }
  bool ok = true;
  for (std::size_t i = 0; i < le_y.size(); ++i)
    if (!(le_y[i] < semi)) {
      bad(idx("planform.leading_edge_crank_y", i), num(p.leading_edge_crank_y[i]),
          "must lie inboard of the tip (semi-span b/2 = " + brief(semi * cr) + ")");
      ok = false;
    }
  for (std::size_t i = 0; i < te_y.size(); ++i)
    if (!(te_y[i] < semi)) {
      bad(idx("planform.trailing_edge_crank_y", i), num(p.trailing_edge_crank_y[i]),
          "must lie inboard of the tip (semi-span b/2 = " + brief(semi * cr) + ")");
      ok = false;
    }
  if (!ok) return;
  if (p.notch_chord && std::fabs(x_te(semi) - 1.0 - cn) > 1e-6) {
    bad("planform.notch_chord", num(*p.notch_chord),
        "must equal the trailing-edge offset of the tip implied by trailing_edge_sweep_deg (" +
            brief((x_te(semi) - 1.0) * cr) + ", tolerance 1e-6 root chords); omit it to derive it");
    return;
  }

  check_flap_hinges(c, semi, x_le, x_te, bad);
}

}  // namespace

std::vector<ValidationIssue> validate(const Case& c) {
  std::vector<ValidationIssue> out;
  const std::function<void(std::string, std::string, std::string)> bad = [&](std::string key, std::string value,
                                                                            std::string msg) {
    out.push_back({std::move(key), std::move(msg), std::move(value)});
  };
  const Planform& p = c.planform;
  for (auto& [key, msg] : surface_issues(c.surface)) {
    std::string value;
    if (key == "surface.camber_ratio") value = num(c.surface.camber_ratio);
    if (key == "surface.twist_tip_deg") value = num(c.surface.twist_tip_deg);
    bad(key, value, msg);
  }

  if (!(p.root_chord > 0.0) || !finite(p.root_chord))
    bad("planform.root_chord", num(p.root_chord), "must be finite and > 0");
  const bool delta = p.shape == PlanformKind::delta;
  if (delta) {
    if (p.span != 0.0)
      bad("planform.span", num(p.span),
          "is not a key of shape = \"delta\" (the span follows from the edges); use shape = \"trapezoid\" or "
          "\"elliptic\" to give it");
    if (p.leading_edge_sweep_deg.empty() || p.leading_edge_sweep_deg.size() > 10)
      bad("planform.leading_edge_sweep_deg", list(p.leading_edge_sweep_deg), "needs 1 to 10 values (up to 9 cranks)");
    for (std::size_t i = 0; i < p.leading_edge_sweep_deg.size(); ++i) {
      const double s = p.leading_edge_sweep_deg[i];
      if (!finite(s) || !(s > 0.0 && s < 90.0))
        bad(idx("planform.leading_edge_sweep_deg", i), num(s), "must be within (0, 90) degrees (exclusive)");
    }
    if (p.leading_edge_crank_y.size() + 1 != p.leading_edge_sweep_deg.size())
      bad("planform.leading_edge_crank_y", list(p.leading_edge_crank_y),
          "needs one station per crank: len(leading_edge_sweep_deg) - 1 = " +
              std::to_string(p.leading_edge_sweep_deg.size() - 1) + " values, has " +
              std::to_string(p.leading_edge_crank_y.size()));
    for (std::size_t i = 0; i < p.leading_edge_crank_y.size(); ++i) {
      const double y = p.leading_edge_crank_y[i];
      if (!finite(y) || !(y > 0.0) || (i > 0 && !(y > p.leading_edge_crank_y[i - 1])))
        bad(idx("planform.leading_edge_crank_y", i), num(y),
            i > 0 ? "stations must be > 0 and strictly increasing (previous " + num(p.leading_edge_crank_y[i - 1]) + ")"
                  : std::string("stations must be > 0 and strictly increasing"));
    }
    if (p.trailing_edge_sweep_deg.empty() || p.trailing_edge_sweep_deg.size() > 10)
      bad("planform.trailing_edge_sweep_deg", list(p.trailing_edge_sweep_deg), "needs 1 to 10 values");
    for (std::size_t i = 0; i < p.trailing_edge_sweep_deg.size(); ++i) {
      const double s = p.trailing_edge_sweep_deg[i];
      if (!finite(s) || !(s > -90.0 && s < 90.0))
        bad(idx("planform.trailing_edge_sweep_deg", i), num(s), "must be within (-90, 90) degrees (exclusive)");
    }
    if (p.trailing_edge_crank_y.size() + 1 != p.trailing_edge_sweep_deg.size())
      bad("planform.trailing_edge_crank_y", list(p.trailing_edge_crank_y),
          "needs one station per crank: len(trailing_edge_sweep_deg) - 1 = " +
              std::to_string(p.trailing_edge_sweep_deg.size() - 1) + " values, has " +
              std::to_string(p.trailing_edge_crank_y.size()));
    for (std::size_t i = 0; i < p.trailing_edge_crank_y.size(); ++i) {
      const double y = p.trailing_edge_crank_y[i];
      if (!finite(y) || !(y > 0.0) || (i > 0 && !(y > p.trailing_edge_crank_y[i - 1])))
        bad(idx("planform.trailing_edge_crank_y", i), num(y),
            i > 0 ? "stations must be > 0 and strictly increasing (previous " + num(p.trailing_edge_crank_y[i - 1]) + ")"
                  : std::string("stations must be > 0 and strictly increasing"));
    }
    if (!finite(p.tip_chord) || p.tip_chord < 0.0 || !(p.tip_chord < p.root_chord))
      bad("planform.tip_chord", num(p.tip_chord), "must be within [0, root_chord) = [0, " + num(p.root_chord) + ")");
    if (p.notch_chord && !finite(*p.notch_chord)) bad("planform.notch_chord", num(*p.notch_chord), "must be finite");
  } else {
    check_closed_form_keys(p, bad);
  }
  if (!finite(p.dihedral_deg) || std::fabs(p.dihedral_deg) >= 90.0)
    bad("planform.dihedral_deg", num(p.dihedral_deg), "must be within (-90, 90) degrees (exclusive)");
  const bool planform_keys_ok = out.empty();

  const LatticeOptions lat = effective_lattice(c);  // the counts it will run with
  if (lat.chordwise < 1) bad("lattice.chordwise", num(static_cast<long long>(lat.chordwise)), "must be >= 1");
  if (lat.spanwise < 1) bad("lattice.spanwise", num(static_cast<long long>(lat.spanwise)), "must be >= 1");
  if (lat.chordwise >= 1 && lat.spanwise >= 1) {
    // Refuse before allocating: the dense influence matrix, its LU factors and
    // the kept wing-on-wing block are three N x N doubles.
    const double n = static_cast<double>(lat.chordwise) * static_cast<double>(lat.spanwise);
    const double need = 3.0 * 8.0 * n * n;
    if (const std::string limit = over_memory(need); !limit.empty()) {
      std::ostringstream m;
      m.precision(3);
      m << "with spanwise = " << lat.spanwise << ", N = " << n << " panels need about "
        << need / 1073741824.0 << " GiB for the influence matrices (3 N^2 doubles); " << limit
        << ": use a coarser lattice";
      bad("lattice.chordwise", num(static_cast<long long>(lat.chordwise)), m.str());
    }
  }

  if (c.wake.nodes < 1) bad("wake.nodes", num(static_cast<long long>(c.wake.nodes)), "must be >= 1");
  if (c.wake.nodes >= 1 && lat.spanwise >= 1) {
    // Refuse before allocating: 2 sides x (spanwise + 1) trailing lines x
    // (nodes + 1) nodes, each held as about 8 three-vectors (position,
    // induced velocity, the relaxation's previous and next positions, the
    // segment kernels' copies): 192 bytes a node.
    const double nodes = 2.0 * (lat.spanwise + 1.0) * (c.wake.nodes + 1.0);
    const double need = 192.0 * nodes;
    if (const std::string limit = over_memory(need); !limit.empty()) {
      std::ostringstream m;
      m.precision(3);
      m << "with spanwise = " << lat.spanwise << ", " << nodes << " wake nodes need about "
        << need / 1073741824.0 << " GiB; " << limit << ": use fewer nodes (the default is 10)";
      bad("wake.nodes", num(static_cast<long long>(c.wake.nodes)), m.str());
    }
  }
  if (c.wake.node_spacing && (!(*c.wake.node_spacing > 0.0) || !finite(*c.wake.node_spacing)))
    bad("wake.node_spacing", num(*c.wake.node_spacing), "must be finite and > 0");
  if (!(c.wake.tolerance_deg > 0.0) || !finite(c.wake.tolerance_deg))
    bad("wake.tolerance_deg", num(c.wake.tolerance_deg), "must be finite and > 0");
  if (!(c.wake.core_radius > 0.0 && c.wake.core_radius < 1.0))
    bad("wake.core_radius", num(c.wake.core_radius), "must be within (0, 1) root chords");
  if (c.wake.max_iterations && *c.wake.max_iterations < 1)
    bad("wake.max_iterations", num(static_cast<long long>(*c.wake.max_iterations)), "must be >= 1");

  if (c.flight.alpha_deg.empty()) bad("flight.alpha_deg", "[]", "needs at least one value");
  for (std::size_t i = 0; i < c.flight.alpha_deg.size(); ++i) {
    const double a = c.flight.alpha_deg[i];
    // The suction analogy divides by sin(alpha) (Kp, Kv) and the ground
    // image by sin(alpha) (SECDIS): alpha = 0 is outside the 1990 method.
    // model.zero_alpha_limits (Q2) removes both divisions; with the exact
    // ground image any alpha is then taken in ground effect, and the
    // analysis refuses a point whose wing (apex, tips, flaps) would touch
    // the ground, naming the least h/b (analysis.cpp ground_images): at
    // alpha < 0 the apex is c0 sin|alpha| below the root trailing edge.
    const bool zero_ok = c.model.zero_alpha_limits;
    const bool ground_zero_ok = zero_ok && c.model.exact_ground_image;
    if (!finite(a) || !(std::fabs(a) < 90.0))
      bad(idx("flight.alpha_deg", i), num(a), "must be finite with |alpha| < 90 degrees");
    else if (a == 0.0 && !zero_ok)
      bad(idx("flight.alpha_deg", i), num(a),
          "must be nonzero in the legacy variant (the 1990 Kp, Kv divide by sin alpha; the reference variant takes 0)");
    else if (std::any_of(c.flight.height_over_span.begin(), c.flight.height_over_span.end(),
                         [](double h) { return std::isfinite(h); }) &&
             !(a + c.flight.flight_path_deg > 0.0) && !ground_zero_ok)
      bad(idx("flight.alpha_deg", i), num(a),
          std::string(c.flight.flight_path_deg != 0.0
                          ? "plus flight.flight_path_deg = " + num(c.flight.flight_path_deg) +
                                " (the pitch attitude to the ground) "
                          : "") +
              "must be > 0 in ground effect with this [model] (the 1990 ground image divides h by sin alpha; the "
              "reference variant's exact image takes attitudes <= 0 while the wing stays above the ground)");
  }
  validate_motion(c, bad);
  for (std::size_t i = 0; i < c.flight.height_over_span.size(); ++i) {
    const double h = c.flight.height_over_span[i];
    if (std::isnan(h) || !(h > 0.0))
      bad(idx("flight.height_over_span", i), num(h), "must be a number > 0 or \"free\" (free air)");
  }
  if (!finite(c.reference.moment_x)) bad("reference.moment_x", num(c.reference.moment_x), "must be finite");
  if (c.reference.chord && !(*c.reference.chord > 0.0 && finite(*c.reference.chord)))
    bad("reference.chord", num(*c.reference.chord), "must be finite and > 0");

  if (!(c.derivatives.alpha_step_deg > 0.0 && c.derivatives.alpha_step_deg < 90.0))
    bad("derivatives.alpha_step_deg", num(c.derivatives.alpha_step_deg), "must be within (0, 90) degrees");
  if (!(c.derivatives.flap_step_deg > 0.0 && c.derivatives.flap_step_deg < 90.0))
    bad("derivatives.flap_step_deg", num(c.derivatives.flap_step_deg), "must be within (0, 90) degrees");
  if (c.derivatives.flaps && c.flaps.empty())
    bad("derivatives.flaps", "true", "requested but the case has no [[flaps]]");

  for (std::size_t f = 0; f < c.flaps.size(); ++f) {
    const Flap& fl = c.flaps[f];
    const std::string key = "flaps[" + std::to_string(f) + "]";
    const auto& h = fl.hinge;
    std::string hv = "[";  // piecewise, as point() (GCC bug 105329)
    hv += point(h[0]);
    hv += ", ";
    hv += point(h[1]);
    hv += "]";
    bool finite_hinge = true;
    for (const auto& pt : h)
      for (double v : pt) finite_hinge = finite_hinge && finite(v);
    if (!finite_hinge) bad(key + ".hinge", hv, "coordinates must be finite");
    else if (h[0][1] < 0.0 || !(h[1][1] > h[0][1]))
      bad(key + ".hinge", hv, "needs the inboard point first with 0 <= y1 < y2");
    else if (fl.edge == FlapEdge::leading && !(h[1][0] > h[0][0]))
      bad(key + ".hinge", hv, "leading-edge hinge must be swept back (x2 > x1): the listing divides by tan of its sweep");
    if (fl.deflection_deg.empty()) bad(key + ".deflection_deg", "[]", "needs at least one value");
    for (std::size_t i = 0; i < fl.deflection_deg.size(); ++i) {
      const double d = fl.deflection_deg[i];
      if (!finite(d) || std::fabs(d) > kMaxFlapDeg)
        bad(idx(key + ".deflection_deg", i), num(d), "must be within [-60, 60] degrees");
    }
  }
  {
    // The sweep is the product of its lists (operating_points): refuse
    // before it is formed. Each point's result holds about 1 KiB plus its
    // strips (spanwise x 2 sides x 12 doubles); the largest list is named.
    double points = static_cast<double>(c.flight.alpha_deg.size()) *
                    static_cast<double>(std::max<std::size_t>(1, c.flight.height_over_span.size()));
    std::string key = "flight.alpha_deg";
    std::size_t longest = c.flight.alpha_deg.size();
    if (c.flight.height_over_span.size() > longest) {
      key = "flight.height_over_span";
      longest = c.flight.height_over_span.size();
    }
    for (std::size_t f = 0; f < c.flaps.size(); ++f) {
      points *= static_cast<double>(std::max<std::size_t>(1, c.flaps[f].deflection_deg.size()));
      if (c.flaps[f].deflection_deg.size() > longest) {
        key = "flaps[" + std::to_string(f) + "].deflection_deg";
        longest = c.flaps[f].deflection_deg.size();
      }
    }
    const double need = points * (1024.0 + 192.0 * std::max(1, effective_lattice(c).spanwise));
    if (const std::string limit = over_memory(need); !limit.empty()) {
      std::ostringstream m;
      m.precision(3);
      m << "the sweep (the product of flight.alpha_deg, flight.height_over_span and every flap's deflection_deg) "
        << "has " << points << " points, whose results need about " << need / 1073741824.0 << " GiB; " << limit
        << ": split the sweep into several cases";
      bad(key, "(" + std::to_string(longest) + " values)", m.str());
    }
  }
  if (planform_keys_ok) {
    if (delta) {
      check_planform_shape(c, bad);
    } else {
      const PlanformGeometry g = make_planform(p, c.model);
      check_flap_hinges(
          c, g.semi_span, [&](double y) { return g.x_leading_edge(y); },
          [&](double y) { return 1.0 + g.trailing_edge_extra(y); }, bad);
    }
  }
  // alpha < 0 in ground effect: the apex (x = 0, z = 0 on every planform,
  // camber and dihedral included) is c0 sin|alpha| below the root trailing
  // edge, whose height h is given; its height above the ground is h + c0 sin
  // alpha (analysis.cpp ground_images checks the lattice's points, whose
  // first lies a quarter panel behind the apex, and the trailing edge).
  if (planform_keys_ok && out.empty()) {
    double span = 0.0;
    try {
      span = make_planform(p, c.model).span * p.root_chord;
    } catch (const std::invalid_argument&) {
      span = 0.0;  // refused by the analysis with its own message
    }
    for (std::size_t i = 0; span > 0.0 && i < c.flight.alpha_deg.size(); ++i) {
      // The pitch attitude to the ground: alpha plus the flight path angle
      // (the ground is inclined at alpha + gamma to the body, issue 28).
      const double attitude = c.flight.alpha_deg[i] + c.flight.flight_path_deg;
      const double drop = -std::sin(attitude * 3.14159265358979323846 / 180.0) * p.root_chord;
      if (!(drop > 0.0)) continue;
      for (std::size_t j = 0; j < c.flight.height_over_span.size(); ++j) {
        const double hb = c.flight.height_over_span[j];
        if (!std::isfinite(hb) || hb * span > drop) continue;
        std::ostringstream m;
        m.precision(6);
        m << "at alpha = " << c.flight.alpha_deg[i] << " deg"
          << (c.flight.flight_path_deg != 0.0 ? " (pitch attitude to the ground alpha + flight_path_deg = " +
                                                   num(attitude) + " deg)"
                                             : std::string())
          << " the apex is c0 sin|alpha" << (c.flight.flight_path_deg != 0.0 ? " + flight_path_deg" : "")
          << "| = " << drop
          << " below the root trailing edge, whose height is h/b * b = " << hb * span
          << ": the apex would be at or below the ground; the least h/b at this alpha is " << drop / span;
        bad(idx("flight.height_over_span", j), num(hb), m.str());
      }
    }
  }

  for (auto& issue : lifting_line_issues(c)) out.push_back(std::move(issue));  // [section], [model] method

  for (const auto& s : model_switches())
    if (c.model.*(s.member) && !s.implemented_when_true)
      bad("model." + std::string(s.key), "true", "is not yet implemented (only false is accepted)");
  return out;
}

int wake_max_iterations(const Case& c) noexcept {
  if (c.wake.max_iterations) return *c.wake.max_iterations;
  return c.model.variant == Variant::legacy ? kLegacyWakeMaxIterations : kReferenceWakeMaxIterations;
}

double wake_node_spacing(const Case& c) noexcept {
  if (c.wake.node_spacing) return *c.wake.node_spacing;
  return (c.model.variant == Variant::legacy ? kLegacyWakeNodeSpacing : kReferenceWakeNodeSpacing) *
         c.planform.root_chord;
}

LatticeOptions effective_lattice(const Case& c) noexcept {
  LatticeOptions l = c.lattice;
  const bool ref = c.model.variant == Variant::reference;
  if (l.chordwise == kLatticeVariantDefault) l.chordwise = ref ? kReferenceLatticeChordwise : 5;
  if (l.spanwise == kLatticeVariantDefault) l.spanwise = ref ? kReferenceLatticeSpanwise : 4;
  if (l.spacing == Spacing::variant_default) l.spacing = ref ? Spacing::cosine : Spacing::uniform;
  return l;
}

bool lattice_counts_defaulted(const Case& c) noexcept {
  return c.lattice.chordwise == kLatticeVariantDefault || c.lattice.spanwise == kLatticeVariantDefault;
}

std::vector<OperatingPoint> operating_points(const Case& c) {
  std::vector<std::vector<double>> defl;
  for (const auto& f : c.flaps) defl.push_back(f.deflection_deg);
  std::vector<std::vector<double>> combos{{}};
  for (const auto& d : defl) {
    std::vector<std::vector<double>> next;
    for (const auto& base : combos)
      for (double v : d) {
        auto b = base;
        b.push_back(v);
        next.push_back(std::move(b));
      }
    combos = std::move(next);
  }
  std::vector<std::optional<double>> heights;
  if (c.flight.height_over_span.empty()) heights.push_back(std::nullopt);
  for (double h : c.flight.height_over_span)
    heights.push_back(std::isinf(h) ? std::nullopt : std::optional<double>(h));  // +inf: free air (case.hpp)
  std::vector<OperatingPoint> out;
  for (const auto& d : combos)
    for (const auto& h : heights)
      for (double a : c.flight.alpha_deg) out.push_back({a, h, d});
  return out;
}

}  // namespace vlmfig
