// vlmfig flapping CASE.toml [--format json|csv|table] [-o FILE] [--svg FILE] [--quiet]: quasi-steady flapping study
// (flapping.hpp; docs/lifting-line.md).
#include <cstdio>
#include <iostream>
#include <memory>

#include "case_command.hpp"
#include "commands.hpp"
#include "output.hpp"
#include "vlmfig/case.hpp"
#include "vlmfig/flapping.hpp"
#include "vlmfig/io/files.hpp"
#include "vlmfig/plot/svg.hpp"

namespace vlmfig::cli {
namespace {

struct FlappingCliOptions {
  std::string case_file, svg;
  CommonOptions common;
};

// --format csv: one row per time step; table: the cycle's summary, then the
// same columns aligned (the JSON has every field, twist distributions too).
std::string flapping_rows(const vlmfig::FlappingResult& r, bool csv) {
  std::string out;
  char b[256];
  const char* head[] = {"t_over_tau", "CL", "CDi", "CPf", "alpha_root_deg", "flapping_rate", "washout_deg"};
  for (std::size_t k = 0; k < 7; ++k) {
    if (csv) out += std::string(k ? "," : "") + head[k];
    else {
      std::snprintf(b, sizeof b, "%16s", head[k]);
      out += b;
    }
  }
  out += "\n";
  constexpr double deg = 180.0 / 3.14159265358979323846;
  for (std::size_t i = 0; i < r.time.size(); ++i) {
    const double v[] = {r.time[i], r.CL[i], r.CDi[i], r.CPf[i], r.alpha[i] * deg, r.flapping_rate[i], r.washout[i] * deg};
    for (std::size_t k = 0; k < 7; ++k) {
      std::snprintf(b, sizeof b, csv ? "%s%.17g" : "%s%16.6g", csv && k ? "," : "", v[k]);
      out += b;
    }
    out += "\n";
  }
  return out;
}

std::string flapping_table(const vlmfig::FlappingOptions& o, const vlmfig::FlappingResult& r) {
  char b[400];
  std::snprintf(b, sizeof b,
                "vlmfig flapping: A = %g, %zu time steps\nideal propulsive efficiency %.4f %%, mean CPf %.6f, "
                "rms flapping rate %.5f, mean CL %.5f, mean CDi %.6f\n",
                o.aspect_ratio, r.time.size(), 100.0 * r.ideal_propulsive_efficiency, r.mean_power_coefficient,
                r.rms_flapping_rate, r.mean_CL, r.mean_CDi);
  return b + flapping_rows(r, false);
}

// CL, CDi and CPf over one cycle (the seed's figures), three panels; for the
// twisting cycles a fourth: the twist against z/b at four instants (the
// seed's Figs. 7 and 12).
std::string cycle_svg(const vlmfig::FlappingResult& r, const std::string& title) {
  vlmfig::plot::Figure f;
  f.title = title;
  f.columns = 3;
  auto panel = [&](const char* id, const char* name, const std::vector<double>& y) {
    vlmfig::plot::Panel p;
    p.id = id;
    p.title = name;
    p.x_label = "t / tau";
    p.y_label = name;
    vlmfig::plot::Series s;
    s.id = id;
    s.label = name;
    s.x = r.time;
    s.y = y;
    s.style = vlmfig::plot::Style::line;
    p.series.push_back(s);
    f.panels.push_back(p);
  };
  panel("CL", "CL", r.CL);
  panel("CDi", "CDi", r.CDi);
  panel("CPf", "CPf", r.CPf);
  bool twisted = false;
  for (const auto& tw : r.twist)
    for (double v : tw) twisted = twisted || v != 0.0;
  if (twisted) {
    vlmfig::plot::Panel p;
    p.id = "twist";
    p.title = "twist (washout positive)";
    p.x_label = "z / b";
    p.y_label = "twist, deg";
    const std::size_t n = r.time.size();
    for (std::size_t q = 0; q < 4; ++q) {
      const std::size_t s = q * n / 4;
      vlmfig::plot::Series ser;
      char label[40];
      std::snprintf(label, sizeof label, "t/tau = %.2f", r.time[s]);
      ser.id = "t" + std::to_string(q);
      ser.label = label;
      ser.x = r.twist_z_over_b;
      for (double v : r.twist[s]) ser.y.push_back(v * 180.0 / 3.14159265358979323846);
      ser.style = vlmfig::plot::Style::line;
      p.series.push_back(ser);
    }
    f.panels.push_back(p);
    f.columns = 2;
  }
  char note[200];
  std::snprintf(note, sizeof note, "ideal propulsive efficiency %.2f %%, mean CPf %.5f, p_rms %.4f",
                100.0 * r.ideal_propulsive_efficiency, r.mean_power_coefficient, r.rms_flapping_rate);
  f.notes.push_back(note);
  return vlmfig::plot::render_svg(f);
}

std::pair<CLI::App*, Runner> add_flapping(CLI::App& app, const Context&) {
  auto o = std::make_shared<FlappingCliOptions>();
  CLI::App* cmd = app.add_subcommand("flapping", "quasi-steady flapping-wing propulsive efficiency ([flapping] case)");
  cmd->add_option("case", o->case_file, "flapping case file (TOML, a [flapping] table)")->required();
  add_common_options(cmd, o->common, {"json", "csv", "table"}, false);
  cmd->add_option("--svg", o->svg, "also write CL, CDi and CPf over the cycle as an SVG figure");
  return {cmd, [o] {
            try {
              const vlmfig::FlappingOptions opt = vlmfig::read_flapping_file(o->case_file);
              const vlmfig::FlappingResult r = vlmfig::solve_flapping(opt);
              Output out(o->common.output);
              out.refuse_input(o->case_file);
              if (!o->svg.empty()) {
                try {
                  vlmfig::io::write_file_atomic(o->svg, cycle_svg(r, "flapping cycle, A = " +
                                                                         vlmfig::format_number(opt.aspect_ratio)));
                } catch (const std::runtime_error& e) {
                  std::cerr << "vlmfig: --svg: " << e.what() << "\n";
                  return 2;
                }
              }
              out.commit(o->common.format == "json"  ? vlmfig::flapping_json(opt, r)
                         : o->common.format == "csv" ? flapping_rows(r, true)
                                                     : flapping_table(opt, r));
              return 0;
            } catch (const std::invalid_argument& e) {
              std::cerr << "vlmfig: " << o->case_file << ": " << e.what() << "\n";
              return 2;
            } catch (const OutputError& e) {
              std::cerr << "vlmfig: " << e.what() << "\n";
              return 2;
            } catch (const std::exception& e) {
              std::cerr << "vlmfig: " << e.what() << "\n";
              return 1;
            }
          }};
}
VLMFIG_REGISTER_COMMAND(45, add_flapping);

}  // namespace
}  // namespace vlmfig::cli
