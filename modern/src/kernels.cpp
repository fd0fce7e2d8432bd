// kernels.cpp - see kernels.hpp for the formula and its source.
#include "vlmfig/kernels.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#endif

namespace vlmfig {

double pow_half(double x) noexcept {
  // Zeros, negatives, subnormals, infinities and NaN: pow's own rules
  // (pow(-0, .5) = +0 where sqrt(-0) = -0).
  if (!(x >= std::numeric_limits<double>::min() && x <= std::numeric_limits<double>::max())) return std::pow(x, 0.5);
  const double s = std::sqrt(x);
  // The remainder r = x - s^2 (exact with an FMA: Boldo & Daumas, the
  // remainder of a correctly rounded square root is representable; here
  // from Dekker's exact product, without an FMA instruction in the default
  // build): the exact root is s + d with d = r / (2 s) to a relative 1e-16.
  const double c = 134217729.0 * s;  // Veltkamp split, 2^27 + 1
  const double hi = c - (c - s), lo = s - hi;
  const double p = s * s;
  const double err = ((hi * hi - p) + 2.0 * hi * lo) + lo * lo;  // s^2 - p exactly
  const double r = (x - p) - err;                               // x - p exact (Sterbenz)
  // ulp(s) = 2^(exponent of s - 52), s being normal.
  const double ulp = std::bit_cast<double>(std::bit_cast<std::uint64_t>(s) & 0x7ff0000000000000ull) * 0x1p-52;
  if (std::fabs(r) < kPowHalfWindow * 2.0 * s * ulp) return s;
  return std::pow(x, 0.5);
}

namespace {
// SMAG: (x**2 + y**2 + z**2)**.5 with a real exponent (gfortran calls pow):
// pow_half gives pow's result to the bit.
double magnitude(Vec3 v) noexcept { return pow_half(v.x * v.x + v.y * v.y + v.z * v.z); }
}  // namespace

Vec3 segment_velocity(const Segment& s, Vec3 p, KernelCutoffs cut) noexcept {
  const Vec3 r0 = s.b - s.a;
  const Vec3 r1 = p - s.a;
  const Vec3 r2 = p - s.b;
  const Vec3 rc = cross(r1, r2);
  const double r1mag = magnitude(r1);
  const double r2mag = magnitude(r2);
  const double rcmag = magnitude(rc);
  // FACTOR
  const double r0mag = cut.relative ? magnitude(r0) : 1.0;
  if (!(rcmag > (cut.relative ? cut.cross * r1mag * r2mag : cut.cross))) return {};
  const double rc2 = rcmag * rcmag;
  const Vec3 fac1{rc.x / rc2, rc.y / rc2, rc.z / rc2};
  double fac2 = 0.0;
  const double rad = cut.relative ? cut.radius * r0mag : cut.radius;
  if (std::fabs(r1mag) > rad) fac2 = dot(r0, r1) / r1mag;
  if (std::fabs(r2mag) > rad) fac2 = fac2 - dot(r0, r2) / r2mag;
  const double pi = std::numbers::pi;
  return {0.25 * fac2 * fac1.x / pi, 0.25 * fac2 * fac1.y / pi, 0.25 * fac2 * fac1.z / pi};
}

Vec3 semi_infinite_velocity(Vec3 start, Vec3 dir, Vec3 p, KernelCutoffs cut) noexcept {
  // Limit of segment_velocity for B = start + L dir, L -> infinity:
  // r0/|r0| -> dir, r1 x r2 / L -> r1 x (-dir)... written directly:
  //   v = 1/(4 pi) * (dir x r1)/|dir x r1|^2 * (1 + dir.r1/|r1|)
  const Vec3 r1 = p - start;
  const Vec3 c = cross(dir, r1);
  const double cmag = magnitude(c);
  const double r1mag = magnitude(r1);
  if (!(cmag > (cut.relative ? cut.cross * r1mag : cut.cross))) return {};
  double f = 1.0;
  if (r1mag > (cut.relative ? 0.0 : cut.radius)) f += dot(dir, r1) / r1mag;
  const double k = 0.25 * f / (std::numbers::pi * cmag * cmag);
  return k * c;
}

}  // namespace vlmfig

