// treecode.cpp - see treecode.hpp.
#include "vlmfig/treecode.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>


#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define VLMFIG_TREE_AVX512 1
#include <immintrin.h>
#endif

#ifdef _OPENMP
#define VLMFIG_PRAGMA(x) _Pragma(#x)
#define VLMFIG_PARALLEL_FOR(work) VLMFIG_PRAGMA(omp parallel for schedule(dynamic) if ((work) > kParallelWork))
#define VLMFIG_SIMD VLMFIG_PRAGMA(omp simd)
#else
#define VLMFIG_SIMD
#define VLMFIG_PARALLEL_FOR(work)
#endif

namespace vlmfig {

namespace {

// Loops with less work (kernel evaluations) run on one thread, as in
// influence.cpp.
constexpr double kParallelWork = 2.0e5;
constexpr int kMaxGauss = 24;
constexpr int kMaxDepth = 64;
// Gauss quadrature of a segment seen from at least d_min (see gauss_count):
// target error relative to the segment's velocity.
constexpr double kQuadratureTolerance = 1.0e-13;
// A segment evaluation costs about this many proxy evaluations (63 vs ~25
// FLOP and one more division): a box gets proxies only if its segments cost
// more than its proxies.
constexpr double kSegmentPerProxy = 2.0;
// A dimension in which a box's extent is below this fraction of its largest
// extent is treated as flat (one interpolation point; the kernel varies by a
// relative 1e-12 across it).
constexpr double kFlat = 1.0e-12;

bool& tree_flag() noexcept {
  static bool on = true;
  return on;
}

// Gauss-Legendre nodes and weights on [-1, 1] for n = 1..kMaxGauss (Newton
// on P_n from the Chebyshev guess; converged to round-off).
struct GaussTables {
  std::array<std::vector<double>, kMaxGauss + 1> x, w;
  GaussTables() {
    for (int n = 1; n <= kMaxGauss; ++n) {
      auto& xs = x[static_cast<std::size_t>(n)];
      auto& ws = w[static_cast<std::size_t>(n)];
      xs.resize(static_cast<std::size_t>(n));
      ws.resize(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i) {
        double t = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
        double dp = 1.0;
        for (int it = 0; it < 100; ++it) {
          double p0 = 1.0, p1 = t;
          for (int k = 2; k <= n; ++k) {
            const double p2 = ((2.0 * k - 1.0) * t * p1 - (k - 1.0) * p0) / k;
            p0 = p1;
            p1 = p2;
          }
          if (n == 1) p0 = 1.0;
          dp = n * (t * p1 - p0) / (t * t - 1.0);
          const double dt = p1 / dp;
          t -= dt;
          if (std::fabs(dt) < 1e-16) break;
        }
        // Recompute the derivative at the converged node.
        double p0 = 1.0, p1 = t;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2.0 * k - 1.0) * t * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (t * p1 - p0) / (t * t - 1.0);
        xs[static_cast<std::size_t>(i)] = t;
        ws[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - t * t) * dp * dp);
      }
    }
  }
};

const GaussTables& gauss() {
  static const GaussTables t;
  return t;
}

// Points of G-point Gauss quadrature needed for a segment of half-length l
// seen from at least d: the integrand is analytic inside the Bernstein
// ellipse through the nearest possible singularity (semi-minor axis d / l
// in the segment's scaled coordinate), rho = d/l + sqrt(1 + (d/l)^2), and
// the error falls as rho^(-2G) (Trefethen, "Approximation Theory and
// Approximation Practice", ch. 19).
int gauss_count(double l, double d) {
  if (!(l > 0.0)) return 1;
  const double s = d / l;
  const double rho = s + std::sqrt(1.0 + s * s);
  const int g = static_cast<int>(std::ceil(-std::log(kQuadratureTolerance) / (2.0 * std::log(rho))));
  return std::clamp(g, 1, kMaxGauss);
}

struct Node {
  double lo[3], hi[3];  // extent of the whole segments
  double c[3];          // centre of the extent
  double rad;           // half-diagonal of the extent
  double cut;           // no proxy use closer than this to the box (radius cut-off)
  std::size_t begin, end;
  std::array<int, 8> kid{};
  int nkid = 0;
  int depth = 0;
  std::ptrdiff_t proxy = -1;  // offset into the proxy arrays
  bool proxies_below = false; // this box or a descendant has proxies
  int n[3] = {1, 1, 1};       // interpolation points per dimension
  int count() const noexcept { return n[0] * n[1] * n[2]; }
};

