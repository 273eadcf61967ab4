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
  const double ax = std::fabs(direction.X), ay = std::fabs(direction.Y),
               az = std::fabs(direction.Z);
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
  double& t, bool& facesRay)
{
  const Vec3 A = a - ray.Origin, B = b - ray.Origin, C = c - ray.Origin;
  const int kx = ray.Kx, ky = ray.Ky, kz = ray.Kz;
  const double Ax = A[kx] - ray.Sx * A[kz], Ay = A[ky] - ray.Sy * A[kz];
  const double Bx = B[kx] - ray.Sx * B[kz], By = B[ky] - ray.Sy * B[kz];
  const double Cx = C[kx] - ray.Sx * C[kz], Cy = C[ky] - ray.Sy * C[kz];
  double U = Cx * By - Cy * Bx;
  double V = Ax * Cy - Ay * Cx;
  double W = Bx * Ay - By * Ax;
  if (U == 0.0 || V == 0.0 || W == 0.0)
  {
    // On an edge in double precision: decide with more bits, as the paper does.
    using Wide = long double;
    U = static_cast<double>(Wide(Cx) * Wide(By) - Wide(Cy) * Wide(Bx));
    V = static_cast<double>(Wide(Ax) * Wide(Cy) - Wide(Ay) * Wide(Cx));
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
void BoundarySurface::IntersectQuad(long long q, const WatertightRay& ray,
  const Vec3 corners[4], long long cell, std::vector<BoundaryHit>& hits) const
{
  const bool inward = this->FacesInward(q);
  double t;
  bool facesRay;
  if (IntersectTriangle(ray, corners[0], corners[1], corners[2], t, facesRay))
  {
    hits.push_back({ t, facesRay != inward, cell });
  }
  if (IntersectTriangle(ray, corners[0], corners[2], corners[3], t, facesRay))
  {
    hits.push_back({ t, facesRay != inward, cell });
  }
}

} // namespace vtkCurvilinear
