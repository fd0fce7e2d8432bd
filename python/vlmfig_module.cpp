// vlmfig_module.cpp - Python bindings of the vlmfig library (docs/python.md).
//
// A case is a dict with the structure of the TOML file (docs/case-format.md)
// or the path of a TOML file. A dict is written out as TOML text here and
// read by vlmfig::io::parse_case, so a dict is validated exactly as a file
// is: the same checks, the same messages naming the dotted key.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "vlmfig/analysis.hpp"
#include "vlmfig/case.hpp"
#include "vlmfig/lifting_line.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/io/writers.hpp"
#include "vlmfig/model.hpp"

#ifndef VLMFIG_VERSION
#define VLMFIG_VERSION "unknown"
#endif

namespace py = pybind11;

namespace {

// ---------------------------------------------------------------- dict -> TOML

// Raised for a dict value that has no TOML form; becomes vlmfig.CaseError.
[[noreturn]] void bad_value(const std::string& key, const std::string& msg) { throw vlmfig::io::CaseError(key, msg); }

std::string join_key(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"') out += "\\\"";
    else if (c == '\\') out += "\\\\";
    else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04X", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += ch;  // non-ASCII bytes pass through: the reader rejects them with its own message
    }
  }
  return out + "\"";
}

std::string toml_key(const std::string& k) {
  bool bare = !k.empty();
  for (const char c : k)
    if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-'))
      bare = false;
  return bare ? k : toml_string(k);
}