// Barycentric Lagrange basis of n Chebyshev points (second kind) of node
// dimension d at x.
void basis(const double* s, const double* w, int n, double x, double* out) {
  if (n == 1) {
    out[0] = 1.0;
    return;
  }
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double diff = x - s[k];
    if (diff == 0.0) {
      for (int m = 0; m < n; ++m) out[m] = m == k ? 1.0 : 0.0;
      return;
    }
    out[k] = w[k] / diff;
    sum += out[k];
  }
  for (int k = 0; k < n; ++k) out[k] /= sum;
}

// Far-field sum over n proxies (vector charges q at s): sum q x (p - s) / |p - s|^3.
inline void proxy_sum_body(const double* __restrict sx, const double* __restrict sy,
                                                          const double* __restrict sz, const double* __restrict qx,
                                                          const double* __restrict qy, const double* __restrict qz,
                                                          std::size_t n, double px, double py, double pz,
                                                          double& ox, double& oy, double& oz) noexcept {
  double vx = 0.0, vy = 0.0, vz = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double dx = px - sx[k], dy = py - sy[k], dz = pz - sz[k];
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double inv = 1.0 / (r2 * std::sqrt(r2));
    vx += (qy[k] * dz - qz[k] * dy) * inv;
    vy += (qz[k] * dx - qx[k] * dz) * inv;
    vz += (qx[k] * dy - qy[k] * dx) * inv;
  }
  ox += vx;
  oy += vy;
  oz += vz;
}

void proxy_sum_portable(const double* sx, const double* sy, const double* sz, const double* qx, const double* qy,
                        const double* qz, std::size_t n, double px, double py, double pz, double& ox, double& oy,
                        double& oz) noexcept {
  proxy_sum_body(sx, sy, sz, qx, qy, qz, n, px, py, pz, ox, oy, oz);
}

#ifdef VLMFIG_TREE_AVX512
// The same sum, 8 proxies per step (lane k % 8), lanes added in a fixed order.
__attribute__((target("avx512f"))) void proxy_sum_avx512(const double* sx, const double* sy, const double* sz,
                                                         const double* qx, const double* qy, const double* qz,
                                                         std::size_t n, double px, double py, double pz, double& ox,
                                                         double& oy, double& oz) noexcept {
  const __m512d PX = _mm512_set1_pd(px), PY = _mm512_set1_pd(py), PZ = _mm512_set1_pd(pz);
  const __m512d half = _mm512_set1_pd(0.5), three = _mm512_set1_pd(3.0);
  __m512d vx = _mm512_setzero_pd(), vy = _mm512_setzero_pd(), vz = _mm512_setzero_pd();
  const __mmask8 full = static_cast<__mmask8>(0xFF);
  for (std::size_t k = 0; k < n; k += 8) {
    const __mmask8 m = n - k >= 8 ? full : static_cast<__mmask8>((1u << (n - k)) - 1u);
    const __m512d dx = _mm512_maskz_sub_pd(m, PX, _mm512_maskz_loadu_pd(m, sx + k));
    const __m512d dy = _mm512_maskz_sub_pd(m, PY, _mm512_maskz_loadu_pd(m, sy + k));
    const __m512d dz = _mm512_maskz_sub_pd(m, PZ, _mm512_maskz_loadu_pd(m, sz + k));
    const __m512d Qx = _mm512_maskz_loadu_pd(m, qx + k), Qy = _mm512_maskz_loadu_pd(m, qy + k),
                  Qz = _mm512_maskz_loadu_pd(m, qz + k);
    const __m512d r2 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx)));
    // 1/|r| by the 14-bit estimate and two Newton steps (y (3 - r2 y^2) / 2:
    // 14 -> 28 -> 56 bits, round-off level), cheaper than sqrt and division.
    __m512d y = _mm512_maskz_rsqrt14_pd(m, r2);
    y = _mm512_mul_pd(_mm512_mul_pd(half, y), _mm512_fnmadd_pd(_mm512_mul_pd(r2, y), y, three));
    y = _mm512_mul_pd(_mm512_mul_pd(half, y), _mm512_fnmadd_pd(_mm512_mul_pd(r2, y), y, three));
    const __m512d inv = _mm512_mul_pd(_mm512_mul_pd(y, y), y);
    vx = _mm512_fmadd_pd(_mm512_fmsub_pd(Qy, dz, _mm512_mul_pd(Qz, dy)), inv, vx);
    vy = _mm512_fmadd_pd(_mm512_fmsub_pd(Qz, dx, _mm512_mul_pd(Qx, dz)), inv, vy);
    vz = _mm512_fmadd_pd(_mm512_fmsub_pd(Qx, dy, _mm512_mul_pd(Qy, dx)), inv, vz);
  }
  alignas(64) double lx[8], ly[8], lz[8];
  _mm512_store_pd(lx, vx);
  _mm512_store_pd(ly, vy);
  _mm512_store_pd(lz, vz);
  for (int l = 0; l < 8; ++l) {
    ox += lx[l];
    oy += ly[l];
    oz += lz[l];
  }
}
#endif

