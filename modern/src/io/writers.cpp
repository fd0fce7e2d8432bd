// io/writers.cpp
#include "vlmfig/io/writers.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "vlmfig/solver.hpp"

namespace vlmfig::io {

namespace {
// [model] method = "lifting_line": the drag, the Newton record and the
// per-section state (docs/lifting-line.md); Kp, Kv and the strips' Kp and
// CL_vortex are 0 (they belong to the suction analogy).
void add_lifting_line(nlohmann::json& o, const LiftingLineRecord& ll) {
  o["CDi"] = ll.CDi;
  o["CDi_trefftz"] = ll.CDi_trefftz;
  o["CD_profile"] = ll.CD_profile;
  o["lifting_line"] = {{"sections_per_half", ll.sections_per_half},
                       {"iterations", ll.iterations},
                       {"converged", ll.converged},
                       {"residual", ll.residual},
                       {"CL_linear", ll.CL_linear}};
  auto& strips = o["strips"];
  for (std::size_t i = 0; i < strips.size() && i < ll.section_cl.size(); ++i) {
    strips[i]["cl"] = ll.section_cl[i];
    strips[i]["alpha_deg"] = ll.section_alpha_deg[i];
    strips[i]["chord"] = ll.chord[i];
  }
}
}  // namespace

// Written by point_to_json for the vortex lattice; the port has none of them.
constexpr const char* kModernOnlyKeys[] = {"CD",         "CDi",          "CDi_trefftz",    "L_over_D",
                                           "e",          "CT_suction",   "CT_chordwise",   "CL_vortex_side",
                                           "CM_vortex_side", "Kv_se"};

nlohmann::json point_to_json(const PointResult& p) {
  using nlohmann::json;
  json o;
  o["index"] = p.index;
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
  o["CN_potential"] = p.loads.CN_potential;
  o["CT_potential"] = p.loads.CT_potential;
  if (!p.lifting_line) {
    // Drag and the edge forces (suction.hpp); the lifting line writes its own
    // CDi and CDi_trefftz (add_lifting_line).
    const auto opt = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
    o["CD"] = p.loads.CD;
    o["CDi"] = p.loads.CDi;
    o["CDi_trefftz"] = p.loads.CDi_trefftz;
    o["L_over_D"] = opt(p.loads.L_over_D);  // null where CD = 0
    o["e"] = opt(p.loads.e);                // null where CDi_trefftz = 0
    o["CT_suction"] = p.loads.CT_suction;
    o["CT_chordwise"] = p.loads.CT_chordwise;
    o["CL_vortex_side"] = p.loads.CL_vortex_side;
    o["CM_vortex_side"] = p.loads.CM_vortex_side;
    o["Kv_se"] = p.loads.Kv_se;
  }
  // 0 = not estimated (the Fortran solver reports none).
  o["rcond"] = p.rcond > 0.0 || !std::isfinite(p.rcond) ? json(p.rcond) : json(nullptr);
  json strips = json::array();
  for (const StripLoad& st : p.loads.strips)
    strips.push_back({{"y", st.y},
                      {"width", st.width},
                      {"circulation", st.circulation},
                      {"downwash", st.downwash},
                      {"Kp", st.kp},
                      {"CL_vortex", st.cl_vortex},
                      {"normal_force", st.normal_force},
                      {"chordwise_force", st.thrust},
                      {"chordwise_force_kept", st.chordwise_force},
                      {"suction", st.suction}});
  o["strips"] = strips;
  if (p.lifting_line) add_lifting_line(o, *p.lifting_line);
  o["wake"] = {{"model", std::string(to_string(p.wake.model))},
               {"iterations", p.wake.iterations},
               {"converged", p.wake.converged},
               {"residual_deg", p.wake.residual_deg},
               {"ground_safeguard_nodes", p.wake.ground_safeguard_nodes}};
  if (p.derivatives) {
    json d = json::object();
    if (p.derivatives->dCL_dalpha_per_deg) d["dCL_dalpha_per_deg"] = *p.derivatives->dCL_dalpha_per_deg;
    if (p.derivatives->dCM_dalpha_per_deg) d["dCM_dalpha_per_deg"] = *p.derivatives->dCM_dalpha_per_deg;
    if (!p.derivatives->dCL_ddelta_per_deg.empty()) {
      d["dCL_ddelta_per_deg"] = p.derivatives->dCL_ddelta_per_deg;
      d["dCM_ddelta_per_deg"] = p.derivatives->dCM_ddelta_per_deg;
    }
    if (p.derivatives->dCL_dqhat) d["dCL_dqhat"] = *p.derivatives->dCL_dqhat;
    if (p.derivatives->dCM_dqhat) d["dCM_dqhat"] = *p.derivatives->dCM_dqhat;
    o["derivatives"] = d;
  }
  return o;
}

std::string record_checksum(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char ch : bytes) {
    h ^= ch;
    h *= 0x100000001b3ULL;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return buf;
}

nlohmann::json to_json(const Result& r) { return to_json(r, ResultMeta{}); }

nlohmann::json model_json(const Model& m) {
  nlohmann::json j = nlohmann::json::object();
  j["leading_edge"] = std::string(to_string(m.leading_edge));
  for (const auto& sw : model_switches()) j[std::string(sw.key)] = m.*(sw.member);
  return j;
}

nlohmann::json to_json(const Result& r, const ResultMeta& meta) {
  using nlohmann::json;
  json j;
  j["schema"] = kResultSchema;
  j["variant"] = std::string(to_string(r.variant));
  j["solver"] = r.solver;
  // Absent for the vortex lattice (its output is unchanged); docs/lifting-line.md.
  if (r.method == Method::lifting_line) j["method"] = "lifting_line";
  if (!meta.case_fingerprint.empty()) j["case_fingerprint"] = meta.case_fingerprint;
  if (!meta.title.empty()) j["title"] = meta.title;  // the case's title (plot titles; trim writes it too)
  if (!meta.model.is_null()) j["model"] = meta.model;
  if (meta.shard)
    j["shard"] = {{"index", meta.shard->index},
                  {"count", meta.shard->count},
                  {"total_points", meta.shard->total_points}};
  if (r.lattice)
    j["lattice"] = {{"chordwise", r.lattice->chordwise},
                    {"spanwise", r.lattice->spanwise},
                    {"spacing", r.lattice->spacing == Spacing::cosine ? "cosine" : "uniform"},
                    {"variant_default", r.lattice->variant_default}};
  j["geometry"] = {{"span", r.geometry.span},
                   {"area", r.geometry.area},
                   {"aspect_ratio", r.geometry.aspect_ratio},
                   {"mean_chord", r.geometry.mean_chord}};
  j["reference"] = {{"area", r.reference_area},
                    {"chord", r.reference_chord},
                    {"moment_x", r.moment_x},
                    {"axes", "body: x aft from apex along root chord, y starboard, z up; CM positive nose-up"}};
  j["rcond_thresholds"] = {{"warn_below", kRcondWarnBelow}, {"error_below", DenseSolver::kMinRcond}};
  json pts = json::array();
  for (const PointResult& p : r.points) pts.push_back(point_to_json(p));
  // The Fortran port computes no drag and no edge forces: not written as 0.
  if (r.solver == "fortran")
    for (json& p : pts)
      for (const char* k : kModernOnlyKeys) p.erase(k);
  if (meta.shard) j["points_checksum"] = record_checksum(pts.dump());
  j["points"] = pts;
  return j;
}

// nlohmann::json writes NaN and Inf as null: a non-finite number anywhere in a
// result is an error, never output (the path names the field).
void require_finite(const nlohmann::json& j, const std::string& path) {
  if (j.is_number_float() && !std::isfinite(j.get<double>()))
    throw NonFiniteError("non-finite value (" + std::to_string(j.get<double>()) + ") in the result at " + path +
                         "; no output written");
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it) require_finite(*it, path + "." + it.key());
  if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) require_finite(j[i], path + "[" + std::to_string(i) + "]");
}