// Shortest text that reads back as the same double (tried from 15 digits up
// to 17), always with a '.' or an exponent so that TOML reads a float.
std::string toml_float(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[40];
  for (int prec = 15; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

bool is_table(const py::handle& h) { return py::isinstance<py::dict>(h); }

// NumPy scalars and arrays as plain Python values (item(), tolist()).
py::object plain(const py::handle& h) {
  const py::module_ np = py::module_::import("numpy");
  if (py::isinstance(h, np.attr("ndarray"))) return h.attr("tolist")();
  if (py::isinstance(h, np.attr("generic"))) return h.attr("item")();
  return py::reinterpret_borrow<py::object>(h);
}

bool is_sequence(const py::handle& h) { return py::isinstance<py::list>(h) || py::isinstance<py::tuple>(h); }

bool is_table_array(const py::handle& h) {
  if (!is_sequence(h)) return false;
  const py::sequence s = py::reinterpret_borrow<py::sequence>(h);
  if (s.size() == 0) return false;
  for (const py::handle e : s)
    if (!is_table(e)) return false;
  return true;
}

std::string inline_value(const py::handle& raw, const std::string& key);

// A case nests a few levels (a table, an array of tables, a hinge's
// points); a dict or list that contains itself, or one nested thousands
// deep, would recurse until the C stack overflows. Refused past this depth.
constexpr int kMaxNesting = 32;
thread_local int g_nesting = 0;
struct NestingGuard {
  explicit NestingGuard(const std::string& key) {
    if (++g_nesting > kMaxNesting) {
      --g_nesting;
      bad_value(key, "nested more than " + std::to_string(kMaxNesting) +
                         " levels deep (a list or dict that contains itself?)");
    }
  }
  ~NestingGuard() { --g_nesting; }
  NestingGuard(const NestingGuard&) = delete;
  NestingGuard& operator=(const NestingGuard&) = delete;
};

std::string inline_table(const py::dict& d, const std::string& key) {
  std::string out = "{";
  bool first = true;
  for (const auto& [k, v] : d) {
    if (!py::isinstance<py::str>(k)) bad_value(key, "table keys must be strings");
    const std::string ks = k.cast<std::string>();
    out += (first ? " " : ", ") + toml_key(ks) + " = " + inline_value(v, join_key(key, ks));
    first = false;
  }
  return out + (first ? "}" : " }");
}

std::string inline_value(const py::handle& raw, const std::string& key) {
  const NestingGuard guard(key);
  const py::object v = plain(raw);
  if (v.is_none()) bad_value(key, "None is not a value (omit the key to take its default)");
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) {
    // Python ints are unbounded; TOML integers are 64-bit.
    const py::int_ lo(-(1LL << 62)), hi(1LL << 62);
    if (v < lo || v > hi) bad_value(key, "integer out of range");
    return std::to_string(v.cast<long long>());
  }
  if (py::isinstance<py::float_>(v)) return toml_float(v.cast<double>());
  if (py::isinstance<py::str>(v)) return toml_string(v.cast<std::string>());
  if (is_table(v)) return inline_table(py::reinterpret_borrow<py::dict>(v), key);
  if (is_sequence(v)) {
    std::string out = "[";
    std::size_t i = 0;
    for (const py::handle e : py::reinterpret_borrow<py::sequence>(v)) {
      out += (i ? ", " : "") + inline_value(e, key + "[" + std::to_string(i) + "]");
      ++i;
    }
    return out + "]";
  }
  bad_value(key, "a value of Python type '" + py::str(v.get_type().attr("__name__")).cast<std::string>() +
                     "' has no TOML form (use a number, bool, str, list or dict)");
}

// One table: its plain keys, then its sub-tables, then its arrays of tables.
void write_table(const py::dict& d, const std::string& path, const std::string& key_prefix, std::string& out) {
  const NestingGuard guard(key_prefix);
  std::vector<std::pair<std::string, py::handle>> tables, table_arrays;
  for (const auto& [k, v] : d) {
    if (!py::isinstance<py::str>(k)) bad_value(key_prefix, "table keys must be strings");
    const std::string ks = k.cast<std::string>();
    if (is_table(v)) tables.emplace_back(ks, v);
    else if (is_table_array(v)) table_arrays.emplace_back(ks, v);
    else out += toml_key(ks) + " = " + inline_value(v, join_key(key_prefix, ks)) + "\n";
  }
  for (const auto& [ks, v] : tables) {
    const std::string p = join_key(path, toml_key(ks));
    out += "\n[" + p + "]\n";
    write_table(py::reinterpret_borrow<py::dict>(v), p, join_key(key_prefix, ks), out);
  }
  for (const auto& [ks, v] : table_arrays) {
    const std::string p = join_key(path, toml_key(ks));
    std::size_t i = 0;
    for (const py::handle e : py::reinterpret_borrow<py::sequence>(v)) {
      out += "\n[[" + p + "]]\n";
      write_table(py::reinterpret_borrow<py::dict>(e), p, join_key(key_prefix, ks) + "[" + std::to_string(i) + "]",
                  out);
      ++i;
    }
  }
}

std::string dict_to_toml(const py::dict& d) {
  std::string out;
  write_table(d, "", "", out);
  return out;
}

// --------------------------------------------------------------- case input

vlmfig::Case load_case(const py::handle& obj, const std::optional<std::string>& variant) {
  // As the CLI's --variant: the preset first, then the case's own [model]
  // switches (io::parse_case).
  std::optional<vlmfig::Variant> preset;
  if (variant) {
    if (*variant == "legacy") preset = vlmfig::Variant::legacy;
    else if (*variant == "reference") preset = vlmfig::Variant::reference;
    else throw vlmfig::io::CaseError("variant", "must be \"legacy\" or \"reference\", got \"" + *variant + "\"");
  }
  if (is_table(obj)) {
    const std::string text = dict_to_toml(py::reinterpret_borrow<py::dict>(obj));
    return vlmfig::io::parse_case(text, "<dict>", preset);
  }
  const py::object os = py::module_::import("os");
  if (!py::isinstance<py::str>(obj) && !py::hasattr(obj, "__fspath__"))
    throw py::type_error("case must be a dict (the TOML structure) or the path of a TOML file (str or "
                         "os.PathLike)");
  const py::object p = os.attr("fspath")(obj);
  if (!py::isinstance<py::str>(p)) throw py::type_error("case path must be a str path");
  return vlmfig::io::read_case_file(p.cast<std::string>(), nullptr, preset);
}

// ------------------------------------------------------------ result output

py::object from_json(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<long long>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<unsigned long long>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& e : j) l.append(from_json(e));
      return l;
    }
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = from_json(it.value());
      return d;
    }
    default: return py::none();
  }
}

