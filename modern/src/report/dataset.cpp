// report/dataset.cpp - dataset.toml discovery, CSV/TOML-record loading and
// the row-selection rules of validation_data/README.md.
#include "vlmfig/report/dataset.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <toml++/toml.h>

namespace vlmfig::report {
namespace {

std::string num_text(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

std::string node_text(const toml::node& n) {
  if (auto s = n.value<std::string>(); s && n.is_string()) return *s;
  if (n.is_integer()) return std::to_string(*n.value<int64_t>());
  if (n.is_floating_point()) return num_text(*n.value<double>());
  if (n.is_boolean()) return *n.value<bool>() ? "true" : "false";
  if (const auto* a = n.as_array()) {
    std::string out;
    for (const auto& e : *a) out += (out.empty() ? "" : "; ") + node_text(e);
    return out;
  }
  if (const auto* t = n.as_table()) {
    std::ostringstream ss;
    ss << *t;
    return ss.str();
  }
  return {};
}

std::string str(const toml::table& t, const char* key, bool required, const std::string& where) {
  const toml::node* n = t.get(key);
  if (!n) {
    if (required) throw DataSetError(where + ": missing required key '" + key + "'");
    return {};
  }
  return node_text(*n);
}

std::vector<Condition> read_when(const toml::node* n, const std::string& where) {
  std::vector<Condition> out;
  if (!n) throw DataSetError(where + ": rule without 'when'");
  const auto* arr = n->as_array();
  if (!arr) throw DataSetError(where + ": 'when' must be an array of conditions");
  for (const auto& e : *arr) {
    const auto* t = e.as_table();
    if (!t) throw DataSetError(where + ": a 'when' entry is not a table");
    Condition c;
    c.column = str(*t, "column", true, where);
    c.op = str(*t, "op", true, where);
    static const std::vector<std::string> ops = {"==", "!=", "<",        "<=",    ">",
                                                 ">=", "in", "contains", "empty", "not_empty"};
    if (std::find(ops.begin(), ops.end(), c.op) == ops.end())
      throw DataSetError(where + ": unknown op '" + c.op + "'");
    if (const toml::node* v = t->get("value")) {
      if (const auto* va = v->as_array())
        for (const auto& x : *va) c.values.push_back(node_text(x));
      else
        c.values.push_back(node_text(*v));
    } else if (c.op != "empty" && c.op != "not_empty") {
      throw DataSetError(where + ": condition on '" + c.column + "' without value");
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<Rule> read_rules(const toml::table& root, const char* key, const std::string& where) {
  std::vector<Rule> out;
  const auto* arr = root.get_as<toml::array>(key);
  if (!arr) return out;
  int i = 0;
  for (const auto& e : *arr) {
    const auto* t = e.as_table();
    const std::string w = where + ": [[" + key + "]] #" + std::to_string(i++);
    if (!t) throw DataSetError(w + " is not a table");
    Rule r;
    r.id = str(*t, "id", false, w);
    r.description = str(*t, "description", false, w);
    r.reason = str(*t, "reason", false, w);
    r.source = str(*t, "source", false, w);
    r.basis = str(*t, "basis", false, w);
    r.basis_reason = str(*t, "basis_reason", false, w);
    r.when = read_when(t->get("when"), w);
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> f;
  std::string cur;
  bool q = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (q) {
      if (ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (ch == '"') {
        q = false;
      } else {
        cur += ch;
      }
    } else if (ch == '"') {
      q = true;
    } else if (ch == ',') {
      f.push_back(cur);
      cur.clear();
    } else if (ch != '\r') {
      cur += ch;
    }
  }
  f.push_back(cur);
  return f;
}

std::optional<double> parse_number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || errno == ERANGE) return std::nullopt;
  while (*end == ' ' || *end == '\t') ++end;
  if (*end != '\0') return std::nullopt;
  return v;
}

void flatten(const toml::table& t, const std::string& prefix, std::map<std::string, std::string>& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix + std::string(k.str());
    if (const auto* sub = v.as_table())
      flatten(*sub, key + ".", out);
    else
      out[key] = node_text(v);
  }
}

}  // namespace

std::optional<double> number(const Row& row, const std::string& column) {
  auto it = row.find(column);
  if (it == row.end()) return std::nullopt;
  return parse_number(it->second);
}

std::string cell(const Row& row, const std::string& column) {
  auto it = row.find(column);
  return it == row.end() ? std::string() : it->second;
}

bool matches(const Condition& c, const Row& row) {
  const std::string v = cell(row, c.column);
  if (c.op == "empty") return v.empty();
  if (c.op == "not_empty") return !v.empty();
  if (c.op == "in") {
    for (const auto& x : c.values) {
      const auto a = parse_number(v), b = parse_number(x);
      if ((a && b && *a == *b) || (!(a && b) && v == x)) return true;
    }
    return false;
  }
  const std::string& x = c.values.empty() ? std::string() : c.values.front();
  if (c.op == "contains") return !v.empty() && v.find(x) != std::string::npos;
  if (v.empty()) return c.op == "!=";
  const auto a = parse_number(v), b = parse_number(x);
  if (a && b) {
    if (c.op == "==") return *a == *b;
    if (c.op == "!=") return *a != *b;
    if (c.op == "<") return *a < *b;
    if (c.op == "<=") return *a <= *b;
    if (c.op == ">") return *a > *b;
    if (c.op == ">=") return *a >= *b;
  }
  if (c.op == "==") return v == x;
  if (c.op == "!=") return v != x;
  if (c.op == "<") return v < x;
  if (c.op == "<=") return v <= x;
  if (c.op == ">") return v > x;
  if (c.op == ">=") return v >= x;
  return false;
}

bool matches(const std::vector<Condition>& when, const Row& row) {
  for (const auto& c : when)
    if (!matches(c, row)) return false;
  return true;
}

std::vector<RowClass> classify(const DataSet& ds) {
  std::vector<RowClass> out(ds.rows.size());
  for (std::size_t r = 0; r < ds.rows.size(); ++r) {
    RowClass& rc = out[r];
    for (std::size_t s = 0; s < ds.series.size(); ++s)
      if (matches(ds.series[s].when, ds.rows[r])) rc.series.push_back(static_cast<int>(s));
    for (std::size_t e = 0; e < ds.exclude.size() && rc.rule < 0; ++e)
      if (matches(ds.exclude[e].when, ds.rows[r])) {
        rc.status = RowStatus::excluded;
        rc.rule = static_cast<int>(e);
      }
    if (rc.status == RowStatus::excluded) continue;  // exclude takes precedence
    for (std::size_t e = 0; e < ds.report_separately.size() && rc.rule < 0; ++e)
      if (matches(ds.report_separately[e].when, ds.rows[r])) {
        rc.status = RowStatus::separate;
        rc.rule = static_cast<int>(e);
      }
  }
  return out;
}

std::string describe(const std::vector<Condition>& when) {
  std::string out;
  for (const auto& c : when) {
    if (!out.empty()) out += " AND ";
    out += c.column + " " + c.op;
    if (c.values.size() == 1) out += " " + c.values.front();
    if (c.values.size() > 1) {
      out += " [";
      for (std::size_t i = 0; i < c.values.size(); ++i) out += (i ? ", " : "") + c.values[i];
      out += "]";
    }
  }
  return out;
}

DataSet load_dataset(const std::filesystem::path& file) {
  const std::string where = file.string();
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw DataSetError(where + ": " + std::string(e.description()));
  }
  if (root["schema_version"].value<int64_t>().value_or(0) != 1)
    throw DataSetError(where + ": schema_version must be 1");
  const auto* d = root.get_as<toml::table>("dataset");
  if (!d) throw DataSetError(where + ": missing [dataset]");
  DataSet ds;
  ds.dir = file.parent_path();
  ds.id = str(*d, "id", true, where);
  ds.title = str(*d, "title", true, where);
  ds.kind = str(*d, "kind", true, where);
  ds.source = str(*d, "source", true, where);
  ds.secondary_source = str(*d, "secondary_source", false, where);
  ds.data_file = str(*d, "data_file", true, where);
  ds.format = str(*d, "format", true, where);
  ds.layout = str(*d, "layout", true, where);
  ds.quantity_column = str(*d, "quantity_column", false, where);
  ds.value_column = str(*d, "value_column", false, where);
  ds.table_key = str(*d, "table_key", false, where);
  ds.trust = str(*d, "trust", false, where);
  ds.trust_reason = str(*d, "trust_reason", false, where);
  const std::string prefix = str(*d, "comment_prefix", true, where);
  if (ds.id != ds.dir.filename().string())
    throw DataSetError(where + ": dataset.id '" + ds.id + "' differs from the folder name");
  for (const char* k : {"geometry", "conditions", "uncertainty"})
    if (!root.get_as<toml::table>(k)) throw DataSetError(where + ": missing [" + std::string(k) + "]");
  flatten(*root.get_as<toml::table>("geometry"), "", ds.geometry);
  flatten(*root.get_as<toml::table>("conditions"), "", ds.conditions);
  for (const auto& [k, v] : *root.get_as<toml::table>("uncertainty")) {
    const std::string key(k.str());
    if (key == "reason") ds.uncertainty_reason = node_text(v);
    else if (key == "source") ds.uncertainty_source = node_text(v);
    else if (auto x = v.value<double>(); x && (v.is_floating_point() || v.is_integer())) ds.uncertainty[key] = *x;
  }
  if (const auto* dev = root.get_as<toml::table>("development")) {
    ds.development_status = str(*dev, "status", true, where + " [development]");
    if (ds.development_status != "used" && ds.development_status != "held_out")
      throw DataSetError(where + ": [development] status = " + ds.development_status +
                         ": must be \"used\" or \"held_out\"");
    if (const auto* inf = dev->get_as<toml::array>("informed"))
      for (const auto& v : *inf) ds.development_informed.push_back(node_text(v));
    ds.development_source = str(*dev, "source", false, where + " [development]");
    if (ds.development_status == "used" && ds.development_informed.empty())
      throw DataSetError(where + ": [development] status = \"used\" needs informed = [\"the choice it informed\", ...]");
  }
  if (const auto* cols = root.get_as<toml::table>("columns"))
    for (const auto& [k, v] : *cols)
      if (const auto* t = v.as_table()) flatten(*t, "", ds.column_meta[std::string(k.str())]);
  ds.series = read_rules(root, "series", where);
  ds.exclude = read_rules(root, "exclude", where);
  ds.report_separately = read_rules(root, "report_separately", where);

  const auto data_path = ds.dir / ds.data_file;
  if (ds.format == "csv") {
    std::ifstream in(data_path);
    if (!in) throw DataSetError(where + ": cannot read data file " + data_path.string());
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty() || line.rfind(prefix, 0) == 0) continue;
      auto f = split_csv(line);
      if (ds.columns.empty()) {
        ds.columns = f;
        continue;
      }
      if (f.size() != ds.columns.size())
        throw DataSetError(data_path.string() + ": row with " + std::to_string(f.size()) +
                           " fields, header has " + std::to_string(ds.columns.size()));
      Row r;
      for (std::size_t i = 0; i < f.size(); ++i) r[ds.columns[i]] = f[i];
      ds.rows.push_back(std::move(r));
    }
  } else if (ds.format == "toml") {
    toml::table data;
    try {
      data = toml::parse_file(data_path.string());
    } catch (const toml::parse_error& e) {
      throw DataSetError(data_path.string() + ": " + std::string(e.description()));
    }
    const auto* recs = data.get_as<toml::array>(ds.table_key);
    if (!recs) throw DataSetError(data_path.string() + ": no array of tables '" + ds.table_key + "'");
    for (const auto& e : *recs) {
      const auto* t = e.as_table();
      if (!t) continue;
      Row r;
      for (const auto& [k, v] : *t) {
        const std::string key(k.str());
        if (std::find(ds.columns.begin(), ds.columns.end(), key) == ds.columns.end())
          ds.columns.push_back(key);
        r[key] = node_text(v);
      }
      ds.rows.push_back(std::move(r));
    }
  } else {
    throw DataSetError(where + ": unknown format '" + ds.format + "'");
  }
  return ds;
}

std::vector<DataSet> discover_datasets(const std::filesystem::path& validation_dir) {
  std::vector<DataSet> out;
  if (!std::filesystem::is_directory(validation_dir))
    throw DataSetError(validation_dir.string() + ": not a directory");
  for (const auto& e : std::filesystem::directory_iterator(validation_dir)) {
    if (!e.is_directory()) continue;
    const auto f = e.path() / "dataset.toml";
    if (std::filesystem::exists(f)) out.push_back(load_dataset(f));
  }
  std::sort(out.begin(), out.end(), [](const DataSet& a, const DataSet& b) { return a.id < b.id; });
  return out;
}

}  // namespace vlmfig::report
