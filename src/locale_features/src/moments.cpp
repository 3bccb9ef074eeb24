#include "locale_features/moments.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace locale_features
{
namespace
{
constexpr int kNarrowSpan = 128;  // sensed regions up to this many columns take the 16-bit path
}  // namespace

Moments computeMoments(const locale_core::HimmGrid& grid, Centroid centroid)
{
  Moments out;
  const int w = grid.width(), h = grid.height();
  const uint8_t* cells = grid.cells().data();
  // The sensed region's bounding box: sums run relative to its corner, in exact integers, so a
  // translated map gives bit-identical moments.
  int x0 = w, x1 = -1, y0 = h, y1 = -1;
  std::vector<uint8_t> columns(static_cast<size_t>(w), 0);  // OR of all rows: which columns were sensed
  for (int y = 0; y < h; ++y)
  {
    const uint8_t* row = cells + static_cast<size_t>(y) * w;
    uint8_t any = 0;
    for (int x = 0; x < w; ++x)
    {
      columns[x] |= row[x];
      any |= row[x];
    }
    if (any)
    {
      y0 = std::min(y0, y);
      y1 = y;
    }
  }
  for (int x = 0; x < w; ++x)
    if (columns[x])
    {
      x0 = std::min(x0, x);
      x1 = x;
    }
  // One pass: per row the exact sums of v dx^p (p <= 3) and of the sensed mask, then the row's dy powers.
  int64_t M[4][4] = {}, b00 = 0, b10 = 0, b01 = 0;
  const int span = x1 - x0 + 1;
  auto add_row = [&](int y, int64_t s0, int64_t s1, int64_t s2, int64_t s3, int64_t c0, int64_t c1) {
    const int64_t dy = y - y0, dy2 = dy * dy, dy3 = dy2 * dy;
    M[0][0] += s0;
    M[1][0] += s1;
    M[2][0] += s2;
    M[3][0] += s3;
    M[0][1] += s0 * dy;
    M[1][1] += s1 * dy;
    M[2][1] += s2 * dy;
    M[0][2] += s0 * dy2;
    M[1][2] += s1 * dy2;
    M[0][3] += s0 * dy3;
    b00 += c0;
    b10 += c1;
    b01 += c0 * dy;
  };
  if (span <= kNarrowSpan)
  {
    // 16-bit operands, 32-bit row sums (15 * sum dx^3 < 2^31 for dx < 128): the compiler turns these
    // dot products into SSE2 multiply-adds. Exact all the same.
    alignas(16) int16_t v[kNarrowSpan], dx[kNarrowSpan], dx2[kNarrowSpan], vdx[kNarrowSpan], mask[kNarrowSpan];
    for (int x = 0; x < span; ++x)
    {
      dx[x] = static_cast<int16_t>(x);
      dx2[x] = static_cast<int16_t>(x * x);
    }
    for (int y = y0; y <= y1; ++y)
    {
      const uint8_t* row = cells + static_cast<size_t>(y) * w + x0;
      for (int x = 0; x < span; ++x)
      {
        v[x] = row[x];
        vdx[x] = static_cast<int16_t>(v[x] * dx[x]);
        mask[x] = row[x] != 0;
      }
      int32_t s0 = 0, s1 = 0, s2 = 0, s3 = 0, c0 = 0, c1 = 0;
      for (int x = 0; x < span; ++x)
      {
        s0 += v[x];
        s1 += v[x] * dx[x];
        s2 += v[x] * dx2[x];
        s3 += vdx[x] * dx2[x];
        c0 += mask[x];
        c1 += mask[x] * dx[x];
      }
      add_row(y, s0, s1, s2, s3, c0, c1);
    }
  }
  else
    for (int y = y0; y <= y1; ++y)
    {
      const uint8_t* row = cells + static_cast<size_t>(y) * w;
      int64_t s0 = 0, s1 = 0, s2 = 0, s3 = 0, c0 = 0, c1 = 0;
      for (int x = x0; x <= x1; ++x)
      {
        const int64_t v = row[x], d = x - x0, sensed = v != 0;
        s0 += v;
        s1 += v * d;
        s2 += v * d * d;
        s3 += v * d * d * d;
        c0 += sensed;
        c1 += sensed * d;
      }
      add_row(y, s0, s1, s2, s3, c0, c1);
    }
  const double m00 = static_cast<double>(M[0][0]);
  const double cx = centroid == Centroid::kSensedMask ? double(b10) / double(b00) : double(M[1][0]) / m00;
  const double cy = centroid == Centroid::kSensedMask ? double(b01) / double(b00) : double(M[0][1]) / m00;

  // Moments about another point (a, b) from the exact relative ones, by the binomial expansion.
  static const double binomial[4][4] = { { 1, 0, 0, 0 }, { 1, 1, 0, 0 }, { 1, 2, 1, 0 }, { 1, 3, 3, 1 } };
  auto shifted = [&](double a, double b, double (*target)[4]) {
    const double pa[4] = { 1.0, -a, a * a, -a * a * a }, pb[4] = { 1.0, -b, b * b, -b * b * b };
    for (int p = 0; p <= 3; ++p)
      for (int q = 0; p + q <= 3; ++q)
      {
        double sum = 0.0;
        for (int r = 0; r <= p; ++r)
          for (int t = 0; t <= q; ++t)
            sum += binomial[p][r] * binomial[q][t] * pa[p - r] * pb[q - t] * double(M[r][t]);
        target[p][q] = sum;
      }
  };
  shifted(cx, cy, out.mu);
  shifted(-static_cast<double>(x0), -static_cast<double>(y0), out.m);  // about the grid's cell (0, 0)
  out.centroid_x = x0 + cx;
  out.centroid_y = y0 + cy;
  out.sensed_cells = static_cast<double>(b00);
  return out;
}

std::array<double, 7> huInvariants(const Moments& mo)
{
  std::array<double, 7> phi{};
  if (mo.empty())
    return phi;
  const double m00 = mo.mu[0][0];
  auto eta = [&](int p, int q) { return mo.mu[p][q] / std::pow(m00, 1.0 + 0.5 * (p + q)); };
  const double n20 = eta(2, 0), n02 = eta(0, 2), n11 = eta(1, 1);
  const double n30 = eta(3, 0), n03 = eta(0, 3), n21 = eta(2, 1), n12 = eta(1, 2);
  const double a = n30 + n12, b = n21 + n03;
  phi[0] = n20 + n02;
  phi[1] = (n20 - n02) * (n20 - n02) + 4 * n11 * n11;
  phi[2] = (n30 - 3 * n12) * (n30 - 3 * n12) + (3 * n21 - n03) * (3 * n21 - n03);
  phi[3] = a * a + b * b;
  phi[4] = (n30 - 3 * n12) * a * (a * a - 3 * b * b) + (3 * n21 - n03) * b * (3 * a * a - b * b);
  phi[5] = (n20 - n02) * (a * a - b * b) + 4 * n11 * a * b;
  phi[6] = (3 * n21 - n03) * a * (a * a - 3 * b * b) - (n30 - 3 * n12) * b * (3 * a * a - b * b);
  return phi;
}

}  // namespace locale_features