class Tree {
 public:
  Tree(const SegmentBatch& b, KernelCutoffs cut, const TreecodeParams& prm);
  void velocities(std::span<const Vec3> pts, const std::size_t* idx, std::size_t n, Vec3 bc, double rb,
                  Vec3* out) const;

 private:
  int build(std::size_t begin, std::size_t end, int depth);
  void setup_node(Node& nd) const;
  void gather(const Node& t, int src, double* bx, double* by, double* bz, std::vector<double>& pts) const;
  void add_points(const Node& t, const std::vector<double>& pts, double* bx, double* by, double* bz) const;

  KernelCutoffs cut_;
  TreecodeParams prm_;
  SegmentBatch s_;                     // segments in tree order
  std::vector<double> mx_, my_, mz_;   // midpoints (build)
  std::vector<std::size_t> perm_;      // build order
  std::vector<Node> nodes_;
  // Proxy points and charges, one block per node with proxies; per-node
  // Chebyshev coordinates and barycentric weights (3 x (degree + 1)).
  std::vector<double> sx_, sy_, sz_, qx_, qy_, qz_;
  std::vector<double> cheb_, wbary_;
  bool simd_ = false;
};

Tree::Tree(const SegmentBatch& b, KernelCutoffs cut, const TreecodeParams& prm) : cut_(cut), prm_(prm) {
  simd_ = simd_kernels();
  const std::size_t n = b.size();
  mx_.resize(n);
  my_.resize(n);
  mz_.resize(n);
  perm_.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    mx_[j] = 0.5 * (b.ax[j] + b.bx[j]);
    my_[j] = 0.5 * (b.ay[j] + b.by[j]);
    mz_[j] = 0.5 * (b.az[j] + b.bz[j]);
    perm_[j] = j;
  }
  s_ = b;
  if (n > 0) build(0, n, 0);
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t o = perm_[j];
    s_.ax[j] = b.ax[o];
    s_.ay[j] = b.ay[o];
    s_.az[j] = b.az[o];
    s_.bx[j] = b.bx[o];
    s_.by[j] = b.by[o];
    s_.bz[j] = b.bz[o];
    s_.g[j] = b.g[o];
  }
  // Proxy blocks and Chebyshev points per node.
  const int np1 = prm_.degree + 1;
  std::size_t total = 0;
  cheb_.assign(nodes_.size() * 3 * static_cast<std::size_t>(np1), 0.0);
  wbary_.assign(cheb_.size(), 0.0);
  int maxdepth = 0;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    Node& nd = nodes_[i];
    maxdepth = std::max(maxdepth, nd.depth);
    for (int d = 0; d < 3; ++d) {
      double* s = &cheb_[(i * 3 + static_cast<std::size_t>(d)) * static_cast<std::size_t>(np1)];
      double* w = &wbary_[(i * 3 + static_cast<std::size_t>(d)) * static_cast<std::size_t>(np1)];
      const double c = nd.c[d], h = 0.5 * (nd.hi[d] - nd.lo[d]);
      if (nd.n[d] == 1) {
        s[0] = c;
        w[0] = 1.0;
      } else {
        const int deg = nd.n[d] - 1;
        for (int k = 0; k <= deg; ++k) {
          s[k] = c + h * std::cos(std::numbers::pi * k / deg);
          w[k] = (k % 2 ? -1.0 : 1.0) * (k == 0 || k == deg ? 0.5 : 1.0);
        }
      }
    }
    const double nseg = static_cast<double>(nd.end - nd.begin);
    if (nseg * kSegmentPerProxy > nd.count() && nd.depth > 0) {
      nd.proxy = static_cast<std::ptrdiff_t>(total);
      total += static_cast<std::size_t>(nd.count());
    }
  }
  // Children come after their parent (depth-first build).
  for (std::size_t i = nodes_.size(); i-- > 0;) {
    Node& nd = nodes_[i];
    nd.proxies_below = nd.proxy >= 0;
    for (int c = 0; c < nd.nkid; ++c)
      nd.proxies_below = nd.proxies_below || nodes_[static_cast<std::size_t>(nd.kid[static_cast<std::size_t>(c)])].proxies_below;
  }
  for (auto* v : {&sx_, &sy_, &sz_, &qx_, &qy_, &qz_}) v->assign(total, 0.0);
  for (Node& nd : nodes_) {
    if (nd.proxy < 0) continue;
    const std::size_t i = static_cast<std::size_t>(&nd - nodes_.data());
    const double* s0 = &cheb_[(i * 3 + 0) * static_cast<std::size_t>(np1)];
    const double* s1 = &cheb_[(i * 3 + 1) * static_cast<std::size_t>(np1)];
    const double* s2 = &cheb_[(i * 3 + 2) * static_cast<std::size_t>(np1)];
    std::size_t o = static_cast<std::size_t>(nd.proxy);
    for (int a = 0; a < nd.n[0]; ++a)
      for (int bb = 0; bb < nd.n[1]; ++bb)
        for (int c = 0; c < nd.n[2]; ++c, ++o) {
          sx_[o] = s0[a];
          sy_[o] = s1[bb];
          sz_[o] = s2[c];
        }
  }
  // Proxy charges, deepest boxes first (a box gathers from its children's
  // proxies); boxes of one depth are independent.
  std::vector<std::vector<int>> by_depth(static_cast<std::size_t>(maxdepth) + 1);
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i].proxy >= 0) by_depth[static_cast<std::size_t>(nodes_[i].depth)].push_back(static_cast<int>(i));
  for (std::size_t d = by_depth.size(); d-- > 0;) {
    const auto& list = by_depth[d];
    double work = 0.0;
    for (int i : list) work += static_cast<double>(nodes_[static_cast<std::size_t>(i)].count()) * 8.0;
    VLMFIG_PARALLEL_FOR(work)
    for (std::size_t k = 0; k < list.size(); ++k) {
      const Node& t = nodes_[static_cast<std::size_t>(list[k])];
      const std::size_t o = static_cast<std::size_t>(t.proxy);
      std::vector<double> pts;
      for (int c = 0; c < t.nkid; ++c) gather(t, t.kid[static_cast<std::size_t>(c)], &qx_[o], &qy_[o], &qz_[o], pts);
      if (t.nkid == 0) gather(t, list[k], &qx_[o], &qy_[o], &qz_[o], pts);
      add_points(t, pts, &qx_[o], &qy_[o], &qz_[o]);
    }
  }
  mx_.clear();
  my_.clear();
  mz_.clear();
  perm_.clear();
}