template <class T>
py::array_t<T> vector_array(const std::vector<T>& v) {
  py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
  auto m = a.template mutable_unchecked<1>();
  for (std::size_t i = 0; i < v.size(); ++i) m(static_cast<py::ssize_t>(i)) = v[i];
  return a;
}

py::array_t<double> matrix_array(const std::vector<std::vector<double>>& rows, std::size_t ncols) {
  py::array_t<double> a({static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(ncols)});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t k = 0; k < ncols; ++k)
      m(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(k)) = rows[i][k];
  return a;
}

// Sweep columns, one entry per computed point (Result::points order).
py::dict result_arrays(const vlmfig::Result& r, std::size_t nflaps) {
  const std::size_t n = r.points.size();
  std::vector<long long> index(n), iterations(n);
  std::vector<bool> free_air(n), converged(n);
  std::vector<double> alpha(n), hb(n), clp(n), clv(n), cl(n), cmp(n), cmv(n), cm(n), kp(n), kv(n), resid(n);
  // Drag (suction.hpp): L/D and e are NaN where undefined (CD = 0, CDi_trefftz
  // = 0: alpha 0 of an uncambered wing), where the point list has None.
  std::vector<double> cd(n), cdi(n), cdt(n), lod(n), eff(n), clvs(n), kvse(n), cdp(n);
  std::vector<std::vector<double>> flaps(n);
  bool have_da = n > 0, have_dd = n > 0 && nflaps > 0, have_dq = n > 0;
  std::vector<double> dcla(n), dcma(n), dclq(n), dcmq(n);
  std::vector<std::vector<double>> dcld(n), dcmd(n);
  for (std::size_t i = 0; i < n; ++i) {
    const vlmfig::PointResult& p = r.points[i];
    index[i] = static_cast<long long>(p.index);
    alpha[i] = p.point.alpha_deg;
    free_air[i] = !p.point.height_over_span.has_value();
    // Free air is the limit h/b -> infinity (the images vanish); the mask
    // `free_air` says which entries these are.
    hb[i] = p.point.height_over_span ? *p.point.height_over_span : INFINITY;
    flaps[i] = p.point.flap_deflections_deg;
    flaps[i].resize(nflaps, 0.0);
    clp[i] = p.loads.CL_potential;
    clv[i] = p.loads.CL_vortex;
    cl[i] = p.loads.CL;
    cmp[i] = p.loads.CM_potential;
    cmv[i] = p.loads.CM_vortex;
    cm[i] = p.loads.CM;
    kp[i] = p.loads.Kp;
    kv[i] = p.loads.Kv;
    cd[i] = p.loads.CD;
    cdi[i] = p.loads.CDi;
    cdt[i] = p.loads.CDi_trefftz;
    if (p.lifting_line) {  // the lifting line's drag is in its record (as in the JSON point)
      cdi[i] = p.lifting_line->CDi;
      cdt[i] = p.lifting_line->CDi_trefftz;
      cdp[i] = p.lifting_line->CD_profile;
    }
    lod[i] = p.loads.L_over_D.value_or(NAN);
    eff[i] = p.loads.e.value_or(NAN);
    clvs[i] = p.loads.CL_vortex_side;
    kvse[i] = p.loads.Kv_se;
    iterations[i] = p.wake.iterations;
    converged[i] = p.wake.converged;
    resid[i] = p.wake.residual_deg;
    const auto& d = p.derivatives;
    if (d && d->dCL_dalpha_per_deg && d->dCM_dalpha_per_deg) {
      dcla[i] = *d->dCL_dalpha_per_deg;
      dcma[i] = *d->dCM_dalpha_per_deg;
    } else {
      have_da = false;
    }
    if (d && d->dCL_ddelta_per_deg.size() == nflaps && d->dCM_ddelta_per_deg.size() == nflaps) {
      dcld[i] = d->dCL_ddelta_per_deg;
      dcmd[i] = d->dCM_ddelta_per_deg;
    } else {
      have_dd = false;
    }
    if (d && d->dCL_dqhat && d->dCM_dqhat) {  // [derivatives] pitch_rate
      dclq[i] = *d->dCL_dqhat;
      dcmq[i] = *d->dCM_dqhat;
    } else {
      have_dq = false;
    }
  }
  auto bool_array = [](const std::vector<bool>& v) {
    py::array_t<bool> a(static_cast<py::ssize_t>(v.size()));
    auto m = a.mutable_unchecked<1>();
    for (std::size_t i = 0; i < v.size(); ++i) m(static_cast<py::ssize_t>(i)) = v[i];
    return a;
  };
  py::dict a;
  a["index"] = vector_array(index);
  a["alpha_deg"] = vector_array(alpha);
  a["height_over_span"] = vector_array(hb);
  a["free_air"] = bool_array(free_air);
  a["flap_deflections_deg"] = matrix_array(flaps, nflaps);
  a["CL_potential"] = vector_array(clp);
  a["CL_vortex"] = vector_array(clv);
  a["CL"] = vector_array(cl);
  a["CM_potential"] = vector_array(cmp);
  a["CM_vortex"] = vector_array(cmv);
  a["CM"] = vector_array(cm);
  a["Kp"] = vector_array(kp);
  a["Kv"] = vector_array(kv);
  if (r.method != vlmfig::Method::lifting_line) {
    a["CD"] = vector_array(cd);
    a["CDi"] = vector_array(cdi);
    a["CDi_trefftz"] = vector_array(cdt);
    a["L_over_D"] = vector_array(lod);
    a["e"] = vector_array(eff);
    a["CL_vortex_side"] = vector_array(clvs);
    a["Kv_se"] = vector_array(kvse);
  } else {
    a["CDi"] = vector_array(cdi);
    a["CDi_trefftz"] = vector_array(cdt);
    a["CD_profile"] = vector_array(cdp);
  }
  a["wake_iterations"] = vector_array(iterations);
  a["wake_converged"] = bool_array(converged);
  a["wake_residual_deg"] = vector_array(resid);
  if (have_da) {
    a["dCL_dalpha_per_deg"] = vector_array(dcla);
    a["dCM_dalpha_per_deg"] = vector_array(dcma);
  }
  if (have_dd) {
    a["dCL_ddelta_per_deg"] = matrix_array(dcld, nflaps);
    a["dCM_ddelta_per_deg"] = matrix_array(dcmd, nflaps);
  }
  if (have_dq) {
    a["dCL_dqhat"] = vector_array(dclq);
    a["dCM_dqhat"] = vector_array(dcmq);
  }
  return a;
}

