// io/fortran_runner.cpp - `--solver fortran` plumbing.
#include "vlmfig/io/fortran_runner.hpp"

#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include "vlmfig/io/namelist.hpp"
#include "vlmfig/io/toml_reader.hpp"

namespace vlmfig::io {

std::map<std::string, std::string> parse_legacy_result(const std::string& text) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    auto trim = [](std::string s) {
      const auto b = s.find_first_not_of(" \t\r");
      const auto e = s.find_last_not_of(" \t\r");
      return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
    };
    out[trim(line.substr(0, eq))] = trim(line.substr(eq + 1));
  }
  return out;
}

std::filesystem::path locate_legacy_executable(const std::filesystem::path& self) {
  std::error_code ec;
  std::filesystem::path dir = std::filesystem::weakly_canonical(self, ec).parent_path();
  if (ec || dir.empty()) dir = self.parent_path();
  return dir / "vlmfig-legacy";
}

namespace {
double number(const std::map<std::string, std::string>& kv, const std::string& key) {
  const auto it = kv.find(key);
  if (it == kv.end()) throw std::runtime_error("vlmfig-legacy result has no '" + key + "'");
  std::string v = it->second;
  for (char& ch : v)
    if (ch == 'D' || ch == 'd') ch = 'E';
  try {
    return std::stod(v);
  } catch (const std::exception&) {
    throw std::runtime_error("vlmfig-legacy result: '" + key + "' is not a number: " + it->second);
  }
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}
}  // namespace

void check_fortran_case(const Case& c) {
  for (const auto& issues : {validate(c), fortran_port_issues(c)})
    if (!issues.empty()) throw CaseError(issues.front());
  // The ground clearance (every lattice point of the flapped wing above the
  // ground at each alpha) is the modern solver's check: its InputError names
  // the height, the alpha and the minimum h/b. One flat-wake solve per point
  // in ground effect (at most 10 x 9 panels here), discarded.
  Case flat = c;
  flat.wake.model = WakeModel::flat;
  for (const OperatingPoint& op : operating_points(c)) {
    if (!op.height_over_span) continue;
    try {
      (void)solve_point(flat, op);
    } catch (const InputError&) {
      throw;
    } catch (const std::exception&) {
      // Anything else is for the port to meet (and report) itself.
    }
  }
}

Result run_fortran(const Case& c, const std::filesystem::path& exe) {
  check_fortran_case(c);
  if (!std::filesystem::exists(exe))
    throw std::runtime_error("--solver fortran: " + exe.string() +
                             " not found (build the legacy_fortran targets; it must sit next to vlmfig)");
  Result r;
  r.variant = c.model.variant;
  r.solver = "fortran";
  const double cr = c.planform.root_chord;
  r.reference_chord = c.reference.chord.value_or(cr);
  r.moment_x = c.reference.moment_x;
  std::random_device rd;
  const auto tmp = std::filesystem::temp_directory_path() / ("vlmfig-" + std::to_string(rd()) + std::to_string(rd()));
  std::filesystem::create_directories(tmp);
  try {
    for (const OperatingPoint& op : operating_points(c)) {
      const auto nml = tmp / "case.nml";
      const auto res = tmp / "result.txt";
      const auto err = tmp / "stderr.txt";
      std::filesystem::remove(res);
      {
        std::string text;
        try {
          text = write_namelist(c, op);
        } catch (const std::invalid_argument& e) {
          throw CaseError("", e.what());  // a case the 1990 program cannot take: bad input (exit 2)
        }
        std::ofstream out(nml);
        out << text;
      }
      const std::string cmd = "cd " + shell_quote(tmp.string()) + " && " + shell_quote(exe.string()) + " " +
                              shell_quote(nml.string()) + " " + shell_quote(res.string()) + " >/dev/null 2>" +
                              shell_quote(err.string());
      const int rc = std::system(cmd.c_str());
      std::ifstream rin(res);
      if (rc != 0 || !rin) {
        std::ifstream ein(err);
        std::stringstream es;
        es << ein.rdbuf();
        throw std::runtime_error("vlmfig-legacy failed (status " + std::to_string(rc) + "): " + es.str());
      }
      std::stringstream ss;
      ss << rin.rdbuf();
      const auto kv = parse_legacy_result(ss.str());
      if (kv.count("schema") == 0 || kv.at("schema") != "vlmfig-legacy-result/1")
        throw std::runtime_error("vlmfig-legacy result: unknown schema (expected vlmfig-legacy-result/1)");
      PointResult p;
      p.point = op;
      p.loads.CL_potential = number(kv, "CL_potential");
      p.loads.CL_vortex = number(kv, "CL_vortex");
      p.loads.CL = number(kv, "CL");
      p.loads.CM_potential = number(kv, "CM_potential");
      p.loads.CM_vortex = number(kv, "CM_vortex");
      p.loads.CM = number(kv, "CM");
      p.loads.Kp = number(kv, "Kp");
      p.loads.Kv = number(kv, "Kv");
      p.wake.model = c.wake.model;
      p.wake.iterations = static_cast<int>(number(kv, "iterations"));
      p.wake.converged = kv.count("converged") && kv.at("converged") == "yes";
      p.wake.residual_deg = number(kv, "residual_deg");
      r.geometry.span = number(kv, "span") * cr;
      r.geometry.area = number(kv, "area") * cr * cr;
      r.geometry.aspect_ratio = number(kv, "aspect_ratio");
      r.geometry.mean_chord = r.geometry.area / r.geometry.span;
      r.points.push_back(p);
    }
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove_all(tmp, ec);
    throw;
  }
  std::error_code ec;
  std::filesystem::remove_all(tmp, ec);
  r.reference_area = r.geometry.area;
  return r;
}

}  // namespace vlmfig::io