// Extent, centre, radius, cut distance and interpolation points of a node
// whose segment range is set (segments still in input order via perm_).
void Tree::setup_node(Node& nd) const {
  for (int d = 0; d < 3; ++d) {
    nd.lo[d] = INFINITY;
    nd.hi[d] = -INFINITY;
  }
  double cutd = cut_.relative ? 0.0 : cut_.radius;
  for (std::size_t k = nd.begin; k < nd.end; ++k) {
    const std::size_t j = perm_[k];
    const double a[3] = {s_.ax[j], s_.ay[j], s_.az[j]}, e[3] = {s_.bx[j], s_.by[j], s_.bz[j]};
    for (int d = 0; d < 3; ++d) {
      nd.lo[d] = std::min({nd.lo[d], a[d], e[d]});
      nd.hi[d] = std::max({nd.hi[d], a[d], e[d]});
    }
    if (cut_.relative) {
      const double l = std::sqrt((e[0] - a[0]) * (e[0] - a[0]) + (e[1] - a[1]) * (e[1] - a[1]) +
                                 (e[2] - a[2]) * (e[2] - a[2]));
      cutd = std::max(cutd, cut_.radius * l);
    }
  }
  nd.cut = cutd;
  double r2 = 0.0, emax = 0.0;
  for (int d = 0; d < 3; ++d) {
    nd.c[d] = 0.5 * (nd.lo[d] + nd.hi[d]);
    const double h = 0.5 * (nd.hi[d] - nd.lo[d]);
    r2 += h * h;
    emax = std::max(emax, nd.hi[d] - nd.lo[d]);
  }
  nd.rad = std::sqrt(r2);
  for (int d = 0; d < 3; ++d) nd.n[d] = nd.hi[d] - nd.lo[d] > kFlat * emax ? prm_.degree + 1 : 1;
}

