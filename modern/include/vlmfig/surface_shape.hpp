// surface_shape.hpp - the input describing camber and twist (see surface.hpp).
#pragma once

#include <vector>

namespace vlmfig {

struct SurfaceShape {
  // Parabolic mean line z = 4 m c xi (1 - xi): m = maximum camber / local chord.
  double camber_ratio = 0.0;
  // Linear twist theta(eta) = twist_tip_deg * eta, positive nose-up, about
  // the local leading edge: z = -(x - x_LE) tan(theta).
  double twist_tip_deg = 0.0;
  // z / root chord at the nodes table_xi x table_eta (both increasing, in
  // [0, 1], at least two each); table_z[j][i] belongs to (xi_i, eta_j).
  // Bilinear in between; dz/dx from the bilinear form.
  std::vector<double> table_xi;
  std::vector<double> table_eta;
  std::vector<std::vector<double>> table_z;

  bool empty() const noexcept {
    return camber_ratio == 0.0 && twist_tip_deg == 0.0 && table_z.empty();
  }
};

}  // namespace vlmfig
