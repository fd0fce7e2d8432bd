// report/claims.cpp - one check per checkable claim (see claims.hpp).
#include "vlmfig/report/claims.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <numbers>
#include <numeric>

namespace vlmfig::report {

std::string verdict_name(Verdict v) {
  switch (v) {
    case Verdict::reproduced: return "reproduced";
    case Verdict::not_reproduced: return "not reproduced";
    case Verdict::not_checkable: return "not checkable";
    case Verdict::not_checked: return "not checked here";
    case Verdict::by_construction: return "holds by construction";
  }
  return "?";
}

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string f4(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%.4f", v);
  return std::string(b) == "-0.0000" ? "0.0000" : b;
}
std::string f3(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}
std::string g3(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}
// A figure that can be at round-off (a spread, a deviation): below 1e-12 it
// prints as the bound "< 1e-12", not its last bits, which differ between
// build types and compilers (-O2/-O3, FMA contraction), so the committed
// report does not depend on them (issue 24).
std::string g3_or_roundoff(double v) { return std::fabs(v) < 1e-12 ? std::string("< 1e-12") : g3(v); }

struct Ctx {
  Runner& r;
  Engine e;
  const std::vector<DataSet>& ds;
  const std::vector<Outcome>& run(const Spec& s) { return r.get(e, s); }
};

using CheckFn = std::function<ClaimEngineValue(Ctx&)>;
struct Check {
  CheckFn fn;
  std::string if_pass, if_fail;
  bool modern_only = false;  // the port cannot run it (reported as such)
};

std::vector<double> range(double a, double b, double step) {
  std::vector<double> v;
  for (double x = a; x <= b + 1e-9; x += step) v.push_back(std::round(x * 1000.0) / 1000.0);
  return v;
}

const std::vector<double> kAlphas2 = range(2, 24, 2);                                            // 2..24 step 2
const std::vector<double> kAlphas4 = range(4, 24, 4);                                           // 4..24 step 4
const std::vector<double> kAlphas1 = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};                           // C3-25
const std::vector<double> kFlapH = {1.0, 0.6, 0.5, 0.45, 0.4, 0.35, 0.3, 0.25, 0.2, 0.1};  // C3-32/34

// DATA.FOR 70 deg delta, dihedral -0.1 deg, 5 x 4, 10 wake nodes x 0.2.
Spec wing(WakeModel w, std::vector<double> alphas, std::vector<double> h = {}) {
  Spec s;
  s.le_sweep_deg = 70.0;
  s.dihedral_deg = -0.1;
  s.wake = w;
  s.alpha_deg = std::move(alphas);
  s.heights = std::move(h);
  return s;
}
Spec wingA1(WakeModel w, std::vector<double> alphas) {
  Spec s = wing(w, std::move(alphas));
  s.le_sweep_deg = delta_sweep_deg(1.0);
  s.dihedral_deg = 0.0;
  return s;
}
Spec flapped(WakeModel w, std::vector<double> alphas, std::vector<double> h, double centre) {
  Spec s = wing(w, std::move(alphas), std::move(h));
  s.te_flap = true;
  s.flap_deg = {centre - 0.5, centre + 0.5};
  return s;
}

constexpr WakeModel R = WakeModel::relaxed;
constexpr WakeModel F = WakeModel::flat;

bool increasing(const std::vector<double>& v) {
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1])) return false;
  return true;
}
double spread(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  return mean != 0.0 ? (*hi - *lo) / std::fabs(mean) : 0.0;
}
template <class F_>
std::vector<double> map(const std::vector<Outcome>& o, F_ f) {
  std::vector<double> v;
  for (const auto& x : o) v.push_back(f(x));
  return v;
}
const auto CL = [](const Outcome& o) { return o.loads.CL; };
const auto CLp = [](const Outcome& o) { return o.loads.CL_potential; };
const auto CLv = [](const Outcome& o) { return o.loads.CL_vortex; };
const auto CM = [](const Outcome& o) { return o.loads.CM; };
const auto Kp = [](const Outcome& o) { return o.loads.Kp; };
const auto Kv = [](const Outcome& o) { return o.loads.Kv; };

// y(x) linear interpolation on (xs, ys) sorted by x; nullopt outside.
std::optional<double> interp(std::vector<std::pair<double, double>> pts, double x) {
  std::sort(pts.begin(), pts.end());
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (x >= pts[i - 1].first && x <= pts[i].first && pts[i].first > pts[i - 1].first)
      return pts[i - 1].second +
             (pts[i].second - pts[i - 1].second) * (x - pts[i - 1].first) / (pts[i].first - pts[i - 1].first);
  return std::nullopt;
}

// Unit-elevon increments: flap spec results are [lo deflection..., hi deflection...].
std::vector<double> unit_increment(const std::vector<Outcome>& o, double (*q)(const Outcome&)) {
  const std::size_t n = o.size() / 2;
  std::vector<double> d;
  for (std::size_t i = 0; i < n; ++i) d.push_back(q(o[n + i]) - q(o[i]));
  return d;
}
double qCL(const Outcome& o) { return o.loads.CL; }
double qCM(const Outcome& o) { return o.loads.CM; }

std::vector<Outcome> last(const std::vector<Outcome>& v) { return {v.back()}; }

std::string status(const Outcome& o) {
  return o.wake.model == WakeModel::flat ? "flat"
         : o.wake.converged              ? "converged, " + std::to_string(o.wake.iterations) + " solves"
                                         : "not converged (cap, " + std::to_string(o.wake.iterations) + " solves)";
}

const std::string kNoLattice = " The figure's wing and lattice are not stated (DATA.FOR 70 deg delta on 5 x 4 presumed).";