int Tree::build(std::size_t begin, std::size_t end, int depth) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  {
    Node& nd = nodes_.back();
    nd.begin = begin;
    nd.end = end;
    nd.depth = depth;
    setup_node(nd);
  }
  if (end - begin <= prm_.leaf) return id;
  // Split at the centre of the midpoints' bounding box, in every dimension
  // whose midpoint extent is at least 1/sqrt(2) of the largest.
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (std::size_t k = begin; k < end; ++k) {
    const std::size_t j = perm_[k];
    const double m[3] = {mx_[j], my_[j], mz_[j]};
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], m[d]);
      hi[d] = std::max(hi[d], m[d]);
    }
  }
  double emax = 0.0;
  for (int d = 0; d < 3; ++d) emax = std::max(emax, hi[d] - lo[d]);
  if (!(emax > 0.0)) return id;  // all midpoints coincide: a leaf
  std::vector<std::pair<std::size_t, std::size_t>> ranges{{begin, end}};
  for (int d = 0; d < 3; ++d) {
    if (!(hi[d] - lo[d] >= emax / std::numbers::sqrt2)) continue;
    const double mid = 0.5 * (lo[d] + hi[d]);
    const std::vector<double>& m = d == 0 ? mx_ : (d == 1 ? my_ : mz_);
    std::vector<std::pair<std::size_t, std::size_t>> next;
    for (const auto& [b, e] : ranges) {
      const auto it = std::partition(perm_.begin() + static_cast<std::ptrdiff_t>(b),
                                     perm_.begin() + static_cast<std::ptrdiff_t>(e),
                                     [&](std::size_t j) { return m[j] < mid; });
      const std::size_t s = static_cast<std::size_t>(it - perm_.begin());
      if (s > b) next.emplace_back(b, s);
      if (e > s) next.emplace_back(s, e);
    }
    ranges = std::move(next);
  }
  // No progress (midpoints one rounding apart) or too deep: a leaf.
  if (ranges.size() < 2 || depth >= kMaxDepth) return id;
  std::array<int, 8> kids{};
  int nk = 0;
  for (const auto& [b, e] : ranges) kids[static_cast<std::size_t>(nk++)] = build(b, e, depth + 1);
  nodes_[static_cast<std::size_t>(id)].kid = kids;
  nodes_[static_cast<std::size_t>(id)].nkid = nk;
  return id;
}

