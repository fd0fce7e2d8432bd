// Analytic checks of the lattice kernels built through the library's
// lower-level public API (lattice.hpp, influence.hpp, solver.hpp):
//  1. a flat rectangular wing of large aspect ratio against lifting-line
//     theory (Glauert's monoplane equation, solved here independently);
//  2. the same lattice at A <= 1 against a lifting-surface solution
//     (Lamar & Gloss TN D-7921 Table III, validation_data);
//  3. symmetry: the half-span problem with the mirror image equals the
//     full-span problem with both halves as independent unknowns.
// The planform input cannot express a rectangle (a tip is where the leading
// edge meets the trailing edge), so the rectangular Lattice is made by hand
// with the solver's conventions (lattice.hpp): panel (k, i), flat index
// k + nchord * i, bound vortex at the panel's quarter chord from the strip's
// left line to its right line, control point at the three-quarter chord,
// trailing lines through the bound-vortex ends to the trailing edge.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <limits>
#include <numbers>
#include <vector>

#include "vlmfig/images.hpp"
#include "vlmfig/influence.hpp"
#include "vlmfig/lattice.hpp"
#include "vlmfig/model.hpp"
#include "vlmfig/planform.hpp"
#include "vlmfig/solver.hpp"
#include "vlmfig/wake.hpp"

using namespace vlmfig;

