// io/vtk.cpp - see io/vtk.hpp.
#include "vlmfig/io/vtk.hpp"

#include "vlmfig/pitch_rate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "vlmfig/io/files.hpp"
#include "vlmfig/surface.hpp"

namespace vlmfig::io {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

std::string n17(double v) {  // round-trip exact
  if (!std::isfinite(v)) throw std::runtime_error("VTK output: non-finite value");
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

struct Poly {  // points and cells being assembled
  std::vector<Vec3> points;
  std::vector<std::vector<std::size_t>> cells;
  std::vector<std::pair<std::string, std::vector<double>>> float_cell, float_point;
  std::vector<std::pair<std::string, std::vector<long>>> int_cell, int_point;
};

template <class T>
void append_array(std::ostringstream& s, const std::string& type, const std::string& name, const std::vector<T>& v) {
  s << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" format=\"ascii\">";
  for (std::size_t i = 0; i < v.size(); ++i) {
    if constexpr (std::is_floating_point_v<T>) s << (i ? " " : "") << n17(v[i]);
    else s << (i ? " " : "") << v[i];
  }
  s << "</DataArray>\n";
}

// kind: "Verts", "Lines" or "Polys".
std::string render(const Poly& p, const std::string& kind, double scale, const std::string& comment) {
  std::ostringstream s;
  s << "<?xml version=\"1.0\"?>\n";
  if (!comment.empty()) {  // "--" may not appear inside an XML comment
    std::string text = comment;
    for (std::size_t k; (k = text.find("--")) != std::string::npos;) text.replace(k, 2, "- ");
    s << "<!-- " << text << " -->\n";
  }
  s << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <PolyData>\n";
  s << "    <Piece NumberOfPoints=\"" << p.points.size() << "\" NumberOfVerts=\""
    << (kind == "Verts" ? p.cells.size() : 0) << "\" NumberOfLines=\"" << (kind == "Lines" ? p.cells.size() : 0)
    << "\" NumberOfStrips=\"0\" NumberOfPolys=\"" << (kind == "Polys" ? p.cells.size() : 0) << "\">\n";
  s << "      <Points>\n        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"ascii\">";
  for (std::size_t i = 0; i < p.points.size(); ++i)
    s << (i ? " " : "") << n17(scale * p.points[i].x) << " " << n17(scale * p.points[i].y) << " "
      << n17(scale * p.points[i].z);
  s << "</DataArray>\n      </Points>\n";
  s << "      <" << kind << ">\n";
  std::vector<long> conn, off;
  for (const auto& c : p.cells) {
    for (std::size_t q : c) conn.push_back(static_cast<long>(q));
    off.push_back(static_cast<long>(conn.size()));
  }
  append_array(s, "Int64", "connectivity", conn);
  append_array(s, "Int64", "offsets", off);
  s << "      </" << kind << ">\n";
  auto data = [&](const char* tag, const auto& floats, const auto& ints) {
    if (floats.empty() && ints.empty()) return;
    s << "      <" << tag << ">\n";
    for (const auto& [name, v] : floats) append_array(s, "Float64", name, v);
    for (const auto& [name, v] : ints) append_array(s, "Int32", name, v);
    s << "      </" << tag << ">\n";
  };
  data("PointData", p.float_point, p.int_point);
  data("CellData", p.float_cell, p.int_cell);
  s << "    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return s.str();
}

Vec3 mirror_y(Vec3 p) { return {p.x, -p.y, p.z}; }

void check_sizes(const Lattice& lat, const Eigen::VectorXd& gamma, const std::vector<int>& flap_id) {
  if (static_cast<std::size_t>(gamma.size()) != lat.size())
    throw std::invalid_argument("VTK output: gamma has " + std::to_string(gamma.size()) + " entries for " +
                                std::to_string(lat.size()) + " panels");
  if (!flap_id.empty() && flap_id.size() != lat.size())
    throw std::invalid_argument("VTK output: flap_id has the wrong size");
}

// Corners along one strip edge: bound-vortex ends b_k and the TE point.
std::vector<Vec3> edge_corners(const Lattice& lat, int i, bool right_edge) {
  const std::size_t n = static_cast<std::size_t>(lat.nchord);
  std::vector<Vec3> c(n + 1);
  c[n] = right_edge ? lat.te_right[static_cast<std::size_t>(i)] : lat.te_left[static_cast<std::size_t>(i)];
  for (int k = lat.nchord - 1; k >= 0; --k) {
    const Vec3& b = right_edge ? lat.right[lat.index(k, i)] : lat.left[lat.index(k, i)];
    const Vec3& nx = c[static_cast<std::size_t>(k) + 1];
    c[static_cast<std::size_t>(k)] = {(b.x - 0.25 * nx.x) / 0.75, (b.y - 0.25 * nx.y) / 0.75, (b.z - 0.25 * nx.z) / 0.75};
  }
  return c;
}

}  // namespace

std::vector<int> flap_panel_ids(const Case& c) {
  const PlanformGeometry g = make_planform(c.planform, c.model);
  LatticeOptions opt = effective_lattice(c);
  opt.glauert_midpoint_control = c.model.cosine_control_points_glauert;
  if (c.model.flaps_in_lattice) {
    // The fitted lattice knows its flaps (Lattice::panel_flap).
    const std::vector<FlapInput> in = flap_inputs(c, {});
    const Lattice lat = make_lattice(g, opt, c.surface, in, c.model);
    std::vector<int> id(lat.size(), 0);
    for (std::size_t n = 0; n < lat.size(); ++n) id[n] = lat.panel_flap[n] + 1;
    return id;
  }
  Lattice base = build_lattice(g, opt);
  apply_surface(base, g, c.surface);
  std::vector<int> id(base.size(), 0);
  const double cr = c.planform.root_chord;
  for (std::size_t f = 0; f < c.flaps.size(); ++f) {
    std::vector<FlapInput> in;
    for (std::size_t q = 0; q < c.flaps.size(); ++q) {
      const Flap& fl = c.flaps[q];
      // 0.1 rad: any nonzero deflection marks the same points (the region
      // tests do not depend on delta); zero deflection moves nothing.
      in.push_back({fl.edge, fl.hinge[0][0] / cr, fl.hinge[0][1] / cr, fl.hinge[1][0] / cr, fl.hinge[1][1] / cr,
                    q == f ? 0.1 : 0.0});
    }
    Lattice moved = base;
    deflect_flaps(moved, g, in, c.model);
    for (std::size_t n = 0; n < base.size(); ++n)
      if (id[n] == 0 && (moved.dzdx[n] != base.dzdx[n] || moved.control[n].z != base.control[n].z))
        id[n] = static_cast<int>(f) + 1;
  }
  return id;
}

std::string vtp_lattice(const Lattice& lat, const Eigen::VectorXd& gamma, const std::vector<int>& flap_id,
                        double scale, bool mirror, const std::string& comment) {
  check_sizes(lat, gamma, flap_id);
  Poly p;
  std::vector<double> circ, strip_circ, slope;
  std::vector<long> flap, chord, strip, side;
  for (int half = 0; half < (mirror ? 2 : 1); ++half)
    for (int i = 0; i < lat.nspan; ++i) {
      const std::vector<Vec3> L = edge_corners(lat, i, false), R = edge_corners(lat, i, true);
      double g_strip = 0.0;
      for (int k = 0; k < lat.nchord; ++k) g_strip += gamma(static_cast<Eigen::Index>(lat.index(k, i)));
      for (int k = 0; k < lat.nchord; ++k) {
        const std::size_t kk = static_cast<std::size_t>(k);
        // Counter-clockwise seen from above (normal +z) on both halves.
        std::array<Vec3, 4> q = {L[kk], L[kk + 1], R[kk + 1], R[kk]};
        if (half == 1) q = {mirror_y(R[kk]), mirror_y(R[kk + 1]), mirror_y(L[kk + 1]), mirror_y(L[kk])};
        std::vector<std::size_t> cell;
        for (const Vec3& v : q) {
          cell.push_back(p.points.size());
          p.points.push_back(v);
        }
        p.cells.push_back(cell);
        const std::size_t id = lat.index(k, i);
        circ.push_back(gamma(static_cast<Eigen::Index>(id)));
        strip_circ.push_back(g_strip);
        slope.push_back(lat.dzdx[id]);
        flap.push_back(flap_id.empty() ? 0 : flap_id[id]);
        chord.push_back(k);
        strip.push_back(i);
        side.push_back(half);
      }
    }
  p.float_cell = {{"circulation", circ}, {"strip_circulation", strip_circ}, {"dzdx", slope}};
  p.int_cell = {{"flap_id", flap}, {"chordwise", chord}, {"strip", strip}, {"side", side}};
  return render(p, "Polys", scale, comment);
}

std::string vtp_control_points(const Lattice& lat, const Eigen::VectorXd& gamma, const std::vector<int>& flap_id,
                               double scale, bool mirror, const std::string& comment) {
  check_sizes(lat, gamma, flap_id);
  Poly p;
  std::vector<double> circ;
  std::vector<long> flap, side;
  for (int half = 0; half < (mirror ? 2 : 1); ++half)
    for (std::size_t n = 0; n < lat.size(); ++n) {
      p.cells.push_back({p.points.size()});
      p.points.push_back(half ? mirror_y(lat.control[n]) : lat.control[n]);
      circ.push_back(gamma(static_cast<Eigen::Index>(n)));
      flap.push_back(flap_id.empty() ? 0 : flap_id[n]);
      side.push_back(half);
    }
  p.float_point = {{"circulation", circ}};
  p.int_point = {{"flap_id", flap}, {"side", side}};
  return render(p, "Verts", scale, comment);
}

std::string vtp_wake(const Wake& wake, const GroundPlane* ground, double scale, bool mirror,
                     const std::string& comment) {
  Poly p;
  std::vector<long> strip, edge, side, image;
  for (int img = 0; img < (ground ? 2 : 1); ++img)
    for (int half = 0; half < (mirror ? 2 : 1); ++half)
      for (std::size_t i = 0; i < wake.left.size(); ++i)
        for (int e = 0; e < 2; ++e) {
          const WakeLine& line = e == 0 ? wake.left[i] : wake.right[i];
          std::vector<std::size_t> cell;
          auto add = [&](Vec3 v) {
            if (half) v = mirror_y(v);
            if (img) v = ground_map(v, *ground);
            cell.push_back(p.points.size());
            p.points.push_back(v);
          };
          add(line.te);
          for (const Vec3& v : line.nodes) add(v);
          p.cells.push_back(cell);
          strip.push_back(static_cast<long>(i));
          edge.push_back(e);
          side.push_back(half);
          image.push_back(img);
        }
  p.int_cell = {{"strip", strip}, {"edge", edge}, {"side", side}, {"image", image}};
  return render(p, "Lines", scale, comment);
}

std::string pvd_collection(const std::vector<PvdEntry>& entries) {
  std::ostringstream s;
  s << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
       "  <Collection>\n";
  for (const PvdEntry& e : entries)
    s << "    <DataSet timestep=\"" << n17(e.timestep) << "\" group=\"\" part=\"" << e.part << "\" file=\""
      << xml_escape(e.file) << "\"/>\n";
  s << "  </Collection>\n</VTKFile>\n";
  return s.str();
}

VtkViews::VtkViews(const Case& c, std::filesystem::path dir, VtkViewOptions opt)
    : case_(c), dir_(std::move(dir)), opt_(opt) {
  require_writable_directory(dir_);
  ops_ = operating_points(c);
  flap_id_ = flap_panel_ids(c);
  span_rc_ = make_planform(c.planform, c.model).span;
  seen_.assign(ops_.size(), false);
}

std::string VtkViews::stem(std::size_t index, int iteration) const {
  char b[48];
  if (opt_.every_iteration) std::snprintf(b, sizeof b, "p%04zu_it%02d", index, iteration);
  else std::snprintf(b, sizeof b, "p%04zu", index);
  return b;
}

void VtkViews::write_frame(const Frame& f, bool final_frame) {
  if (f.index >= ops_.size()) throw std::runtime_error("VTK output: point index out of range");
  const OperatingPoint& op = ops_[f.index];
  std::optional<GroundPlane> ground;
  if (op.height_over_span)
    ground = make_ground_plane(*op.height_over_span * span_rc_, ground_inclination_rad(case_, op.alpha_deg * kDegToRad),
                                case_.model.exact_ground_image);
  std::ostringstream c;
  c << "vlmfig point " << f.index << ": alpha_deg = " << n17(op.alpha_deg) << ", height_over_span = "
    << (op.height_over_span ? n17(*op.height_over_span) : std::string("free air")) << ", flap_deflections_deg = [";
  for (std::size_t q = 0; q < op.flap_deflections_deg.size(); ++q) c << (q ? ", " : "") << n17(op.flap_deflections_deg[q]);
  c << "], solve " << f.iteration << "; lengths in the case unit";
  const double scale = case_.planform.root_chord;
  const std::string st = stem(f.index, f.iteration);
  const std::string names[3] = {st + "_lattice.vtp", st + "_control.vtp", st + "_wake.vtp"};
  const std::string texts[3] = {vtp_lattice(f.lattice, f.gamma, flap_id_, scale, opt_.mirror, c.str()),
                                vtp_control_points(f.lattice, f.gamma, flap_id_, scale, opt_.mirror, c.str()),
                                vtp_wake(f.wake, ground ? &*ground : nullptr, scale, opt_.mirror, c.str())};
  for (int k = 0; k < 3; ++k) {
    write_file_atomic(dir_ / names[k], texts[k]);
    written_.push_back(dir_ / names[k]);
    if (opt_.every_iteration) iterations_[f.index].push_back({static_cast<double>(f.iteration), k, names[k]});
    if (final_frame) finals_.push_back({static_cast<double>(f.index), k, names[k]});
  }
}

void VtkViews::flush() {
  if (!pending_) return;
  if (!opt_.every_iteration) {
    write_frame(*pending_, true);
  } else {  // already written; it is the final frame of its point
    const std::string st = stem(pending_->index, pending_->iteration);
    const char* kinds[3] = {"_lattice.vtp", "_control.vtp", "_wake.vtp"};
    for (int k = 0; k < 3; ++k) finals_.push_back({static_cast<double>(pending_->index), k, st + kinds[k]});
  }
  pending_.reset();
}

void VtkViews::on_solve(std::size_t index, int iteration, const Lattice& lat, const Wake& wake,
                        const Eigen::VectorXd& gamma) {
  if (pending_ && pending_->index != index) flush();
  if (index < seen_.size()) seen_[index] = true;
  Frame f{index, iteration, lat, wake, gamma};
  if (opt_.every_iteration) write_frame(f, false);
  pending_ = std::move(f);
}

std::vector<std::filesystem::path> VtkViews::finish() {
  flush();
  for (const auto& [index, entries] : iterations_) {
    char b[32];
    std::snprintf(b, sizeof b, "p%04zu.pvd", index);
    write_file_atomic(dir_ / b, pvd_collection(entries));
    written_.push_back(dir_ / b);
  }
  std::stable_sort(finals_.begin(), finals_.end(),
                   [](const PvdEntry& a, const PvdEntry& b) { return a.timestep < b.timestep; });
  write_file_atomic(dir_ / "views.pvd", pvd_collection(finals_));
  written_.push_back(dir_ / "views.pvd");
  return written_;
}

std::vector<std::filesystem::path> VtkViews::finish(const Result& r) {
  for (const PointResult& p : r.points) {
    if (p.index >= ops_.size()) throw std::runtime_error("VTK output: result point index out of range");
    if (seen_[p.index]) continue;
    const std::size_t index = p.index;
    const SolveObserver obs = [&](int it, const Lattice& l, const Wake& w, const Eigen::VectorXd& g) {
      on_solve(index, it, l, w, g);
    };
    solve_point(case_, ops_[index], nullptr, &obs);
  }
  return finish();
}

std::vector<std::filesystem::path> write_vtk_views(const Case& c, const Result& r, const std::filesystem::path& dir,
                                                   VtkViewOptions opt) {
  VtkViews views(c, dir, opt);
  return views.finish(r);
}

}  // namespace vlmfig::io
