// io/diff.cpp - see diff.hpp.
#include "vlmfig/io/diff.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "vlmfig/io/writers.hpp"

namespace vlmfig::io {
namespace {

bool ignored(const std::string& path, const DiffOptions& opt) {
  for (const auto& p : opt.ignore) {
    if (path == p) return true;
    if (!p.empty() && (p.back() == '.' || p.back() == '[') && path.rfind(p, 0) == 0) return true;
    if (path.rfind(p + ".", 0) == 0 || path.rfind(p + "[", 0) == 0) return true;
  }
  return false;
}

void walk(const nlohmann::json& a, const nlohmann::json& b, const std::string& path, const DiffOptions& opt,
          DiffResult& out) {
  if (ignored(path, opt)) return;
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
    } else {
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
      if (ignored(p, opt)) continue;
      const bool ia = a.contains(k), ib = b.contains(k);
      if (ia && ib) {
        walk(a.at(k), b.at(k), p, opt, out);
      } else {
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
        walk(a[i], b[i], p, opt, out);
      } else if (!ignored(p, opt)) {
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
  walk(old_doc, new_doc, "", opt, r);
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

std::string format_diff(const DiffResult& d, const std::string& old_name, const std::string& new_name,
                        const DiffOptions& opt) {
  std::ostringstream o;
  o << "--- " << old_name << "\n+++ " << new_name << "\n";
  for (const auto& f : d.differences) {
    o << f.path << ": " << f.old_value << " -> " << f.new_value;
    if (f.numeric) o << "  (abs " << num("%.3e", f.abs_diff) << ", rel " << num("%.3e", f.rel_diff) << ")";
    o << "\n";
  }
  o << (d.equal() ? "equal" : std::to_string(d.differences.size()) + " difference(s)") << " within rtol "
    << num("%g", opt.rtol) << ", atol " << num("%g", opt.atol) << "; " << d.compared_numbers
    << " numbers compared, largest relative difference within tolerance " << num("%.3e", d.max_rel_within) << "\n";
  return o.str();
}

}  // namespace vlmfig::io