std::string write_json(const Result& r) { return write_json_meta(r, ResultMeta{}); }

std::string write_json_meta(const Result& r, const ResultMeta& meta) {
  const nlohmann::json j = to_json(r, meta);
  require_finite(j, "result");
  return j.dump(2) + "\n";
}

namespace {
std::string num(double v) {  // shortest text that reads back to the same double (0.1, not 0.10000000000000001)
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// Field access for the JSON readers: a clear message naming the field.
const nlohmann::json& at(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw std::runtime_error(where + ": missing field '" + key + "'");
  return j.at(key);
}
double dbl(const nlohmann::json& j, const char* key, const std::string& where) {
  const auto& v = at(j, key, where);
  if (!v.is_number()) throw std::runtime_error(where + "." + key + ": expected a number");
  return v.get<double>();
}
std::vector<double> dbls(const nlohmann::json& v, const std::string& where) {
  if (!v.is_array()) throw std::runtime_error(where + ": expected an array of numbers");
  std::vector<double> out;
  for (const auto& e : v) {
    if (!e.is_number()) throw std::runtime_error(where + ": expected an array of numbers");
    out.push_back(e.get<double>());
  }
  return out;
}
}  // namespace

PointResult point_from_json(const nlohmann::json& j) {
  const std::string w = "point";
  PointResult p;
  const auto& idx = at(j, "index", w);
  if (!idx.is_number_unsigned()) throw std::runtime_error("point.index: expected a non-negative integer");
  p.index = idx.get<std::size_t>();
  const std::string wi = "points[index " + std::to_string(p.index) + "]";
  p.point.alpha_deg = dbl(j, "alpha_deg", wi);
  const auto& h = at(j, "height_over_span", wi);
  if (!h.is_null()) p.point.height_over_span = dbl(j, "height_over_span", wi);
  p.point.flap_deflections_deg = dbls(at(j, "flap_deflections_deg", wi), wi + ".flap_deflections_deg");
  Loads& l = p.loads;
  l.CL_potential = dbl(j, "CL_potential", wi);
  l.CL_vortex = dbl(j, "CL_vortex", wi);
  l.CL = dbl(j, "CL", wi);
  l.CM_potential = dbl(j, "CM_potential", wi);
  l.CM_vortex = dbl(j, "CM_vortex", wi);
  l.CM = dbl(j, "CM", wi);
  l.Kp = dbl(j, "Kp", wi);
  l.Kv = dbl(j, "Kv", wi);
  if (j.contains("CN_potential")) l.CN_potential = dbl(j, "CN_potential", wi);
  if (j.contains("CT_potential")) l.CT_potential = dbl(j, "CT_potential", wi);
  // Keys added with issue 23: absent in older results.
  const auto optional_number = [](const nlohmann::json& o, const char* k, const std::string& w, double& v) {
    if (o.contains(k)) v = dbl(o, k, w);
  };
  const auto opt_dbl = [&](const char* k, double& v) { optional_number(j, k, wi, v); };
  const auto opt_nullable = [&](const char* k, std::optional<double>& v) {
    if (j.contains(k) && !j.at(k).is_null()) v = dbl(j, k, wi);
  };
  if (!j.contains("lifting_line")) {
    opt_dbl("CD", l.CD);
    opt_dbl("CDi", l.CDi);
    opt_dbl("CDi_trefftz", l.CDi_trefftz);
    opt_nullable("L_over_D", l.L_over_D);
    opt_nullable("e", l.e);
    opt_dbl("CT_suction", l.CT_suction);
    opt_dbl("CT_chordwise", l.CT_chordwise);
    opt_dbl("CL_vortex_side", l.CL_vortex_side);
    opt_dbl("CM_vortex_side", l.CM_vortex_side);
    opt_dbl("Kv_se", l.Kv_se);
  }
  p.rcond = at(j, "rcond", wi).is_null() ? 0.0 : dbl(j, "rcond", wi);
  const auto& strips = at(j, "strips", wi);
  if (!strips.is_array()) throw std::runtime_error(wi + ".strips: expected an array");
  for (const auto& s : strips) {
    const std::string ws = wi + ".strips[]";
    StripLoad st;
    st.y = dbl(s, "y", ws);
    st.width = dbl(s, "width", ws);
    st.circulation = dbl(s, "circulation", ws);
    st.downwash = dbl(s, "downwash", ws);
    st.kp = dbl(s, "Kp", ws);
    st.cl_vortex = dbl(s, "CL_vortex", ws);
    for (const auto& [k, v] : {std::pair<const char*, double*>{"normal_force", &st.normal_force},
                               {"chordwise_force", &st.thrust},
                               {"chordwise_force_kept", &st.chordwise_force},
                               {"suction", &st.suction}})
      optional_number(s, k, ws, *v);
    l.strips.push_back(st);
  }
  const auto& wk = at(j, "wake", wi);
  const auto& model = at(wk, "model", wi + ".wake");
  if (model == "flat") p.wake.model = WakeModel::flat;
  else if (model == "relaxed") p.wake.model = WakeModel::relaxed;
  else throw std::runtime_error(wi + ".wake.model: expected \"flat\" or \"relaxed\"");
  const auto& it = at(wk, "iterations", wi + ".wake");
  const auto& cv = at(wk, "converged", wi + ".wake");
  if (!it.is_number_integer() || !cv.is_boolean())
    throw std::runtime_error(wi + ".wake: iterations must be an integer and converged a boolean");
  p.wake.iterations = it.get<int>();
  p.wake.converged = cv.get<bool>();
  p.wake.residual_deg = dbl(wk, "residual_deg", wi + ".wake");
  if (wk.contains("ground_safeguard_nodes")) {
    const auto& gs = wk.at("ground_safeguard_nodes");
    if (!gs.is_number_integer()) throw std::runtime_error(wi + ".wake.ground_safeguard_nodes: expected an integer");
    p.wake.ground_safeguard_nodes = gs.get<int>();
  }
  if (j.contains("lifting_line")) {
    const auto& ll = j.at("lifting_line");
    const std::string wl = wi + ".lifting_line";
    LiftingLineRecord rec;
    rec.CDi = dbl(j, "CDi", wi);
    rec.CDi_trefftz = dbl(j, "CDi_trefftz", wi);
    rec.CD_profile = dbl(j, "CD_profile", wi);
    rec.sections_per_half = static_cast<int>(dbl(ll, "sections_per_half", wl));
    rec.iterations = static_cast<int>(dbl(ll, "iterations", wl));
    const auto& cv = at(ll, "converged", wl);
    if (!cv.is_boolean()) throw std::runtime_error(wl + ".converged: expected a boolean");
    rec.converged = cv.get<bool>();
    rec.residual = dbl(ll, "residual", wl);
    rec.CL_linear = dbl(ll, "CL_linear", wl);
    for (const auto& st : strips) {
      rec.section_cl.push_back(dbl(st, "cl", wi + ".strips[]"));
      rec.section_alpha_deg.push_back(dbl(st, "alpha_deg", wi + ".strips[]"));
      rec.chord.push_back(dbl(st, "chord", wi + ".strips[]"));
    }
    p.lifting_line = rec;
  }
  if (j.contains("derivatives")) {
    const auto& d = j.at("derivatives");
    const std::string wd = wi + ".derivatives";
    Derivatives dv;
    if (d.contains("dCL_dalpha_per_deg")) dv.dCL_dalpha_per_deg = dbl(d, "dCL_dalpha_per_deg", wd);
    if (d.contains("dCM_dalpha_per_deg")) dv.dCM_dalpha_per_deg = dbl(d, "dCM_dalpha_per_deg", wd);
    if (d.contains("dCL_ddelta_per_deg")) {
      dv.dCL_ddelta_per_deg = dbls(d.at("dCL_ddelta_per_deg"), wd + ".dCL_ddelta_per_deg");
      dv.dCM_ddelta_per_deg = dbls(at(d, "dCM_ddelta_per_deg", wd), wd + ".dCM_ddelta_per_deg");
    }
    if (d.contains("dCL_dqhat")) dv.dCL_dqhat = dbl(d, "dCL_dqhat", wd);
    if (d.contains("dCM_dqhat")) dv.dCM_dqhat = dbl(d, "dCM_dqhat", wd);
    p.derivatives = dv;
  }
  return p;
}

Result result_from_json(const nlohmann::json& j) {
  const std::string w = "result";
  if (!j.is_object() || !j.contains("schema") || j.at("schema") != kResultSchema)
    throw std::runtime_error(std::string("not a ") + kResultSchema + " document");
  Result r;
  const auto& v = at(j, "variant", w);
  if (v == "legacy") r.variant = Variant::legacy;
  else if (v == "reference") r.variant = Variant::reference;
  else throw std::runtime_error("result.variant: expected \"legacy\" or \"reference\"");
  const auto& s = at(j, "solver", w);
  if (!s.is_string()) throw std::runtime_error("result.solver: expected a string");
  r.solver = s.get<std::string>();
  if (j.contains("method")) {
    const auto& m = j.at("method");
    if (m == "lifting_line") r.method = Method::lifting_line;
    else if (m != "vortex_lattice") throw std::runtime_error("result.method: expected \"vortex_lattice\" or \"lifting_line\"");
  }
  if (j.contains("lattice")) {
    const auto& l = j.at("lattice");
    if (!l.is_object() || !l.contains("chordwise") || !l.at("chordwise").is_number_integer() ||
        !l.contains("spanwise") || !l.at("spanwise").is_number_integer() || !l.contains("spacing") ||
        !l.at("spacing").is_string() || !l.contains("variant_default") || !l.at("variant_default").is_boolean())
      throw std::runtime_error("result.lattice: expected {chordwise, spanwise, spacing, variant_default}");
    const std::string sp = l.at("spacing").get<std::string>();
    if (sp != "cosine" && sp != "uniform") throw std::runtime_error("result.lattice.spacing: expected \"cosine\" or \"uniform\"");
    r.lattice = LatticeUsed{l.at("chordwise").get<int>(), l.at("spanwise").get<int>(),
                            sp == "cosine" ? Spacing::cosine : Spacing::uniform, l.at("variant_default").get<bool>()};
  }
  const auto& g = at(j, "geometry", w);
  r.geometry = {dbl(g, "span", "geometry"), dbl(g, "area", "geometry"), dbl(g, "aspect_ratio", "geometry"),
                dbl(g, "mean_chord", "geometry")};
  const auto& ref = at(j, "reference", w);
  r.reference_area = dbl(ref, "area", "reference");
  r.reference_chord = dbl(ref, "chord", "reference");
  r.moment_x = dbl(ref, "moment_x", "reference");
  const auto& pts = at(j, "points", w);
  if (!pts.is_array()) throw std::runtime_error("result.points: expected an array");
  for (const auto& p : pts) r.points.push_back(point_from_json(p));
  return r;
}

ResultMeta meta_from_json(const nlohmann::json& j) {
  ResultMeta m;
  if (j.contains("case_fingerprint") && j.at("case_fingerprint").is_string())
    m.case_fingerprint = j.at("case_fingerprint").get<std::string>();
  if (j.contains("title") && j.at("title").is_string()) m.title = j.at("title").get<std::string>();
  if (j.contains("model") && j.at("model").is_object()) m.model = j.at("model");
  if (j.contains("shard")) {
    const auto& s = j.at("shard");
    if (!s.is_object() || !s.contains("index") || !s.contains("count") || !s.contains("total_points") ||
        !s.at("index").is_number_integer() || !s.at("count").is_number_integer() ||
        !s.at("total_points").is_number_unsigned())
      throw std::runtime_error("result.shard: expected {index, count, total_points} integers");
    m.shard = ShardInfo{s.at("index").get<int>(), s.at("count").get<int>(), s.at("total_points").get<std::size_t>()};
  }
  return m;
}

namespace {
// Kp = CL_potential / (sin a cos^2 a) and Kv = CL_vortex / (sin^2 a cos a)
// are the suction analogy's lift constants of the undeflected wing (per
// radian of its angle of attack); with a flap deflected the lift is no
// longer the wing's at alpha alone (at alpha 0, delta -5: CL < 0 while
// "Kp" = 3.43), so the table and the CSV leave them out there (the JSON
// keeps the numbers; docs/case-format.md, result fields).
bool kp_kv_defined(const PointResult& p) {
  return std::all_of(p.point.flap_deflections_deg.begin(), p.point.flap_deflections_deg.end(),
                     [](double d) { return d == 0.0; });
}
}  // namespace

std::string write_csv(const Result& r) {
  require_finite(to_json(r), "result");
  std::ostringstream os;
  std::size_t nflaps = r.points.empty() ? 0 : r.points.front().point.flap_deflections_deg.size();
  os << "alpha_deg,height_over_span";
  for (std::size_t f = 0; f < nflaps; ++f) os << ",flap" << f << "_deflection_deg";
  os << ",CL_potential,CL_vortex,CL,CM_potential,CM_vortex,CM,Kp,Kv,wake_model,wake_iterations,wake_converged,"
        "wake_residual_deg,rcond,rcond_warn_below,index";
  // Derivative columns when the case asked for them ([derivatives]); empty
  // cells where a point has none.
  bool d_alpha = false, d_q = false;
  std::size_t d_flaps = 0;
  for (const PointResult& p : r.points)
    if (p.derivatives) {
      d_alpha = d_alpha || p.derivatives->dCL_dalpha_per_deg.has_value();
      d_q = d_q || p.derivatives->dCL_dqhat.has_value();
      d_flaps = std::max(d_flaps, p.derivatives->dCL_ddelta_per_deg.size());
    }
  if (d_alpha) os << ",dCL_dalpha_per_deg,dCM_dalpha_per_deg";
  for (std::size_t f = 0; f < d_flaps; ++f) os << ",dCL_ddelta" << f << "_per_deg,dCM_ddelta" << f << "_per_deg";
  if (d_q) os << ",dCL_dqhat,dCM_dqhat";
  const bool ll = r.method == Method::lifting_line;  // lifting-line columns at the end
  // Drag columns of the vortex lattice (the lifting line has its own).
  os << (ll ? ",CDi,CDi_trefftz,CD_profile,newton_iterations,newton_converged\n"
            : ",CD,CDi,CDi_trefftz,L_over_D,e,CL_vortex_side,Kv_se\n");
  for (const PointResult& p : r.points) {
    os << num(p.point.alpha_deg) << "," << (p.point.height_over_span ? num(*p.point.height_over_span) : "");
    for (double d : p.point.flap_deflections_deg) os << "," << num(d);
    const Loads& l = p.loads;
    os << "," << num(l.CL_potential) << "," << num(l.CL_vortex) << "," << num(l.CL) << "," << num(l.CM_potential)
       << "," << num(l.CM_vortex) << "," << num(l.CM) << "," << (kp_kv_defined(p) ? num(l.Kp) : "") << ","
       << (kp_kv_defined(p) ? num(l.Kv) : "") << ","
       << to_string(p.wake.model) << "," << p.wake.iterations << "," << (p.wake.converged ? "true" : "false") << ","
       << num(p.wake.residual_deg) << "," << (p.rcond > 0.0 ? num(p.rcond) : "") << "," << num(kRcondWarnBelow)
       << "," << p.index;
    const auto opt = [](const std::optional<double>& v) { return v ? num(*v) : std::string(); };
    if (d_alpha)
      os << "," << (p.derivatives ? opt(p.derivatives->dCL_dalpha_per_deg) : "") << ","
         << (p.derivatives ? opt(p.derivatives->dCM_dalpha_per_deg) : "");
    for (std::size_t f = 0; f < d_flaps; ++f) {
      const bool has = p.derivatives && f < p.derivatives->dCL_ddelta_per_deg.size();
      os << "," << (has ? num(p.derivatives->dCL_ddelta_per_deg[f]) : "") << ","
         << (has ? num(p.derivatives->dCM_ddelta_per_deg[f]) : "");
    }
    if (d_q)
      os << "," << (p.derivatives ? opt(p.derivatives->dCL_dqhat) : "") << ","
         << (p.derivatives ? opt(p.derivatives->dCM_dqhat) : "");
    if (ll && p.lifting_line) {
      const LiftingLineRecord& q = *p.lifting_line;
      os << "," << num(q.CDi) << "," << num(q.CDi_trefftz) << "," << num(q.CD_profile) << "," << q.iterations << ","
         << (q.converged ? "true" : "false");
    } else if (ll) {
      os << ",,,,,";
    } else if (r.solver == "fortran") {
      os << ",,,,,,,";  // the port computes no drag
    } else {
      os << "," << num(l.CD) << "," << num(l.CDi) << "," << num(l.CDi_trefftz) << "," << opt(l.L_over_D) << ","
         << opt(l.e) << "," << num(l.CL_vortex_side) << "," << num(l.Kv_se);
    }
    os << "\n";
  }
  return os.str();
}

std::string write_table(const Result& r) {
  require_finite(to_json(r), "result");
  std::ostringstream os;
  char buf[256];
  os << "vlmfig (" << to_string(r.variant) << ", solver " << r.solver
     << (r.method == Method::lifting_line ? ", lifting line" : "") << ")\n";
  std::snprintf(buf, sizeof buf, "span %.6f  area %.6f  AR %.6f  mean chord %.6f  (ref. chord %.6f, moment x %.6f)\n",
                r.geometry.span, r.geometry.area, r.geometry.aspect_ratio, r.geometry.mean_chord, r.reference_chord,
                r.moment_x);
  os << buf;
  if (r.lattice)
    os << "lattice " << r.lattice->chordwise << " x " << r.lattice->spanwise << " "
       << (r.lattice->spacing == Spacing::cosine ? "cosine" : "uniform")
       << (r.lattice->variant_default ? " (the variant's default)" : "") << "\n";
  const bool ll = r.method == Method::lifting_line;  // its drag is on a line of its own
  std::snprintf(buf, sizeof buf, "%8s %8s %-14s %9s %9s %9s %9s %9s %9s %8s %8s %9s %8s %-14s\n", "alpha", "h/b",
                "flaps", "CL_p", "CL_v", "CL", "CM_p", "CM_v", "CM", "Kp", "Kv", ll ? "-" : "CD", ll ? "-" : "L/D",
                "wake");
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
                  p.wake.converged || p.wake.model == WakeModel::flat ? "" : " (trunc.)");  // flat: not iterated
    const Loads& l = p.loads;
    char cd[32] = "-", ld[32] = "-";
    const bool drag = !ll && r.solver != "fortran";  // the port computes no drag
    if (drag) std::snprintf(cd, sizeof cd, "%.5f", l.CD);
    if (drag && l.L_over_D) std::snprintf(ld, sizeof ld, "%.3f", *l.L_over_D);
    // The flap column has no length bound (one field per flap): streamed,
    // padded as %-14s would pad it; the numbers through a bounded buffer.
    std::snprintf(buf, sizeof buf, "%8.3f %8s ", p.point.alpha_deg, hb);
    os << buf << std::left << std::setw(14) << fl << std::right;
    char kp[32] = "n/a", kv[32] = "n/a";  // Kp, Kv: only where no flap is deflected (kp_kv_defined)
    if (kp_kv_defined(p)) {
      std::snprintf(kp, sizeof kp, "%.4f", l.Kp);
      std::snprintf(kv, sizeof kv, "%.4f", l.Kv);
    }
    std::snprintf(buf, sizeof buf, " %9.4f %9.4f %9.4f %9.4f %9.4f %9.4f %8s %8s %9s %8s ", l.CL_potential,
                  l.CL_vortex, l.CL, l.CM_potential, l.CM_vortex, l.CM, kp, kv, cd, ld);
    os << buf << std::left << std::setw(14) << wk << std::right << "\n";
    if (p.lifting_line) {
      const LiftingLineRecord& q = *p.lifting_line;
      std::snprintf(buf, sizeof buf, "%8s CDi %.6f  CDi_trefftz %.6f  CD_profile %.6f  Newton %d%s\n", "", q.CDi,
                    q.CDi_trefftz, q.CD_profile, q.iterations, q.converged ? "" : " (not converged)");
      os << buf;
    }
    if (p.derivatives && p.derivatives->dCL_dqhat && p.derivatives->dCM_dqhat) {
      // [derivatives] pitch_rate: AVL's CLq, Cmq (per unit qhat = q c_ref / (2 V)).
      std::snprintf(buf, sizeof buf, "%8s CLq %.6f  Cmq %.6f  (per unit qhat = q c_ref / (2 V))\n", "",
                    *p.derivatives->dCL_dqhat, *p.derivatives->dCM_dqhat);
      os << buf;
    }
  }
  return os.str();
}

}  // namespace vlmfig::io
