// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkCurvilinearCellWalk.h
 * @brief  Follows a ray from cell to cell through the faces it crosses, exactly.
 *
 * Internal header of CurvilinearVolume::RayCast (no OpenGL). The faces of a trilinear
 * cell are bilinear patches, and a ray inside a cell leaves it where it crosses one of
 * them. The walk works in the ray's sheared frame (that of the watertight ray-triangle
 * test of Woop, Benthin and Wald), where the ray is the Z axis and every grid point has
 * two offsets across it and the depth of its foot on it. There a face is pierced when the
 * ray passes on one side of its four (straight) edges, each edge's side being one 2-D
 * cross product of its projected ends, the same in every cell that shares the edge. A
 * face whose edges do not enclose the ray but whose corners' convex hull does (a face
 * curved across the ray) may be crossed twice, out into the neighbour and back: it is
 * solved too. A face's crossing is the inverse bilinear map of the origin, its depth the
 * bilinear interpolation of the corners' depths. Where a face is too curved for its edges
 * to describe it and no crossing results, every face is tested with the exact ray/patch
 * test (IntersectPatchCoordinates). The crossing's patch coordinates give the parametric
 * position of the exit in this cell and of the entry in the neighbour across the face,
 * and the scalar there (the bilinear interpolation of the face's four values), so a ray is
 * cut into pieces that are each inside one cell, with nothing between them and nothing
 * counted twice.
 *
 * A crossing is a function of the ray and of the face's corners in the order of their grid
 * points only, and the grid is read in the frame's coordinates, shared by all blocks: the
 * two cells of a face, and a block's boundary face and the same face inside the whole
 * grid, see the same crossing bit for bit, so where pieces start and end does not depend
 * on how a grid is split into blocks or ranks.
 *
 * Face f of a cell has normal axis f / 2 and lies at its lower (f even) or upper side;
 * its in-face axes are the next two axes in cyclic order.
 */
#ifndef vtkCurvilinearCellWalk_h
#define vtkCurvilinearCellWalk_h

#include "vtkCurvilinearBoundarySurface.h"
#include "vtkCurvilinearGridView.h"
#include "vtkCurvilinearMarchCounters.h"

#include <algorithm>
#include <cmath>

namespace vtkCurvilinear
{

/// One end of a piece of ray inside a cell.
struct PieceEnd
{
  double T = 0.0; // depth along the ray
  Vec3 R;         // parametric position in the current cell
  double S = 0.0; // scalar there
  int Face = -1;  // face of the current cell it lies on; -1 inside the cell
};

/// Corner (binary order) of face f at in-face position (a, b) in {0, 1}^2.
inline int FaceCorner(int face, int a, int b)
{
  const int normal = face / 2, axisA = (normal + 1) % 3, axisB = (normal + 2) % 3;
  return ((face & 1) << normal) | (a << axisA) | (b << axisB);
}

template <typename GridT>
class CellWalk
{
public:
  CellWalk(const GridT& grid, WalkCounters& counters)
    : Grid(grid)
    , Counters(counters)
  {
    static const int order[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    for (int f = 0; f < 6; ++f)
    {
      for (int c = 0; c < 4; ++c)
      {
        this->FaceCorners[f][c] = FaceCorner(f, order[c][0], order[c][1]);
      }
    }
    // Edge 4 a + k runs along axis a from the k-th corner (in binary order) whose bit a is
    // clear: it has the same ends in the same order in every cell that shares it.
    for (int a = 0; a < 3; ++a)
    {
      int k = 0;
      for (int c = 0; c < 8; ++c)
      {
        if (!((c >> a) & 1))
        {
          this->EdgeStart[4 * a + k++] = c;
        }
      }
    }
    // A face's loop c0 -> c1 -> c2 -> c3 -> c0 runs forward along the edges from c0 and
    // c1, backward along those from c3 and c0.
    for (int f = 0; f < 6; ++f)
    {
      const int normal = f / 2, axisA = (normal + 1) % 3, axisB = (normal + 2) % 3;
      const int* c = this->FaceCorners[f];
      const int starts[4] = { c[0], c[1], c[3], c[0] };
      const int axes[4] = { axisA, axisB, axisA, axisB };
      for (int n = 0; n < 4; ++n)
      {
        for (int e = 0; e < 12; ++e)
        {
          if (e / 4 == axes[n] && this->EdgeStart[e] == starts[n])
          {
            this->FaceEdge[f][n] = e;
          }
        }
        (n < 2 ? this->FaceForward[f] : this->FaceBackward[f]) |= 1u << this->FaceEdge[f][n];
      }
    }
  }

  /// The ray (unit direction), and its sheared frame.
  void SetRay(const Vec3& origin, const Vec3& direction)
  {
    this->Origin = origin;
    this->Direction = direction;
    const double ax = std::fabs(direction[0]), ay = std::fabs(direction[1]),
                 az = std::fabs(direction[2]);
    this->Kz = (ax > ay) ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
    this->Kx = (this->Kz + 1) % 3;
    this->Ky = (this->Kx + 1) % 3;
    this->Sx = direction[this->Kx] / direction[this->Kz];
    this->Sy = direction[this->Ky] / direction[this->Kz];
    this->Sz = 1.0 / direction[this->Kz];
  }

  /// Makes cell ijk the current one (its corners, values, and whether it is empty).
  void Load(const int ijk[3])
  {
    long long ids[8];
    this->Grid.CornerIds(ijk[0], ijk[1], ijk[2], ids);
    for (int c = 0; c < 8; ++c)
    {
      this->ReadCorner(c, ids[c]);
    }
    this->PositiveEdges = this->NegativeEdges = 0;
    this->Finish(ijk, 0u);
  }

  /// The scalar at parametric position r of the current cell.
  double ScalarAt(const Vec3& r) const
  {
    return this->Grid.ScalarAssociation == Association::Cells ? this->Values[0]
                                                              : this->Scalar().Evaluate(r);
  }

  /**
   * Enters cell ijk through its face `face`, at the crossing nearest depth tHint. False when
   * the ray does not cross that face (it passed it within the boundary test's tolerance).
   */
  bool EnterThroughFace(const int ijk[3], int face, double tHint)
  {
    this->Load(ijk);
    PatchHit hits[2];
    int count = this->SolveFace(face, hits);
    if (count == 0)
    {
      count = this->TestFace(face, hits);
    }
    if (count == 0)
    {
      return false;
    }
    const PatchHit& hit =
      (count == 2 && std::fabs(hits[1].T - tHint) < std::fabs(hits[0].T - tHint)) ? hits[1]
                                                                                  : hits[0];
    this->SetEnd(this->Entry, face, hit);
    return true;
  }

  /**
   * Enters cell ijk, which holds the ray's point of depth t at parametric r, where the ray
   * enters it: at its last face crossing at or before t, or at t itself when there is none
   * at or after tStart (the ray starts inside the cell).
   */
  void EnterAround(const int ijk[3], const Vec3& r, double t, double tStart)
  {
    this->Load(ijk);
    const double slack = 1e-9 * this->Size;
    bool found = false;
    for (int face = 0; face < 6; ++face)
    {
      PatchHit hits[2];
      const int count = this->MayCross(face) ? this->SolveFace(face, hits) : 0;
      for (int n = 0; n < count; ++n)
      {
        const double depth = hits[n].T;
        if (depth <= t + slack && depth >= tStart && (!found || depth > this->Entry.T))
        {
          this->SetEnd(this->Entry, face, hits[n]);
          found = true;
        }
      }
    }
    if (found)
    {
      this->Entry.T = std::min(this->Entry.T, t);
      return;
    }
    this->Entry.T = t;
    this->Entry.R = r;
    this->Entry.S = this->ScalarAt(r);
    this->Entry.Face = -1;
  }

  /**
   * Finds where the ray leaves the current cell after Entry (into Exit): the earliest
   * crossing after the entry of a face the ray may cross (MayCross; the entry face only
   * where it may be crossed twice); of any face, by the exact test, when that gives none.
   * False when no face is crossed after the entry (a degenerate cell seen edge-on, or
   * rounding beside an edge).
   */
  bool FindExit()
  {
    const double slack = 1e-9 * this->Size;
    bool found = false;
    for (int face = 0; face < 6; ++face)
    {
      if (face == this->Entry.Face ? this->Pierces(face) || !this->InHull(face)
                                   : !this->MayCross(face))
      {
        continue;
      }
      PatchHit hits[2];
      const int count = this->SolveFace(face, hits);
      for (int n = 0; n < count; ++n)
      {
        found = this->TakeExit(face, hits[n], slack, found) || found;
      }
    }
    if (found)
    {
      return true;
    }
    ++this->Counters.AllFaceTests;
    for (int face = 0; face < 6; ++face)
    {
      PatchHit hits[2];
      const int count = this->TestFace(face, hits);
      for (int n = 0; n < count; ++n)
      {
        found = this->TakeExit(face, hits[n], slack, found) || found;
      }
    }
    return found;
  }

  /// Moves into the neighbour across the exit face; false when that leaves the grid.
  bool Advance()
  {
    const int face = this->Exit.Face, normal = face / 2, side = face & 1;
    int next[3] = { this->Ijk[0], this->Ijk[1], this->Ijk[2] };
    next[normal] += side ? 1 : -1;
    if (next[normal] < 0 || next[normal] >= this->Grid.CellDims[normal])
    {
      return false;
    }
    PieceEnd entry = this->Exit;
    entry.R[normal] = side ? 0.0 : 1.0;
    entry.Face = 2 * normal + (1 - side);
    // The face between the cells keeps its corners; the far four are read.
    long long ids[8];
    this->Grid.CornerIds(next[0], next[1], next[2], ids);
    const int bit = 1 << normal;
    for (int c = 0; c < 8; ++c)
    {
      if (((c & bit) != 0) != (side != 0))
      {
        this->Corners[c] = this->Corners[c ^ bit];
        this->Values[c] = this->Values[c ^ bit];
        this->Projected[c] = this->Projected[c ^ bit];
      }
    }
    for (int c = 0; c < 8; ++c)
    {
      if (((c & bit) != 0) == (side != 0))
      {
        this->ReadCorner(c, ids[c]);
      }
    }
    // The shared face's edges keep their sides: the same loop positions of the two faces.
    const int entryFace = 2 * normal + (1 - side);
    unsigned positive = 0, negative = 0, known = 0;
    for (int n = 0; n < 4; ++n)
    {
      const int from = this->FaceEdge[face][n], to = this->FaceEdge[entryFace][n];
      positive |= ((this->PositiveEdges >> from) & 1u) << to;
      negative |= ((this->NegativeEdges >> from) & 1u) << to;
      known |= 1u << to;
    }
    this->PositiveEdges = positive;
    this->NegativeEdges = negative;
    this->Finish(next, known);
    if (this->Grid.ScalarAssociation == Association::Cells)
    {
      entry.S = this->Values[0];
    }
    this->Entry = entry;
    return true;
  }

  int Ijk[3] = { 0, 0, 0 };
  long long CellId = -1;
  bool Empty = false;           // blanked, or a NaN value on a corner (or the cell's value)
  double Low = 0.0, High = 0.0; // the range of the cell's values
  Vec3 Corners[8];
  double Values[8];
  double Size = 0.0; // a length typical of the cell (TrilinearGeometry::Size)

  /// The cell as a trilinear map, and its scalar's trilinear coefficients (made when first
  /// asked for: most cells the walk crosses are never integrated).
  const TrilinearGeometry& Geometry() const
  {
    if (!this->HasGeometry)
    {
      this->GeometryCache.SetCorners(this->Corners);
      this->HasGeometry = true;
    }
    return this->GeometryCache;
  }
  const TrilinearScalar& Scalar() const
  {
    if (!this->HasScalar)
    {
      this->ScalarCache.SetCorners(this->Values);
      this->HasScalar = true;
    }
    return this->ScalarCache;
  }
  PieceEnd Entry;
  PieceEnd Exit;

private:
  struct Point2
  {
    double X, Y, Z; // across the ray, and the depth of the foot on it
  };

  /// Corner c from grid point id: its position, value and position in the ray's frame.
  void ReadCorner(int c, long long id)
  {
    this->Corners[c] = this->Grid.Point(id);
    this->Values[c] =
      this->Grid.ScalarAssociation == Association::Cells ? 0.0 : this->Grid.Scalar(id);
    const Vec3 q = this->Corners[c] - this->Origin;
    this->Projected[c] = { q[this->Kx] - this->Sx * q[this->Kz],
      q[this->Ky] - this->Sy * q[this->Kz], this->Sz * q[this->Kz] };
  }

  /**
   * Completes loading cell ijk once its corners and (point) values are in place, and the
   * sides of the edges in `known` (those of the face it shares with the cell before).
   */
  void Finish(const int ijk[3], unsigned known)
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Ijk[a] = ijk[a];
    }
    this->CellId = this->Grid.CellId(ijk[0], ijk[1], ijk[2]);
    this->HasGeometry = this->HasScalar = false;
    this->Size = MaxAbs(this->Corners[1] - this->Corners[0]) +
      MaxAbs(this->Corners[2] - this->Corners[0]) + MaxAbs(this->Corners[4] - this->Corners[0]);
    for (int e = 0; e < 12; ++e)
    {
      if ((known >> e) & 1)
      {
        continue;
      }
      const Point2& a = this->Projected[this->EdgeStart[e]];
      const Point2& b = this->Projected[this->EdgeStart[e] | (1 << (e / 4))];
      const double cross = a.X * b.Y - a.Y * b.X;
      if (cross > 0.0)
      {
        this->PositiveEdges |= 1u << e;
      }
      else if (cross < 0.0)
      {
        this->NegativeEdges |= 1u << e;
      }
    }
    if (this->Grid.ScalarAssociation == Association::Cells)
    {
      const double value = this->Grid.Scalar(this->CellId);
      for (double& v : this->Values)
      {
        v = value;
      }
    }
    double sum = 0.0;
    this->Low = this->High = this->Values[0];
    for (const double v : this->Values)
    {
      sum += v;
      // Trilinear interpolation stays within the corners' range.
      this->Low = std::min(this->Low, v);
      this->High = std::max(this->High, v);
    }
    this->Empty = std::isnan(sum) || this->Grid.IsHidden(this->CellId);
    ++this->Counters.Cells;
  }

  /**
   * Whether the ray passes on one side of all four edges of face f (zeros count for
   * either side, so a ray through an edge pierces both faces beside it): no edge of the
   * face's loop on the other side, for one of the two sides.
   */
  bool Pierces(int face) const
  {
    const unsigned forward = this->FaceForward[face], backward = this->FaceBackward[face];
    return ((this->NegativeEdges & forward) == 0 && (this->PositiveEdges & backward) == 0) ||
      ((this->PositiveEdges & forward) == 0 && (this->NegativeEdges & backward) == 0);
  }

  /**
   * Whether the ray may cross face f: it pierces it (once), or passes inside the convex
   * hull of the face's projected corners, which holds the whole patch, though outside its
   * edges: then a face curved across the ray may be crossed twice (out into the neighbour
   * and back), which the edges alone do not show.
   */
  bool MayCross(int face) const { return this->Pierces(face) || this->InHull(face); }

  /**
   * Whether the ray passes inside (or on) the convex hull of face f's projected corners:
   * inside one of the four triangles of three corners, from the sides of the face's edges
   * (Finish) and of its two diagonals. Without branches (a third of the cost with them).
   */
  bool InHull(int face) const
  {
    const int* c = this->FaceCorners[face];
    const Point2& p0 = this->Projected[c[0]];
    const Point2& p1 = this->Projected[c[1]];
    const Point2& p2 = this->Projected[c[2]];
    const Point2& p3 = this->Projected[c[3]];
    const double d02 = p0.X * p2.Y - p0.Y * p2.X;
    const double d13 = p1.X * p3.Y - p1.Y * p3.X;
    const unsigned pos02 = d02 > 0.0, pos13 = d13 > 0.0;
    const unsigned neg02 = d02 < 0.0, neg13 = d13 < 0.0;
    // The loop c0 -> c1 -> c2 -> c3 -> c0 runs its first two edges forward, the others
    // backward: a backward edge's sides swap.
    const int* e = this->FaceEdge[face];
    const unsigned plus = this->PositiveEdges, minus = this->NegativeEdges;
    const unsigned pos01 = (plus >> e[0]) & 1u, neg01 = (minus >> e[0]) & 1u;
    const unsigned pos12 = (plus >> e[1]) & 1u, neg12 = (minus >> e[1]) & 1u;
    const unsigned pos23 = (minus >> e[2]) & 1u, neg23 = (plus >> e[2]) & 1u;
    const unsigned pos30 = (minus >> e[3]) & 1u, neg30 = (plus >> e[3]) & 1u;
    // Inside a triangle: its three edges (in order around it) not on both sides.
    const unsigned t012 = (pos01 | pos12 | neg02) & (neg01 | neg12 | pos02);
    const unsigned t023 = (pos02 | pos23 | pos30) & (neg02 | neg23 | neg30);
    const unsigned t013 = (pos01 | pos13 | pos30) & (neg01 | neg13 | neg30);
    const unsigned t123 = (pos12 | pos23 | neg13) & (neg12 | neg23 | pos13);
    return (t012 & t023 & t013 & t123) == 0u;
  }

  /**
   * The ray's crossings of face f, from its projected corners: the inverse bilinear map of
   * the origin in the sheared frame (patch coordinates within 1e-8 of [0, 1]), the depth
   * interpolating the corners' depths.
   */
  int SolveFace(int face, PatchHit hits[2]) const
  {
    constexpr double tolerance = 1e-8;
    ++this->Counters.FaceTests;
    const int* c = this->FaceCorners[face];
    const Point2& p0 = this->Projected[c[0]];
    const Point2& p1 = this->Projected[c[1]];
    const Point2& p2 = this->Projected[c[2]];
    const Point2& p3 = this->Projected[c[3]];
    const double ex = p1.X - p0.X, ey = p1.Y - p0.Y, fx = p3.X - p0.X, fy = p3.Y - p0.Y;
    const double gx = p0.X - p1.X + p2.X - p3.X, gy = p0.Y - p1.Y + p2.Y - p3.Y;
    const double hx = -p0.X, hy = -p0.Y;
    const double k2 = gx * fy - gy * fx;
    const double k1 = ex * fy - ey * fx + hx * gy - hy * gx;
    const double k0 = hx * ey - hy * ex;
    double roots[2];
    int candidates = 0;
    if (std::fabs(k2) <= 1e-12 * std::fabs(k1))
    {
      if (k1 == 0.0)
      {
        return 0;
      }
      roots[candidates++] = -k0 / k1;
    }
    else
    {
      const double discriminant = k1 * k1 - 4.0 * k0 * k2;
      if (discriminant < 0.0)
      {
        return 0;
      }
      const double q = -0.5 * (k1 + std::copysign(std::sqrt(discriminant), k1));
      roots[candidates++] = q / k2;
      if (q != 0.0)
      {
        roots[candidates++] = k0 / q;
      }
    }
    int count = 0;
    for (int r = 0; r < candidates; ++r)
    {
      const double v = roots[r];
      if (!(v >= -tolerance && v <= 1.0 + tolerance))
      {
        continue;
      }
      const double ux = ex + gx * v, uy = ey + gy * v;
      const double u = std::fabs(ux) >= std::fabs(uy) ? (hx - fx * v) / ux : (hy - fy * v) / uy;
      if (!(u >= -tolerance && u <= 1.0 + tolerance))
      {
        continue;
      }
      // Seen nearly edge-on, the face's projection is too thin to place the crossing on
      // it accurately: then the exact ray/patch test does.
      const double du = (ex + gx * v) * (fy + gy * u) - (ey + gy * v) * (fx + gx * u);
      if (!(std::fabs(du) > 1e-6 * (std::fabs(ex * fy) + std::fabs(ey * fx) + 1e-300)))
      {
        return this->TestFace(face, hits);
      }
      const double depth =
        (1.0 - v) * ((1.0 - u) * p0.Z + u * p1.Z) + v * ((1.0 - u) * p3.Z + u * p2.Z);
      hits[count++] = { depth, u, v, false };
    }
    return count;
  }

  /// Face f's crossings by the exact ray/patch test.
  int TestFace(int face, PatchHit hits[2]) const
  {
    const Vec3 corners[4] = { this->Corners[this->FaceCorners[face][0]],
      this->Corners[this->FaceCorners[face][1]], this->Corners[this->FaceCorners[face][2]],
      this->Corners[this->FaceCorners[face][3]] };
    ++this->Counters.FaceTests;
    return IntersectPatchCoordinates(this->Origin, this->Direction, corners, hits, false);
  }

  /// Takes face's crossing hit as the exit if it is after the entry, and before Exit if `have`.
  bool TakeExit(int face, const PatchHit& hit, double slack, bool have)
  {
    // The entry face's own crossing at the entry is not an exit.
    const double earliest =
      face == this->Entry.Face ? this->Entry.T + slack : this->Entry.T - slack;
    if (!(hit.T >= earliest) || (have && !(hit.T < this->Exit.T)))
    {
      return false;
    }
    this->SetEnd(this->Exit, face, hit);
    this->Exit.T = std::max(this->Exit.T, this->Entry.T);
    return true;
  }

  /// The end of a piece at a crossing of face: parametric position and scalar there.
  void SetEnd(PieceEnd& end, int face, const PatchHit& hit) const
  {
    const int normal = face / 2;
    end.T = hit.T;
    end.Face = face;
    end.R[normal] = face & 1;
    end.R[(normal + 1) % 3] = hit.U;
    end.R[(normal + 2) % 3] = hit.V;
    if (this->Grid.ScalarAssociation == Association::Cells)
    {
      end.S = this->Values[0];
      return;
    }
    const int* c = this->FaceCorners[face];
    const double s0 = this->Values[c[0]], s1 = this->Values[c[1]], s2 = this->Values[c[2]],
                 s3 = this->Values[c[3]];
    const double u = hit.U, v = hit.V;
    end.S = (1.0 - v) * ((1.0 - u) * s0 + u * s1) + v * ((1.0 - u) * s3 + u * s2);
  }

  const GridT& Grid;
  WalkCounters& Counters;
  Vec3 Origin;
  Vec3 Direction;
  int Kx = 0, Ky = 1, Kz = 2; // the sheared frame (SetRay)
  double Sx = 0.0, Sy = 0.0, Sz = 1.0;
  int FaceCorners[6][4];
  int EdgeStart[12];
  int FaceEdge[6][4];
  /// Per face, the edges its loop runs forward along (from c0 and c1) and backward.
  unsigned FaceForward[6] = { 0, 0, 0, 0, 0, 0 }, FaceBackward[6] = { 0, 0, 0, 0, 0, 0 };
  Point2 Projected[8];
  /// Per edge (a bit each): the cross product of its projected ends is > 0, < 0.
  unsigned PositiveEdges = 0, NegativeEdges = 0;
  mutable TrilinearGeometry GeometryCache;
  mutable TrilinearScalar ScalarCache;
  mutable bool HasGeometry = false, HasScalar = false;
};

} // namespace vtkCurvilinear

#endif