// Adds the charges of node src (its proxies if it has them and is not t,
// else the Gauss charges of its segments, through its children) to t's.
void Tree::gather(const Node& t, int src, double* bx, double* by, double* bz, std::vector<double>& pts) const {
  const Node& s = nodes_[static_cast<std::size_t>(src)];
  // A child's proxies represent t's basis exactly when its degree is at
  // least t's in every dimension (a flat child: one point where t has
  // more); otherwise its children (or segments).
  auto covers = [&](int d) { return s.n[d] >= t.n[d] || s.n[d] == 1; };
  if (s.proxy >= 0 && &s != &t && covers(0) && covers(1) && covers(2)) {
    // Separable: Q_t[A,B,C] += sum_abc LA(s_a) LB(s_b) LC(s_c) Q_s[a,b,c],
    // one dimension at a time.
    const std::size_t np1 = static_cast<std::size_t>(prm_.degree + 1);
    const std::size_t it = static_cast<std::size_t>(&t - nodes_.data()), is = static_cast<std::size_t>(src);
    const int n0 = s.n[0], n1 = s.n[1], n2 = s.n[2], m0 = t.n[0], m1 = t.n[1], m2 = t.n[2];
    // T_d[K][a] = L^t_K(s_a) in dimension d.
    std::vector<double> tm[3];
    for (int d = 0; d < 3; ++d) {
      tm[d].assign(static_cast<std::size_t>(t.n[d] * s.n[d]), 0.0);
      double l[32];
      for (int a = 0; a < s.n[d]; ++a) {
        basis(&cheb_[(it * 3 + static_cast<std::size_t>(d)) * np1], &wbary_[(it * 3 + static_cast<std::size_t>(d)) * np1],
              t.n[d], cheb_[(is * 3 + static_cast<std::size_t>(d)) * np1 + static_cast<std::size_t>(a)], l);
        for (int k = 0; k < t.n[d]; ++k) tm[d][static_cast<std::size_t>(k * s.n[d] + a)] = l[k];
      }
    }
    const std::size_t o = static_cast<std::size_t>(s.proxy);
    const double* q[3] = {&qx_[o], &qy_[o], &qz_[o]};
    double* out[3] = {bx, by, bz};
    std::vector<double> w1(static_cast<std::size_t>(n0 * n1 * m2)), w2(static_cast<std::size_t>(n0 * m1 * m2));
    for (int comp = 0; comp < 3; ++comp) {
      const double* qc = q[comp];
      // Dimension 2: w1[a][b][C] = sum_c T2[C][c] Q[a][b][c].
      for (int ab = 0; ab < n0 * n1; ++ab)
        for (int C = 0; C < m2; ++C) {
          double acc = 0.0;
          for (int c = 0; c < n2; ++c) acc += tm[2][static_cast<std::size_t>(C * n2 + c)] * qc[ab * n2 + c];
          w1[static_cast<std::size_t>(ab * m2 + C)] = acc;
        }
      // Dimension 1: w2[a][B][C] = sum_b T1[B][b] w1[a][b][C].
      for (int a = 0; a < n0; ++a)
        for (int B = 0; B < m1; ++B)
          for (int C = 0; C < m2; ++C) {
            double acc = 0.0;
            for (int b = 0; b < n1; ++b)
              acc += tm[1][static_cast<std::size_t>(B * n1 + b)] * w1[static_cast<std::size_t>((a * n1 + b) * m2 + C)];
            w2[static_cast<std::size_t>((a * m1 + B) * m2 + C)] = acc;
          }
      // Dimension 0: Q_t[A][B][C] += sum_a T0[A][a] w2[a][B][C].
      for (int A = 0; A < m0; ++A)
        for (int BC = 0; BC < m1 * m2; ++BC) {
          double acc = 0.0;
          for (int a = 0; a < n0; ++a)
            acc += tm[0][static_cast<std::size_t>(A * n0 + a)] * w2[static_cast<std::size_t>(a * m1 * m2 + BC)];
          out[comp][A * m1 * m2 + BC] += acc;
        }
    }
    return;
  }
  if (s.nkid > 0) {
    for (int c = 0; c < s.nkid; ++c) gather(t, s.kid[static_cast<std::size_t>(c)], bx, by, bz, pts);
    return;
  }
  // Gauss charges, enough points for the nearest distance at which t's
  // proxies are used: radius (1/theta - 1). Collected, then added at once.
  const double dmin = t.rad * (1.0 / prm_.theta - 1.0);
  const GaussTables& gt = gauss();
  for (std::size_t j = s.begin; j < s.end; ++j) {
    const double ex = s_.bx[j] - s_.ax[j], ey = s_.by[j] - s_.ay[j], ez = s_.bz[j] - s_.az[j];
    const double half = 0.5 * std::sqrt(ex * ex + ey * ey + ez * ez);
    const int ng = gauss_count(half, dmin);
    const auto& xs = gt.x[static_cast<std::size_t>(ng)];
    const auto& ws = gt.w[static_cast<std::size_t>(ng)];
    const double cx = 0.5 * (s_.ax[j] + s_.bx[j]), cy = 0.5 * (s_.ay[j] + s_.by[j]), cz = 0.5 * (s_.az[j] + s_.bz[j]);
    for (std::size_t g = 0; g < xs.size(); ++g) {
      const double f = 0.5 * s_.g[j] * ws[g], u = 0.5 * xs[g];
      pts.insert(pts.end(), {cx + u * ex, cy + u * ey, cz + u * ez, f * ex, f * ey, f * ez});
    }
  }
}

// rt[c][:] += s * ab[:] over n entries (the rank-1 updates of add_points).
inline void axpy_body(double* __restrict rt, const double* __restrict ab, double s, int n) noexcept {
  VLMFIG_SIMD
  for (int k = 0; k < n; ++k) rt[k] += s * ab[k];
}
void axpy_portable(double* rt, const double* ab, double s, int n) noexcept { axpy_body(rt, ab, s, n); }
#ifdef VLMFIG_TREE_AVX512
__attribute__((target("avx512f"))) void axpy_avx512(double* rt, const double* ab, double s, int n) noexcept {
  axpy_body(rt, ab, s, n);
}
#endif

