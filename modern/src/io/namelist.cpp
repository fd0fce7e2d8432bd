// io/namelist.cpp - Case -> &PANEL/&DATA of legacy_fortran/vlmnml.f.
//
// This is the one place that knows the Fortran port's input conventions:
//   lengths in root chords (CO(1) = 1), angles in degrees, SWEEP = LE sweep
//   Lambda (vlmnml.f converts to 90 - Lambda), TE cranks as chordwise x
//   positions TRCRA, TE flaps with streamwise side edges (ILINTI = ILINTO =
//   1), LE flaps with FOUT where the hinge normal through the outboard hinge
//   end meets the LE (same construction as lattice.cpp), NCMAX = 2*max - 1
//   (flat wake: 2).
#include "vlmfig/io/namelist.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "vlmfig/planform.hpp"

namespace vlmfig::io {

namespace {
std::string f(double v) {
  if (!std::isfinite(v)) throw std::invalid_argument("namelist: non-finite value");
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}
constexpr double kDeg = 180.0 / std::numbers::pi;
}  // namespace

std::vector<ValidationIssue> fortran_port_issues(const Case& c) {
  std::vector<ValidationIssue> out;
  auto bad = [&](std::string key, std::string value, std::string msg) {
    out.push_back({std::move(key), std::move(msg), std::move(value)});
  };
  if (c.model.variant != Variant::legacy)
    bad("model.variant", "\"reference\"",
        "the Fortran port is the 1990 program: legacy variant only (run with --variant legacy or set [model] "
        "variant = \"legacy\")");
  else
    for (const auto& s : model_switches())
      if (c.model.*(s.member))
        bad("model." + std::string(s.key), "true", "the Fortran port has only the legacy behaviour (false)");
  if (c.model.leading_edge != LeadingEdge::sharp)
    bad("model.leading_edge", "\"round\"", "the Fortran port has only the 1990 sharp leading edge");
  if (c.planform.shape != PlanformKind::delta)
    bad("planform.shape", c.planform.shape == PlanformKind::trapezoid ? "\"trapezoid\"" : "\"elliptic\"",
        "the Fortran port has the 1990 delta-family planform only (shape = \"delta\")");
  if (!c.surface.empty())
    bad("surface", "",
        "the Fortran port takes camber and twist only through ZWINGIN/SLOPE, which the listing switches off; "
        "cambered or twisted cases run in the modern solver only");
  if (effective_lattice(c).spacing != Spacing::uniform)
    bad("lattice.spacing", "\"cosine\"", "the Fortran port has uniform spacing only");
  auto limit = [&](const std::string& key, int v, int hi, const std::string& why) {
    if (v > hi)
      bad(key, std::to_string(v),
          "must be <= " + std::to_string(hi) + " for the Fortran port (the 1990 array limit: " + why + ")");
  };
  limit("lattice.chordwise", effective_lattice(c).chordwise, 10, "NCHORD <= 10, XCP(10,10) in BLOK.FOR");
  limit("lattice.spanwise", effective_lattice(c).spanwise, 9, "NSPAN <= 9, COSUMX(20,10) holds NSPAN+1 lines");
  limit("wake.nodes", c.wake.nodes, 19, "NWAKE <= 19, XWVLLF(20,10) holds NWAKE+1 nodes");
  if (c.wake.tolerance_deg != 0.01)
    bad("wake.tolerance_deg", format_number(c.wake.tolerance_deg), "the Fortran port hard-codes 0.01 deg (COD)");
  int le = 0, te = 0;
  for (const auto& fl : c.flaps) (fl.edge == FlapEdge::leading ? le : te) += 1;
  if (le > 9)
    bad("flaps", std::to_string(le) + " leading-edge flaps",
        "the Fortran port allows at most 9 (FLINX(10): FLAPLE reads flap JA+1)");
  if (te > 10) bad("flaps", std::to_string(te) + " trailing-edge flaps", "the Fortran port allows at most 10 (TFINX(10))");
  return out;
}

std::string write_namelist(const Case& c, const OperatingPoint& op) {
  for (const auto& issues : {validate(c), fortran_port_issues(c)})
    if (!issues.empty()) throw std::invalid_argument(describe(issues.front()));
  if (op.flap_deflections_deg.size() != c.flaps.size())
    throw std::invalid_argument("operating point: one deflection per flap expected");

  const double cr = c.planform.root_chord;
  const PlanformGeometry g = make_planform(c.planform, c.model);
  std::ostringstream o;
  o << "&PANEL\n NCHORD=" << effective_lattice(c).chordwise << ", NSPAN=" << effective_lattice(c).spanwise << ", NWAKE=" << c.wake.nodes
    << ", WAKDEL=" << f(wake_node_spacing(c) / cr) << "\n/\n";
  o << "&DATA\n";
  o << " ALPHA=" << f(op.alpha_deg) << ",\n";
  if (op.height_over_span) o << " IGE=4, HOVB=" << f(*op.height_over_span) << ",\n";
  else o << " IGE=2, HOVB=0.0,\n";
  o << " DI=" << f(c.planform.dihedral_deg) << ",\n";
  o << " CO(1)=1.0, CT=" << f(g.tip_chord) << ", CN=" << f(g.notch_chord) << ",\n";
  o << " CBAR=" << f(c.reference.chord.value_or(cr) / cr) << ", CMOM=" << f(c.reference.moment_x / cr) << ",\n";
  const auto& le = c.planform.leading_edge_sweep_deg;
  o << " LEEDS=" << le.size() << ",\n";
  for (std::size_t j = 0; j < le.size(); ++j) o << " SWEEP(" << j + 1 << ")=" << f(le[j]) << ",\n";
  for (std::size_t j = 0; j < g.le_crank_y.size(); ++j) o << " CRAN(" << j + 1 << ")=" << f(g.le_crank_y[j]) << ",\n";
  const auto& te = c.planform.trailing_edge_sweep_deg;
  o << " NTREDS=" << te.size() << ",\n";
  for (std::size_t j = 0; j < te.size(); ++j) o << " TWEEP(" << j + 1 << ")=" << f(te[j]) << ",\n";
  double spock = 0.2;  // DATA.FOR's value; unused without TE cranks
  // Every segment outboard of the first, the outermost included (one more
  // than there are cranks).
  for (std::size_t j = 1; j < g.tweep_rad.size(); ++j)
    if (std::fabs(std::tan(g.tweep_rad[j])) < 1e-12)
      throw std::invalid_argument("planform.trailing_edge_sweep_deg[" + std::to_string(j) +
                                  "]: GEOM divides by tan of an outboard TE sweep; 0 cannot be expressed");
  double trcra = 1.0, yprev = 0.0;
  for (std::size_t j = 0; j < g.te_crank_y.size(); ++j) {
    const double tw = g.tweep_rad[j];
    const double y = g.te_crank_y[j];
    trcra += (y - yprev) * std::tan(tw);
    if (j == 0 && tw < .001) spock = y;  // GEOM: TRSPN(1)=SPOCK when TWEEP(1) < .001
    o << " TRCRA(" << j + 1 << ")=" << f(trcra) << ",\n";
    yprev = y;
  }
  o << " SPOCK=" << f(spock) << ",\n";

  // Leading-edge flaps, inboard to outboard (FLAPLE reads flap JA+1).
  std::vector<std::size_t> le_idx, te_idx;
  for (std::size_t i = 0; i < c.flaps.size(); ++i)
    (c.flaps[i].edge == FlapEdge::leading ? le_idx : te_idx).push_back(i);
  std::stable_sort(le_idx.begin(), le_idx.end(),
                   [&](std::size_t a, std::size_t b) { return c.flaps[a].hinge[0][1] < c.flaps[b].hinge[0][1]; });
  o << " NLEFL=" << le_idx.size() << ",\n";
  if (!le_idx.empty()) {
    std::size_t numedgl = 1;
    for (std::size_t j = 0; j < le_idx.size(); ++j)
      if (c.flaps[le_idx[j]].hinge[1][1] >= c.flaps[le_idx[numedgl - 1]].hinge[1][1]) numedgl = j + 1;
    o << " ILIGN=" << (c.flaps[le_idx.front()].hinge[0][1] == 0.0 ? 1 : 0) << ", NUMEDGL=" << numedgl << ",\n";
    for (std::size_t j = 0; j < le_idx.size(); ++j) {
      const Flap& fl = c.flaps[le_idx[j]];
      const double x1 = fl.hinge[0][0] / cr, y1 = fl.hinge[0][1] / cr, x2 = fl.hinge[1][0] / cr,
                   y2 = fl.hinge[1][1] / cr;
      const double tan_f = (x2 - x1) / (y2 - y1);
      auto gap = [&](double t) { return (x2 - t) - g.x_leading_edge(y2 + t * tan_f); };
      double t = 0.0;
      if (gap(0.0) > 0.0) {
        double lo = 0.0, hi = x2;
        for (int it = 0; it < 200; ++it) {
          const double mid = 0.5 * (lo + hi);
          (gap(mid) > 0.0 ? lo : hi) = mid;
        }
        t = 0.5 * (lo + hi);
      }
      const double foutx = x2 - t, fouty = y2 + t * tan_f;
      const std::string n = "(" + std::to_string(j + 1) + ")";
      o << " FANG" << n << "=" << f(std::atan(tan_f) * kDeg) << ", FLASWE" << n << "="
        << f(g.leading_edge_angle(fouty) * kDeg) << ", FLINX" << n << "=" << f(x1) << ", FLINY" << n << "=" << f(y1)
        << ", FOUTX" << n << "=" << f(foutx) << ", FOUTY" << n << "=" << f(fouty) << ", IDFLECT" << n
        << "=1, DELLE" << n << "=" << f(op.flap_deflections_deg[le_idx[j]]) << ",\n";
    }
  }
  o << " NTEFL=" << te_idx.size() << ",\n";
  for (std::size_t j = 0; j < te_idx.size(); ++j) {
    const Flap& fl = c.flaps[te_idx[j]];
    const double x1 = fl.hinge[0][0] / cr, y1 = fl.hinge[0][1] / cr, x2 = fl.hinge[1][0] / cr,
                 y2 = fl.hinge[1][1] / cr;
    const std::string n = "(" + std::to_string(j + 1) + ")";
    o << " ILINTI" << n << "=1, ILINTO" << n << "=1, TFANG" << n << "=" << f(std::atan((x2 - x1) / (y2 - y1)) * kDeg)
      << ", TFLSWE" << n << "=0.0, TFINX" << n << "=" << f(x1) << ", TFINY" << n << "=" << f(y1) << ", TOUTX" << n
      << "=" << f(x2) << ", TOUTY" << n << "=" << f(y2) << ", ITEFLEC" << n << "=1, DELTE" << n << "="
      << f(op.flap_deflections_deg[te_idx[j]]) << ",\n";
  }
  const int ncmax = c.wake.model == WakeModel::flat ? 2 : 2 * wake_max_iterations(c) - 1;
  o << " NCMAX=" << ncmax << "\n/\n";
  return o.str();
}

}  // namespace vlmfig::io
