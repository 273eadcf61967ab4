// Boundary faces of a structured grid and ray-in-grid intervals (see the header).
// Compiled with floating-point contraction off: the watertight test needs the edge
// functions of a shared edge to be exact negatives of each other in both triangles.
#include "vtkCurvilinearBoundarySurface.h"

#include <algorithm>
#include <cmath>

namespace vtkCurvilinear
{

//------------------------------------------------------------------------------
void WatertightRay::Set(const Vec3& origin, const Vec3& direction)
{
  this->Origin = origin;
  this->Direction = direction;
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

//------------------------------------------------------------------------------
bool IntersectTriangle(const WatertightRay& ray, const Vec3& a, const Vec3& b, const Vec3& c,
  double& t, double barycentric[3], bool& facesRay)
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
  barycentric[0] = U / det;
  barycentric[1] = V / det;
  barycentric[2] = W / det;
  // det = -(n . D) / |D_kz| for n = (b - a) x (c - a), whichever axis kz is.
  facesRay = det > 0.0;
  return true;
}

//------------------------------------------------------------------------------
void BuildIntervals(std::vector<BoundaryHit>& hits, double tNear, double tFar, double tolerance,
  std::vector<RayInterval>& intervals)
{
  intervals.clear();
  hits.erase(std::remove_if(hits.begin(), hits.end(),
               [tNear, tolerance](const BoundaryHit& h) { return h.T < tNear - tolerance; }),
    hits.end());
  std::sort(hits.begin(), hits.end(), [](const BoundaryHit& x, const BoundaryHit& y) {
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
  };
  std::vector<Crossing> crossings;
  crossings.reserve(hits.size());
  int inside = 0; // layers of grid around tNear: exits minus entries beyond it
  for (std::size_t first = 0; first < hits.size();)
  {
    Crossing crossing{ hits[first].T, false, false, -1 };
    std::size_t last = first;
    for (; last < hits.size() && hits[last].T - hits[first].T <= tolerance; ++last)
    {
      if (hits[last].Entering)
      {
        if (!crossing.Enters)
        {
          crossing.EntryCell = hits[last].Cell;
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
  auto close = [&](double t) {
    const double t0 = std::max(openedAt, tNear), t1 = std::min(t, tFar);
    if (t1 > t0)
    {
      intervals.push_back({ t0, t1, openedAt >= tNear ? openedCell : -1 });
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
void BoundarySurface::Quad(long long q, long long corners[4], long long& cell) const
{
  int face = 0;
  while (q >= this->FaceOffsets[face + 1])
  {
    ++face;
  }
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
bool RefineOnPatch(const Vec3& origin, const Vec3& direction, const Vec3 corners[4], double& t,
  double u, double v)
{
  // B(u, v) = c0 + u e1 + v e3 + u v twist, corners in face order (0,0) (1,0) (1,1) (0,1).
  const Vec3 e1 = corners[1] - corners[0], e3 = corners[3] - corners[0];
  const Vec3 twist = corners[2] - corners[3] - corners[1] + corners[0];
  const double size = MaxAbs(e1) + MaxAbs(e3) + 1e-300;
  double tt = t;
  for (int iteration = 0; iteration < 8; ++iteration)
  {
    const Vec3 patch = corners[0] + u * e1 + v * e3 + (u * v) * twist;
    const Vec3 residual = origin + tt * direction - patch;
    if (MaxAbs(residual) <= 1e-12 * size)
    {
      break;
    }
    // Jacobian of the residual in (t, u, v): columns d, -dB/du, -dB/dv.
    Mat3 jacobian;
    jacobian.Col[0] = direction;
    jacobian.Col[1] = -1.0 * (e1 + v * twist);
    jacobian.Col[2] = -1.0 * (e3 + u * twist);
    Mat3 inverse;
    if (!Invert(jacobian, inverse))
    {
      return false; // the ray runs along the patch
    }
    const Vec3 step = inverse * residual;
    tt -= step[0];
    u -= step[1];
    v -= step[2];
  }
  const Vec3 residual = origin + tt * direction - (corners[0] + u * e1 + v * e3 + (u * v) * twist);
  constexpr double margin = 1e-6;
  if (!(MaxAbs(residual) <= 1e-9 * size) || u < -margin || u > 1 + margin || v < -margin ||
    v > 1 + margin || !(std::fabs(tt - t) <= size))
  {
    return false;
  }
  t = tt;
  return true;
}

//------------------------------------------------------------------------------
void BoundarySurface::IntersectQuad(long long q, const WatertightRay& ray,
  const Vec3 corners[4], long long cell, std::vector<BoundaryHit>& hits) const
{
  const bool inward = this->FacesInward(q);
  // Face-local (u, v) of the corners of the two triangles: (c0, c1, c2) and (c0, c2, c3).
  static const int triangles[2][3] = { { 0, 1, 2 }, { 0, 2, 3 } };
  static const double uv[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  for (const auto& triangle : triangles)
  {
    double t, weights[3];
    bool facesRay;
    if (IntersectTriangle(ray, corners[triangle[0]], corners[triangle[1]], corners[triangle[2]],
          t, weights, facesRay))
    {
      double u = 0.0, v = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        u += weights[c] * uv[triangle[c]][0];
        v += weights[c] * uv[triangle[c]][1];
      }
      RefineOnPatch(ray.Origin, ray.Direction, corners, t, u, v);
      hits.push_back({ t, facesRay != inward, cell });
    }
  }
}

} // namespace vtkCurvilinear