py::dict run(const py::object& case_obj, const std::optional<std::string>& variant) {
  const vlmfig::Case c = load_case(case_obj, variant);
  vlmfig::Result r;
  {
    py::gil_scoped_release nogil;
    // Ctrl-C (and any other Python signal handler) is honoured between
    // points and wake passes, not only after the sweep: the hooks take the
    // GIL and raise the pending exception (KeyboardInterrupt) through it.
    vlmfig::AnalysisHooks hooks;
    const auto check_signals = [] {
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    };
    hooks.select = [check_signals](std::size_t) {
      check_signals();
      return true;
    };
    hooks.on_wake_pass = [check_signals](std::size_t, int, double, bool) { check_signals(); };
    r = vlmfig::analyze_case(c, hooks);  // [model] method: lattice or lifting line
  }
  // write_json refuses a non-finite number anywhere (names the field): the
  // same rule as the CLI's output.
  (void)vlmfig::io::write_json(r);
  vlmfig::io::ResultMeta meta;
  meta.title = c.title;  // as the CLI's JSON (the fingerprint is run provenance, left out)
  meta.model = vlmfig::io::model_json(c.model);  // every [model] switch it ran with, as the CLI records
  py::dict out = from_json(vlmfig::io::to_json(r, meta));
  out["arrays"] = result_arrays(r, c.flaps.size());
  return out;
}