namespace {
constexpr double kPi = std::numbers::pi;

// Flat rectangular half wing, chord 1, semi-span s = A/2 (A = b^2/S = 2s/c),
// nc chordwise panels (uniform), ns strips (edges at s sin(pi/2 i/ns), the
// library's cosine spanwise spacing, which resolves the tip).
Lattice rectangle(double aspect, int nc, int ns) {
  const double s = aspect / 2.0;
  Lattice lat;
  lat.nchord = nc;
  lat.nspan = ns;
  const std::size_t n = static_cast<std::size_t>(nc * ns);
  lat.control.resize(n);
  lat.left.resize(n);
  lat.right.resize(n);
  lat.dzdx.assign(n, 0.0);
  for (int i = 0; i < ns; ++i) {
    const double yl = s * std::sin(0.5 * kPi * i / ns), yr = s * std::sin(0.5 * kPi * (i + 1) / ns);
    lat.strip_width.push_back(yr - yl);
    lat.strip_y.push_back(0.5 * (yl + yr));
    lat.te_left.push_back({1.0, yl, 0.0});
    lat.te_right.push_back({1.0, yr, 0.0});
    for (int k = 0; k < nc; ++k) {
      const double x0 = static_cast<double>(k) / nc, dx = 1.0 / nc;
      const std::size_t q = lat.index(k, i);
      lat.left[q] = {x0 + 0.25 * dx, yl, 0.0};
      lat.right[q] = {x0 + 0.25 * dx, yr, 0.0};
      lat.control[q] = {x0 + 0.75 * dx, 0.5 * (yl + yr), 0.0};
    }
  }
  return lat;
}

// Influence matrix of a flat (planar) lattice with a planar wake. closed:
// 2 nodes x 1 chord closed by semi-infinite legs along x (the steady lifting
// problem: no finite wake end); otherwise the 1990 finite wake, 10 nodes x
// 0.2 c0.
Eigen::MatrixXd flat_matrix(const Lattice& lat, const ImageSet& images, bool closed = true) {
  const Wake wake = closed ? make_flat_wake(lat, 1, 1.0) : make_flat_wake(lat, 10, 0.2);
  const InfluenceAssembler asmb(lat, images);
  const std::vector<double> deltd(lat.size(), 0.0);
  return asmb.matrix(wake, deltd, 0.0, WakeClosure{closed, {1.0, 0.0, 0.0}});
}

// Circulations for unit sin(alpha) (the right-hand side sin(alpha - 0) cos 0).
Eigen::VectorXd unit_gamma(const Eigen::MatrixXd& a, double* rcond = nullptr) {
  DenseSolver solver;
  const SolveStatus f = solver.factorize(a);
  EXPECT_TRUE(f.ok) << f.message;
  if (rcond) *rcond = f.rcond;
  const std::vector<double> slopes(static_cast<std::size_t>(a.rows()), 0.0);
  Eigen::VectorXd g;
  const SolveStatus s = solver.solve(right_hand_side(slopes, kPi / 2.0, 0.0), g);
  EXPECT_TRUE(s.ok) << s.message;
  return g;
}

// Lift slope per rad of a half-span lattice solved with its mirror image:
// Kp = sum_j 4 DELY_j G_j / S (loads.hpp), S the area of both halves.
double lattice_kp(double aspect, int nc, int ns) {
  const Lattice lat = rectangle(aspect, nc, ns);
  ImageSet img;  // left mirror on, free air
  const Eigen::VectorXd g = unit_gamma(flat_matrix(lat, img));
  double sum = 0.0;
  for (int i = 0; i < ns; ++i)
    for (int k = 0; k < nc; ++k) sum += 4.0 * lat.strip_width[static_cast<std::size_t>(i)] * g(static_cast<Eigen::Index>(lat.index(k, i)));
  return sum / aspect;  // S = 2 s c = A for c = 1
}

// Prandtl's lifting line, section slope 2 pi, by Glauert's method:
// Gamma = 2 b U sum A_n sin(n theta), odd n (symmetric loading), collocated
// at theta_m = m pi / (2N), m = 1..N:
//   alpha = sum_n A_n sin(n theta) (2 b / (pi c(theta)) + n / sin theta),
//   CL = pi A A_1.
// Rectangle: c = 1, b = A. Ellipse (the check of this solver): c = c0 sin
// theta with S = pi b c0 / 4, so 2 b / (pi c) = A / (2 sin theta).
double lifting_line_cl_alpha(double aspect, int nterms, bool elliptic = false) {
  Eigen::MatrixXd m(nterms, nterms);
  Eigen::VectorXd rhs = Eigen::VectorXd::Ones(nterms);  // alpha = 1 rad
  for (int r = 0; r < nterms; ++r) {
    const double th = (r + 1) * kPi / (2.0 * nterms);
    const double mu = elliptic ? aspect / (2.0 * std::sin(th)) : 2.0 * aspect / kPi;
    for (int c = 0; c < nterms; ++c) {
      const int n = 2 * c + 1;
      m(r, c) = std::sin(n * th) * (mu + n / std::sin(th));
    }
  }
  const Eigen::VectorXd an = m.partialPivLu().solve(rhs);
  return kPi * aspect * an(0);
}

// Helmbold's lift slope (Helmbold 1942; DATCOM 4.1.3.2 for an unswept wing,
// section slope 2 pi): 2 pi A / (2 + sqrt(A^2 + 4)). Printed for reference:
// it is an interpolation between slender-wing theory and Prandtl's
// elliptic-wing lifting line, not a rectangular-wing result.
double helmbold(double aspect) { return 2.0 * kPi * aspect / (2.0 + std::sqrt(aspect * aspect + 4.0)); }

struct Extrapolated {
  double f3 = 0.0, order = 0.0, value = 0.0, error = 0.0;  // error = |f3 - value|
};
// Spanwise refinement study 4 x ns, 4 x 2 ns, 4 x 4 ns (the spanwise strips
// dominate the error; doubling the chordwise panels moves Kp by < 0.1 %),
// Richardson extrapolation with the observed order.
Extrapolated converged_kp(double aspect, int ns) {
  const double f1 = lattice_kp(aspect, 4, ns), f2 = lattice_kp(aspect, 4, 2 * ns), f3 = lattice_kp(aspect, 4, 4 * ns);
  EXPECT_LT(std::fabs(f2 - f3), std::fabs(f1 - f2)) << "lattice sequence does not converge at A = " << aspect;
  Extrapolated e;
  e.f3 = f3;
  e.order = std::log2(std::fabs((f1 - f2) / (f2 - f3)));
  e.value = f3 + (f3 - f2) / (std::pow(2.0, e.order) - 1.0);
  e.error = std::fabs(f3 - e.value);
  return e;
}
}  // namespace

TEST(AnalyticLiftingLine, GlauertSolutionIsConvergedAndBelowTheEllipticWing) {
  // Checks of the test's own reference: for an elliptic planform the
  // solver returns Prandtl's closed form 2 pi A / (A + 2) to round-off
  // (1e-12: a 40 x 40 solve of O(1) entries); for the rectangle the series
  // converges (40 vs 80 terms agree to 1e-4 relative: the tip behaviour
  // makes the coefficients decay algebraically), the rectangle lies below
  // the elliptic wing, and Glauert's factor tau in
  // Kp = 2 pi A / (A + 2 (1 + tau)) grows with A (the rectangular loading
  // departs further from the ellipse as the span grows against the chord).
  constexpr double kClosedForm = 1e-12, kSeriesTol = 1e-4;
  double previous_tau = 0.0;
  for (double A : {6.0, 10.0, 20.0}) {
    const double ell = 2.0 * kPi * A / (A + 2.0);
    EXPECT_NEAR(lifting_line_cl_alpha(A, 40, true) / ell, 1.0, kClosedForm) << A;
    const double a40 = lifting_line_cl_alpha(A, 40), a80 = lifting_line_cl_alpha(A, 80);
    const double tau = (2.0 * kPi * A / a80 - A) / 2.0 - 1.0;
    std::printf("A = %4.1f: LLT rectangle %.5f (40 terms %.5f), elliptic %.5f, tau %.3f\n", A, a80, a40, ell, tau);
    EXPECT_NEAR(a40 / a80, 1.0, kSeriesTol);
    EXPECT_LT(a80, ell);
    EXPECT_GT(tau, previous_tau);
    previous_tau = tau;
  }
}

