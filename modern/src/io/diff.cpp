// io/diff.cpp - see diff.hpp.
#include "vlmfig/io/diff.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "vlmfig/io/writers.hpp"

namespace vlmfig::io {
namespace {

// A path or pattern as components: "points[3].CL" -> points, [3], CL.
std::vector<std::string> components(const std::string& path) {
  std::vector<std::string> out;
  std::string cur;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const char ch = path[i];
    if (ch == '.') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else if (ch == '[') {
      if (!cur.empty()) out.push_back(cur);
      const std::size_t close = path.find(']', i);
      cur = path.substr(i, close == std::string::npos ? std::string::npos : close - i + 1);
      out.push_back(cur);
      cur.clear();
      if (close == std::string::npos) break;
      i = close;
    } else {
      cur += ch;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

struct Pattern {
  std::string text;
  std::vector<std::string> parts;
  bool bare_key = false, prefix = false;
};

bool component_matches(const std::string& pat, const std::string& c) {
  if (pat == c) return true;
  const bool c_index = !c.empty() && c[0] == '[';
  if (pat == "[*]") return c_index;
  if (pat == "*") return !c_index;
  return false;
}

bool matches(const Pattern& p, const std::string& path, const std::vector<std::string>& parts) {
  if (p.prefix) return path.rfind(p.text, 0) == 0;
  if (p.bare_key) return std::find(parts.begin(), parts.end(), p.text) != parts.end();
  if (p.parts.size() > parts.size()) return false;
  for (std::size_t i = 0; i < p.parts.size(); ++i)
    if (!component_matches(p.parts[i], parts[i])) return false;
  return true;
}

// The fields of a point that --coefficients compares.
bool coefficient_field(const std::vector<std::string>& parts) {
  static const std::set<std::string> keep = {"index",        "alpha_deg",    "height_over_span", "flap_deflections_deg",
                                             "CL_potential", "CL_vortex",    "CL",               "CM_potential",
                                             "CM_vortex",    "CM",           "Kp",               "Kv",
                                             "derivatives"};
  if (parts.empty()) return true;  // the document
  if (parts[0] != "points") return parts[0] == "schema";
  if (parts.size() < 3) return true;  // points, points[i]
  return keep.count(parts[2]) != 0;
}

struct Walk {
  const DiffOptions& opt;
  std::vector<Pattern> patterns;
  std::vector<bool> hit;
  DiffResult& out;

  bool skipped(const std::string& path) {
    if (path.empty()) return false;
    const auto parts = components(path);
    if (opt.coefficients_only && !coefficient_field(parts)) return true;
    bool skip = false;
    for (std::size_t i = 0; i < patterns.size(); ++i)
      if (matches(patterns[i], path, parts)) {
        hit[i] = true;
        skip = true;
      }
    return skip;
  }

  void walk(const nlohmann::json& a, const nlohmann::json& b, const std::string& path) {
    if (skipped(path)) return;
    auto add = [&](const std::string& ov, const std::string& nv) {
      FieldDiff d;
      d.path = path.empty() ? "(document)" : path;
      d.old_value = ov;
      d.new_value = nv;
      out.differences.push_back(d);
    };
    if (a.is_number() && b.is_number()) {
      const double x = a.get<double>(), y = b.get<double>();
      ++out.compared_numbers;
      const double diff = std::fabs(y - x), scale = std::max(std::fabs(x), std::fabs(y));
      const double rel = scale > 0 ? diff / scale : 0.0;
      if (!(diff <= opt.atol + opt.rtol * scale) && !(std::isnan(x) && std::isnan(y))) {
        FieldDiff d;
        d.path = path;
        d.old_value = a.dump();
        d.new_value = b.dump();
        d.abs_diff = diff;
        d.rel_diff = rel;
        d.numeric = true;
        out.differences.push_back(d);
        out.max_rel_beyond = std::max(out.max_rel_beyond, rel);
      } else {
        ++out.numbers_within;
        out.max_rel_within = std::max(out.max_rel_within, rel);
      }
      return;
    }
    if (a.is_object() && b.is_object()) {
      std::set<std::string> keys;
      for (auto it = a.begin(); it != a.end(); ++it) keys.insert(it.key());
      for (auto it = b.begin(); it != b.end(); ++it) keys.insert(it.key());
      for (const auto& k : keys) {
        const std::string p = path.empty() ? k : path + "." + k;
        const bool ia = a.contains(k), ib = b.contains(k);
        if (ia && ib) {
          walk(a.at(k), b.at(k), p);
        } else if (!skipped(p)) {
          FieldDiff d;
          d.path = p;
          d.old_value = ia ? a.at(k).dump() : "(missing)";
          d.new_value = ib ? b.at(k).dump() : "(missing)";
          out.differences.push_back(d);
        }
      }
      return;
    }
    if (a.is_array() && b.is_array()) {
      const std::size_t n = std::max(a.size(), b.size());
      for (std::size_t i = 0; i < n; ++i) {
        const std::string p = path + "[" + std::to_string(i) + "]";
        if (i < a.size() && i < b.size()) {
          walk(a[i], b[i], p);
        } else if (!skipped(p)) {
          FieldDiff d;
          d.path = p;
          d.old_value = i < a.size() ? a[i].dump() : "(missing)";
          d.new_value = i < b.size() ? b[i].dump() : "(missing)";
          out.differences.push_back(d);
        }
      }
      return;
    }
    if (a != b) add(a.dump(), b.dump());
  }
};

// Every path of a document (to tell whether an ignore pattern names a field).
void mark_patterns(const nlohmann::json& j, const std::string& path, const std::vector<Pattern>& pats,
                   std::vector<bool>& hit) {
  if (!path.empty()) {
    const auto parts = components(path);
    for (std::size_t i = 0; i < pats.size(); ++i)
      if (!hit[i] && matches(pats[i], path, parts)) hit[i] = true;
  }
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it)
      mark_patterns(it.value(), path.empty() ? it.key() : path + "." + it.key(), pats, hit);
  else if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) mark_patterns(j[i], path + "[" + std::to_string(i) + "]", pats, hit);
}

void check_schema(const nlohmann::json& j, const std::string& name) {
  if (!j.is_object() || !j.contains("schema") || !j["schema"].is_string())
    throw DiffInputError(name + ": not a vlmfig result (no \"schema\" key; expected \"" + std::string(kResultSchema) + "\")");
  if (j["schema"].get<std::string>() != kResultSchema)
    throw DiffInputError(name + ": schema \"" + j["schema"].get<std::string>() + "\", expected \"" +
                         std::string(kResultSchema) + "\"");
}

std::string num(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

DiffResult diff_results(const nlohmann::json& old_doc, const nlohmann::json& new_doc, const DiffOptions& opt) {
  check_schema(old_doc, "old");
  check_schema(new_doc, "new");
  DiffResult r;
  Walk w{opt, {}, {}, r};
  for (const auto& text : opt.ignore) {
    if (text.empty()) throw DiffInputError("--ignore: an empty pattern");
    Pattern p;
    p.text = text;
    p.prefix = text.back() == '.' || text.back() == '[';
    p.parts = components(text);
    p.bare_key = !p.prefix && text.find_first_of(".[") == std::string::npos && text != "*";
    w.patterns.push_back(p);
  }
  std::vector<bool> exists(w.patterns.size(), false);
  mark_patterns(old_doc, "", w.patterns, exists);
  mark_patterns(new_doc, "", w.patterns, exists);
  for (std::size_t i = 0; i < w.patterns.size(); ++i)
    if (!exists[i])
      throw DiffInputError("--ignore " + w.patterns[i].text +
                           ": matches no field of either file (paths look like solver, points[0].CL, "
                           "points[*].strips, points[*].wake.residual_deg; a bare key such as strips matches at "
                           "any depth)");
  w.hit.assign(w.patterns.size(), false);
  w.walk(old_doc, new_doc, "");
  return r;
}

nlohmann::json read_result_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DiffInputError(path + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(ss.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw DiffInputError(path + ": not valid JSON (" + std::string(e.what()) + ")");
  }
  check_schema(j, path);
  return j;
}

namespace {

// A path with every index as [*]: points[3].strips[2].cl -> points[*].strips[*].cl.
std::string field_of(const std::string& path) {
  std::string key;
  for (const auto& c : components(path)) key += c[0] == '[' ? std::string("[*]") : (key.empty() ? "" : ".") + c;
  return key.empty() ? path : key;
}

std::string tolerance_text(const DiffOptions& opt) {
  return "rtol " + num("%g", opt.rtol) + ", atol " + num("%g", opt.atol);
}

void write_summary(std::ostringstream& o, const std::vector<FieldSummary>& s, bool folders) {
  if (s.empty()) return;
  o << "per field (largest relative difference first):\n";
  for (const auto& f : s) {
    o << "  " << f.field << ": " << f.count << " differ";
    if (f.numeric)
      o << ", largest rel " << num("%.3e", f.max_rel) << " (abs " << num("%.3e", f.max_abs) << ")";
    // A whole object or array on one side only is shown cut (--detail has it whole).
    auto cut = [](const std::string& v) { return v.size() > 80 ? v.substr(0, 77) + "..." : v; };
    o << " at " << f.where << ": " << cut(f.old_value) << " -> " << cut(f.new_value) << "\n";
  }
  if (folders) o << "(per file below; every field with --detail)\n";
}

// The verdict line of one diff (no trailing newline).
std::string verdict(const DiffResult& d, const DiffOptions& opt) {
  std::ostringstream o;
  const std::string tol = tolerance_text(opt);
  const std::string scope = opt.coefficients_only ? " (coefficients only)" : "";
  if (d.equal()) {
    o << "equal" << scope << ": all " << d.compared_numbers << " numbers agree within " << tol
      << (d.max_rel_within == 0.0 ? " (all identical)"
                                  : "; the largest relative difference is " + num("%.3e", d.max_rel_within));
    return o.str();
  }
  const int numeric = static_cast<int>(std::count_if(d.differences.begin(), d.differences.end(),
                                                     [](const FieldDiff& f) { return f.numeric; }));
  o << "DIFFERENT" << scope << ": " << d.differences.size() << " field(s) differ beyond " << tol << " ("
    << numeric << " of " << d.compared_numbers << " numbers";
  if (numeric > 0) o << ", largest relative difference " << num("%.3e", d.max_rel_beyond);
  o << "; " << (d.differences.size() - static_cast<std::size_t>(numeric)) << " other fields)";
  if (d.numbers_within > 0)
    o << "; the other " << d.numbers_within << " numbers agree"
      << (d.max_rel_within == 0.0 ? " exactly" : " to within " + num("%.3e", d.max_rel_within) + " relative");
  return o.str();
}

void write_detail(std::ostringstream& o, const DiffResult& d, const std::string& prefix) {
  for (const auto& f : d.differences) {
    o << prefix << f.path << ": " << f.old_value << " -> " << f.new_value;
    if (f.numeric) o << "  (abs " << num("%.3e", f.abs_diff) << ", rel " << num("%.3e", f.rel_diff) << ")";
    o << "\n";
  }
}

}  // namespace

std::vector<FieldSummary> summarize(const std::vector<std::pair<std::string, const DiffResult*>>& diffs) {
  std::map<std::string, FieldSummary> by_field;
  for (const auto& [file, d] : diffs)
    for (const auto& f : d->differences) {
      const std::string key = field_of(f.path);
      auto& s = by_field[key];
      const bool first = s.count == 0;
      s.field = key;
      ++s.count;
      // The largest numeric difference names the place; a non-numeric one
      // (a string, a missing key) only while no number differs.
      if (first || (f.numeric && (!s.numeric || f.rel_diff > s.max_rel))) {
        s.where = file.empty() ? f.path : file + ":" + f.path;
        s.old_value = f.old_value;
        s.new_value = f.new_value;
        if (f.numeric) {
          s.max_rel = f.rel_diff;
          s.max_abs = f.abs_diff;  // at the same place
        }
      }
      s.numeric = s.numeric || f.numeric;
    }
  std::vector<FieldSummary> out;
  for (auto& [k, s] : by_field) out.push_back(s);
  std::stable_sort(out.begin(), out.end(), [](const FieldSummary& a, const FieldSummary& b) {
    if (a.numeric != b.numeric) return !a.numeric;  // a changed string or missing key first: structural
    return a.max_rel > b.max_rel;
  });
  return out;
}

std::string format_diff(const DiffResult& d, const std::string& old_name, const std::string& new_name,
                        const DiffOptions& opt) {
  std::ostringstream o;
  o << "--- " << old_name << "\n+++ " << new_name << "\n";
  write_summary(o, summarize({{"", &d}}), false);
  if (opt.detail) {
    if (!d.equal()) o << "every differing field:\n";
    write_detail(o, d, "  ");
  } else if (!d.equal()) {
    o << "(every differing field: --detail)\n";
  }
  o << verdict(d, opt) << "\n";
  return o.str();
}

bool DirDiff::equal() const {
  return only_old.empty() && only_new.empty() &&
         std::all_of(files.begin(), files.end(), [](const auto& f) { return f.second.equal(); });
}

namespace {
std::set<std::string> json_files(const std::string& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw DiffInputError(dir + ": not a folder");
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".json" && e.is_regular_file()) names.insert(e.path().filename().string());
  if (ec) throw DiffInputError(dir + ": cannot list the folder (" + ec.message() + ")");
  return names;
}
}  // namespace

DirDiff diff_result_dirs(const std::string& old_dir, const std::string& new_dir, const DiffOptions& opt) {
  const auto a = json_files(old_dir), b = json_files(new_dir);
  if (a.empty() && b.empty()) throw DiffInputError(old_dir + " and " + new_dir + ": no *.json result in either folder");
  DirDiff d;
  for (const auto& n : a) {
    if (!b.count(n)) {
      d.only_old.push_back(n);
      continue;
    }
    const auto x = read_result_file((std::filesystem::path(old_dir) / n).string());
    const auto y = read_result_file((std::filesystem::path(new_dir) / n).string());
    try {
      d.files.emplace_back(n, diff_results(x, y, opt));
    } catch (const DiffInputError& e) {
      throw DiffInputError(n + ": " + e.what());
    }
  }
  for (const auto& n : b)
    if (!a.count(n)) d.only_new.push_back(n);
  return d;
}

std::string format_dir_diff(const DirDiff& d, const std::string& old_name, const std::string& new_name,
                            const DiffOptions& opt) {
  std::ostringstream o;
  o << "--- " << old_name << "/\n+++ " << new_name << "/\n";
  std::vector<std::pair<std::string, const DiffResult*>> all;
  for (const auto& [n, r] : d.files) all.emplace_back(n, &r);
  write_summary(o, summarize(all), true);
  for (const auto& n : d.only_old) o << n << ": only in " << old_name << "\n";
  for (const auto& n : d.only_new) o << n << ": only in " << new_name << "\n";
  int differ = 0;
  for (const auto& [n, r] : d.files) {
    if (r.equal()) continue;
    ++differ;
    o << n << ": " << verdict(r, opt) << "\n";
    if (opt.detail) write_detail(o, r, "  ");
  }
  const std::size_t missing = d.only_old.size() + d.only_new.size();
  o << (d.equal() ? "equal" : "DIFFERENT") << (opt.coefficients_only ? " (coefficients only)" : "") << ": "
    << d.files.size() << " file(s) compared, " << differ << " differ beyond " << tolerance_text(opt);
  if (missing > 0) o << ", " << missing << " on one side only";
  if (!d.equal() && !opt.detail) o << " (every differing field: --detail)";
  o << "\n";
  return o.str();
}

}  // namespace vlmfig::io