// Adds the collected charges (x, y, z, qx, qy, qz per point) to t's proxies:
// Q[ab][c] += sum_y La(x_y) Lb(y_y) Lc(z_y) q_y, as the matrix product
// (3c x points) (points x ab) by rank-1 updates in point order.
void Tree::add_points(const Node& t, const std::vector<double>& pts, double* bx, double* by, double* bz) const {
  const std::size_t m = pts.size() / 6;
  if (m == 0) return;
  const std::size_t np1 = static_cast<std::size_t>(prm_.degree + 1);
  const std::size_t i = static_cast<std::size_t>(&t - nodes_.data());
  const int n0 = t.n[0], n1 = t.n[1], n2 = t.n[2], nab = n0 * n1;
  std::vector<double> rt(static_cast<std::size_t>(3 * n2 * nab), 0.0), ab(static_cast<std::size_t>(nab));
  double la[32], lb[32], lc[32];
  for (std::size_t y = 0; y < m; ++y) {
    const double* p = &pts[6 * y];
    basis(&cheb_[(i * 3 + 0) * np1], &wbary_[(i * 3 + 0) * np1], n0, p[0], la);
    basis(&cheb_[(i * 3 + 1) * np1], &wbary_[(i * 3 + 1) * np1], n1, p[1], lb);
    basis(&cheb_[(i * 3 + 2) * np1], &wbary_[(i * 3 + 2) * np1], n2, p[2], lc);
    for (int a = 0; a < n0; ++a)
      for (int b = 0; b < n1; ++b) ab[static_cast<std::size_t>(a * n1 + b)] = la[a] * lb[b];
    for (int comp = 0; comp < 3; ++comp)
      for (int c = 0; c < n2; ++c) {
        double* row = &rt[static_cast<std::size_t>((comp * n2 + c) * nab)];
#ifdef VLMFIG_TREE_AVX512
        if (simd_)
          axpy_avx512(row, ab.data(), lc[c] * p[3 + comp], nab);
        else
#endif
          axpy_portable(row, ab.data(), lc[c] * p[3 + comp], nab);
      }
  }
  double* out[3] = {bx, by, bz};
  for (int comp = 0; comp < 3; ++comp)
    for (int c = 0; c < n2; ++c)
      for (int k = 0; k < nab; ++k) out[comp][k * n2 + c] += rt[static_cast<std::size_t>((comp * n2 + c) * nab + k)];
}

// Velocities at a batch of points (indices idx[0..n) into pts) within rb of
// centre bc. The acceptance test is the batch's, (radius + rb) / R < theta
// with R the centres' distance (Wang, Tlupova & Krasny's target batches):
// it implies radius / |p - centre| < theta for every point of the batch, so
// the per-point bound holds, and a box's proxies stay in cache while the
// batch's points use them.
void Tree::velocities(std::span<const Vec3> pts, const std::size_t* idx, std::size_t n, Vec3 bc, double rb,
                      Vec3* out) const {
  thread_local std::vector<int> stack;
  thread_local std::vector<double> f;
  thread_local std::vector<Vec3> near;
  f.assign(3 * n, 0.0);
  near.assign(n, Vec3{});
  stack.clear();
  if (!nodes_.empty()) stack.push_back(0);
  while (!stack.empty()) {
    const Node& nd = nodes_[static_cast<std::size_t>(stack.back())];
    stack.pop_back();
    const double dx = bc.x - nd.c[0], dy = bc.y - nd.c[1], dz = bc.z - nd.c[2];
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (nd.proxy >= 0 && nd.rad + rb < prm_.theta * r && r - rb - nd.rad > nd.cut) {
      const std::size_t o = static_cast<std::size_t>(nd.proxy);
      const std::size_t m = static_cast<std::size_t>(nd.count());
      for (std::size_t k = 0; k < n; ++k) {
        const Vec3 p = pts[idx[k]];
#ifdef VLMFIG_TREE_AVX512
        if (simd_)
          proxy_sum_avx512(&sx_[o], &sy_[o], &sz_[o], &qx_[o], &qy_[o], &qz_[o], m, p.x, p.y, p.z, f[3 * k],
                           f[3 * k + 1], f[3 * k + 2]);
        else
#endif
          proxy_sum_portable(&sx_[o], &sy_[o], &sz_[o], &qx_[o], &qy_[o], &qz_[o], m, p.x, p.y, p.z, f[3 * k],
                             f[3 * k + 1], f[3 * k + 2]);
      }
    } else if (nd.nkid == 0 || !nd.proxies_below) {
      // A leaf, or a box with no proxies in it or below it: its segments,
      // contiguous in tree order, directly.
      for (std::size_t k = 0; k < n; ++k) near[k] += batch_velocity(s_, nd.begin, nd.end, pts[idx[k]], cut_);
    } else {
      // Children pushed in reverse so that they are visited in order.
      for (int c = nd.nkid; c-- > 0;) stack.push_back(nd.kid[static_cast<std::size_t>(c)]);
    }
  }
  constexpr double inv4pi = 0.25 / std::numbers::pi;
  for (std::size_t k = 0; k < n; ++k)
    out[idx[k]] = near[k] + Vec3{inv4pi * f[3 * k], inv4pi * f[3 * k + 1], inv4pi * f[3 * k + 2]};
}

// Target batches: the points split like the segments (centre of the bounding
// box, dimensions of at least 1/sqrt(2) of the largest extent) down to at
// most kBatch points; ranges of idx.
constexpr std::size_t kBatch = 32;