// --------------------------------------------------------------- one point

py::array_t<double> points_array(const std::vector<vlmfig::Vec3>& pts) {
  py::array_t<double> a({static_cast<py::ssize_t>(pts.size()), py::ssize_t{3}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto r = static_cast<py::ssize_t>(i);
    m(r, 0) = pts[i].x;
    m(r, 1) = pts[i].y;
    m(r, 2) = pts[i].z;
  }
  return a;
}

py::dict solve_one(const py::object& case_obj, const std::optional<double>& alpha_deg,
                   const std::optional<double>& height_over_span, const std::optional<std::vector<double>>& flaps,
                   bool free_air, const std::optional<std::string>& variant) {
  vlmfig::Case c = load_case(case_obj, variant);
  // The point's values replace the case's sweeps and are validated by the
  // same rules (messages name flight.alpha_deg, flaps[i].deflection_deg...).
  if (alpha_deg) c.flight.alpha_deg = {*alpha_deg};
  if (free_air && height_over_span)
    throw vlmfig::io::CaseError("height_over_span", "given together with free_air=True");
  if (free_air) c.flight.height_over_span.clear();
  if (height_over_span) c.flight.height_over_span = {*height_over_span};
  if (flaps) {
    if (flaps->size() != c.flaps.size())
      throw vlmfig::io::CaseError("flap_deflections_deg", "has " + std::to_string(flaps->size()) +
                                                              " values; the case has " +
                                                              std::to_string(c.flaps.size()) + " flaps");
    for (std::size_t i = 0; i < flaps->size(); ++i) c.flaps[i].deflection_deg = {(*flaps)[i]};
  }
  const auto issues = vlmfig::validate(c);
  if (!issues.empty()) throw vlmfig::io::CaseError(issues.front().key, issues.front().message);
  if (c.method == vlmfig::Method::lifting_line)
    throw vlmfig::io::CaseError("model.method", "solve_point returns the lattice's geometry and wake: for "
                                                "method = \"lifting_line\" use run()");
  const auto ops = vlmfig::operating_points(c);
  if (ops.size() != 1) {
    // Name what is still swept: only those arguments are missing.
    std::vector<std::string> missing;
    if (c.flight.alpha_deg.size() > 1)
      missing.push_back("alpha_deg (the case sweeps " + std::to_string(c.flight.alpha_deg.size()) + " values)");
    if (c.flight.height_over_span.size() > 1)
      missing.push_back("height_over_span or free_air=True (the case sweeps " +
                        std::to_string(c.flight.height_over_span.size()) + " heights)");
    std::vector<std::string> swept_flaps;
    for (std::size_t i = 0; i < c.flaps.size(); ++i)
      if (c.flaps[i].deflection_deg.size() > 1) swept_flaps.push_back("flaps[" + std::to_string(i) + "]");
    if (!swept_flaps.empty()) {
      std::string f;
      for (const auto& n : swept_flaps) f += (f.empty() ? "" : ", ") + n;
      missing.push_back("flap_deflections_deg (the case sweeps the deflection of " + f + ")");
    }
    std::string list;
    for (std::size_t i = 0; i < missing.size(); ++i)
      list += (i == 0 ? "" : i + 1 == missing.size() ? " and " : ", ") + missing[i];
    throw vlmfig::io::CaseError("", "solve_point needs one operating point; the case gives " +
                                        std::to_string(ops.size()) + ": give " + list);
  }
  vlmfig::PointSolution s;
  // The wake the returned circulation was solved with (the last solve);
  // PointSolution::wake is the geometry after the last relaxation pass.
  vlmfig::Wake solved_wake;
  {
    py::gil_scoped_release nogil;
    const vlmfig::SolveObserver keep_wake = [&solved_wake](int, const vlmfig::Lattice&, const vlmfig::Wake& w,
                                                           const Eigen::VectorXd&) { solved_wake = w; };
    s = vlmfig::solve_point(c, ops.front(), nullptr, &keep_wake);
  }
  const vlmfig::Loads& L = s.loads;
  for (const double v : {L.CL_potential, L.CL_vortex, L.CL, L.CM_potential, L.CM_vortex, L.CM, L.Kp, L.Kv})
    if (!std::isfinite(v)) throw vlmfig::AnalysisError("non-finite load coefficient at this point");

  py::dict loads;
  loads["CL_potential"] = L.CL_potential;
  loads["CL_vortex"] = L.CL_vortex;
  loads["CL"] = L.CL;
  loads["CM_potential"] = L.CM_potential;
  loads["CM_vortex"] = L.CM_vortex;
  loads["CM"] = L.CM;
  loads["Kp"] = L.Kp;
  loads["Kv"] = L.Kv;
  loads["CD"] = L.CD;
  loads["CDi"] = L.CDi;
  loads["CDi_trefftz"] = L.CDi_trefftz;
  loads["L_over_D"] = L.L_over_D ? py::object(py::float_(*L.L_over_D)) : py::object(py::none());
  loads["e"] = L.e ? py::object(py::float_(*L.e)) : py::object(py::none());
  loads["CL_vortex_side"] = L.CL_vortex_side;
  loads["Kv_se"] = L.Kv_se;
  std::vector<double> y, width, circ, down, kp, clv;
  for (const auto& st : L.strips) {
    y.push_back(st.y);
    width.push_back(st.width);
    circ.push_back(st.circulation);
    down.push_back(st.downwash);
    kp.push_back(st.kp);
    clv.push_back(st.cl_vortex);
  }
  py::dict strips;
  strips["y"] = vector_array(y);
  strips["width"] = vector_array(width);
  strips["circulation"] = vector_array(circ);
  strips["downwash"] = vector_array(down);
  strips["Kp"] = vector_array(kp);
  strips["CL_vortex"] = vector_array(clv);
  loads["strips"] = strips;

  const int nchord = s.lattice.nchord, nspan = s.lattice.nspan;
  py::array_t<double> gamma(static_cast<py::ssize_t>(s.gamma.size()));
  {
    auto m = gamma.mutable_unchecked<1>();
    for (Eigen::Index i = 0; i < s.gamma.size(); ++i) m(i) = s.gamma(i);
  }
  // Wake nodes: the left lines of strips 0..nspan-1, then the right lines;
  // each line its nodes 1..NWAKE+1 in downstream order.
  auto wake_nodes = [](const vlmfig::Wake& w) {
    std::vector<vlmfig::Vec3> nodes;
    for (const auto* side : {&w.left, &w.right})
      for (const vlmfig::WakeLine& line : *side) nodes.insert(nodes.end(), line.nodes.begin(), line.nodes.end());
    return nodes;
  };
  std::vector<vlmfig::Vec3> te;
  for (const auto* side : {&s.wake.left, &s.wake.right})
    for (const vlmfig::WakeLine& line : *side) te.push_back(line.te);
  const std::vector<vlmfig::Vec3> nodes = wake_nodes(solved_wake), final_nodes = wake_nodes(s.wake);
  const std::size_t lines = te.size();
  const std::size_t per_line = lines ? final_nodes.size() / lines : 0;
  if (nodes.size() != final_nodes.size()) throw vlmfig::AnalysisError("no solve recorded for this point");

  py::dict out;
  out["alpha_deg"] = ops.front().alpha_deg;
  out["height_over_span"] =
      ops.front().height_over_span ? py::object(py::float_(*ops.front().height_over_span)) : py::object(py::none());
  py::list fl;
  for (const double d : ops.front().flap_deflections_deg) fl.append(d);
  out["flap_deflections_deg"] = fl;
  out["loads"] = loads;
  out["nchord"] = nchord;
  out["nspan"] = nspan;
  out["circulation"] = gamma;
  out["circulation_grid"] = gamma.attr("reshape")(py::make_tuple(nspan, nchord));
  out["control_points"] = points_array(s.lattice.control);
  out["wake_te"] = points_array(te);
  out["wake_nodes"] = points_array(nodes);
  out["wake_nodes_final"] = points_array(final_nodes);
  out["wake_nodes_per_line"] = per_line;
  py::dict wake;
  wake["model"] = std::string(vlmfig::to_string(s.wake_record.model));
  wake["iterations"] = s.wake_record.iterations;
  wake["converged"] = s.wake_record.converged;
  wake["residual_deg"] = s.wake_record.residual_deg;
  out["wake"] = wake;
  out["rcond"] = s.rcond;
  out["length_unit"] = "root chord";
  return out;
}

}  // namespace