TEST(AnalyticLiftingLine, RectangularWingTendsToLiftingLineTheoryAsOneOverAspectRatio) {
  // Lifting-line theory is the A -> infinity limit of lifting-surface
  // theory. For a rectangular wing its error is concentrated in the tip
  // regions, about one chord wide, where the flow is not the local 2-D flow
  // LLT assumes (the side edge carries a chordwise-varying load), i.e. a
  // fraction c/b = 1/A of the span: the lattice must lie below LLT by a gap
  // that closes like C / A. (The elliptic-wing correction of Helmbold's
  // formula, 1.6 % at A = 10, is a smooth-planform O(1/A^2) term and does
  // not describe the rectangular tip.)
  // Asserted, with the lattice's discretisation error e_disc from the
  // refinement study (Richardson, observed order printed):
  //  - the converged lattice lies below LLT at every A;
  //  - A * gap(A) is the same constant C at A = 10, 20, 40, 80, to within
  //    A * e_disc(A) + 80 * e_disc(80) (the two estimates' errors scaled by
  //    A); C itself is not prescribed (no fitted number);
  //  - hence VLM -> LLT: gap(80) < gap(40) < gap(20) < gap(10).
  // The measured C (about 0.4: 4 % at A = 10) is printed; issue 5's earlier
  // measurement on a near-rectangular cropped planform (A = 11.46, Kp 5.00
  // vs LLT 5.20) shows the same size of gap. It is larger than the "1-3 %"
  // often quoted for LLT at A ~ 10, which refers to smooth (elliptic-like)
  // planforms.
  const std::vector<double> aspects{10.0, 20.0, 40.0, 80.0};
  std::vector<double> c, err, gap;
  for (double A : aspects) {
    const double llt = lifting_line_cl_alpha(A, 80);
    const Extrapolated e = converged_kp(A, 20);
    gap.push_back(1.0 - e.value / llt);
    c.push_back(A * gap.back());
    err.push_back(A * e.error / llt);
    std::printf("A = %4.1f: VLM 4 x 80 %.5f, extrapolated %.5f (order %.2f, e_disc %.2e), LLT %.5f, Helmbold %.5f: "
                "gap %.4f, A * gap %.4f +- %.4f\n",
                A, e.f3, e.value, e.order, e.error / llt, llt, helmbold(A), gap.back(), c.back(), err.back());
    EXPECT_GT(gap.back(), 0.0) << "a lifting surface lies below the lifting line, A = " << A;
  }
  for (std::size_t i = 0; i + 1 < aspects.size(); ++i) {
    EXPECT_NEAR(c[i], c.back(), err[i] + err.back()) << "gap is not ~ 1/A between A = " << aspects[i] << " and 80";
    EXPECT_LT(gap[i + 1], gap[i]);
  }
}

TEST(AnalyticLiftingSurface, RectangularWingOfLowAspectRatioAgainstLamarGlossTableIII) {
  // Where LLT fails (A <= 1) the reference is a lifting-surface solution:
  // TN D-7921 Table III, column m1 = NASA TR R-428's continuous-loading
  // method, transcribed in validation_data/lamar_gloss_tnd7921_table3.
  // Tolerance = the data set's stated uncertainty (Kp_rel 0.05 %, printed
  // precision) + this lattice's discretisation error (Richardson estimate
  // from 4 x 16/32/64) + 0.5 % for R-428's own truncation (a finite series
  // of loading functions; project choice, a sixth of the 3 % code-to-code
  // allowance validation.hpp uses for lattice programs).
  constexpr double kStatedRel = 0.0005, kMethodRel = 0.005;
  const std::map<double, double> table = [] {
    std::map<double, double> t;
    std::ifstream in(VLMFIG_EXAMPLES_DIR "/../validation_data/lamar_gloss_tnd7921_table3/rectangular_Kp_Kv.csv");
    std::string line;
    bool header = true;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      if (header) {
        header = false;
        continue;
      }
      std::stringstream ss(line);
      std::string a, kp;
      std::getline(ss, a, ',');
      std::getline(ss, kp, ',');
      t[std::stod(a)] = std::stod(kp);
    }
    return t;
  }();
  ASSERT_EQ(table.size(), 6u);
  for (const auto& [A, kp] : table) {
    if (A < 0.2 && A != 0.05) continue;  // 0.05, 0.2, 0.3, 0.4, 1.0 (0.1 adds nothing between 0.05 and 0.2)
    const Extrapolated e = converged_kp(A, 16);
    const double tol = kStatedRel + e.error / kp + kMethodRel;
    std::printf("A = %.2f: VLM 4 x 64 %.5f, extrapolated %.5f (order %.2f), TN D-7921 %.5f: %+.3f %% (tol %.3f %%); "
                "slender pi A / 2 = %.5f, Helmbold %.5f\n",
                A, e.f3, e.value, e.order, kp, 100.0 * (e.value / kp - 1.0), 100.0 * tol, kPi * A / 2.0, helmbold(A));
    EXPECT_NEAR(e.value / kp, 1.0, tol) << "A = " << A;
  }
}

