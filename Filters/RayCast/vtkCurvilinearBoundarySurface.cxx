// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Boundary faces of a structured grid and ray-in-grid intervals (see the header).
// Compiled with floating-point contraction off, so that a patch and its neighbour compute
// the quantities of their shared edge identically.
#include "vtkCurvilinearBoundarySurface.h"

#include <algorithm>
#include <cmath>

namespace vtkCurvilinear
{

//------------------------------------------------------------------------------
namespace
{
/// Per-ray constants of the watertight ray-triangle test of Woop, Benthin and Wald.
struct WatertightRay
{
  Vec3 Origin;
  int Kx, Ky, Kz;
  double Sx, Sy, Sz;

  void Set(const Vec3& origin, const Vec3& direction);
};

void WatertightRay::Set(const Vec3& origin, const Vec3& direction)
{
  this->Origin = origin;
  const double ax = std::fabs(direction[0]), ay = std::fabs(direction[1]),
               az = std::fabs(direction[2]);
  this->Kz = (ax > ay) ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
  this->Kx = (this->Kz + 1) % 3;
  this->Ky = (this->Kx + 1) % 3;
  if (direction[this->Kz] < 0.0)
  {
    std::swap(this->Kx, this->Ky);
  }
  this->Sx = direction[this->Kx] / direction[this->Kz];
  this->Sy = direction[this->Ky] / direction[this->Kz];
  this->Sz = 1.0 / direction[this->Kz];
}
/**
 * Watertight intersection (Woop, Benthin and Wald, JCGT 2013) of a ray with triangle
 * (a, b, c); on a hit, the depth and whether (b - a) x (c - a) faces against the ray.
 */
bool IntersectTriangle(const WatertightRay& ray, const Vec3& a, const Vec3& b, const Vec3& c,
  double& t, bool& facesRay, double weights[3])
{
  const Vec3 A = a - ray.Origin, B = b - ray.Origin, C = c - ray.Origin;
  const int kx = ray.Kx, ky = ray.Ky, kz = ray.Kz;
  const double Ax = A[kx] - ray.Sx * A[kz], Ay = A[ky] - ray.Sy * A[kz];
  const double Bx = B[kx] - ray.Sx * B[kz], By = B[ky] - ray.Sy * B[kz];
  const double Cx = C[kx] - ray.Sx * C[kz], Cy = C[ky] - ray.Sy * C[kz];
  double U = Cx * By - Cy * Bx;
  double V = Ax * Cy - Ay * Cx;
  double W = Bx * Ay - By * Ax;
  // On an edge in double precision: decide with more bits, as the paper does, but one
  // edge function at a time, so that the triangle across the edge (which computes the
  // exact negative) decides the same way.
  using Wide = long double;
  if (U == 0.0)
  {
    U = static_cast<double>(Wide(Cx) * Wide(By) - Wide(Cy) * Wide(Bx));
  }
  if (V == 0.0)
  {
    V = static_cast<double>(Wide(Ax) * Wide(Cy) - Wide(Ay) * Wide(Cx));
  }
  if (W == 0.0)
  {
    W = static_cast<double>(Wide(Bx) * Wide(Ay) - Wide(By) * Wide(Ax));
  }
  if ((U < 0.0 || V < 0.0 || W < 0.0) && (U > 0.0 || V > 0.0 || W > 0.0))
  {
    return false;
  }
  const double det = U + V + W;
  if (det == 0.0)
  {
    return false; // the ray lies in the triangle's plane
  }
  const double Az = ray.Sz * A[kz], Bz = ray.Sz * B[kz], Cz = ray.Sz * C[kz];
  t = (U * Az + V * Bz + W * Cz) / det;
  weights[0] = U / det;
  weights[1] = V / det;
  weights[2] = W / det;
  // det = -(n . D) / |D_kz| for n = (b - a) x (c - a), whichever axis kz is.
  facesRay = det > 0.0;
  return true;
}

/**
 * Patch coordinates of a point of a patch whose edge `edge` (from corner edge to corner
 * edge + 1) is collapsed, from its barycentric weights w in the triangle of corners
 * edge + 1, edge + 2, edge + 3: the bilinear map is then the triangle fan from the
 * collapsed corner, whose inverse follows from which weights multiply which corners.
 */
void TriangleCoordinates(int edge, const double w[3], double& u, double& v)
{
  auto ratio = [](double x, double sum) { return sum > 0.0 ? x / sum : 0.5; };
  switch (edge)
  {
    case 0: // c0 = c1; w: c1, c2, c3
      v = w[1] + w[2];
      u = ratio(w[1], v);
      break;
    case 1: // c1 = c2; w: c2, c3, c0
      u = w[0];
      v = ratio(w[1], w[1] + w[2]);
      break;
    case 2: // c2 = c3; w: c3, c0, c1
      v = w[0];
      u = ratio(w[2], w[1] + w[2]);
      break;
    default: // c3 = c0; w: c0, c1, c2
      u = w[1] + w[2];
      v = ratio(w[2], u);
      break;
  }
}
} // namespace

//------------------------------------------------------------------------------
int IntersectPatchCoordinates(const Vec3& origin, const Vec3& direction, const Vec3 corners[4],
  PatchHit hits[2], bool orientation)
{
  // A patch with a collapsed edge (a pole, a wedge) is the flat triangle of its other
  // three corners: the watertight triangle test is exact there, and keeps rays through
  // the collapsed point (shared by every patch around a pole) from slipping through.
  const double size = MaxAbs(corners[2] - corners[0]) + MaxAbs(corners[3] - corners[1]);
  for (int edge = 0; edge < 4; ++edge)
  {
    if (MaxAbs(corners[(edge + 1) % 4] - corners[edge]) <= 1e-12 * size)
    {
      WatertightRay ray;
      ray.Set(origin, direction);
      const Vec3& a = corners[(edge + 1) % 4];
      const Vec3& b = corners[(edge + 2) % 4];
      const Vec3& c = corners[(edge + 3) % 4];
      // (b - a) x (c - a) has the orientation of dB/du x dB/dv.
      double w[3];
      if (!IntersectTriangle(ray, a, b, c, hits[0].T, hits[0].FacesRay, w))
      {
        return 0;
      }
      TriangleCoordinates(edge, w, hits[0].U, hits[0].V);
      return 1;
    }
  }

  // Reshetov's geometric method: the ray meets the segment between the patch's points at
  // parameter u on edges v = 0 and v = 1 where a quadratic in u vanishes.
  constexpr double tolerance = 1e-8; // patch coordinates accepted beyond [0, 1]
  const Vec3 p00 = corners[0] - origin, p10 = corners[1] - origin;
  const Vec3 e10 = corners[1] - corners[0], e11 = corners[2] - corners[1],
             e00 = corners[3] - corners[0];
  const Vec3 normal = Cross(e10, corners[3] - corners[2]);
  const double a = Dot(Cross(p00, direction), e00);
  const double c = Dot(normal, direction);
  const double b = Dot(Cross(p10, direction), e11) - (a + c);
  double roots[2];
  int candidates = 0;
  if (c == 0.0)
  {
    if (b == 0.0)
    {
      return 0; // degenerate patch, or a ray along it
    }
    roots[candidates++] = -a / b;
  }
  else
  {
    const double discriminant = b * b - 4.0 * a * c;
    if (discriminant < 0.0)
    {
      return 0;
    }
    const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
    roots[candidates++] = q / c;
    if (q != 0.0)
    {
      roots[candidates++] = a / q;
    }
  }
  int count = 0;
  for (int r = 0; r < candidates; ++r)
  {
    const double u = roots[r];
    if (!(u >= -tolerance && u <= 1.0 + tolerance))
    {
      continue;
    }
    // Closest approach of the ray and the patch's v-segment at u.
    const Vec3 pa = (1.0 - u) * p00 + u * p10;
    const Vec3 pb = (1.0 - u) * e00 + u * e11;
    const Vec3 n = Cross(direction, pb);
    const double length2 = Dot(n, n);
    if (!(length2 > 0.0))
    {
      continue; // the ray runs along the segment
    }
    const Vec3 m = Cross(n, pa);
    const double inverseLength2 = 1.0 / length2;
    const double v = Dot(m, direction) * inverseLength2;
    if (!(v >= -tolerance && v <= 1.0 + tolerance))
    {
      continue;
    }
    hits[count] = { Dot(m, pb) * inverseLength2, u, v, false };
    if (orientation)
    {
      // dB/du x dB/dv at (u, v).
      const Vec3 du = (1.0 - v) * e10 + v * (corners[2] - corners[3]);
      hits[count].FacesRay = Dot(Cross(du, pb), direction) < 0.0;
    }
    ++count;
  }
  return count;
}

//------------------------------------------------------------------------------
int IntersectPatch(
  const Vec3& origin, const Vec3& direction, const Vec3 corners[4], double t[2], bool facesRay[2])
{
  PatchHit hits[2];
  const int count = IntersectPatchCoordinates(origin, direction, corners, hits, true);
  for (int n = 0; n < count; ++n)
  {
    t[n] = hits[n].T;
    facesRay[n] = hits[n].FacesRay;
  }
  return count;
}

//------------------------------------------------------------------------------
void BuildIntervals(std::vector<BoundaryHit>& hits, double tNear, double tFar, double tolerance,
  std::vector<RayInterval>& intervals)
{
  intervals.clear();
  // Hits at a NaN or infinite depth (degenerate patches of non-finite size) cross
  // nothing: dropped, as a NaN would otherwise never join a run below.
  hits.erase(std::remove_if(hits.begin(), hits.end(),
               [tNear, tolerance](const BoundaryHit& h)
               { return !(h.T >= tNear - tolerance) || !std::isfinite(h.T); }),
    hits.end());
  std::sort(hits.begin(), hits.end(),
    [](const BoundaryHit& x, const BoundaryHit& y)
    {
      if (x.T != y.T)
      {
        return x.T < y.T;
      }
      if (x.Entering != y.Entering)
      {
        return !x.Entering; // leaving first: a seam closes one interval and opens the next
      }
      return x.Cell < y.Cell;
    });

  // Collapse each run of nearly equal depths into at most one exit and one entry.
  struct Crossing
  {
    double T;
    bool Leaves;
    bool Enters;
    long long EntryCell;
    int EntryFace;
  };
  std::vector<Crossing> crossings;
  crossings.reserve(hits.size());
  int inside = 0; // layers of grid around tNear: exits minus entries beyond it
  for (std::size_t first = 0; first < hits.size();)
  {
    Crossing crossing{ hits[first].T, false, false, -1, -1 };
    std::size_t last = first;
    // The first hit always belongs to its run, so that the scan advances whatever the
    // tolerance.
    for (; last < hits.size() && (last == first || hits[last].T - hits[first].T <= tolerance);
         ++last)
    {
      if (hits[last].Entering)
      {
        if (!crossing.Enters)
        {
          crossing.EntryCell = hits[last].Cell;
          crossing.EntryFace = hits[last].Face;
        }
        crossing.Enters = true;
      }
      else
      {
        crossing.Leaves = true;
      }
    }
    inside += (crossing.Leaves ? 1 : 0) - (crossing.Enters ? 1 : 0);
    crossings.push_back(crossing);
    first = last;
  }

  int depth = std::max(0, inside);
  double openedAt = tNear;
  long long openedCell = -1;
  int openedFace = -1;
  auto close = [&](double t)
  {
    const double t0 = std::max(openedAt, tNear), t1 = std::min(t, tFar);
    // An interval without a finite end (a broken boundary that is never left) has no
    // samples to take.
    if (t1 > t0 && std::isfinite(t1 - t0))
    {
      const bool entered = openedAt >= tNear;
      intervals.push_back({ t0, t1, entered ? openedCell : -1, entered ? openedFace : -1 });
    }
  };
  for (const Crossing& crossing : crossings)
  {
    if (crossing.Leaves && depth > 0)
    {
      if (--depth == 0)
      {
        close(crossing.T);
      }
    }
    if (crossing.Enters)
    {
      if (depth++ == 0)
      {
        openedAt = crossing.T;
        openedCell = crossing.EntryCell;
        openedFace = crossing.EntryFace;
      }
    }
  }
  if (depth > 0)
  {
    // Inconsistent crossings (a folded boundary): end the stretch at the last one seen.
    close(crossings.empty() ? tNear : crossings.back().T);
  }
}

//------------------------------------------------------------------------------
void AddUncovered(const RayInterval& added, std::vector<RayInterval>& intervals)
{
  const std::size_t existing = intervals.size();
  double from = added.T0;
  for (std::size_t n = 0; n < existing && from < added.T1; ++n)
  {
    const double t0 = intervals[n].T0, t1 = intervals[n].T1;
    if (t0 > from)
    {
      intervals.push_back({ from, std::min(t0, added.T1), -1, -1, true });
    }
    from = std::max(from, t1);
  }
  if (from < added.T1)
  {
    intervals.push_back({ from, added.T1, -1, -1, true });
  }
  std::sort(intervals.begin(), intervals.end(),
    [](const RayInterval& x, const RayInterval& y) { return x.T0 < y.T0; });
}

//------------------------------------------------------------------------------
void BoundarySurface::FaceAxes(int face, int& normalAxis, int& axisA, int& axisB, int& layer) const
{
  normalAxis = face / 2;
  axisA = (normalAxis + 1) % 3;
  axisB = (normalAxis + 2) % 3;
  layer = (face % 2) ? 1 : 0;
}

//------------------------------------------------------------------------------
long long BoundarySurface::FacePoint(int face, int a, int b) const
{
  int normalAxis, axisA, axisB, layer;
  this->FaceAxes(face, normalAxis, axisA, axisB, layer);
  int point[3];
  point[normalAxis] = layer ? this->Index.PointDims[normalAxis] - 1 : 0;
  point[axisA] = a;
  point[axisB] = b;
  return this->Index.PointId(point[0], point[1], point[2]);
}

//------------------------------------------------------------------------------
int BoundarySurface::FaceOfQuad(long long q) const
{
  int face = 0;
  while (q >= this->FaceOffsets[face + 1])
  {
    ++face;
  }
  return face;
}

//------------------------------------------------------------------------------
void BoundarySurface::Quad(long long q, long long corners[4], long long& cell) const
{
  const int face = this->FaceOfQuad(q);
  int normalAxis, axisA, axisB, layer;
  this->FaceAxes(face, normalAxis, axisA, axisB, layer);
  const long long local = q - this->FaceOffsets[face];
  const int a = static_cast<int>(local % this->Index.CellDims[axisA]);
  const int b = static_cast<int>(local / this->Index.CellDims[axisA]);
  int point[3], cellIjk[3];
  point[normalAxis] = layer ? this->Index.PointDims[normalAxis] - 1 : 0;
  cellIjk[normalAxis] = layer ? this->Index.CellDims[normalAxis] - 1 : 0;
  cellIjk[axisA] = a;
  cellIjk[axisB] = b;
  static const int offsets[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  for (int c = 0; c < 4; ++c)
  {
    point[axisA] = a + offsets[c][0];
    point[axisB] = b + offsets[c][1];
    corners[c] = this->Index.PointId(point[0], point[1], point[2]);
  }
  cell = this->Index.CellId(cellIjk[0], cellIjk[1], cellIjk[2]);
}

//------------------------------------------------------------------------------
void BoundarySurface::IntersectQuad(long long q, const Vec3& origin, const Vec3& direction,
  const Vec3 corners[4], long long cell, std::vector<BoundaryHit>& hits) const
{
  const bool inward = this->FacesInward(q);
  double t[2];
  bool facesRay[2];
  const int count = IntersectPatch(origin, direction, corners, t, facesRay);
  const int face = this->FaceOfQuad(q);
  for (int n = 0; n < count; ++n)
  {
    hits.push_back({ t[n], facesRay[n] != inward, cell, face });
  }
}

} // namespace vtkCurvilinear