void split_points(std::span<const Vec3> pts, std::vector<std::size_t>& idx, std::size_t begin, std::size_t end,
                  int depth, std::vector<std::pair<std::size_t, std::size_t>>& out) {
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  auto coord = [&](std::size_t i, int d) { return d == 0 ? pts[i].x : (d == 1 ? pts[i].y : pts[i].z); };
  for (std::size_t k = begin; k < end; ++k)
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], coord(idx[k], d));
      hi[d] = std::max(hi[d], coord(idx[k], d));
    }
  double emax = 0.0;
  for (int d = 0; d < 3; ++d) emax = std::max(emax, hi[d] - lo[d]);
  if (end - begin <= kBatch || !(emax > 0.0) || depth >= kMaxDepth) {
    out.emplace_back(begin, end);
    return;
  }
  std::vector<std::pair<std::size_t, std::size_t>> ranges{{begin, end}};
  for (int d = 0; d < 3; ++d) {
    if (!(hi[d] - lo[d] >= emax / std::numbers::sqrt2)) continue;
    const double mid = 0.5 * (lo[d] + hi[d]);
    std::vector<std::pair<std::size_t, std::size_t>> next;
    for (const auto& [b, e] : ranges) {
      const auto it = std::partition(idx.begin() + static_cast<std::ptrdiff_t>(b),
                                     idx.begin() + static_cast<std::ptrdiff_t>(e),
                                     [&](std::size_t i) { return coord(i, d) < mid; });
      const std::size_t m = static_cast<std::size_t>(it - idx.begin());
      if (m > b) next.emplace_back(b, m);
      if (e > m) next.emplace_back(m, e);
    }
    ranges = std::move(next);
  }
  if (ranges.size() < 2) {
    out.emplace_back(begin, end);
    return;
  }
  for (const auto& [b, e] : ranges) split_points(pts, idx, b, e, depth + 1, out);
}

}  // namespace

std::vector<Vec3> tree_velocities(const SegmentBatch& b, std::span<const Vec3> points, KernelCutoffs cut,
                                  const TreecodeParams& prm) {
  if (!(prm.theta > 0.0 && prm.theta < 1.0) || prm.degree < 1 || prm.degree > 30 || prm.leaf < 1)
    throw std::invalid_argument("tree_velocities: theta must be in (0, 1), degree in 1..30, leaf >= 1");
  const Tree tree(b, cut, prm);
  std::vector<Vec3> out(points.size());
  std::vector<std::size_t> idx(points.size());
  for (std::size_t q = 0; q < idx.size(); ++q) idx[q] = q;
  std::vector<std::pair<std::size_t, std::size_t>> batches;
  if (!points.empty()) split_points(points, idx, 0, idx.size(), 0, batches);
  // Work per batch: a point's sum costs at least a few thousand kernel
  // evaluations (near field plus proxies) once there are more than about
  // 2e4 segments; counted as kBatch x min(segments, 2e4).
  VLMFIG_PARALLEL_FOR(static_cast<double>(kBatch) * std::min(static_cast<double>(b.size()), 2.0e4))
  for (std::size_t t = 0; t < batches.size(); ++t) {
    const auto [b0, b1] = batches[t];
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (std::size_t k = b0; k < b1; ++k) {
      const Vec3 p = points[idx[k]];
      lo[0] = std::min(lo[0], p.x);
      hi[0] = std::max(hi[0], p.x);
      lo[1] = std::min(lo[1], p.y);
      hi[1] = std::max(hi[1], p.y);
      lo[2] = std::min(lo[2], p.z);
      hi[2] = std::max(hi[2], p.z);
    }
    const Vec3 bc{0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
    double rb = 0.0;
    for (std::size_t k = b0; k < b1; ++k) {
      const Vec3 d = points[idx[k]] - bc;
      rb = std::max(rb, std::sqrt(dot(d, d)));
    }
    tree.velocities(points, &idx[b0], b1 - b0, bc, rb, out.data());
  }
  return out;
}

double& min_pairs() noexcept {
  static double v = kTreecodeMinPairs;
  return v;
}

bool use_treecode(std::size_t points, std::size_t segments, double core2) noexcept {
  return tree_flag() && core2 == 0.0 && static_cast<double>(points) * static_cast<double>(segments) >= min_pairs();
}

void set_treecode_min_pairs(double pairs) noexcept { min_pairs() = pairs; }
double treecode_min_pairs() noexcept { return min_pairs(); }

void set_treecode(bool on) noexcept { tree_flag() = on; }
bool treecode() noexcept { return tree_flag(); }

}  // namespace vlmfig
