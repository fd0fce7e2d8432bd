// io/toml_reader.cpp - TOML -> Case, unknown keys are errors naming the key.
#include "vlmfig/io/toml_reader.hpp"

#include "vlmfig/lifting_line.hpp"
#include "vlmfig/planform.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <optional>
#include <cerrno>
#include <cstring>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <toml++/toml.h>
#include <vector>

namespace vlmfig::io {

namespace {

std::size_t levenshtein(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0u : 1u)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string join(const std::string& prefix, std::string_view k) {
  return prefix.empty() ? std::string(k) : prefix + "." + std::string(k);
}

[[noreturn]] void unknown_key(const std::string& prefix, std::string_view key, const std::vector<std::string>& allowed) {
  std::string best;
  std::size_t best_d = 1000;
  for (const auto& a : allowed) {
    const std::size_t d = levenshtein(key, a);
    if (d < best_d) {
      best_d = d;
      best = a;
    }
  }
  std::string msg = "unknown key";
  if (!best.empty() && best_d <= std::max<std::size_t>(3, key.size() / 3))
    msg += " (did you mean '" + join(prefix, best) + "'?)";
  else {
    msg += " (allowed:";
    for (const auto& a : allowed) msg += " " + a;
    msg += ")";
  }
  throw CaseError(join(prefix, key), msg);
}

void check_keys(const toml::table& t, const std::string& prefix, const std::vector<std::string>& allowed) {
  for (auto&& [k, v] : t) {
    (void)v;
    if (std::find(allowed.begin(), allowed.end(), k.str()) == allowed.end()) unknown_key(prefix, k.str(), allowed);
  }
}

// A node as a short TOML literal: numbers in their shortest form, strings
// quoted, arrays bracketed; tables and dates as empty (the type says it).
std::string literal(const toml::node& n) {
  if (auto v = n.value_exact<double>()) return format_number(*v);
  if (auto v = n.value_exact<int64_t>()) return std::to_string(*v);
  if (auto v = n.value_exact<bool>()) return *v ? "true" : "false";
  if (auto v = n.value_exact<std::string>()) return "'" + *v + "'";
  if (const toml::array* a = n.as_array()) {
    std::string s = "[";
    for (std::size_t i = 0; i < a->size() && s.size() < 48; ++i) s += (i ? ", " : "") + literal(*a->get(i));
    return s + "]";
  }
  return "";
}

// What a node holds, for "wrong type" messages: the value as written when it
// is short, and its TOML type.
std::string found(const toml::node& n) {
  const char* type = "a value";
  switch (n.type()) {
    case toml::node_type::string: type = "a string"; break;
    case toml::node_type::integer: type = "an integer"; break;
    case toml::node_type::floating_point: type = "a float"; break;
    case toml::node_type::boolean: type = "a boolean"; break;
    case toml::node_type::date: type = "a date"; break;
    case toml::node_type::time: type = "a time"; break;
    case toml::node_type::date_time: type = "a date-time"; break;
    case toml::node_type::array: type = "an array"; break;
    case toml::node_type::table: type = "a table"; break;
    default: break;
  }
  std::string text = literal(n);
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text.empty() ? std::string(type) : text + " (" + type + ")";
}

[[noreturn]] void wrong_type(const toml::node& n, const std::string& key, const std::string& expected) {
  throw CaseError(key, "must be " + expected + ", found " + found(n));
}

double get_number(const toml::node& n, const std::string& key) {
  if (auto d = n.value_exact<double>()) return *d;
  if (auto i = n.value_exact<int64_t>()) return static_cast<double>(*i);
  wrong_type(n, key, "a number");
}

int get_int(const toml::node& n, const std::string& key) {
  if (auto i = n.value_exact<int64_t>()) {
    if (*i < -1000000000 || *i > 1000000000)
      throw CaseError(ValidationIssue{key, "must be an integer within [-1e9, 1e9]", std::to_string(*i)});
    return static_cast<int>(*i);
  }
  wrong_type(n, key, "an integer");
}

bool get_bool(const toml::node& n, const std::string& key) {
  if (auto b = n.value_exact<bool>()) return *b;
  wrong_type(n, key, "true or false");
}

std::string get_string(const toml::node& n, const std::string& key) {
  if (auto s = n.value_exact<std::string>()) return *s;
  wrong_type(n, key, "a string");
}

// Number or array of numbers.
std::vector<double> get_numbers(const toml::node& n, const std::string& key) {
  std::vector<double> out;
  if (const toml::array* a = n.as_array()) {
    for (std::size_t i = 0; i < a->size(); ++i)
      out.push_back(get_number(*a->get(i), key + "[" + std::to_string(i) + "]"));
    return out;
  }
  out.push_back(get_number(n, key));
  return out;
}

const toml::table& get_table(const toml::node& n, const std::string& key) {
  if (const toml::table* t = n.as_table()) return *t;
  wrong_type(n, key, "a table ([" + key + "])");
}

void read_planform(const toml::table& t, Planform& p) {
  const std::string s = "planform";
  // shape first: it decides which keys belong to the table.
  if (const toml::node* v = t.get("shape")) {
    const std::string sh = get_string(*v, "planform.shape");
    if (sh == "delta") p.shape = PlanformKind::delta;
    else if (sh == "trapezoid") p.shape = PlanformKind::trapezoid;
    else if (sh == "elliptic") p.shape = PlanformKind::elliptic;
    else
      throw CaseError(
          ValidationIssue{"planform.shape", "must be \"delta\", \"trapezoid\" or \"elliptic\"", "\"" + sh + "\""});
  }
  const std::vector<std::string> delta_keys{"shape", "root_chord", "leading_edge_sweep_deg", "leading_edge_crank_y",
                                            "trailing_edge_sweep_deg", "trailing_edge_crank_y", "tip_chord",
                                            "notch_chord", "dihedral_deg"};
  const std::vector<std::string> trapezoid_keys{"shape",     "span",          "root_chord", "tip_chord",
                                                "leading_edge_sweep_deg", "dihedral_deg"};
  const std::vector<std::string> elliptic_keys{"shape", "span", "root_chord", "dihedral_deg"};
  const auto& allowed = p.shape == PlanformKind::delta       ? delta_keys
                        : p.shape == PlanformKind::trapezoid ? trapezoid_keys
                                                             : elliptic_keys;
  const char* shape_name = p.shape == PlanformKind::delta ? "delta" : p.shape == PlanformKind::trapezoid ? "trapezoid" : "elliptic";
  for (auto&& [k, v] : t) {
    (void)v;
    const std::string key(k.str());
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    const bool other_shape = key == "span" ||
                             std::find(delta_keys.begin(), delta_keys.end(), key) != delta_keys.end();
    if (other_shape)
      throw CaseError(ValidationIssue{join(s, key),
                                      std::string("is not a key of shape = \"") + shape_name + "\" (its keys:" +
                                          [&] {
                                            std::string l;
                                            for (const auto& a : allowed) l += " " + a;
                                            return l;
                                          }() +
                                          ")",
                                      literal(v)});
    unknown_key(s, key, allowed);
  }
  if (p.shape != PlanformKind::delta) p.leading_edge_sweep_deg = {0.0};  // trapezoid default: unswept
  if (p.shape == PlanformKind::trapezoid && !t.get("tip_chord"))
    throw CaseError(ValidationIssue{"planform.tip_chord",
                                    "is required for shape = \"trapezoid\" (tip_chord = root_chord: a rectangular wing)",
                                    ""});
  if (p.shape != PlanformKind::delta && !t.get("span"))
    throw CaseError(ValidationIssue{"planform.span",
                                    std::string("is required for shape = \"") + shape_name + "\" (the full span, tip to tip)",
                                    ""});
  for (auto&& [k, v] : t) {
    const std::string key = join(s, k.str());
    if (k == "root_chord") p.root_chord = get_number(v, key);
    else if (k == "span") p.span = get_number(v, key);
    else if (k == "leading_edge_sweep_deg") p.leading_edge_sweep_deg = get_numbers(v, key);
    else if (k == "leading_edge_crank_y") p.leading_edge_crank_y = get_numbers(v, key);
    else if (k == "trailing_edge_sweep_deg") p.trailing_edge_sweep_deg = get_numbers(v, key);
    else if (k == "trailing_edge_crank_y") p.trailing_edge_crank_y = get_numbers(v, key);
    else if (k == "tip_chord") p.tip_chord = get_number(v, key);
    else if (k == "notch_chord") p.notch_chord = get_number(v, key);
    else if (k == "dihedral_deg") p.dihedral_deg = get_number(v, key);
  }
}

void read_lattice(const toml::table& t, LatticeOptions& l) {
  const std::string s = "lattice";
  check_keys(t, s, {"chordwise", "spanwise", "spacing"});
  for (auto&& [k, v] : t) {
    const std::string key = join(s, k.str());
    if (k == "chordwise" || k == "spanwise") {
      // Refused here: 0 in the options stands for "not given" (the
      // variant's default, case.hpp effective_lattice).
      const int n = get_int(v, key);
      if (n < 1) throw CaseError(ValidationIssue{key, "must be >= 1", std::to_string(n)});
      (k == "chordwise" ? l.chordwise : l.spanwise) = n;
    } else if (k == "spacing") {
      const std::string sp = get_string(v, key);
      if (sp == "uniform") l.spacing = Spacing::uniform;
      else if (sp == "cosine") l.spacing = Spacing::cosine;
      else throw CaseError(ValidationIssue{key, "must be \"uniform\" or \"cosine\"", "\"" + sp + "\""});
    }
  }
}

void read_wake(const toml::table& t, WakeOptions& w) {
  const std::string s = "wake";
  check_keys(t, s, {"model", "nodes", "node_spacing", "tolerance_deg", "max_iterations", "core_radius"});
  for (auto&& [k, v] : t) {
    const std::string key = join(s, k.str());
    if (k == "model") {
      const std::string m = get_string(v, key);
      if (m == "flat") w.model = WakeModel::flat;
      else if (m == "relaxed") w.model = WakeModel::relaxed;
      else throw CaseError(ValidationIssue{key, "must be \"flat\" or \"relaxed\"", "\"" + m + "\""});
    } else if (k == "nodes") w.nodes = get_int(v, key);
    else if (k == "node_spacing") w.node_spacing = get_number(v, key);
    else if (k == "tolerance_deg") w.tolerance_deg = get_number(v, key);
    else if (k == "max_iterations") w.max_iterations = get_int(v, key);
    else if (k == "core_radius") w.core_radius = get_number(v, key);
  }
}

// flight.height_over_span: a number, "free" (free air), or an array of
// them; free air is stored as +infinity (case.hpp), so a ground sweep can
// be referred to free air within one case.
std::vector<double> get_heights(const toml::node& n, const std::string& key) {
  auto one = [](const toml::node& e, const std::string& k) {
    if (auto s = e.value_exact<std::string>()) {
      if (*s == "free") return std::numeric_limits<double>::infinity();
      throw CaseError(ValidationIssue{k, "must be a number or \"free\" (free air)", "\"" + *s + "\""});
    }
    if (e.value_exact<double>() || e.value_exact<int64_t>()) return get_number(e, k);
    wrong_type(e, k, "a number or \"free\" (free air)");
  };
  std::vector<double> out;
  if (const toml::array* a = n.as_array()) {
    for (std::size_t i = 0; i < a->size(); ++i) out.push_back(one(*a->get(i), key + "[" + std::to_string(i) + "]"));
    return out;
  }
  out.push_back(one(n, key));
  return out;
}

void read_flight(const toml::table& t, FlightOptions& f) {
  const std::string s = "flight";
  check_keys(t, s, {"alpha_deg", "height_over_span", "flight_path_deg"});
  for (auto&& [k, v] : t) {
    const std::string key = join(s, k.str());
    if (k == "alpha_deg") f.alpha_deg = get_numbers(v, key);
    else if (k == "height_over_span") f.height_over_span = get_heights(v, key);
    else if (k == "flight_path_deg") f.flight_path_deg = get_number(v, key);
  }
}

void read_reference(const toml::table& t, ReferenceOptions& r) {
  const std::string s = "reference";
  check_keys(t, s, {"moment_x", "chord"});
  for (auto&& [k, v] : t) {
    const std::string key = join(s, k.str());
    if (k == "moment_x") r.moment_x = get_number(v, key);
    else if (k == "chord") r.chord = get_number(v, key);
  }
}

void read_derivatives(const toml::table& t, DerivativeOptions& d) {
  const std::string s = "derivatives";
  check_keys(t, s, {"alpha", "alpha_step_deg", "flaps", "flap_step_deg", "pitch_rate", "pitch_rate_step"});
  for (auto&& [k, v] : t) {
    const std::string key = join(s, k.str());
    if (k == "alpha") d.alpha = get_bool(v, key);
    else if (k == "alpha_step_deg") d.alpha_step_deg = get_number(v, key);
    else if (k == "flaps") d.flaps = get_bool(v, key);
    else if (k == "flap_step_deg") d.flap_step_deg = get_number(v, key);
    else if (k == "pitch_rate") d.pitch_rate = get_bool(v, key);
    else if (k == "pitch_rate_step") d.pitch_rate_step = get_number(v, key);
  }
}

void read_surface(const toml::table& t, SurfaceShape& sh) {
  const std::string s = "surface";
  check_keys(t, s, {"camber_ratio", "twist_tip_deg", "table_xi", "table_eta", "table_z"});
  for (auto&& [k, v] : t) {
    const std::string key = join(s, k.str());
    if (k == "camber_ratio") sh.camber_ratio = get_number(v, key);
    else if (k == "twist_tip_deg") sh.twist_tip_deg = get_number(v, key);
    else if (k == "table_xi") sh.table_xi = get_numbers(v, key);
    else if (k == "table_eta") sh.table_eta = get_numbers(v, key);
    else if (k == "table_z") {
      const toml::array* rows = v.as_array();
      if (!rows) wrong_type(v, key, "an array of rows, one per table_eta value");
      for (std::size_t j = 0; j < rows->size(); ++j)
        sh.table_z.push_back(get_numbers(*rows->get(j), key + "[" + std::to_string(j) + "]"));
    }
  }
}

void read_model(const toml::table& t, Model& m, std::optional<Variant> variant) {
  const std::string s = "model";
  std::vector<std::string> allowed{"variant", "method", "lifting_line", "leading_edge"};  // method, lifting_line: read_method
  for (const auto& sw : model_switches()) allowed.emplace_back(sw.key);
  check_keys(t, s, allowed);
  if (variant) {
    m = model_preset(*variant);  // --variant: the preset, then the case's own switches below
  } else if (const toml::node* v = t.get("variant")) {
    const std::string var = get_string(*v, "model.variant");
    if (var == "legacy") m = model_preset(Variant::legacy);
    else if (var == "reference") m = model_preset(Variant::reference);
    else throw CaseError(ValidationIssue{"model.variant", "must be \"legacy\" or \"reference\"", "\"" + var + "\""});
  }
  for (const auto& sw : model_switches())
    if (const toml::node* v = t.get(sw.key)) m.*(sw.member) = get_bool(*v, join(s, sw.key));
  if (const toml::node* v = t.get("leading_edge")) {
    const std::string e = get_string(*v, "model.leading_edge");
    if (e == "sharp") m.leading_edge = LeadingEdge::sharp;
    else if (e == "round") m.leading_edge = LeadingEdge::round;
    else throw CaseError(ValidationIssue{"model.leading_edge", "must be \"sharp\" or \"round\"", "\"" + e + "\""});
  }
}

// [model] method (the engine; Case::method, not a Model switch) and
// lifting_line (the lifting line's formulation, Case::lifting_line).
void read_method(const toml::table& t, Case& c) {
  if (const toml::node* v = t.get("method")) {
    const std::string m = get_string(*v, "model.method");
    if (m == "vortex_lattice") c.method = Method::vortex_lattice;
    else if (m == "lifting_line") c.method = Method::lifting_line;
    else
      throw CaseError(ValidationIssue{"model.method", "must be \"vortex_lattice\" or \"lifting_line\"", "\"" + m + "\""});
  }
  if (const toml::node* f = t.get("lifting_line")) {
    const std::string fm = get_string(*f, "model.lifting_line");
    if (fm == "goates_hunsaker") c.lifting_line.formulation = LiftingLineFormulation::goates_hunsaker;
    else if (fm == "phillips_snyder") c.lifting_line.formulation = LiftingLineFormulation::phillips_snyder;
    else
      throw CaseError(
          ValidationIssue{"model.lifting_line", "must be \"goates_hunsaker\" or \"phillips_snyder\"", "\"" + fm + "\""});
  }
}

// [section]: the lifting line's section data; polar paths are relative to
// the case file's directory.
void read_section(const toml::table& t, SectionOptions& sec, std::string_view source_name) {
  const std::string s = "section";
  check_keys(t, s, {"lift_slope_per_rad", "zero_lift_alpha_deg", "polar", "flap_efficiency"});
  for (auto&& [k, v] : t) {
    const std::string key = join(s, k.str());
    if (k == "lift_slope_per_rad") sec.lift_slope_per_rad = get_number(v, key);
    else if (k == "zero_lift_alpha_deg") sec.zero_lift_alpha_deg = get_number(v, key);
    else if (k == "flap_efficiency") sec.flap_efficiency = get_number(v, key);
    else if (k == "polar") sec.polar_file = get_string(v, key);
  }
  if (!sec.polar_file.empty()) {
    if (t.get("lift_slope_per_rad") || t.get("zero_lift_alpha_deg"))
      throw CaseError(ValidationIssue{"section.polar", "replaces lift_slope_per_rad and zero_lift_alpha_deg: give "
                                                       "either the polar or the linear section, not both",
                                      "'" + sec.polar_file + "'"});
    std::filesystem::path file(sec.polar_file);
    const std::filesystem::path src(source_name);
    if (file.is_relative() && !source_name.empty() && source_name.front() != '<')
      file = src.parent_path() / file;
    try {
      load_polar(file, sec);
    } catch (const std::invalid_argument& e) {
      throw CaseError(ValidationIssue{"section.polar", e.what(), "'" + sec.polar_file + "'"});
    }
  }
}

// A flap given by the chord fraction of its hinge instead of its hinge
// points (flaps[i].chord_fraction, span or span_fraction): converted to the
// hinge by flap_hinges_from_chord_fraction once the planform is known.
struct FlapChordSpec {
  std::size_t index = 0;
  double fraction = 0.0;
  std::optional<std::array<double, 2>> span, span_fraction;
};

std::string num(double v) {  // a number as the error message's value
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

std::array<double, 2> get_pair(const toml::node& v, const std::string& key) {
  const std::vector<double> p = get_numbers(v, key);
  if (p.size() != 2) wrong_type(v, key, "a pair [from, to]");
  return {p[0], p[1]};
}

Flap read_flap(const toml::table& t, const std::string& s, std::optional<FlapChordSpec>& spec) {
  check_keys(t, s, {"edge", "hinge", "chord_fraction", "span", "span_fraction", "deflection_deg"});
  Flap f;
  bool have_hinge = false;
  std::optional<double> fraction;
  std::optional<std::array<double, 2>> span, span_fraction;
  for (auto&& [k, v] : t) {
    const std::string key = join(s, k.str());
    if (k == "edge") {
      const std::string e = get_string(v, key);
      if (e == "trailing") f.edge = FlapEdge::trailing;
      else if (e == "leading") f.edge = FlapEdge::leading;
      else throw CaseError(ValidationIssue{key, "must be \"trailing\" or \"leading\"", "\"" + e + "\""});
    } else if (k == "hinge") {
      const toml::array* a = v.as_array();
      if (!a || a->size() != 2) wrong_type(v, key, "[[x1, y1], [x2, y2]]");
      for (std::size_t i = 0; i < 2; ++i) {
        const toml::array* pt = a->get(i)->as_array();
        if (!pt || pt->size() != 2) wrong_type(v, key, "[[x1, y1], [x2, y2]]");
        for (std::size_t j = 0; j < 2; ++j)
          f.hinge[i][j] = get_number(*pt->get(j), key + "[" + std::to_string(i) + "][" + std::to_string(j) + "]");
      }
      have_hinge = true;
    } else if (k == "chord_fraction") {
      fraction = get_number(v, key);
      if (!(*fraction > 0.0 && *fraction < 1.0))
        throw CaseError(ValidationIssue{key, "must lie strictly between 0 and 1 (the hinge's distance behind the "
                                             "leading edge as a fraction of the local chord)",
                                        num(*fraction)});
    } else if (k == "span") {
      span = get_pair(v, key);
    } else if (k == "span_fraction") {
      span_fraction = get_pair(v, key);
    } else if (k == "deflection_deg") f.deflection_deg = get_numbers(v, key);
  }
  if (have_hinge && fraction)
    throw CaseError(ValidationIssue{join(s, "chord_fraction"),
                                    "cannot be given together with " + join(s, "hinge") +
                                        ": give the hinge points or the hinge's chord fraction, not both",
                                    num(*fraction)});
  if (!fraction && (span || span_fraction))
    throw CaseError(join(s, span ? "span" : "span_fraction"),
                    "needs " + join(s, "chord_fraction") + " (with hinge, the hinge points give the span)");
  if (span && span_fraction)
    throw CaseError(join(s, "span_fraction"), "cannot be given together with " + join(s, "span") + ": give one");
  if (!have_hinge && !fraction)
    throw CaseError(join(s, "hinge"), "is required (missing): every [[flaps]] needs its hinge line [[x1, y1], [x2, y2]] "
                                      "or its chord_fraction (with an optional span or span_fraction)");
  if (fraction) spec = FlapChordSpec{0, *fraction, span, span_fraction};
  return f;
}

// Hinge points of the flaps given by chord fraction: at each end y of the
// span, x = x_LE(y) + fraction * c(y) on the true planform edges (case
// units). Between the ends the hinge is the straight line a [[flaps]] hinge
// always is: at the same fraction everywhere when both edges are straight
// over the span (refused across a crank, where they are not); on an
// elliptic wing the fraction holds at the two ends only (docs/case-format.md).
void flap_hinges_from_chord_fraction(Case& c, const std::vector<FlapChordSpec>& specs) {
  if (specs.empty()) return;
  Case planform_only = c;  // the planform must be valid before its edges are read
  planform_only.flaps.clear();
  for (const ValidationIssue& issue : validate(planform_only))
    if (issue.key.rfind("planform", 0) == 0) throw CaseError(issue);
  const PlanformGeometry g = make_planform(c.planform, c.model);
  const double cr = c.planform.root_chord, semi = g.semi_span * cr;
  for (const FlapChordSpec& sp : specs) {
    const std::string key = "flaps[" + std::to_string(sp.index) + "]";
    std::array<double, 2> y{0.0, semi};
    std::string span_key = key + ".chord_fraction";
    if (sp.span) {
      y = *sp.span, span_key = key + ".span";
    } else if (sp.span_fraction) {
      span_key = key + ".span_fraction";
      const auto& e = *sp.span_fraction;
      if (!(e[0] >= 0.0 && e[0] < e[1] && e[1] <= 1.0))
        throw CaseError(ValidationIssue{span_key, "must be [eta1, eta2] with 0 <= eta1 < eta2 <= 1 (fractions of the "
                                                  "semi-span)",
                                        "[" + num(e[0]) + ", " + num(e[1]) + "]"});
      y = {e[0] * semi, e[1] * semi};
    }
    // 1e-9 root chords: a span typed as the semi-span to 9 digits is the tip.
    const double tol = 1e-9 * cr;
    if (!(y[0] >= 0.0 && y[0] < y[1] && y[1] <= semi + tol))
      throw CaseError(ValidationIssue{span_key,
                                      "must be [y1, y2] with 0 <= y1 < y2 <= b/2 = " + num(semi) + " (case units)",
                                      "[" + num(y[0]) + ", " + num(y[1]) + "]"});
    y[1] = std::min(y[1], semi);
    std::vector<double> cranks;
    if (g.shape == PlanformKind::delta) {
      for (double yc : g.le_crank_y) cranks.push_back(yc * cr);
      for (double yc : g.te_crank_y) cranks.push_back(yc * cr);
    }
    for (double yc : cranks)
      if (yc > y[0] + tol && yc < y[1] - tol)
        throw CaseError(ValidationIssue{span_key,
                                        "spans the planform crank at y = " + num(yc) +
                                            ": a hinge is one straight line, at a constant chord fraction only "
                                            "where both edges are straight; split the flap there (two [[flaps]])",
                                        "[" + num(y[0]) + ", " + num(y[1]) + "]"});
    Flap& f = c.flaps[sp.index];
    for (std::size_t k = 0; k < 2; ++k) {
      const double yr = y[k] / cr;  // root chords
      const double xle = g.true_x_leading_edge(yr), xte = 1.0 + g.trailing_edge_extra(yr);
      f.hinge[k] = {(xle + sp.fraction * (xte - xle)) * cr, y[k]};
    }
  }
}

// toml++ 3.3.0 (Debian 12) reaches __builtin_unreachable in
// is_non_ascii_horizontal_whitespace() for code points U+00A1..U+0499,
// U+2F6E..U+3367 and U+FBA6..U+FEFE (found by fuzz/case_reader_fuzzer), i.e.
// undefined behaviour on ordinary text such as an accented letter. The
// reader therefore hands toml++ pure ASCII: non-ASCII text is allowed only in
// comments (replaced by spaces) and in basic strings (rewritten as \uXXXX
// escapes, so the parsed string is unchanged); anywhere else it is an error
// naming the line and column. The same pass rejects invalid UTF-8, NUL bytes
// and files over kMaxCaseBytes.
constexpr std::size_t kMaxCaseBytes = 1u << 20;  // a case file is a few kB

std::string ascii_for_tomlpp(std::string_view in) {
  if (in.size() > kMaxCaseBytes)
    throw CaseError("", "case file is " + std::to_string(in.size()) + " bytes; the limit is " +
                            std::to_string(kMaxCaseBytes) + " (1 MiB)");
  enum class St { outside, comment, basic, literal, ml_basic, ml_literal };
  St st = St::outside;
  std::string out;
  out.reserve(in.size() + 16);
  std::size_t line = 1, col = 1;
  auto where = [&] { return "line " + std::to_string(line) + ", column " + std::to_string(col); };
  auto starts = [&](std::size_t i, std::string_view t) { return in.substr(i, t.size()) == t; };
  for (std::size_t i = 0; i < in.size();) {
    const auto c = static_cast<unsigned char>(in[i]);
    if (c == 0) throw CaseError("", "NUL byte at " + where() + ": not a text file");
    if (c >= 0x80) {
      // Decode one UTF-8 sequence (RFC 3629: no overlongs, no surrogates).
      std::size_t n = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 ? 2 : 0;
      if (c > 0xF4) n = 0;
      char32_t cp = n == 2 ? (c & 0x1Fu) : n == 3 ? (c & 0x0Fu) : (c & 0x07u);
      bool ok = n != 0 && i + n <= in.size();
      for (std::size_t k = 1; ok && k < n; ++k) {
        const auto t = static_cast<unsigned char>(in[i + k]);
        ok = (t & 0xC0u) == 0x80u;
        cp = (cp << 6) | (t & 0x3Fu);
      }
      ok = ok && !(n == 3 && cp < 0x800) && !(n == 4 && (cp < 0x10000 || cp > 0x10FFFF)) &&
           !(cp >= 0xD800 && cp <= 0xDFFF);
      if (!ok) throw CaseError("", "invalid UTF-8 at " + where() + ": not a text case file");
      if (st == St::comment) {
        out += ' ';
      } else if (st == St::basic || st == St::ml_basic) {
        char buf[16];
        std::snprintf(buf, sizeof buf, cp > 0xFFFF ? "\\U%08X" : "\\u%04X", static_cast<unsigned>(cp));
        out += buf;
      } else {
        throw CaseError("", "non-ASCII character at " + where() +
                                " outside a comment or a \"...\" string (TOML keys and numbers are ASCII)");
      }
      i += n;
      ++col;
      continue;
    }
    const char ch = static_cast<char>(c);
    std::size_t take = 1;  // bytes copied verbatim at this step
    switch (st) {
      case St::outside:
        if (ch == '#') st = St::comment;
        else if (starts(i, "\"\"\"")) { take = 3; st = St::ml_basic; }
        else if (starts(i, "'''")) { take = 3; st = St::ml_literal; }
        else if (ch == '"') st = St::basic;
        else if (ch == '\'') st = St::literal;
        break;
      case St::comment:
        if (ch == '\n') st = St::outside;
        break;
      case St::basic:
      case St::ml_basic:
        if (ch == '\\' && i + 1 < in.size() && static_cast<unsigned char>(in[i + 1]) < 0x80) take = 2;
        else if (st == St::basic && (ch == '"' || ch == '\n')) st = St::outside;
        else if (st == St::ml_basic && starts(i, "\"\"\"")) {
          take = 3;  // the closing delimiter may carry up to two content quotes
          while (take < 5 && i + take < in.size() && in[i + take] == '"') ++take;
          st = St::outside;
        }
        break;
      case St::literal:
        if (ch == '\'' || ch == '\n') st = St::outside;
        break;
      case St::ml_literal:
        if (starts(i, "'''")) {
          take = 3;
          while (take < 5 && i + take < in.size() && in[i + take] == '\'') ++take;
          st = St::outside;
        }
        break;
    }
    for (std::size_t k = 0; k < take; ++k) {
      out += in[i + k];
      if (in[i + k] == '\n') { ++line; col = 1; } else { ++col; }
    }
    i += take;
  }
  return out;
}

// toml++ reports a key or table given twice as "cannot redefine existing
// <type> '<name>'" with the position of the second one. Rethrown naming the
// dotted key (the table from the last header above that line), the value
// given the second time and the rule.
void duplicate_key_check(std::string_view text, const toml::parse_error& e) {
  const std::string_view d = e.description();
  if (d.find("cannot redefine existing") == std::string_view::npos) return;
  const auto q1 = d.find('\''), q2 = d.rfind('\'');
  if (q1 == std::string_view::npos || q2 <= q1) return;
  const std::string name(d.substr(q1 + 1, q2 - q1 - 1));
  const auto line_no = static_cast<std::size_t>(e.source().begin.line);
  auto trim = [](std::string_view v) {
    while (!v.empty() && (v.front() == ' ' || v.front() == '\t')) v.remove_prefix(1);
    while (!v.empty() && (v.back() == ' ' || v.back() == '\t' || v.back() == '\r')) v.remove_suffix(1);
    return v;
  };
  std::string table, value;
  std::map<std::string, int> array_count;
  bool header_line = false;
  std::size_t pos = 0;
  for (std::size_t ln = 1; pos <= text.size() && ln <= line_no; ++ln) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view l = trim(text.substr(pos, end - pos));
    pos = end + 1;
    if (l.size() > 2 && l[0] == '[') {
      const bool arr = l[1] == '[';
      const auto close = l.find(']');
      if (close == std::string_view::npos) continue;
      const std::string t(trim(l.substr(arr ? 2 : 1, close - (arr ? 2 : 1))));
      if (ln == line_no) {
        header_line = true;
        break;
      }
      table = arr ? t + "[" + std::to_string(array_count[t]++) + "]" : t;
    } else if (ln == line_no) {
      const auto eq = l.find('=');
      if (eq != std::string_view::npos) {
        std::string_view v = trim(l.substr(eq + 1));
        if (const auto hash = v.find(" #"); hash != std::string_view::npos) v = trim(v.substr(0, hash));
        value = std::string(v.substr(0, 40));
      }
    }
  }
  const std::string key = header_line || table.empty() ? name : table + "." + name;
  throw CaseError(ValidationIssue{key,
                                  "duplicate " + std::string(header_line ? "table" : "key") + " at line " +
                                      std::to_string(line_no) + ": TOML allows each key and table to be defined "
                                      "once; remove one of the two",
                                  value});
}

}  // namespace

Case parse_case(std::string_view text, std::string_view source_name, std::optional<Variant> variant,
                std::optional<Method> method) {
  // A UTF-8 byte-order mark (as some editors write) is not part of the text.
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  toml::table root;
  try {
    const std::string ascii = ascii_for_tomlpp(text);
    root = toml::parse(ascii, source_name);
  } catch (const toml::parse_error& e) {
    duplicate_key_check(text, e);
    std::ostringstream os;
    os << "TOML syntax error at line " << e.source().begin.line << ", column " << e.source().begin.column << ": "
       << e.description();
    throw CaseError("", os.str());
  }
  if (root.empty())
    throw CaseError("", "the case file holds no keys (an empty file?); a case needs at least one table such as "
                        "[planform] or [flight]");
  Case c;
  check_keys(root, "",
             {"title", "planform", "lattice", "wake", "flight", "reference", "model", "derivatives", "flaps", "surface",
              "section"});
  if (const toml::node* n = root.get("title")) c.title = get_string(*n, "title");
  if (const toml::node* n = root.get("planform")) read_planform(get_table(*n, "planform"), c.planform);
  // Keys left out take the variant's default when the case runs (the
  // variant may still be overridden, e.g. by --variant).
  c.lattice.chordwise = kLatticeVariantDefault;
  c.lattice.spanwise = kLatticeVariantDefault;
  c.lattice.spacing = Spacing::variant_default;
  if (const toml::node* n = root.get("lattice")) read_lattice(get_table(*n, "lattice"), c.lattice);
  if (const toml::node* n = root.get("wake")) read_wake(get_table(*n, "wake"), c.wake);
  if (const toml::node* n = root.get("flight")) read_flight(get_table(*n, "flight"), c.flight);
  if (const toml::node* n = root.get("reference")) read_reference(get_table(*n, "reference"), c.reference);
  if (const toml::node* n = root.get("derivatives")) read_derivatives(get_table(*n, "derivatives"), c.derivatives);
  if (variant) c.model = model_preset(*variant);
  if (const toml::node* n = root.get("model")) {
    read_model(get_table(*n, "model"), c.model, variant);
    read_method(get_table(*n, "model"), c);
  }
  if (method) c.method = *method;
  if (const toml::node* n = root.get("section")) read_section(get_table(*n, "section"), c.section, source_name);
  if (const toml::node* n = root.get("surface")) read_surface(get_table(*n, "surface"), c.surface);
  if (const toml::node* n = root.get("flaps")) {
    const toml::array* a = n->as_array();
    if (!a) wrong_type(*n, "flaps", "an array of tables ([[flaps]])");
    std::vector<FlapChordSpec> by_fraction;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string key = "flaps[" + std::to_string(i) + "]";
      std::optional<FlapChordSpec> spec;
      c.flaps.push_back(read_flap(get_table(*a->get(i), key), key, spec));
      if (spec) {
        spec->index = i;
        by_fraction.push_back(*spec);
      }
    }
    flap_hinges_from_chord_fraction(c, by_fraction);
  }
  check_case(c);
  return c;
}

