// io/writers.cpp
#include "vlmfig/io/writers.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <sstream>

namespace vlmfig::io {

nlohmann::json to_json(const Result& r) {
  using nlohmann::json;
  json j;
  j["schema"] = kResultSchema;
  j["variant"] = std::string(to_string(r.variant));
  j["solver"] = r.solver;
  j["geometry"] = {{"span", r.geometry.span},
                   {"area", r.geometry.area},
                   {"aspect_ratio", r.geometry.aspect_ratio},
                   {"mean_chord", r.geometry.mean_chord}};
  j["reference"] = {{"area", r.reference_area},
                    {"chord", r.reference_chord},
                    {"moment_x", r.moment_x},
                    {"axes", "body: x aft from apex along root chord, y starboard, z up; CM positive nose-up"}};
  json pts = json::array();
  for (const PointResult& p : r.points) {
    json o;
    o["alpha_deg"] = p.point.alpha_deg;
    o["height_over_span"] = p.point.height_over_span ? json(*p.point.height_over_span) : json(nullptr);
    o["flap_deflections_deg"] = p.point.flap_deflections_deg;
    o["CL_potential"] = p.loads.CL_potential;
    o["CL_vortex"] = p.loads.CL_vortex;
    o["CL"] = p.loads.CL;
    o["CM_potential"] = p.loads.CM_potential;
    o["CM_vortex"] = p.loads.CM_vortex;
    o["CM"] = p.loads.CM;
    o["Kp"] = p.loads.Kp;
    o["Kv"] = p.loads.Kv;
    json strips = json::array();
    for (const StripLoad& st : p.loads.strips)
      strips.push_back({{"y", st.y},
                        {"width", st.width},
                        {"circulation", st.circulation},
                        {"downwash", st.downwash},
                        {"Kp", st.kp},
                        {"CL_vortex", st.cl_vortex}});
    o["strips"] = strips;
    o["wake"] = {{"model", std::string(to_string(p.wake.model))},
                 {"iterations", p.wake.iterations},
                 {"converged", p.wake.converged},
                 {"residual_deg", p.wake.residual_deg}};
    if (p.derivatives) {
      json d;
      if (p.derivatives->dCL_dalpha_per_deg) d["dCL_dalpha_per_deg"] = *p.derivatives->dCL_dalpha_per_deg;
      if (p.derivatives->dCM_dalpha_per_deg) d["dCM_dalpha_per_deg"] = *p.derivatives->dCM_dalpha_per_deg;
      if (!p.derivatives->dCL_ddelta_per_deg.empty()) {
        d["dCL_ddelta_per_deg"] = p.derivatives->dCL_ddelta_per_deg;
        d["dCM_ddelta_per_deg"] = p.derivatives->dCM_ddelta_per_deg;
      }
      o["derivatives"] = d;
    }
    pts.push_back(o);
  }
  j["points"] = pts;
  return j;
}

namespace {
// nlohmann::json writes NaN and Inf as null: a non-finite number anywhere in a
// result is an error, never output (the path names the field).
void require_finite(const nlohmann::json& j, const std::string& path) {
  if (j.is_number_float() && !std::isfinite(j.get<double>()))
    throw std::runtime_error("non-finite value in the result at " + path + "; no output written");
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it) require_finite(*it, path + "." + it.key());
  if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) require_finite(j[i], path + "[" + std::to_string(i) + "]");
}
}  // namespace

std::string write_json(const Result& r) {
  const nlohmann::json j = to_json(r);
  require_finite(j, "result");
  return j.dump(2) + "\n";
}

namespace {
std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
}  // namespace

std::string write_csv(const Result& r) {
  require_finite(to_json(r), "result");
  std::ostringstream os;
  std::size_t nflaps = r.points.empty() ? 0 : r.points.front().point.flap_deflections_deg.size();
  os << "alpha_deg,height_over_span";
  for (std::size_t f = 0; f < nflaps; ++f) os << ",flap" << f << "_deflection_deg";
  os << ",CL_potential,CL_vortex,CL,CM_potential,CM_vortex,CM,Kp,Kv,wake_model,wake_iterations,wake_converged,"
        "wake_residual_deg\n";
  for (const PointResult& p : r.points) {
    os << num(p.point.alpha_deg) << "," << (p.point.height_over_span ? num(*p.point.height_over_span) : "");
    for (double d : p.point.flap_deflections_deg) os << "," << num(d);
    const Loads& l = p.loads;
    os << "," << num(l.CL_potential) << "," << num(l.CL_vortex) << "," << num(l.CL) << "," << num(l.CM_potential)
       << "," << num(l.CM_vortex) << "," << num(l.CM) << "," << num(l.Kp) << "," << num(l.Kv) << ","
       << to_string(p.wake.model) << "," << p.wake.iterations << "," << (p.wake.converged ? "true" : "false") << ","
       << num(p.wake.residual_deg) << "\n";
  }
  return os.str();
}

std::string write_table(const Result& r) {
  require_finite(to_json(r), "result");
  std::ostringstream os;
  char buf[256];
  os << "vlmfig (" << to_string(r.variant) << ", solver " << r.solver << ")\n";
  std::snprintf(buf, sizeof buf, "span %.6f  area %.6f  AR %.6f  mean chord %.6f  (ref. chord %.6f, moment x %.6f)\n",
                r.geometry.span, r.geometry.area, r.geometry.aspect_ratio, r.geometry.mean_chord, r.reference_chord,
                r.moment_x);
  os << buf;
  std::snprintf(buf, sizeof buf, "%8s %8s %-14s %9s %9s %9s %9s %9s %9s %8s %8s %-14s\n", "alpha", "h/b", "flaps",
                "CL_p", "CL_v", "CL", "CM_p", "CM_v", "CM", "Kp", "Kv", "wake");
  os << buf;
  for (const PointResult& p : r.points) {
    std::string fl;
    for (double d : p.point.flap_deflections_deg) {
      char b[32];
      std::snprintf(b, sizeof b, "%s%.2f", fl.empty() ? "" : "/", d);
      fl += b;
    }
    if (fl.empty()) fl = "-";
    char hb[32];
    if (p.point.height_over_span) std::snprintf(hb, sizeof hb, "%.4f", *p.point.height_over_span);
    else std::snprintf(hb, sizeof hb, "free");
    char wk[64];
    std::snprintf(wk, sizeof wk, "%s %d%s", std::string(to_string(p.wake.model)).c_str(), p.wake.iterations,
                  p.wake.converged ? "" : " (trunc.)");
    const Loads& l = p.loads;
    std::snprintf(buf, sizeof buf, "%8.3f %8s %-14s %9.4f %9.4f %9.4f %9.4f %9.4f %9.4f %8.4f %8.4f %-14s\n",
                  p.point.alpha_deg, hb, fl.c_str(), l.CL_potential, l.CL_vortex, l.CL, l.CM_potential, l.CM_vortex,
                  l.CM, l.Kp, l.Kv, wk);
    os << buf;
  }
  return os.str();
}

}  // namespace vlmfig::io