std::map<std::string, Check> registry() {
  std::map<std::string, Check> m;

  m["C3-20"] = {[](Ctx& c) {
                  const auto r = last(c.run(wing(R, kAlphas2))), f = last(c.run(wing(F, kAlphas2)));
                  const double ratio = (r[0].loads.CL_vortex - f[0].loads.CL_vortex) /
                                       (r[0].loads.CL_potential - f[0].loads.CL_potential);
                  const auto r1 = last(c.run(wingA1(R, kAlphas2))), f1 = last(c.run(wingA1(F, kAlphas2)));
                  const double ratio1 = (r1[0].loads.CL_vortex - f1[0].loads.CL_vortex) /
                                        (r1[0].loads.CL_potential - f1[0].loads.CL_potential);
                  return ClaimEngineValue{true,
                                          f3(ratio) + " (70 deg delta, 5 x 4, relaxed " + status(r[0]) +
                                              "); A = 1: " + f3(ratio1),
                                          {ratio, ratio1}, std::fabs(ratio - 3.7) <= 0.05};
                },
                "",
                "RESTORATION.md A-1: the truncation branch of ZWAKEIN reads COSUMZ(I,II) in the scan; with that "
                "reading the ratio is 3.75, with the chosen COSUMZ(1,II) (supported by C2-15/16, C3-16, C3-29) it is "
                "2.27. The relaxed run at 24 deg ends at the 10-solve cap, so the ratio sits on the truncated branch; "
                "wing and lattice of Fig. 3.12 are not stated."};

  m["C3-21"] = {[](Ctx& c) {
                  const auto r = map(c.run(wing(R, kAlphas2)), CL), f = map(c.run(wing(F, kAlphas2)), CL);
                  std::vector<double> d;
                  for (std::size_t i = 1; i < kAlphas2.size(); ++i) d.push_back(std::fabs(r[i] - f[i]));
                  return ClaimEngineValue{true,
                                          "|CL_relaxed - CL_flat| = " + f4(d.front()) + " (4 deg), " + f4(d[4]) +
                                              " (12), " + f4(d.back()) + " (24); increasing: " +
                                              (increasing(d) ? "yes" : "no"),
                                          d, increasing(d)};
                },
                "Regression check: the difference grows with alpha on the presumed wing.",
                "The difference is not monotonic in alpha: the relaxed wake switches from converged (<= 12 deg) to "
                "the truncated branch (>= 16 deg, QUIRKS.md Q14), which moves Kv by a step." + kNoLattice};

  m["C3-29"] = {[](Ctx& c) {
                  const auto o = c.run(wing(R, kAlphas2)), g = c.run(wing(R, kAlphas2, {0.1}));
                  std::vector<double> fr;
                  for (std::size_t i = 0; i < o.size(); ++i)
                    fr.push_back((g[i].loads.CL_potential - o[i].loads.CL_potential) / (g[i].loads.CL - o[i].loads.CL));
                  const bool pass = std::fabs(fr.back() - 1.0 / 3.0) <= 0.05 && fr[0] >= 0.8 && fr[1] >= 0.8;
                  return ClaimEngineValue{true,
                                          "potential share " + f3(fr.back()) + " at 24 deg; " + f3(fr[0]) + " (2 deg), " +
                                              f3(fr[1]) + " (4 deg); h/b = 0.1",
                                          fr, pass};
                },
                "Regression check (RESTORATION.md A-1 (d) uses it to choose the WI reading).",
                "Share outside 1/3 +- 0.05 at 24 deg or below 0.8 at low alpha." + kNoLattice};

  m["C3-30"] = {[](Ctx& c) {
                  const auto o = last(c.run(wing(R, kAlphas2))), g = last(c.run(wing(R, kAlphas2, {0.1})));
                  const double vp = o[0].loads.CL_vortex / o[0].loads.CL_potential;
                  const double inc = (g[0].loads.CL_vortex - o[0].loads.CL_vortex) /
                                     (g[0].loads.CL_potential - o[0].loads.CL_potential);
                  const bool pass = vp >= 0.8 && vp <= 1.25 && std::fabs(inc - 2.0) <= 0.4;
                  return ClaimEngineValue{true, "CLv/CLp = " + f3(vp) + " (free air); increase ratio " + f3(inc) + " (h/b 0.1)",
                                          {vp, inc}, pass};
                },
                "Regression check of both ratios at 24 deg.",
                "One of the two ratios is outside the project's reading of 'nearly equal' (0.8..1.25) / 'twice' "
                "(2 +- 20 %)." + kNoLattice};

  m["C3-25"] = {[](Ctx& c) {
                  const auto o = map(c.run(wing(F, kAlphas1)), CL), g = map(c.run(wing(F, kAlphas1, {0.1})), CL);
                  std::vector<double> pct;
                  for (std::size_t i = 0; i < o.size(); ++i) pct.push_back(100.0 * (g[i] - o[i]) / o[i]);
                  const auto k = std::max_element(pct.begin(), pct.end()) - pct.begin();
                  const double am = kAlphas1[k];
                  return ClaimEngineValue{true,
                                          "peak " + f3(pct[k]) + " % at alpha " + f3(am) + " deg (flat wake, h/b 0.1, 1..10 deg)",
                                          pct, am >= 2.0 && am <= 4.0};
                },
                "Regression check: the flat-wake percent increase peaks near 3 deg.",
                "The flat-wake percent increase does not peak in 2..4 deg. The flat wake lies in the chord plane and "
                "approaches the ground as alpha grows; the peak depends on the wake length NWAKE x WAKDEL and the "
                "image quirk (QUIRKS.md Q1)." + kNoLattice};

  m["C3-24"] = {[](Ctx& c) {
                  const std::vector<double> a = {2, 4, 6};
                  const auto r = c.run(wing(R, kAlphas2, {0.1})), f = c.run(wing(F, kAlphas2, {0.1}));
                  bool pass = true;
                  std::vector<double> d;
                  for (std::size_t i = 0; i < a.size(); ++i) {
                    d.push_back(f[i].loads.CL_potential - r[i].loads.CL_potential);
                    d.push_back(f[i].loads.CL_vortex - r[i].loads.CL_vortex);
                    pass = pass && d[d.size() - 2] > 0 && d.back() > 0;
                  }
                  return ClaimEngineValue{true,
                                          "flat - relaxed at 2/4/6 deg: CLp " + g3(d[0]) + ", " + g3(d[2]) + ", " + g3(d[4]) +
                                              "; CLv " + g3(d[1]) + ", " + g3(d[3]) + ", " + g3(d[5]),
                                          d, pass};
                },
                "Regression check.", "Not both flat-wake lifts above the relaxed ones." + kNoLattice};

  m["C3-27"] = {[](Ctx& c) {
                  const std::vector<double> h = {1.0, 0.5, 0.3, 0.2, 0.1};
                  std::vector<double> all;
                  bool pass = true;
                  std::string t;
                  for (double a : {10.0, 20.0}) {
                    std::vector<double> v;
                    for (double x : h) v.push_back(c.run(wing(R, {a}, {x}))[0].loads.CL);
                    pass = pass && increasing(v);
                    all.insert(all.end(), v.begin(), v.end());
                    t += (t.empty() ? "" : "; ") + std::string("alpha ") + f3(a).substr(0, 2) + ": CL " + f4(v.front()) +
                         " (h/b 1) -> " + f4(v.back()) + " (0.1)";
                  }
                  return ClaimEngineValue{true, t + (pass ? "; monotonic" : "; NOT monotonic"), all, pass};
                },
                "Regression check: CL rises monotonically as h/b falls at 10 and 20 deg.",
                "CL does not rise monotonically as the wing approaches the ground."};

  m["C2-15"] = {[](Ctx& c) {
                  const auto f = map(c.run(wing(F, kAlphas2)), Kp), r = map(c.run(wing(R, kAlphas2)), Kp),
                             g = map(c.run(wing(R, kAlphas2, {0.1})), Kp);
                  bool ge = true;
                  for (std::size_t i = 0; i < r.size(); ++i) ge = ge && g[i] > r[i];
                  const double sf = spread(f), sr = spread(r);
                  return ClaimEngineValue{true,
                                          "Kp spread 2..24 deg: flat " + g3_or_roundoff(sf) + ", relaxed " + g3_or_roundoff(sr) +
                                              "; Kp(h/b 0.1) > Kp(free air) at every alpha: " + (ge ? "yes" : "no"),
                                          {sf, sr}, sf < 1e-3 && sr < 0.02 && ge};
                },
                "Regression check.",
                "A Kp spread above the stated bounds (flat < 1e-3, relaxed < 2 %) or Kp not raised by the ground."};

  m["C2-16"] = {[](Ctx& c) {
                  const auto f = map(c.run(wing(F, kAlphas2)), Kv), r = map(c.run(wing(R, kAlphas2)), Kv);
                  const auto rp = map(c.run(wing(R, kAlphas2)), Kp);
                  const double sf = spread(f), sr = spread(r), sp = spread(rp);
                  return ClaimEngineValue{true,
                                          "Kv spread 2..24 deg: flat " + g3_or_roundoff(sf) + ", relaxed " + g3_or_roundoff(sr) +
                                              " (relaxed Kp spread " + g3_or_roundoff(sp) + ")",
                                          {sf, sr, sp}, sf < 0.01 && sr > sp};
                },
                "Regression check: flat-wake Kv nearly constant, relaxed-wake Kv varies more than Kp.",
                "Flat-wake Kv not constant to 1 % (project choice), or the relaxed Kv varies less than Kp."};

  m["C3-02"] = {[](Ctx& c) {
                  const auto p = map(c.run(wingA1(R, kAlphas2)), CLp);
                  std::vector<double> s;
                  for (std::size_t i = 1; i < p.size(); ++i) s.push_back((p[i] - p[i - 1]) / 2.0);
                  bool dec = true;
                  for (std::size_t i = 1; i < s.size(); ++i) dec = dec && s[i] < s[i - 1];
                  return ClaimEngineValue{true,
                                          "dCLp/dalpha " + f4(s.front()) + " /deg (2-4) -> " + f4(s.back()) +
                                              " (22-24); strictly decreasing: " + (dec ? "yes" : "no"),
                                          s, dec};
                },
                "Regression check (A = 1.0 delta, inferred wing).",
                "The potential slope is not strictly decreasing on the A = 1 delta (inferred wing)."};

  m["C3-03"] = {[](Ctx& c) {
                  const auto r = map(c.run(wingA1(R, kAlphas2)), Kp), f = map(c.run(wingA1(F, kAlphas2)), Kp);
                  double mx = 0.0;
                  for (std::size_t i = 0; i < r.size(); ++i) mx = std::max(mx, std::fabs(r[i] / f[i] - 1.0));
                  return ClaimEngineValue{true,
                                          "max |Kp_relaxed/Kp_flat - 1| = " + g3(mx) + " (A = 1, 2..24 deg); Kp(flat) = " +
                                              f4(f[0]) + " vs VLM-SA 1.294",
                                          {mx, f[0]}, mx <= 0.01};
                },
                "Checkable part (a) holds; TN D-3767's Kp is not available as a number, so the comparison itself "
                "is not checked.",
                "Relaxed and flat Kp differ by more than 1 % on the A = 1 delta; TN D-3767's Kp is not available."};

  m["C3-04"] = {[](Ctx& c) {
                  const auto a = range(8, 24, 2);
                  const auto r = c.run(wingA1(R, a)), f = c.run(wingA1(F, a));
                  bool pass = true;
                  std::vector<double> d;
                  for (std::size_t i = 0; i < a.size(); ++i) {
                    const double dv = std::fabs(r[i].loads.Kv / f[i].loads.Kv - 1.0);
                    const double dp = std::fabs(r[i].loads.Kp / f[i].loads.Kp - 1.0);
                    d.push_back(dv);
                    d.push_back(dp);
                    pass = pass && dv > dp;
                  }
                  return ClaimEngineValue{true,
                                          "at 24 deg: |dKv|/Kv = " + g3(d[d.size() - 2]) + ", |dKp|/Kp = " + g3(d.back()) +
                                              "; inequality at every alpha 8..24: " + (pass ? "yes" : "no"),
                                          d, pass};
                },
                "Regression check (A = 1.0 delta).", "The relaxed wake moves Kp relatively more than Kv at some alpha."};

  m["C3-16"] = {[](Ctx& c) {
                  const auto r = map(c.run(wingA1(R, kAlphas2)), Kv);
                  bool nondec = true;
                  for (std::size_t i = 1; i < r.size(); ++i) nondec = nondec && r[i] >= r[i - 1];
                  return ClaimEngineValue{true,
                                          "relaxed Kv " + f3(r.front()) + " (2 deg) -> " + f3(r.back()) +
                                              " (24 deg); non-decreasing: " + (nondec ? "yes" : "no"),
                                          r, nondec && r.back() > r.front()};
                },
                "Checkable part (Kv rises with alpha on the A = 1 delta) holds; the cross-over angle needs TN D-3767's "
                "Kv, which is not available.",
                "Kv of the A = 1 delta does not rise monotonically with alpha; the truncated wake iteration "
                "(QUIRKS.md Q14) changes Kv where it starts. TN D-3767's Kv is not available."};

  m["C3-01"] = {[](Ctx& c) {
                  const DataSet* pol = nullptr;
                  for (const auto& d : c.ds)
                    if (d.id == "polhamus_tnd3767_fig12") pol = &d;
                  if (!pol) return ClaimEngineValue{false, "data set missing", {}, false};
                  const auto cls = classify(*pol);
                  std::vector<double> as;
                  std::vector<std::pair<double, double>> pts;
                  for (std::size_t i = 0; i < pol->rows.size(); ++i) {
                    const auto A = number(pol->rows[i], "AR"), a = number(pol->rows[i], "alpha_deg"),
                               cl = number(pol->rows[i], "CL");
                    if (cls[i].status == RowStatus::excluded || !A || *A != 1.0 || !a || *a == 0.0) continue;
                    as.push_back(*a);
                    if (*a <= 12.0) pts.emplace_back(*a, *cl);
                  }
                  std::sort(as.begin(), as.end());
                  as.erase(std::unique(as.begin(), as.end()), as.end());
                  Spec s;  // the same Spec as the experiment comparison (shared cache)
                  s.le_sweep_deg = delta_sweep_deg(1.0);
                  s.alpha_deg = as;
                  const auto& o = c.run(s);
                  double mx = 0.0;
                  for (const auto& [a, cl] : pts) {
                    const auto k = std::lower_bound(as.begin(), as.end(), a) - as.begin();
                    mx = std::max(mx, std::fabs(o[k].loads.CL - cl));
                  }
                  return ClaimEngineValue{true,
                                          "max |CL - CL_exp| = " + f4(mx) + " over " + std::to_string(pts.size()) +
                                              " Polhamus A = 1 points, alpha <= 12 deg (5 x 4, relaxed)",
                                          {mx}, mx <= 0.02};
                },
                "Checked against the Polhamus A = 1 data (a plausible but unconfirmed stand-in for Fig. 3.1's "
                "experiment); APAS is not available.",
                "Beyond the 0.02 'agree well' band against the Polhamus A = 1 data, which may not be Fig. 3.1's "
                "experiment; APAS not available."};

  m["C3-19"] = {[](Ctx& c) {
                  const auto o = map(c.run(wing(R, kAlphas2)), CM), g = map(c.run(wing(R, kAlphas2, {0.1})), CM);
                  bool below = true;
                  for (std::size_t i = 0; i < o.size(); ++i) below = below && g[i] < o[i];
                  auto slope = [&](const std::vector<double>& y) {
                    const double n = static_cast<double>(y.size());
                    double sx = 0, sy = 0, sxx = 0, sxy = 0;
                    for (std::size_t i = 0; i < y.size(); ++i) {
                      sx += kAlphas2[i];
                      sy += y[i];
                      sxx += kAlphas2[i] * kAlphas2[i];
                      sxy += kAlphas2[i] * y[i];
                    }
                    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
                  };
                  const double so = slope(o), sg = slope(g);
                  const double rel = std::fabs(sg) / std::fabs(so) - 1.0;
                  return ClaimEngineValue{true,
                                          "CM(h/b 0.1) below free air at every alpha: " + std::string(below ? "yes" : "no") +
                                              "; dCM/dalpha " + f4(so) + " (free air) vs " + f4(sg) + " /deg (" +
                                              f3(100 * rel) + " %)",
                                          {so, sg}, below && rel >= 0.0 && rel < 0.10};
                },
                "Regression check.",
                "Either CM is not more nose-down near the ground at every alpha, or the slope grows by more than "
                "the 10 % read as 'nearly constant'." + kNoLattice};

  auto matched = [](const std::vector<Outcome>& a, const std::vector<Outcome>& b, bool potential) {
    // max |CM_a - CM_b(CL_a)| over a's points inside b's CL range
    std::vector<std::pair<double, double>> pb;
    for (const auto& o : b)
      pb.emplace_back(potential ? o.loads.CL_potential : o.loads.CL, potential ? o.loads.CM_potential : o.loads.CM);
    double mx = 0.0;
    for (const auto& o : a)
      if (auto y = interp(pb, potential ? o.loads.CL_potential : o.loads.CL))
        mx = std::max(mx, std::fabs((potential ? o.loads.CM_potential : o.loads.CM) - *y));
    return mx;
  };

  m["C3-22"] = {[matched](Ctx& c) {
                  const auto& r = c.run(wing(R, kAlphas2));
                  const auto& f = c.run(wing(F, kAlphas2));
                  const double dt = matched(r, f, false), dp = matched(r, f, true);
                  return ClaimEngineValue{true, "max |CM_relaxed - CM_flat| at matched CL: total " + f4(dt) +
                                                    ", potential " + f4(dp),
                                          {dt, dp}, dt < 0.005 && dp < 0.005};
                },
                "Regression check (free air).",
                "The flat- and relaxed-wake CM(CL) curves differ by more than 0.005 (project reading of "
                "'identical')." + kNoLattice};

  m["C3-23"] = {[](Ctx& c) {
                  const auto& r = c.run(wing(R, kAlphas2));
                  std::vector<double> s;
                  for (std::size_t i = 1; i < r.size(); ++i)
                    s.push_back((r[i].loads.CM_potential - r[i - 1].loads.CM_potential) /
                                (r[i].loads.CL_potential - r[i - 1].loads.CL_potential));
                  bool more_neg = true;
                  for (std::size_t i = 1; i < s.size(); ++i) more_neg = more_neg && s[i] < s[i - 1];
                  // linear fit CM(CL)
                  const double n = static_cast<double>(r.size());
                  double sx = 0, sy = 0, sxx = 0, sxy = 0, lo = 1e300, hi = -1e300;
                  for (const auto& o : r) {
                    sx += o.loads.CL;
                    sy += o.loads.CM;
                    sxx += o.loads.CL * o.loads.CL;
                    sxy += o.loads.CL * o.loads.CM;
                    lo = std::min(lo, o.loads.CM);
                    hi = std::max(hi, o.loads.CM);
                  }
                  const double b = (n * sxy - sx * sy) / (n * sxx - sx * sx), a0 = (sy - b * sx) / n;
                  double res = 0.0;
                  for (const auto& o : r) res = std::max(res, std::fabs(o.loads.CM - (a0 + b * o.loads.CL)));
                  const double frac = hi > lo ? res / (hi - lo) : 0.0;
                  return ClaimEngineValue{true,
                                          "dCMp/dCLp " + f4(s.front()) + " -> " + f4(s.back()) + " (more negative: " +
                                              (more_neg ? "yes" : "no") + "); CM(CL) max linear-fit residual " +
                                              f3(100 * frac) + " % of range",
                                          {s.front(), s.back(), frac}, more_neg && frac < 0.02};
                },
                "Regression check (free air, relaxed wake).",
                "Either the potential moment slope does not become steadily more negative, or CM(CL) departs "
                "from a line by more than 2 % of its range (project choice)." + kNoLattice};

  auto xcp_pairs = [](const std::vector<Outcome>& o) {
    std::vector<std::pair<double, double>> v;
    for (const auto& x : o) v.emplace_back(x.loads.CL, -x.loads.CM / (x.loads.CL / std::cos(x.alpha_deg * kDeg)));
    return v;
  };

  m["C3-28"] = {[xcp_pairs](Ctx& c) {
                  const auto& r = c.run(wing(R, kAlphas2, {0.1}));
                  const auto& f = c.run(wing(F, kAlphas2, {0.1}));
                  const auto pf = xcp_pairs(f);
                  std::vector<std::pair<double, double>> cmf;
                  for (const auto& o : f) cmf.emplace_back(o.loads.CL, o.loads.CM);
                  bool aft = true;
                  double mx = 0.0, mn = 1e300;
                  int n = 0;
                  for (const auto& [cl, x] : xcp_pairs(r)) {
                    const auto xf = interp(pf, cl);
                    const auto cf = interp(cmf, cl);
                    if (!xf || !cf) continue;
                    ++n;
                    aft = aft && x > *xf;
                    const double cmr = -x * cl;  // proportional; relative difference uses CM directly below
                    (void)cmr;
                  }
                  for (const auto& o : r)
                    if (auto cf = interp(cmf, o.loads.CL)) {
                      const double rel = std::fabs(o.loads.CM - *cf) / std::fabs(*cf);
                      mx = std::max(mx, rel);
                      mn = std::min(mn, rel);
                    }
                  const bool pass = n > 0 && aft && mx >= 0.01 && mx <= 0.10;
                  return ClaimEngineValue{true,
                                          "h/b 0.1, matched CL (" + std::to_string(n) + " points): x_cp relaxed aft of flat: " +
                                              (aft ? "yes" : "no") + "; |dCM|/|CM| up to " + f3(100 * mx) + " %",
                                          {mx}, pass};
                },
                "Regression check (h/b = 0.1 presumed).",
                "Relaxed-wake centre of pressure not aft of the flat-wake one at every matched CL, or the CM "
                "difference outside 1-10 % ('a few percent', project choice). Height not stated (h/b 0.1 presumed)." +
                    kNoLattice};

  m["C3-31"] = {[xcp_pairs](Ctx& c) {
                  const auto po = xcp_pairs(c.run(wing(R, kAlphas2)));
                  double mx = 0.0;
                  int n = 0;
                  for (const auto& [cl, x] : xcp_pairs(c.run(wing(R, kAlphas2, {0.1}))))
                    if (auto xo = interp(po, cl)) {
                      ++n;
                      mx = std::max(mx, std::fabs(x - *xo));
                    }
                  return ClaimEngineValue{true, "max |x_cp(h/b 0.1) - x_cp(free air)| = " + f4(mx) + " c0 over " +
                                                    std::to_string(n) + " matched-CL points",
                                          {mx}, n > 0 && mx < 0.01};
                },
                "Regression check.",
                "The centre of pressure moves by more than 0.01 c0 between free air and h/b = 0.1 at matched CL "
                "(project reading of 'not significantly')." + kNoLattice};

  m["C3-37"] = {[](Ctx& c) {
                  const std::vector<double> a = {16, 20, 24};
                  auto pick = [](const std::vector<Outcome>& v) { return std::vector<Outcome>{v[7], v[9], v[11]}; };
                  const auto ro = pick(c.run(wing(R, kAlphas2))), fo = pick(c.run(wing(F, kAlphas2))),
                             rg = pick(c.run(wing(R, kAlphas2, {0.1}))), fg = pick(c.run(wing(F, kAlphas2, {0.1})));
                  bool pass = true;
                  std::vector<double> d;
                  for (std::size_t i = 0; i < a.size(); ++i) {
                    const double go = std::fabs(ro[i].loads.CL - fo[i].loads.CL),
                                 gg = std::fabs(rg[i].loads.CL - fg[i].loads.CL);
                    d.push_back(go);
                    d.push_back(gg);
                    pass = pass && gg > go;
                  }
                  const double wv = std::fabs(ro[2].loads.CL_vortex - fo[2].loads.CL_vortex),
                               wp = std::fabs(ro[2].loads.CL_potential - fo[2].loads.CL_potential),
                               gv = std::fabs(rg[2].loads.CL_vortex - ro[2].loads.CL_vortex),
                               gp = std::fabs(rg[2].loads.CL_potential - ro[2].loads.CL_potential);
                  pass = pass && wv > wp && gv > gp;
                  d.insert(d.end(), {wv, wp, gv, gp});
                  return ClaimEngineValue{true,
                                          "wake effect on CL at 24 deg: free air " + f4(d[4]) + ", h/b 0.1 " + f4(d[5]) +
                                              "; at 24 deg |dCLv| vs |dCLp|: wake " + f4(wv) + " vs " + f4(wp) +
                                              ", ground " + f4(gv) + " vs " + f4(gp),
                                          d, pass};
                },
                "Regression check of the three inequalities at 16-24 deg.",
                "At least one inequality fails (wake effect larger in ground effect; vortex lift more sensitive "
                "than potential lift to wake and ground)." + kNoLattice};

  // Flap claims: unit elevon = CM(delta + 0.5) - CM(delta - 0.5), DATA.FOR flap, relaxed wake.
  m["C3-32"] = {[](Ctx& c) {
                  bool pass = true;
                  std::vector<double> all;
                  std::string t;
                  for (double a : {8.0, 16.0, 24.0}) {
                    std::vector<double> d = {unit_increment(c.run(flapped(R, {a}, {}, 8.0)), qCL)[0]};
                    for (double h : kFlapH) d.push_back(unit_increment(c.run(flapped(R, {a}, {h}, 8.0)), qCL)[0]);
                    const bool mono = increasing(d);
                    // slopes vs h (h falling)
                    std::vector<double> s, hh;
                    for (std::size_t i = 2; i < d.size(); ++i) {
                      s.push_back((d[i] - d[i - 1]) / (kFlapH[i - 2] - kFlapH[i - 1]));
                      hh.push_back(0.5 * (kFlapH[i - 2] + kFlapH[i - 1]));
                    }
                    bool grows = true;
                    for (std::size_t i = 1; i < s.size(); ++i) grows = grows && s[i] > s[i - 1];
                    std::string infl = "none";
                    double hinf = -1.0;
                    for (std::size_t i = 2; i < s.size(); ++i)
                      if ((s[i] - s[i - 1]) * (s[i - 1] - s[i - 2]) < 0) {
                        hinf = hh[i - 1];
                        infl = f3(hinf);
                        break;
                      }
                    if (a < 20) pass = pass && mono && grows;
                    else pass = pass && mono && hinf >= 0.35 && hinf <= 0.45;
                    all.insert(all.end(), d.begin(), d.end());
                    t += (t.empty() ? "" : "; ") + std::string("alpha ") + std::to_string(static_cast<int>(a)) +
                         ": dCL " + f4(d.front()) + " (free air) -> " + f4(d.back()) + " (h/b 0.1), monotonic " +
                         (mono ? "yes" : "no") + (a < 20 ? std::string(", slope grows ") + (grows ? "yes" : "no")
                                                         : ", first slope-change near h/b " + infl);
                  }
                  return ClaimEngineValue{true, t, all, pass};
                },
                "Regression check on the presumed flap (DATA.FOR) and unit deflection 7.5 -> 8.5 deg.",
                "Not every part holds (monotonic dCL for all three alphas; continuously growing slope at 8 and 16 deg; "
                "a slope change near h/b = 0.4 at 24 deg). Elevon geometry, wake model and h/b grid of Fig. 3.19 are "
                "not stated (DATA.FOR flap, relaxed wake presumed); the relaxed wake is truncated at low h/b "
                "(QUIRKS.md Q14), which makes the curves ragged." + kNoLattice};

  m["C3-34"] = {[](Ctx& c) {
                  bool pass = true;
                  std::vector<double> all;
                  std::string t;
                  for (double a : {8.0, 16.0, 24.0}) {
                    std::vector<double> d = {std::fabs(unit_increment(c.run(flapped(R, {a}, {}, 8.0)), qCM)[0])};
                    for (double h : kFlapH) d.push_back(std::fabs(unit_increment(c.run(flapped(R, {a}, {h}, 8.0)), qCM)[0]));
                    const bool mono = increasing(d);
                    const auto k = std::max_element(d.begin() + 1, d.end()) - d.begin();
                    const double hmax = kFlapH[k - 1];
                    if (a < 20) pass = pass && mono;
                    else pass = pass && hmax >= 0.25 && hmax <= 0.35 && k + 1 < static_cast<long>(d.size());
                    all.insert(all.end(), d.begin(), d.end());
                    t += (t.empty() ? "" : "; ") + std::string("alpha ") + std::to_string(static_cast<int>(a)) +
                         ": |dCM| " + f4(d.front()) + " -> " + f4(d.back()) +
                         (a < 20 ? std::string(", monotonic ") + (mono ? "yes" : "no") : ", max at h/b " + f3(hmax));
                  }
                  return ClaimEngineValue{true, t, all, pass};
                },
                "Regression check on the presumed flap and unit deflection.",
                "Monotonic at 8/16 deg or a maximum near h/b = 0.3 at 24 deg does not hold on the presumed flap "
                "(DATA.FOR), relaxed wake (truncated at low h/b, QUIRKS.md Q14)." + kNoLattice};

  auto alpha_peak = [](Ctx& c, double (*q)(const Outcome&), const std::string& name) {
    const auto a = range(8, 24, 2);
    auto d = unit_increment(c.run(flapped(R, a, {0.1}, 8.0)), q);
    for (auto& x : d) x = std::fabs(x);
    const auto k = std::max_element(d.begin(), d.end()) - d.begin();
    return ClaimEngineValue{true, "h/b 0.1: " + name + " peaks at alpha " + f3(a[k]).substr(0, 4) + " deg (" + f4(d[k]) + ")",
                            d, a[k] > 16.0 && a[k] < 24.0};
  };
  m["C3-33"] = {[alpha_peak](Ctx& c) { return alpha_peak(c, qCL, "|dCL|"); }, "Regression check.",
                "The peak over alpha 8..24 is not strictly inside (16, 24) deg on the presumed wing/flap." + kNoLattice};
  m["C3-35"] = {[alpha_peak](Ctx& c) { return alpha_peak(c, qCM, "|dCM|"); }, "Regression check.",
                "The peak over alpha 8..24 is not strictly inside (16, 24) deg on the presumed wing/flap." + kNoLattice};

  m["C3-08"] = {[](Ctx& c) {
                  const auto d8 = unit_increment(c.run(flapped(R, kAlphas2, {}, 8.0)), qCM);
                  const auto d20 = unit_increment(c.run(flapped(R, kAlphas2, {}, 20.0)), qCM);
                  std::vector<double> a8, a20;
                  for (double x : d8) a8.push_back(std::fabs(x));
                  for (double x : d20) a20.push_back(std::fabs(x));
                  std::vector<double> all = a8;
                  all.insert(all.end(), a20.begin(), a20.end());
                  return ClaimEngineValue{true,
                                          "|dCM| per unit elevon, 2 -> 24 deg: delta 8: " + f4(a8.front()) + " -> " +
                                              f4(a8.back()) + " (increasing " + (increasing(a8) ? "yes" : "no") +
                                              "); delta 20: " + f4(a20.front()) + " -> " + f4(a20.back()) +
                                              " (increasing " + (increasing(a20) ? "yes" : "no") + ")",
                                          all, increasing(a8) && increasing(a20)};
                },
                "Regression check (free air; CL rises with alpha, so 'with CL' is read as 'with alpha').",
                "|dCM| does not rise with alpha for both deflections on the presumed flap (DATA.FOR)." + kNoLattice};

  m["C3-09"] = {[](Ctx& c) {
                  const auto r8 = unit_increment(c.run(flapped(R, kAlphas2, {}, 8.0)), qCM);
                  const auto r20 = unit_increment(c.run(flapped(R, kAlphas2, {}, 20.0)), qCM);
                  const auto f8 = unit_increment(c.run(flapped(F, kAlphas2, {}, 8.0)), qCM);
                  const auto f20 = unit_increment(c.run(flapped(F, kAlphas2, {}, 20.0)), qCM);
                  bool pass = true;
                  double rr = 0, rf = 0;
                  for (std::size_t i = 0; i < r8.size(); ++i) {
                    pass = pass && std::fabs(r20[i]) < std::fabs(r8[i]);
                    rr += std::fabs(r20[i] / r8[i]) / static_cast<double>(r8.size());
                    rf += std::fabs(f20[i] / f8[i]) / static_cast<double>(r8.size());
                  }
                  return ClaimEngineValue{true,
                                          "mean |dCM(20)|/|dCM(8)|: relaxed " + f3(rr) + ", flat " + f3(rf) +
                                              "; smaller at 20 deg at every alpha: " + (pass ? "yes" : "no"),
                                          {rr, rf}, pass};
                },
                "Regression check (same alpha used as 'same CL'; the flat-wake ratio is shown for the paper's "
                "attribution to the free wake).",
                "Control power at 20 deg not below that at 8 deg at every alpha." + kNoLattice};

  m["C3-13"] = {[](Ctx& c) {
                  const std::vector<double> a = {4, 8, 12};
                  const auto o = unit_increment(c.run(flapped(R, kAlphas4, {}, 20.0)), qCM);
                  const auto g = unit_increment(c.run(flapped(R, kAlphas4, {0.11}, 20.0)), qCM);
                  bool pass = true;
                  std::vector<double> d;
                  for (std::size_t i = 0; i < a.size(); ++i) {
                    pass = pass && g[i] < o[i];
                    d.push_back(g[i] - o[i]);
                  }
                  return ClaimEngineValue{true,
                                          "dCM(h/b 0.11) - dCM(free air) at 4, 8, 12 deg: " + g3(d.front()) + " .. " +
                                              g3(d.back()) + "; more nose-down at every alpha: " + (pass ? "yes" : "no"),
                                          d, pass};
                },
                "Regression check (same alpha as a proxy for same CL; h/b = 0.11 from p. 48-49).",
                "The ground does not add nose-down control power at every low-medium alpha on the presumed flap "
                "(DATA.FOR)." + kNoLattice};

  m["C3-14"] = {[](Ctx& c) {
                  const auto a = kAlphas4;
                  const auto& oo = c.run(flapped(R, a, {}, 20.0));
                  const auto o = unit_increment(oo, qCM);
                  const auto g = unit_increment(c.run(flapped(R, a, {0.11}, 20.0)), qCM);
                  double cross = -1.0;
                  for (std::size_t i = 1; i < a.size(); ++i)
                    if ((g[i] - o[i]) * (g[i - 1] - o[i - 1]) < 0) {
                      const double t = (g[i - 1] - o[i - 1]) / ((g[i - 1] - o[i - 1]) - (g[i] - o[i]));
                      const std::size_t n = oo.size() / 2;
                      cross = oo[n + i - 1].loads.CL + t * (oo[n + i].loads.CL - oo[n + i - 1].loads.CL);
                      break;
                    }
                  return ClaimEngineValue{true,
                                          cross < 0 ? std::string("no cross-over of dCM(h/b 0.11) and dCM(free air) in 2..24 deg")
                                                    : "cross-over at CL = " + f3(cross),
                                          {cross}, cross > 0 && std::fabs(cross - 1.0) <= 0.1};
                },
                "Checked part: the cross-over CL; the 'CL = 2.0' sentence is implausible for this wing.",
                "No GE/free-air cross-over of the unit-elevon dCM near CL = 1.0 on the presumed wing/flap; the "
                "text's CL = 2.0 is beyond this wing's range (probably a misprint)." + kNoLattice};

  m["C3-36"] = {[](Ctx& c) {
                  int n = 0, ok = 0;
                  for (double a : {8.0, 16.0, 24.0}) {
                    const auto& o = c.run(flapped(R, {a}, {}, 8.0));
                    const double l0 = std::fabs(unit_increment(o, qCL)[0]), m0 = std::fabs(unit_increment(o, qCM)[0]);
                    for (double h : kFlapH) {
                      const auto& g = c.run(flapped(R, {a}, {h}, 8.0));
                      ++n;
                      if (std::fabs(unit_increment(g, qCL)[0]) > l0 && std::fabs(unit_increment(g, qCM)[0]) > m0) ++ok;
                    }
                  }
                  const double fr = static_cast<double>(ok) / n;
                  return ClaimEngineValue{true,
                                          std::to_string(ok) + " of " + std::to_string(n) +
                                              " (alpha, h/b) points have larger |dCL| and |dCM| than free air",
                                          {fr}, fr >= 0.75};
                },
                "'Generally' read as at least 75 % of the C3-32 grid (project choice).",
                "Fewer than 75 % of the C3-32 grid points show both increments larger in ground effect."};

  m["C3-26"] = {[](Ctx& c) {
                  const auto o = map(c.run(wing(R, kAlphas2)), CL), g = map(c.run(wing(R, kAlphas2, {0.1})), CL);
                  std::vector<double> pct;
                  for (std::size_t i = 0; i < o.size(); ++i) pct.push_back(100.0 * (g[i] - o[i]) / o[i]);
                  const double sp = spread(pct);
                  const bool rise = pct.back() >= pct[pct.size() - 3];
                  return ClaimEngineValue{true,
                                          "relaxed-wake increase " + f3(pct.front()) + " % (2 deg) .. " + f3(pct.back()) +
                                              " % (24 deg); relative spread " + f3(sp) + "; rise 20 -> 24: " +
                                              (rise ? "yes" : "no"),
                                          pct, sp < 0.5 && rise};
                },
                "Checkable part (roughly flat in alpha, rising toward 24 deg; project reading: spread < 50 %); "
                "Ref. 4 data not available.",
                "The relaxed-wake percent increase is not roughly flat with a rise toward 24 deg (project reading: "
                "spread < 50 %, rise from 20 to 24 deg); Ref. 4 data not available." + kNoLattice};

  m["C3-07"] = {[](Ctx& c) {
                  const auto& r = c.run(wingA1(R, kAlphas2));
                  double cross = -1.0;
                  std::vector<double> d;
                  for (const auto& o : r) {
                    const double ca = std::cos(o.alpha_deg * kDeg);
                    const double xp = -o.loads.CM_potential / (o.loads.CL_potential / ca);
                    const double xv = -o.loads.CM_vortex / o.loads.CL_vortex;
                    d.push_back(xp - xv);
                  }
                  for (std::size_t i = 1; i < d.size(); ++i)
                    if (d[i] * d[i - 1] < 0) {
                      const double t = d[i - 1] / (d[i - 1] - d[i]);
                      cross = r[i - 1].loads.CL + t * (r[i].loads.CL - r[i - 1].loads.CL);
                      break;
                    }
                  const bool aft = d.back() > 0;
                  return ClaimEngineValue{true,
                                          (cross < 0 ? std::string("no crossing of x_cp,p and x_cp,v in 2..24 deg")
                                                     : "crossing at CL = " + f3(cross)) +
                                              "; x_cp,p - x_cp,v at 24 deg = " + f4(d.back()) + " c0",
                                          d, cross > 0 && std::fabs(cross - 0.11) <= 0.02 && aft};
                },
                "Checked on the A = 1 delta (inferred wing), centroid reading.",
                "The potential- and vortex-lift centroids do not cross near CL = 0.11 with the potential one aft "
                "above it (A = 1 delta inferred, centroid reading; the moments-themselves reading is not checked). "
                "The vortex moment arm is the strip's leading edge (C2-19) and the potential arm the 3/4-chord "
                "control point (QUIRKS.md Q7), which shifts the potential centroid aft by 0.5 panel chord."};

  m["C3-15"] = {[](Ctx& c) {
                  std::vector<double> ratio, kp;
                  for (double A : {1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0}) {
                    Spec s = wing(F, {1.0});
                    s.le_sweep_deg = delta_sweep_deg(A);
                    s.dihedral_deg = 0.0;
                    const double k = c.run(s)[0].loads.Kp;
                    kp.push_back(k);
                    ratio.push_back(k / (std::numbers::pi * A / 2.0));
                  }
                  bool bound = true;
                  for (std::size_t i = 0; i < ratio.size(); ++i) bound = bound && ratio[i] < 1.0;
                  for (std::size_t i = 1; i < ratio.size(); ++i) bound = bound && ratio[i] < ratio[i - 1];
                  const double e1 = kp[0] / 1.29414 - 1.0, e2 = kp[2] / 2.20084 - 1.0;
                  std::vector<double> nums = kp;
                  return ClaimEngineValue{true,
                                          "Kp(A = 1) " + f4(kp[0]) + " (VLM-SA 1.2941, " + f3(100 * e1) + " %), Kp(A = 2) " +
                                              f4(kp[2]) + " (2.2008, " + f3(100 * e2) + " %); Kp/(pi A/2) < 1 falling with A: " +
                                              (bound ? "yes" : "no"),
                                          nums, bound && std::fabs(e1) <= 0.01 && std::fabs(e2) <= 0.01};
                },
                "Checkable part: Kp(A) within 1 % of VLM-SA at A = 1, 2 and below the slender limit; TN D-3767's "
                "Kp is not available.",
                "Kp(A) differs from the VLM-SA peer values by more than 1 %, or violates the slender bound; "
                "TN D-3767's Kp is not available (5 x 4 lattice)."};

  m["C2-21"] = {[](Ctx& c) {
                  const auto& d = c.run(wing(R, {10}));
                  std::vector<double> v;
                  bool pass = true;
                  std::string t;
                  for (double cn : {0.1, 0.2}) {
                    Spec s = wing(R, {10});
                    s.notch_chord = cn;
                    s.te_sweep_deg = std::atan(cn / ((1.0 + cn) * std::tan(20.0 * kDeg))) * 180.0 / std::numbers::pi;
                    const auto& a = c.run(s);
                    const double dl = std::fabs(a[0].loads.CL / d[0].loads.CL - 1.0),
                                 dm = std::fabs(a[0].loads.CM / d[0].loads.CM - 1.0);
                    v.push_back(dl);
                    v.push_back(dm);
                    pass = pass && dm > dl;
                    t += (t.empty() ? "" : "; ") + std::string("notch ") + f3(cn).substr(0, 3) + ": |dCL|/CL " + f3(dl) +
                         ", |dCM|/CM " + f3(dm);
                  }
                  return ClaimEngineValue{true, t + " (alpha 10, 70 deg LE, tip at the same LE line)", v, pass};
                },
                "Regression check on arrow wings built from the 70 deg delta.",
                "The notch moves CL relatively more than CM on these arrow wings."};

  m["A-01"] = {[](Ctx& c) {
                 const auto r = last(c.run(wing(R, kAlphas2)));
                 std::string t = "cap: " + status(r[0]) + ", residual " + f3(r[0].wake.residual_deg) + " deg";
                 bool pass = r[0].wake.iterations == 10 && !r[0].wake.converged;
                 std::vector<double> nums = {static_cast<double>(r[0].wake.iterations), r[0].loads.CL, r[0].loads.CM};
                 if (c.e != Engine::port) {
                   Spec s = wing(R, {24});
                   s.max_iterations = 30;  // modern only
                   const auto& r30 = c.run(s);
                   const double dcl = std::fabs(r30[0].loads.CL - r[0].loads.CL),
                                dcm = std::fabs(r30[0].loads.CM - r[0].loads.CM);
                   t += "; cap 30: " + status(r30[0]) + ", |dCL| " + f4(dcl) + ", |dCM| " + f4(dcm);
                   pass = pass && dcl < 0.001 && dcm < 0.001;
                 } else {
                   t += "; cap 30 not runnable in the port (cap hard-coded)";
                 }
                 return ClaimEngineValue{true, t, nums, pass};
               },
               "The cap is 10 solves, reported as not converged, and a cap of 30 does not change CL or CM by 0.001.",
               "(1) holds: 10 solves and the truncation is reported (QUIRKS.md Q14). (2) 'does not alter the results' "
               "fails: with a cap of 30 CL or CM moves by more than 0.001 (the 1990 relaxation, Q3/Q11, does not "
               "converge at 24 deg, so where it stops matters)."};

  m["C2-07"] = {[](Ctx& c) {
                  int conv = 0, bad = 0;
                  for (const Spec& s : {wing(R, kAlphas2), wing(R, kAlphas2, {0.1}), wingA1(R, kAlphas2)})
                    for (const auto& o : c.run(s))
                      if (o.wake.converged) {
                        ++conv;
                        if (!(o.wake.residual_deg < 0.01)) ++bad;
                      }
                  return ClaimEngineValue{true,
                                          std::to_string(conv) + " converged relaxed runs, " + std::to_string(bad) +
                                              " with final residual >= 0.01 deg",
                                          {static_cast<double>(conv), static_cast<double>(bad)}, bad == 0};
                },
                "Every run declared converged ends with all node angles below 0.01 deg.",
                "Some runs are declared converged with a node angle >= 0.01 deg: the sticky per-node flags of "
                "ZWAKEIN (QUIRKS.md Q10) count a node as converged forever once it passed."};

  m["C2-14"] = {[](Ctx& c) {
                  double worst = 0.0;
                  int n = 0;
                  for (const Spec& s : {wing(R, kAlphas2), wing(F, kAlphas2), wing(R, kAlphas2, {0.1})})
                    for (const auto& o : c.run(s)) {
                      const double a = o.alpha_deg * kDeg, sa = std::sin(a), ca = std::cos(a);
                      const auto& L = o.loads;
                      worst = std::max({worst, std::fabs(L.CL_potential + L.CL_vortex - L.CL),
                                        std::fabs(L.Kp - L.CL_potential / (ca * ca * sa)) / std::fabs(L.Kp),
                                        std::fabs(L.Kv - L.CL_vortex / (ca * sa * sa)) / std::fabs(L.Kv)});
                      ++n;
                    }
                  return ClaimEngineValue{true, "worst deviation " + g3_or_roundoff(worst) + " over " + std::to_string(n) + " runs",
                                          {worst}, worst <= 1e-4};
                },
                "Output consistency of eq. 2.25 on every run.", "Eq. 2.25 does not hold to 1e-4 on some run."};

  m["C2-18"] = {[](Ctx& c) {
                  int n = 0, pos = 0;
                  for (const Spec& s : {wing(R, kAlphas2), wing(F, kAlphas2), wingA1(R, kAlphas2)})
                    for (const auto& o : c.run(s)) {
                      ++n;
                      if (!(o.loads.CM < 0)) ++pos;
                    }
                  return ClaimEngineValue{true, std::to_string(n - pos) + " of " + std::to_string(n) +
                                                    " free-air runs have CM(apex) < 0 (nose-down)",
                                          {static_cast<double>(pos)}, pos == 0};
                },
                "Moments about the apex are nose-down for the flat deltas (free air).", "Some CM(apex) is not negative."};

  m["A-02"] = {[](Ctx& c) {
                 Spec s = wing(R, {24}, {0.1});
                 const auto& plain = c.run(s);
                 s.te_flap = true;
                 s.flap_deg = {0.0};
                 const auto& zero = c.run(s);
                 const double d = std::max({std::fabs(plain[0].loads.CL - zero[0].loads.CL),
                                            std::fabs(plain[0].loads.CM - zero[0].loads.CM),
                                            std::fabs(plain[0].loads.Kv - zero[0].loads.Kv)});
                 return ClaimEngineValue{true, "max |difference| no flap vs DELTE = 0: " + g3(d), {d}, d <= 1e-12};
               },
               "DELTE = 0 gives the result of no flap (the case format has no ITEFLEC; NTEFL = 0 is 'no [[flaps]]').",
               "DELTE = 0 and no flap differ by more than 1e-12."};

  m["A-07"] = {[](Ctx& c) {
                 const auto o = last(c.run(wing(R, kAlphas2)));
                 const double ar = o[0].geometry.aspect_ratio;
                 return ClaimEngineValue{true, "AR = " + f4(ar) + " (70 deg delta)", {ar}, std::fabs(ar - 1.4559) <= 5e-5};
               },
               "AR echo 1.4559; every listed output is in the result (CLp, CLv, CL, CMp, CMv, CM, Kp, Kv).",
               "AR echo differs from 1.4559."};

  m["A-06"] = {[](Ctx& c) {
                 Spec s = wing(R, {24}, {0.1});
                 s.te_flap = true;
                 s.flap_deg = {8.5};
                 const auto& o = c.run(s);
                 const auto& L = o[0].loads;
                 return ClaimEngineValue{true,
                                         "listed case: CL " + f4(L.CL) + ", CM " + f4(L.CM) + ", Kp " + f4(L.Kp) + ", Kv " +
                                             f4(L.Kv) + " (" + status(o[0]) + ")",
                                         {L.CL, L.CM, L.Kp, L.Kv}, o[0].ok};
               },
               "The listed DATA.FOR/PANEL.FOR case runs as printed (examples/listed_1990.toml; golden case listed_1990).",
               "The listed case does not run."};

  // Arithmetic claims: independent of the engine, computed once per engine for the table.
  m["C3-18"] = {[](Ctx&) {
                  const double b = 2.0 * std::tan(20.0 * kDeg), h = 0.11 * b;
                  return ClaimEngineValue{true, "h = 0.11 b = " + f4(h) + " c0 (70 deg delta)", {h}, std::fabs(h - 0.05) <= 0.005};
                },
                "", "Arithmetic: 0.11 b = 0.080 c0 for the 70 deg delta of Fig. 3.7; 0.05 c0 fits an A ~ 0.9-1 wing "
                    "(claims.toml arithmetic): the figure's wing is not the stated one, or the text is in error."};
  m["C3-12"] = {[](Ctx&) {
                  const double b = 2.0 * std::tan(20.0 * kDeg), href = 0.4 * 2.0 / 3.0;
                  const double h10 = (href - 0.5 * std::sin(10 * kDeg)) / b, h15 = (href - 0.5 * std::sin(15 * kDeg)) / b;
                  return ClaimEngineValue{true, "eq. 2.24 with Fox's definition: h/b = " + f4(h10) + " (10 deg), " + f4(h15) +
                                                    " (15 deg)",
                                          {h10, h15}, std::fabs(h10 - 0.4625) <= 0.0005 && std::fabs(h15 - 0.4675) <= 0.0005};
                },
                "", "Arithmetic (claims.toml): eq. 2.24 gives 0.247 and 0.189, not 0.4625 and 0.4675; the paper's values "
                    "rise with alpha, which no reference point ahead of the TE can give. The implied definition cannot "
                    "be recovered (different wing, definition, OCR digits or an error in the paper)."};
  m["A-05"] = {[](Ctx&) {
                 Case d;  // the 1990 program's defaults (the reference's wake spacing is 0.1)
                 d.model = model_preset(Variant::legacy);
                 const bool ok = d.lattice.chordwise == 5 && d.lattice.spanwise == 4 && d.wake.nodes == 10 &&
                                 wake_node_spacing(d) == 0.2;
                 return ClaimEngineValue{true, "defaults " + std::to_string(d.lattice.chordwise) + " x " +
                                                   std::to_string(d.lattice.spanwise) + ", " + std::to_string(d.wake.nodes) +
                                                   " wake nodes x " + f3(wake_node_spacing(d)),
                                         {}, ok};
               },
               "The case defaults are the listed lattice; every claim check here uses it.", "Defaults differ."};
  m["A-04"] = {[](Ctx&) {
                 Case c10, c11;
                 c10.planform.leading_edge_sweep_deg.assign(10, 70.0);
                 c11.planform.leading_edge_sweep_deg.assign(11, 70.0);
                 for (int i = 0; i < 9; ++i) c10.planform.leading_edge_crank_y.push_back(0.01 * (i + 1));
                 for (int i = 0; i < 10; ++i) c11.planform.leading_edge_crank_y.push_back(0.01 * (i + 1));
                 bool named = false;
                 for (const auto& is : validate(c11)) named = named || is.key.find("leading_edge") != std::string::npos;
                 bool ok10 = true;
                 for (const auto& is : validate(c10)) ok10 = ok10 && is.key.find("leading_edge_sweep") == std::string::npos;
                 return ClaimEngineValue{true,
                                         std::string("9 cranks accepted: ") + (ok10 ? "yes" : "no") +
                                             "; 10 cranks rejected naming the key: " + (named ? "yes" : "no"),
                                         {}, named && ok10};
               },
               "Input validation enforces the 9-crank limit.", "The crank limit is not enforced as stated."};
  return m;
}