void check_case(const Case& c) {
  const auto issues = validate(c);
  if (!issues.empty()) throw CaseError(issues.front());
}

std::string read_case_bytes(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw CaseError("", path.string() + " is a directory, not a case file (give the .toml file in it)");
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw CaseError("", "cannot open case file " + path.string() + " (" + std::strerror(errno) + ")");
  // Read once (a pipe or FIFO gives its bytes only once) and at most one
  // byte past the limit (an endless pipe is refused, not read into memory).
  std::string text;
  char buf[65536];
  while (text.size() <= kMaxCaseBytes) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int e = errno;
      ::close(fd);
      throw CaseError("", "cannot read case file " + path.string() + " (" + std::strerror(e) + ")");
    }
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  if (text.size() > kMaxCaseBytes)
    throw CaseError("", "case file " + path.string() + " is over the limit of " + std::to_string(kMaxCaseBytes) +
                            " bytes (1 MiB; read stopped there)");
  return text;
}

Case read_case_file(const std::filesystem::path& path, std::string* bytes, std::optional<Variant> variant,
                    std::optional<Method> method) {
  std::string text = read_case_bytes(path);
  Case c = parse_case(text, path.string(), variant, method);
  if (bytes) *bytes = std::move(text);
  return c;
}

}  // namespace vlmfig::io