PYBIND11_MODULE(vlmfig, m) {
  m.doc() = "VLM-FIG vortex-lattice method for slender delta wings with flaps in ground effect (docs/python.md)";
  m.attr("__version__") = VLMFIG_VERSION;
  // Results are NumPy arrays: an interpreter without NumPy (a pyenv or venv
  // python first on PATH) fails here, at import, naming the interpreter the
  // module was built for, not at the first vlmfig.run.
  try {
    py::module_::import("numpy");
  } catch (py::error_already_set& e) {
    const std::string here = py::str(py::module_::import("sys").attr("executable"));
    throw py::import_error(std::string("vlmfig: NumPy cannot be imported by this interpreter, ") + here + " (" +
                           e.what() + "); the module was built for " VLMFIG_PYTHON_EXECUTABLE
                           " (Python " VLMFIG_PYTHON_VERSION ", with NumPy): run it with that interpreter, or "
                           "install numpy for this one");
  }

  // vlmfig.CaseError (a ValueError): a bad case, message "key: rule"; .key
  // holds the dotted key. vlmfig.InputError (a ValueError): a case refused
  // while building the geometry (e.g. wing below the ground).
  // vlmfig.AnalysisError (a RuntimeError): a numerical failure.
  static py::exception<vlmfig::io::CaseError> case_error(m, "CaseError", PyExc_ValueError);
  static py::exception<vlmfig::InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<vlmfig::AnalysisError> analysis_error(m, "AnalysisError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const vlmfig::io::CaseError& e) {
      py::object err = py::handle(case_error.ptr())(e.what());
      err.attr("key") = e.key();
      PyErr_SetObject(case_error.ptr(), err.ptr());
    } catch (const vlmfig::InputError& e) {
      input_error(e.what());
    } catch (const vlmfig::AnalysisError& e) {
      analysis_error(e.what());
    }
  });

  m.def("run", &run, py::arg("case"), py::kw_only(), py::arg("variant") = py::none(),
        R"doc(Analyse a case: every operating point of its sweeps.

case: dict with the TOML structure (docs/case-format.md) or a TOML path.
variant: None, "legacy" or "reference" (overrides [model] variant, as the
CLI's --variant).

Returns the JSON result of `vlmfig run --format json` as a dict, plus
result["arrays"]: NumPy columns over the points (alpha_deg, CL, ...;
height_over_span is +inf where free_air is True).)doc");
  m.def("solve_point", &solve_one, py::arg("case"), py::kw_only(), py::arg("alpha_deg") = py::none(),
        py::arg("height_over_span") = py::none(), py::arg("flap_deflections_deg") = py::none(),
        py::arg("free_air") = false, py::arg("variant") = py::none(),
        R"doc(Solve one operating point and return its loads, circulation and wake.

Values not given are taken from the case, which must then have a single
value for them. Lengths are in root chords.)doc");
  m.def("case_to_toml", [](const py::dict& d) { return dict_to_toml(d); }, py::arg("case"),
        "The TOML text a case dict is read as.");
}
