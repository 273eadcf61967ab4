// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkCurvilinearTrilinearCell.h
 * @brief  One hexahedral cell of a structured grid as a trilinear map, and its inverse.
 *
 * Internal header of CurvilinearVolume::RayCast (no OpenGL, no VTK objects). A cell maps
 * parametric coordinates r = (u, v, w) in [0,1]^3 to world space by trilinear interpolation
 * of its eight corners. Corners are numbered in binary order, corner (a, b, c) having index
 * a + 2b + 4c (not VTK's hexahedron order), so that the map can be stored as the polynomial
 *   X(u,v,w) = c0 + c1 u + c2 v + c3 w + c4 uv + c5 uw + c6 vw + c7 uvw,
 * which makes evaluation, the Jacobian and the scalar gradient a handful of fused
 * multiply-adds. All coordinates are relative to a local origin so that grids far from the
 * world origin keep their precision.
 */
#ifndef vtkCurvilinearTrilinearCell_h
#define vtkCurvilinearTrilinearCell_h

#include <algorithm>
#include <cmath>

namespace vtkCurvilinear
{

struct Vec3
{
  double Data[3] = { 0.0, 0.0, 0.0 };

  Vec3() = default;
  Vec3(double x, double y, double z)
    : Data{ x, y, z }
  {
  }
  double operator[](int a) const { return this->Data[a]; }
  double& operator[](int a) { return this->Data[a]; }
};

inline Vec3 operator+(const Vec3& a, const Vec3& b)
{
  return { a[0] + b[0], a[1] + b[1], a[2] + b[2] };
}
inline Vec3 operator-(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
inline Vec3 operator*(double s, const Vec3& a)
{
  return { s * a[0], s * a[1], s * a[2] };
}
inline double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
inline double Norm(const Vec3& a)
{
  return std::sqrt(Dot(a, a));
}
inline double MaxAbs(const Vec3& a)
{
  return std::max(std::fabs(a[0]), std::max(std::fabs(a[1]), std::fabs(a[2])));
}
inline Vec3 Normalized(const Vec3& a)
{
  const double n = Norm(a);
  return n > 0.0 ? (1.0 / n) * a : a;
}

/// 3x3 matrix stored by columns: Col[a] is the derivative of X along parametric axis a.
struct Mat3
{
  Vec3 Col[3];

  Vec3 operator*(const Vec3& v) const { return v[0] * Col[0] + v[1] * Col[1] + v[2] * Col[2]; }
  /// Transpose times vector.
  Vec3 TransposeTimes(const Vec3& v) const
  {
    return { Dot(Col[0], v), Dot(Col[1], v), Dot(Col[2], v) };
  }
  double Determinant() const { return Dot(Col[0], Cross(Col[1], Col[2])); }
};

/**
 * Inverse of a 3x3 matrix through its adjugate. Returns false when the matrix is
 * singular relative to the size of its columns (a collapsed or flat cell there).
 */
inline bool Invert(const Mat3& m, Mat3& inverse)
{
  const Vec3 r0 = Cross(m.Col[1], m.Col[2]);
  const Vec3 r1 = Cross(m.Col[2], m.Col[0]);
  const Vec3 r2 = Cross(m.Col[0], m.Col[1]);
  const double det = Dot(m.Col[0], r0);
  // |det| > 1e-13 |c0| |c1| |c2|, squared (no square roots on this hot path) unless the
  // squares leave the range of doubles.
  const double scale2 = Dot(m.Col[0], m.Col[0]) * Dot(m.Col[1], m.Col[1]) * Dot(m.Col[2], m.Col[2]);
  const double det2 = det * det;
  if (det2 > 0.0 && det2 < HUGE_VAL && scale2 > 0.0 && scale2 < HUGE_VAL)
  {
    if (!(det2 > 1e-26 * scale2))
    {
      return false;
    }
  }
  else if (!(std::fabs(det) > 1e-13 * Norm(m.Col[0]) * Norm(m.Col[1]) * Norm(m.Col[2])))
  {
    return false;
  }
  const double s = 1.0 / det;
  // Rows of the inverse are r0, r1, r2 scaled; store as columns of the result.
  inverse.Col[0] = { s * r0[0], s * r1[0], s * r2[0] };
  inverse.Col[1] = { s * r0[1], s * r1[1], s * r2[1] };
  inverse.Col[2] = { s * r0[2], s * r1[2], s * r2[2] };
  return true;
}

/// Trilinear polynomial coefficients of a scalar over a cell (same layout as the geometry).
struct TrilinearScalar
{
  double C[8];

  void SetCorners(const double v[8])
  {
    C[0] = v[0];
    C[1] = v[1] - v[0];
    C[2] = v[2] - v[0];
    C[3] = v[4] - v[0];
    C[4] = v[3] - v[2] - v[1] + v[0];
    C[5] = v[5] - v[4] - v[1] + v[0];
    C[6] = v[6] - v[4] - v[2] + v[0];
    C[7] = v[7] - v[6] - v[5] - v[3] + v[4] + v[2] + v[1] - v[0];
  }
  double Evaluate(const Vec3& r) const
  {
    const double u = r[0], v = r[1], w = r[2];
    return C[0] + u * (C[1] + v * (C[4] + w * C[7]) + w * C[5]) + v * (C[2] + w * C[6]) + w * C[3];
  }
  /// Derivatives with respect to u, v, w.
  Vec3 ParametricGradient(const Vec3& r) const
  {
    const double u = r[0], v = r[1], w = r[2];
    return { C[1] + v * C[4] + w * (C[5] + v * C[7]), C[2] + u * C[4] + w * (C[6] + u * C[7]),
      C[3] + u * C[5] + v * (C[6] + u * C[7]) };
  }
};

/// The geometry of one cell: corner positions as a trilinear polynomial.
struct TrilinearGeometry
{
  Vec3 C[8];

  void SetCorners(const Vec3 x[8])
  {
    C[0] = x[0];
    C[1] = x[1] - x[0];
    C[2] = x[2] - x[0];
    C[3] = x[4] - x[0];
    C[4] = x[3] - x[2] - x[1] + x[0];
    C[5] = x[5] - x[4] - x[1] + x[0];
    C[6] = x[6] - x[4] - x[2] + x[0];
    C[7] = x[7] - x[6] - x[5] - x[3] + x[4] + x[2] + x[1] - x[0];
  }
  Vec3 Evaluate(const Vec3& r) const
  {
    const double u = r[0], v = r[1], w = r[2];
    const double uv = u * v, uw = u * w, vw = v * w, uvw = uv * w;
    return { C[0][0] + u * C[1][0] + v * C[2][0] + w * C[3][0] + uv * C[4][0] + uw * C[5][0] +
        vw * C[6][0] + uvw * C[7][0],
      C[0][1] + u * C[1][1] + v * C[2][1] + w * C[3][1] + uv * C[4][1] + uw * C[5][1] +
        vw * C[6][1] + uvw * C[7][1],
      C[0][2] + u * C[1][2] + v * C[2][2] + w * C[3][2] + uv * C[4][2] + uw * C[5][2] +
        vw * C[6][2] + uvw * C[7][2] };
  }
  Mat3 Jacobian(const Vec3& r) const
  {
    const double u = r[0], v = r[1], w = r[2];
    Mat3 j;
    j.Col[0] = C[1] + v * C[4] + w * C[5] + (v * w) * C[7];
    j.Col[1] = C[2] + u * C[4] + w * C[6] + (u * w) * C[7];
    j.Col[2] = C[3] + u * C[5] + v * C[6] + (u * v) * C[7];
    return j;
  }
  /// A length typical of the cell, for relative tolerances.
  double Size() const { return MaxAbs(C[1]) + MaxAbs(C[2]) + MaxAbs(C[3]); }
};

/// The world gradient of a cell's scalar at parametric r: the parametric gradient through
/// the inverse Jacobian there (zero where the Jacobian is singular).
inline Vec3 WorldGradient(
  const TrilinearGeometry& geometry, const TrilinearScalar& scalar, const Vec3& r)
{
  Mat3 inverse;
  return Invert(geometry.Jacobian(r), inverse)
    ? inverse.TransposeTimes(scalar.ParametricGradient(r))
    : Vec3();
}

/**
 * Parametric tolerance for "inside the cell": points on a shared face belong to both, and
 * a point this close outside a cell takes the value of the trilinear extension, a
 * difference of 1e-6 of the cell's value range (far below what an 8-bit image shows).
 */
constexpr double InsideTolerance = 1e-6;

/**
 * Parametric step below which the chord iterations of the cell walk have converged: the
 * error left is a fraction of it, a few 1e-7 of a cell, which moves a sample's value by as
 * little as the inside tolerance does.
 */
constexpr double ChordTolerance = 1e-6;

inline bool IsInside(const Vec3& r, double tolerance = InsideTolerance)
{
  return r[0] >= -tolerance && r[0] <= 1.0 + tolerance && r[1] >= -tolerance &&
    r[1] <= 1.0 + tolerance && r[2] >= -tolerance && r[2] <= 1.0 + tolerance;
}

inline Vec3 Clamped(const Vec3& r)
{
  return { std::min(1.0, std::max(0.0, r[0])), std::min(1.0, std::max(0.0, r[1])),
    std::min(1.0, std::max(0.0, r[2])) };
}

/**
 * Solves X(r) = p by Newton's method from the start value in r. Robust on degenerate cells:
 * where the Jacobian is singular (collapsed edges, zero-volume corners) it takes a
 * Levenberg-Marquardt step instead, and steps that increase the residual are halved.
 * Returns true when the iteration converged (the residual is negligible against the cell
 * size); r then holds the parametric coordinates, which may lie outside [0,1]^3 when p is
 * outside the cell (useful to know which neighbour to try next). On return the inverse
 * Jacobian at r is in inverseJacobian when hasInverse is set.
 */
inline bool InverseMap(const TrilinearGeometry& cell, const Vec3& p, Vec3& r, Mat3& inverseJacobian,
  bool& hasInverse, int maxIterations = 16)
{
  const double tolerance = 1e-12 * cell.Size() + 1e-300;
  Vec3 residual = cell.Evaluate(r) - p;
  double residualNorm = MaxAbs(residual);
  hasInverse = false;
  for (int iteration = 0; iteration < maxIterations; ++iteration)
  {
    const Mat3 j = cell.Jacobian(r);
    Vec3 step;
    hasInverse = Invert(j, inverseJacobian);
    if (hasInverse)
    {
      step = inverseJacobian * residual;
    }
    else
    {
      // Levenberg-Marquardt: (J^T J + lambda I) step = J^T residual.
      const Vec3 g = j.TransposeTimes(residual);
      Mat3 normal;
      for (int a = 0; a < 3; ++a)
      {
        normal.Col[a] = j.TransposeTimes(j.Col[a]);
      }
      const double lambda =
        1e-6 * (Dot(j.Col[0], j.Col[0]) + Dot(j.Col[1], j.Col[1]) + Dot(j.Col[2], j.Col[2])) +
        1e-300;
      for (int a = 0; a < 3; ++a)
      {
        normal.Col[a][a] += lambda;
      }
      Mat3 normalInverse;
      if (!Invert(normal, normalInverse))
      {
        return false;
      }
      step = normalInverse * g;
    }
    // Keep the iterate within a sane range: beyond a few cells the trilinear extrapolation
    // says nothing useful, and a huge step only means the map is singular along it.
    double factor = 1.0;
    const double stepSize = MaxAbs(step);
    if (stepSize > 4.0)
    {
      factor = 4.0 / stepSize;
    }
    Vec3 next = r - factor * step;
    Vec3 nextResidual = cell.Evaluate(next) - p;
    double nextNorm = MaxAbs(nextResidual);
    for (int halving = 0; halving < 8 && nextNorm > residualNorm && nextNorm > tolerance; ++halving)
    {
      factor *= 0.5;
      next = r - factor * step;
      nextResidual = cell.Evaluate(next) - p;
      nextNorm = MaxAbs(nextResidual);
    }
    const double change = MaxAbs(next - r);
    r = next;
    residual = nextResidual;
    residualNorm = nextNorm;
    if (residualNorm <= tolerance || change < 1e-13)
    {
      if (!hasInverse || change > 1e-9)
      {
        hasInverse = Invert(cell.Jacobian(r), inverseJacobian);
      }
      return residualNorm <= 1e-9 * cell.Size() + 1e-300;
    }
  }
  return residualNorm <= 1e-9 * cell.Size() + 1e-300;
}

/**
 * InverseMap with several starting points, for cells where Newton from one start does not
 * converge (folded or strongly twisted cells). Returns true if a solution inside the cell
 * was found; r is then that solution.
 */
inline bool InverseMapInside(
  const TrilinearGeometry& cell, const Vec3& p, Vec3& r, Mat3& inverseJacobian, bool& hasInverse)
{
  static const double starts[9][3] = { { 0.5, 0.5, 0.5 }, { 0.1, 0.1, 0.1 }, { 0.9, 0.1, 0.1 },
    { 0.1, 0.9, 0.1 }, { 0.9, 0.9, 0.1 }, { 0.1, 0.1, 0.9 }, { 0.9, 0.1, 0.9 }, { 0.1, 0.9, 0.9 },
    { 0.9, 0.9, 0.9 } };
  for (const auto& start : starts)
  {
    Vec3 candidate(start[0], start[1], start[2]);
    if (InverseMap(cell, p, candidate, inverseJacobian, hasInverse) && IsInside(candidate))
    {
      r = candidate;
      return true;
    }
  }
  return false;
}

} // namespace vtkCurvilinear

#endif