namespace {
Vec3 mirror(Vec3 p) { return {p.x, -p.y, p.z}; }

// Full-span lattice: the half-span lattice's strips mirrored to y < 0 (in
// reverse order, so that the strips run from the left tip to the right tip),
// each mirrored strip's left line being the mirror of the original's right
// line, followed by the original strips.
Lattice full_span(const Lattice& h) {
  Lattice f;
  f.nchord = h.nchord;
  f.nspan = 2 * h.nspan;
  const std::size_t n = 2 * h.size();
  f.control.resize(n);
  f.left.resize(n);
  f.right.resize(n);
  f.dzdx.resize(n);
  for (int i = 0; i < f.nspan; ++i) {
    const bool m = i < h.nspan;
    const int src = m ? h.nspan - 1 - i : i - h.nspan;
    const std::size_t ss = static_cast<std::size_t>(src);
    f.strip_width.push_back(h.strip_width[ss]);
    f.strip_y.push_back(m ? -h.strip_y[ss] : h.strip_y[ss]);
    f.te_left.push_back(m ? mirror(h.te_right[ss]) : h.te_left[ss]);
    f.te_right.push_back(m ? mirror(h.te_left[ss]) : h.te_right[ss]);
    for (int k = 0; k < h.nchord; ++k) {
      const std::size_t q = f.index(k, i), o = h.index(k, src);
      f.control[q] = m ? mirror(h.control[o]) : h.control[o];
      f.left[q] = m ? mirror(h.right[o]) : h.left[o];
      f.right[q] = m ? mirror(h.left[o]) : h.right[o];
      f.dzdx[q] = h.dzdx[o];
    }
  }
  return f;
}

// 2-norm condition number from the singular values.
double condition_number(const Eigen::MatrixXd& a) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a);
  const auto& s = svd.singularValues();
  return s(0) / s(s.size() - 1);
}