// Claims the harness does not recompute, with the reason.
std::string not_checked_reason(const std::string& id) {
  if (id == "C2-05" || id == "C2-17" || id == "C2-04" || id == "C2-19")
    return "equation of the listing: the port reproduces it line by line (legacy_fortran/RESTORATION.md); not "
           "re-derived by this harness";
  if (id == "C2-11") return "formula only; its use is checked in C3-12";
  if (id == "C3-05")
    return "the suction analogy has no onset angle (CLv ~ sin^2 alpha), so VLM-FIG cannot show the kink; the "
           "kink is a property of the experiment (Polhamus A = 1: CL 0.069 at 3.03 deg, 0.097 at 4.07 deg)";
  return "convention / geometry of the lattice, images or input (unit tests and the port restoration cover it); "
         "no number to recompute here";
}

}  // namespace

std::vector<ClaimResult> check_claims(const DataSet& claims, const std::vector<DataSet>& datasets, Runner& runner) {
  static const std::map<std::string, Check> reg = registry();
  const std::array<Engine, 3> engines = {Engine::port, Engine::legacy, Engine::reference};
  std::vector<ClaimResult> out;
  for (const Row& row : claims.rows) {
    ClaimResult cr;
    cr.id = cell(row, "id");
    cr.kind = cell(row, "kind");
    cr.page = cell(row, "page");
    cr.figure = cell(row, "figure");
    cr.quantity = cell(row, "quantity");
    cr.paper_value = cell(row, "value") + (cell(row, "value_unit").empty() ? "" : " " + cell(row, "value_unit"));
    cr.checkable = cell(row, "checkable");
    auto it = reg.find(cr.id);
    if (cr.checkable == "no") {
      cr.verdict = Verdict::not_checkable;
      cr.explanation = cell(row, "check");
    } else if (it == reg.end()) {
      cr.verdict = Verdict::not_checked;
      cr.explanation = not_checked_reason(cr.id);
    } else {
      bool all_pass = true, any = false;
      for (std::size_t k = 0; k < engines.size(); ++k) {
        const Engine e = engines[k];
        if (!runner.available(e)) {
          cr.engines[k].text = e == Engine::reference ? "not available" : "port not found";
          continue;
        }
        Ctx ctx{runner, e, datasets};
        cr.engines[k] = it->second.fn(ctx);
        if (e != Engine::reference) {
          any = true;
          all_pass = all_pass && cr.engines[k].pass;
        }
      }
      cr.verdict = !any ? Verdict::not_checked : all_pass ? Verdict::reproduced : Verdict::not_reproduced;
      cr.explanation = all_pass ? it->second.if_pass : it->second.if_fail;
      if (cr.checkable == "partly" && cr.explanation.find("not available") == std::string::npos)
        cr.explanation += " (claim checkable only in part: " + cell(row, "check") + ")";
      if (cr.id == "C2-14" && any) {
        // loads.cpp computes Kp and Kv from the same sums as CL_p and CL_v
        // (Kp = CL_p / (sin a cos^2 a), Kv = CL_v / (sin^2 a cos a)) and CL =
        // CL_p + CL_v: the check cannot fail, whatever the physics.
        cr.verdict = all_pass ? Verdict::by_construction : Verdict::not_reproduced;
        if (all_pass)
          cr.explanation = "eq. 2.25 holds by construction: loads.cpp defines Kp and Kv from the sums of CL_p and CL_v "
                           "(Kp = CL_p / (sin a cos^2 a), Kv = CL_v / (sin^2 a cos a)) and CL = CL_p + CL_v; shown, "
                           "not counted as reproduced";
      }
    }
    out.push_back(std::move(cr));
  }
  return out;
}

}  // namespace vlmfig::report