// ---- Reference fast path -------------------------------------------------

namespace vlmfig {

void SegmentBatch::push(const Segment& s, double strength) {
  ax.push_back(s.a.x);
  ay.push_back(s.a.y);
  az.push_back(s.a.z);
  bx.push_back(s.b.x);
  by.push_back(s.b.y);
  bz.push_back(s.b.z);
  g.push_back(strength);
}

void SegmentBatch::clear() noexcept {
  for (auto* v : {&ax, &ay, &az, &bx, &by, &bz, &g}) v->clear();
}

namespace {
// Portable body: one segment at a time, in order.
Vec3 batch_kernel(const double* __restrict ax, const double* __restrict ay, const double* __restrict az,
                  const double* __restrict bx, const double* __restrict by, const double* __restrict bz,
                  const double* __restrict g, std::size_t n, double px, double py, double pz, double radius,
                  double cross2, double core2, bool relative) noexcept {
  const double radius2 = radius * radius;
  double vx = 0.0, vy = 0.0, vz = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const double r0x = bx[j] - ax[j], r0y = by[j] - ay[j], r0z = bz[j] - az[j];
    const double r1x = px - ax[j], r1y = py - ay[j], r1z = pz - az[j];
    const double r2x = px - bx[j], r2y = py - by[j], r2z = pz - bz[j];
    const double cx = r1y * r2z - r2y * r1z;
    const double cy = r2x * r1z - r1x * r2z;
    const double cz = r1x * r2y - r2x * r1y;
    const double c2 = cx * cx + cy * cy + cz * cz;
    const double r1s = r1x * r1x + r1y * r1y + r1z * r1z;
    const double r2s = r2x * r2x + r2y * r2y + r2z * r2z;
    if (!(c2 > (relative ? cross2 * r1s * r2s : cross2))) continue;
    const double r1m = std::sqrt(r1s);
    const double r2m = std::sqrt(r2s);
    const double r0s = r0x * r0x + r0y * r0y + r0z * r0z;
    // |r1| > radius |r0| compared squared (no third root).
    const bool in1 = relative ? r1s > radius2 * r0s : r1m > radius;
    const bool in2 = relative ? r2s > radius2 * r0s : r2m > radius;
    // r0.r1/|r1| - r0.r2/|r2| = (r0.r1 |r2| - r0.r2 |r1|) / (|r1| |r2|): the two
    // quotients and the final one in a single division. |r1| |r2| > 0 here,
    // since c2 > 0 and c2 <= |r1|^2 |r2|^2.
    double f = 0.0;
    if (in1) f = (r0x * r1x + r0y * r1y + r0z * r1z) * r2m;
    if (in2) f -= (r0x * r2x + r0y * r2y + r0z * r2z) * r1m;
    const double k = g[j] * f / (r1m * r2m * (c2 + core2 * r0s));
    vx += k * cx;
    vy += k * cy;
    vz += k * cz;
  }
  return {vx, vy, vz};
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define VLMFIG_HAVE_AVX512_KERNEL 1
// AVX-512 body: 8 segments per step (lane j % 8), fused multiply-adds,
// masked divisions (inactive lanes are not divided; maskz_sqrt with a full
// mask avoids GCC 12's -Wuninitialized in _mm512_sqrt_pd), lanes summed at the
// end in a fixed order. Chosen at run time when the CPU has AVX-512F.
struct Block {
  __m512d kx, ky, kz;  // k * (r1 x r2) per lane (0 for inactive lanes)
};

__attribute__((target("avx512f"), always_inline)) inline Block block_avx512(
    const double* __restrict ax, const double* __restrict ay, const double* __restrict az,
    const double* __restrict bx, const double* __restrict by, const double* __restrict bz,
    const double* __restrict g, __mmask8 m, __m512d PX, __m512d PY, __m512d PZ, __m512d RAD, __m512d CR2,
    __m512d CO2, bool relative) noexcept {
  const __m512d Ax = _mm512_maskz_loadu_pd(m, ax), Ay = _mm512_maskz_loadu_pd(m, ay),
                Az = _mm512_maskz_loadu_pd(m, az);
  const __m512d Bx = _mm512_maskz_loadu_pd(m, bx), By = _mm512_maskz_loadu_pd(m, by),
                Bz = _mm512_maskz_loadu_pd(m, bz);
  const __m512d G = _mm512_maskz_loadu_pd(m, g);
  const __m512d r0x = _mm512_sub_pd(Bx, Ax), r0y = _mm512_sub_pd(By, Ay), r0z = _mm512_sub_pd(Bz, Az);
  const __m512d r1x = _mm512_sub_pd(PX, Ax), r1y = _mm512_sub_pd(PY, Ay), r1z = _mm512_sub_pd(PZ, Az);
  const __m512d r2x = _mm512_sub_pd(PX, Bx), r2y = _mm512_sub_pd(PY, By), r2z = _mm512_sub_pd(PZ, Bz);
  const __m512d cx = _mm512_fmsub_pd(r1y, r2z, _mm512_mul_pd(r2y, r1z));
  const __m512d cy = _mm512_fmsub_pd(r2x, r1z, _mm512_mul_pd(r1x, r2z));
  const __m512d cz = _mm512_fmsub_pd(r1x, r2y, _mm512_mul_pd(r2x, r1y));
  const __m512d c2 = _mm512_fmadd_pd(cz, cz, _mm512_fmadd_pd(cy, cy, _mm512_mul_pd(cx, cx)));
  const __mmask8 full = static_cast<__mmask8>(0xFF);
  const __m512d r1s = _mm512_fmadd_pd(r1z, r1z, _mm512_fmadd_pd(r1y, r1y, _mm512_mul_pd(r1x, r1x)));
  const __m512d r2s = _mm512_fmadd_pd(r2z, r2z, _mm512_fmadd_pd(r2y, r2y, _mm512_mul_pd(r2x, r2x)));
  const __m512d r1m = _mm512_maskz_sqrt_pd(full, r1s);
  const __m512d r2m = _mm512_maskz_sqrt_pd(full, r2s);
  const __m512d d1 = _mm512_fmadd_pd(r0z, r1z, _mm512_fmadd_pd(r0y, r1y, _mm512_mul_pd(r0x, r1x)));
  const __m512d d2 = _mm512_fmadd_pd(r0z, r2z, _mm512_fmadd_pd(r0y, r2y, _mm512_mul_pd(r0x, r2x)));
  const __m512d r0s = _mm512_fmadd_pd(r0z, r0z, _mm512_fmadd_pd(r0y, r0y, _mm512_mul_pd(r0x, r0x)));
  const __m512d cr2 = relative ? _mm512_mul_pd(CR2, _mm512_mul_pd(r1s, r2s)) : CR2;
  // Relative cut-off |r1| > radius |r0| compared squared (RAD holds radius^2 then).
  const __m512d rad2 = relative ? _mm512_mul_pd(RAD, r0s) : RAD;
  const __mmask8 in1 = _mm512_cmp_pd_mask(relative ? r1s : r1m, rad2, _CMP_GT_OQ);
  const __mmask8 in2 = _mm512_cmp_pd_mask(relative ? r2s : r2m, rad2, _CMP_GT_OQ);
  const __mmask8 on = static_cast<__mmask8>(_mm512_cmp_pd_mask(c2, cr2, _CMP_GT_OQ) & m);
  // d1/|r1| - d2/|r2| = (d1 |r2| - d2 |r1|) / (|r1| |r2|): one division a lane
  // (the unit that divides also takes the roots: it bounds the kernel).
  const __m512d num = _mm512_sub_pd(_mm512_maskz_mul_pd(in1, d1, r2m), _mm512_maskz_mul_pd(in2, d2, r1m));
  const __m512d k = _mm512_maskz_div_pd(on, _mm512_mul_pd(G, num),
                                        _mm512_mul_pd(_mm512_mul_pd(r1m, r2m), _mm512_fmadd_pd(CO2, r0s, c2)));
  return {_mm512_mul_pd(k, cx), _mm512_mul_pd(k, cy), _mm512_mul_pd(k, cz)};
}

// The radius threshold block_avx512 compares with: |r1| > radius (absolute)
// or, relative, |r1|^2 > radius^2 |r0|^2 (so RAD holds radius^2 then).
double radius_threshold(double radius, bool relative) noexcept { return relative ? radius * radius : radius; }

__mmask8 tail_mask(std::size_t left) noexcept {
  return left >= 8 ? static_cast<__mmask8>(0xFF) : static_cast<__mmask8>((1u << left) - 1u);
}

__attribute__((target("avx512f"))) Vec3 batch_kernel_avx512(
    const double* __restrict ax, const double* __restrict ay, const double* __restrict az,
    const double* __restrict bx, const double* __restrict by, const double* __restrict bz,
    const double* __restrict g, std::size_t n, double px, double py, double pz, double radius, double cross2,
    double core2, bool relative) noexcept {
  const __m512d PX = _mm512_set1_pd(px), PY = _mm512_set1_pd(py), PZ = _mm512_set1_pd(pz);
  const __m512d RAD = _mm512_set1_pd(radius_threshold(radius, relative)), CR2 = _mm512_set1_pd(cross2),
                CO2 = _mm512_set1_pd(core2);
  __m512d sx = _mm512_setzero_pd(), sy = _mm512_setzero_pd(), sz = _mm512_setzero_pd();
  for (std::size_t j = 0; j < n; j += 8) {
    const Block b = block_avx512(ax + j, ay + j, az + j, bx + j, by + j, bz + j, g + j, tail_mask(n - j), PX, PY,
                                 PZ, RAD, CR2, CO2, relative);
    sx = _mm512_add_pd(sx, b.kx);
    sy = _mm512_add_pd(sy, b.ky);
    sz = _mm512_add_pd(sz, b.kz);
  }
  alignas(64) double lx[8], ly[8], lz[8];
  _mm512_store_pd(lx, sx);
  _mm512_store_pd(ly, sy);
  _mm512_store_pd(lz, sz);
  Vec3 v{};
  for (int l = 0; l < 8; ++l) v += Vec3{lx[l], ly[l], lz[l]};
  return v;
}

__attribute__((target("avx512f"))) void each_normal_kernel_avx512(
    const double* __restrict ax, const double* __restrict ay, const double* __restrict az,
    const double* __restrict bx, const double* __restrict by, const double* __restrict bz,
    const double* __restrict g, std::size_t n, double px, double py, double pz, double nx, double ny, double nz,
    double radius, double cross2, bool relative, double* __restrict out) noexcept {
  const __m512d PX = _mm512_set1_pd(px), PY = _mm512_set1_pd(py), PZ = _mm512_set1_pd(pz);
  const __m512d RAD = _mm512_set1_pd(radius_threshold(radius, relative)), CR2 = _mm512_set1_pd(cross2),
                CO2 = _mm512_setzero_pd();
  const __m512d S = _mm512_set1_pd(0.25 / std::numbers::pi);
  const __m512d NX = _mm512_set1_pd(nx), NY = _mm512_set1_pd(ny), NZ = _mm512_set1_pd(nz);
  for (std::size_t j = 0; j < n; j += 8) {
    const __mmask8 m = tail_mask(n - j);
    const Block b =
        block_avx512(ax + j, ay + j, az + j, bx + j, by + j, bz + j, g + j, m, PX, PY, PZ, RAD, CR2, CO2, relative);
    const __m512d vn = _mm512_fmadd_pd(NZ, b.kz, _mm512_fmadd_pd(NY, b.ky, _mm512_mul_pd(NX, b.kx)));
    _mm512_mask_storeu_pd(out + j, m, _mm512_mul_pd(S, vn));
  }
}
#endif

bool& simd_flag() noexcept {
#ifdef VLMFIG_HAVE_AVX512_KERNEL
  static bool on = __builtin_cpu_supports("avx512f");
#else
  static bool on = false;
#endif
  return on;
}
}  // namespace

bool simd_kernels_available() noexcept {
#ifdef VLMFIG_HAVE_AVX512_KERNEL
  return __builtin_cpu_supports("avx512f");
#else
  return false;
#endif
}

void set_simd_kernels(bool on) noexcept { simd_flag() = on && simd_kernels_available(); }
bool simd_kernels() noexcept { return simd_flag(); }

Vec3 batch_velocity(const SegmentBatch& b, std::size_t begin, std::size_t end, Vec3 p, KernelCutoffs cut,
                    double core2) noexcept {
  if (end <= begin) return {};
  const double cross2 = cut.cross * cut.cross;
  Vec3 v;
#ifdef VLMFIG_HAVE_AVX512_KERNEL
  if (simd_flag())
    v = batch_kernel_avx512(b.ax.data() + begin, b.ay.data() + begin, b.az.data() + begin, b.bx.data() + begin,
                            b.by.data() + begin, b.bz.data() + begin, b.g.data() + begin, end - begin, p.x, p.y,
                            p.z, cut.radius, cross2, core2, cut.relative);
  else
#endif
    v = batch_kernel(b.ax.data() + begin, b.ay.data() + begin, b.az.data() + begin, b.bx.data() + begin,
                     b.by.data() + begin, b.bz.data() + begin, b.g.data() + begin, end - begin, p.x, p.y, p.z,
                     cut.radius, cross2, core2, cut.relative);
  constexpr double inv4pi = 0.25 / std::numbers::pi;
  return {inv4pi * v.x, inv4pi * v.y, inv4pi * v.z};
}

void batch_each_normal(const SegmentBatch& b, std::size_t begin, std::size_t end, Vec3 p, Vec3 n, KernelCutoffs cut,
                       std::vector<double>& out) {
  out.resize(end > begin ? end - begin : 0);
  if (end <= begin) return;
#ifdef VLMFIG_HAVE_AVX512_KERNEL
  if (simd_flag()) {
    each_normal_kernel_avx512(b.ax.data() + begin, b.ay.data() + begin, b.az.data() + begin, b.bx.data() + begin,
                              b.by.data() + begin, b.bz.data() + begin, b.g.data() + begin, end - begin, p.x, p.y,
                              p.z, n.x, n.y, n.z, cut.radius, cut.cross * cut.cross, cut.relative, out.data());
    return;
  }
#endif
  for (std::size_t j = begin; j < end; ++j) out[j - begin] = dot(n, batch_velocity(b, j, j + 1, p, cut));
}

Vec3 semi_infinite_velocity_cored(Vec3 start, Vec3 dir, Vec3 p, KernelCutoffs cut, double core2) noexcept {
  const Vec3 r1 = p - start;
  const Vec3 c = cross(dir, r1);
  const double c2 = dot(c, c);
  const double r1s = dot(r1, r1);
  if (!(c2 > (cut.relative ? cut.cross * cut.cross * r1s : cut.cross * cut.cross))) return {};
  const double r1mag = std::sqrt(r1s);
  double f = 1.0;
  if (r1mag > (cut.relative ? 0.0 : cut.radius)) f += dot(dir, r1) / r1mag;
  const double k = 0.25 * f / (std::numbers::pi * (c2 + core2));
  return k * c;
}

}  // namespace vlmfig