void check_symmetry(const Lattice& half, const char* name) {
  const Lattice full = full_span(half);
  ImageSet with_mirror;  // ILOC = 1, 2
  ImageSet no_mirror;
  no_mirror.left_mirror = false;  // ILOC = 1 only: both halves are real unknowns
  // Finite wake: the semi-infinite closure (influence.cpp closure_velocity)
  // always adds its left mirror, whatever ImageSet::left_mirror says, so a
  // full-span problem with a closed wake cannot be posed through the API.
  const Eigen::MatrixXd ah = flat_matrix(half, with_mirror, false), af = flat_matrix(full, no_mirror, false);
  const Eigen::VectorXd gh = unit_gamma(ah), gf = unit_gamma(af);
  // Bound: the two systems are the same operator summed in a different
  // order, so the solutions differ by the perturbation bound of a linear
  // solve, cond(A) x eps x (a small factor for the sums: 10), relative to
  // max |Gamma|.
  const double eps = std::numeric_limits<double>::epsilon();
  const double bound = 10.0 * std::max(condition_number(ah), condition_number(af)) * eps;
  const double scale = gh.cwiseAbs().maxCoeff();
  double worst = 0.0, worst_mirror = 0.0;
  for (int i = 0; i < half.nspan; ++i)
    for (int k = 0; k < half.nchord; ++k) {
      const auto qh = static_cast<Eigen::Index>(half.index(k, i));
      const auto qr = static_cast<Eigen::Index>(full.index(k, half.nspan + i));      // right half
      const auto ql = static_cast<Eigen::Index>(full.index(k, half.nspan - 1 - i));  // its mirror
      worst = std::max(worst, std::fabs(gf(qr) - gh(qh)) / scale);
      worst_mirror = std::max(worst_mirror, std::fabs(gf(ql) - gf(qr)) / scale);
    }
  std::printf("%s: %zu unknowns (full span), cond %.3g, bound %.2e; max |G_full - G_half| / max|G| = %.2e, "
              "max |G_left - G_right| / max|G| = %.2e\n",
              name, full.size(), condition_number(af), bound, worst, worst_mirror);
  EXPECT_LE(worst, bound) << name;
  EXPECT_LE(worst_mirror, bound) << name;
  // The matrices themselves: the half-span entry (row r, column c) is the
  // full-span entry (r, c) plus (r, mirror of c), to round-off of O(1)
  // entries summed over 2 images.
  double worst_entry = 0.0;
  const double amax = af.cwiseAbs().maxCoeff();
  for (int i = 0; i < half.nspan; ++i)
    for (int k = 0; k < half.nchord; ++k)
      for (int j = 0; j < half.nspan; ++j)
        for (int l = 0; l < half.nchord; ++l) {
          const auto r = static_cast<Eigen::Index>(half.index(k, i)), c = static_cast<Eigen::Index>(half.index(l, j));
          const auto fr = static_cast<Eigen::Index>(full.index(k, half.nspan + i));
          const auto fc = static_cast<Eigen::Index>(full.index(l, half.nspan + j));
          const auto fm = static_cast<Eigen::Index>(full.index(l, half.nspan - 1 - j));
          worst_entry = std::max(worst_entry, std::fabs(ah(r, c) - af(fr, fc) - af(fr, fm)) / amax);
        }
  // 100 eps: each entry is a sum of ~2 nc + 4 segment velocities of size
  // <= max|A|, each with a few ulps of round-off.
  EXPECT_LE(worst_entry, 100.0 * eps) << name;

  // The reference variant's batch path (FastInfluence, influence.hpp): the
  // same two problems, and the same matrices as the scalar path to the
  // round-off of the two summation orders (100 eps relative to max |A|).
  const Wake wh = make_flat_wake(half, 10, 0.2), wf = make_flat_wake(full, 10, 0.2);
  const std::vector<double> dh(half.size(), 0.0), df(full.size(), 0.0);
  Eigen::MatrixXd fh, ff;
  FastInfluence(half, with_mirror, dh, 0.0).matrix(wh, WakeClosure{}, fh);
  FastInfluence(full, no_mirror, df, 0.0).matrix(wf, WakeClosure{}, ff);
  EXPECT_LE((fh - ah).cwiseAbs().maxCoeff() / amax, 100.0 * eps) << name << ": fast vs scalar, half span";
  EXPECT_LE((ff - af).cwiseAbs().maxCoeff() / amax, 100.0 * eps) << name << ": fast vs scalar, full span";
  const Eigen::VectorXd fgh = unit_gamma(fh), fgf = unit_gamma(ff);
  double fast_worst = 0.0;
  for (int i = 0; i < half.nspan; ++i)
    for (int k = 0; k < half.nchord; ++k) {
      const auto qh = static_cast<Eigen::Index>(half.index(k, i));
      const auto qr = static_cast<Eigen::Index>(full.index(k, half.nspan + i));
      const auto ql = static_cast<Eigen::Index>(full.index(k, half.nspan - 1 - i));
      fast_worst = std::max({fast_worst, std::fabs(fgf(qr) - fgh(qh)) / scale, std::fabs(fgf(ql) - fgf(qr)) / scale});
    }
  std::printf("%s, batch path: max |G_full - G_half|, |G_left - G_right| / max|G| = %.2e\n", name, fast_worst);
  EXPECT_LE(fast_worst, bound) << name << ": batch path";
}
}  // namespace

TEST(AnalyticSymmetry, MirrorImageEqualsExplicitFullSpanRectangle) {
  check_symmetry(rectangle(6.0, 4, 8), "rectangle A = 6, 4 x 8");
}

TEST(AnalyticSymmetry, MirrorImageEqualsExplicitFullSpanDelta) {
  // The DATA.FOR 70 deg delta on the library's own lattice (GEOM), uniform
  // and cosine spacing.
  for (Spacing sp : {Spacing::uniform, Spacing::cosine}) {
    Planform p;
    p.leading_edge_sweep_deg = {70.0};
    const PlanformGeometry g = make_planform(p, model_preset(Variant::reference));
    LatticeOptions o;
    o.chordwise = 6;
    o.spanwise = 7;
    o.spacing = sp;
    check_symmetry(build_lattice(g, o), sp == Spacing::uniform ? "delta 70, 6 x 7 uniform" : "delta 70, 6 x 7 cosine");
  }
}
