// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkCurvilinearBoundarySurface.h
 * @brief  The six boundary faces of a structured grid and where a ray is inside the grid.
 *
 * Internal header of CurvilinearVolume::RayCast. The grid's boundary is made of the
 * bilinear patches that bound its trilinear cells, one per boundary quad; rays are
 * intersected with the patches themselves (the geometric ray/bilinear-patch test of
 * Reshetov, "Cool Patches", Ray Tracing Gems 2019), so a ray's stretch inside the grid is
 * exactly where the cells are, also for strongly twisted faces that two triangles would
 * misplace. A line may cross a patch twice. A patch with a collapsed edge (poles, wedges)
 * is a flat triangle, intersected with the watertight test of Woop, Benthin and Wald. Patch
 * coordinates are accepted with a small tolerance beyond [0,1]: a ray through an edge or a vertex
 * shared by several patches is then seen by all of them, and the crossings at the same depth with
 * the same sense are merged into one, so no ray slips between faces (and coincident faces, periodic
 * seams or C-grid cuts, give an exit and an entry at the same depth). Sorted crossings with their
 * sense (entering or leaving) give the intervals of the ray inside the grid, for any
 * number of re-entries (non-convex grids), together with the boundary cell each interval
 * starts in. Quads are implicit (face, a, b); the only stored data is one bit per quad
 * saying which side of the patch faces out.
 */
#ifndef vtkCurvilinearBoundarySurface_h
#define vtkCurvilinearBoundarySurface_h

#include "vtkCurvilinearGridView.h"

#include <cstdint>
#include <vector>

namespace vtkCurvilinear
{

/// A ray crossing the boundary: depth, sense, and the grid cell next to the crossed face.
struct BoundaryHit
{
  double T;
  bool Entering;
  long long Cell;
  int Face = -1; // the grid face crossed, numbered as BoundarySurface's faces
};

/// A stretch of a ray inside the grid. EntryCell is -1 when the ray starts inside.
struct RayInterval
{
  double T0;
  double T1;
  long long EntryCell;
  int EntryFace = -1;     // the face of EntryCell the ray enters through (-1: none)
  bool Uncovered = false; // added by AddUncovered: no boundary face bounds it
};

/// A crossing of a ray with a bilinear patch: depth, patch coordinates, orientation.
struct PatchHit
{
  double T;
  double U, V;   // along the patch's edges c0 -> c1 and c0 -> c3
  bool FacesRay; // dB/du x dB/dv faces against the ray's direction
};

/**
 * IntersectPatch with the patch coordinates of each crossing (FacesRay only if orientation
 * is asked for; the triangle of a collapsed patch always has it). The result is a function of
 * the ray and of the four corners in their order only, so that two cells sharing a face,
 * or a block's boundary face and the same face inside the whole grid, see the same
 * crossing bit for bit.
 */
int IntersectPatchCoordinates(const Vec3& origin, const Vec3& direction, const Vec3 corners[4],
  PatchHit hits[2], bool orientation);

/**
 * Crossings of the line origin + t direction with the bilinear patch of corners c0 (0,0),
 * c1 (1,0), c2 (1,1), c3 (0,1): up to two, each with its depth t (any sign) and whether
 * the patch normal dB/du x dB/dv faces against the direction. Returns their number.
 */
int IntersectPatch(
  const Vec3& origin, const Vec3& direction, const Vec3 corners[4], double t[2], bool facesRay[2]);

/**
 * Turns the crossings of one ray (any order) into the sorted intervals where the ray is
 * inside the grid, clipped to [tNear, tFar]. hits is reordered. tolerance is the depth
 * difference below which two crossings of the same sense are the same crossing (a ray
 * through an edge shared by two triangles).
 */
void BuildIntervals(std::vector<BoundaryHit>& hits, double tNear, double tFar, double tolerance,
  std::vector<RayInterval>& intervals);

/**
 * Adds the parts of a stretch that sorted, disjoint intervals leave uncovered, as
 * intervals of their own entered anywhere (EntryCell -1): the intervals keep their ends,
 * where the ray crosses the boundary, and the sampling that starts there.
 */
void AddUncovered(const RayInterval& added, std::vector<RayInterval>& intervals);

class BoundarySurface
{
public:
  /// Enumerates the boundary quads and computes which way each one faces.
  template <typename GridT>
  void Build(const GridT& grid);

  long long NumberOfQuads() const { return this->FaceOffsets[6]; }

  /**
   * Faces are numbered i-, i+, j-, j+, k-, k+; each has two in-face axes A and B (the
   * next two index axes in cyclic order). Quad (a, b) of face f is quad number
   * FirstQuad(f) + a + b * FaceCells(f, 0); FacePoint gives the grid point at face-local
   * point (a, b).
   */
  long long FirstQuad(int face) const { return this->FaceOffsets[face]; }
  int FaceCells(int face, int inFaceAxis) const
  {
    return this->Index.CellDims[(face / 2 + 1 + inFaceAxis) % 3];
  }
  long long FacePoint(int face, int a, int b) const;

  /**
   * Grid point ids of quad q's corners in face-local order (a,b), (a+1,b), (a+1,b+1),
   * (a,b+1), and the id of the cell behind the quad.
   */
  void Quad(long long q, long long corners[4], long long& cell) const;

  /// The face (0 to 5) quad q lies on.
  int FaceOfQuad(long long q) const;

  /// Whether the patch normal of quad q (dB/du x dB/dv) points into the grid.
  bool FacesInward(long long q) const
  {
    return (this->InwardBits[static_cast<std::size_t>(q >> 6)] >> (q & 63)) & 1u;
  }

  /// Whether dB/du x dB/dv of quad q's patch points into the grid.
  /**
   * Intersects quad q's patch (corners already loaded) with a ray, appending the
   * crossings to hits.
   */
  void IntersectQuad(long long q, const Vec3& origin, const Vec3& direction, const Vec3 corners[4],
    long long cell, std::vector<BoundaryHit>& hits) const;

  std::size_t MemorySize() const { return this->InwardBits.size() * sizeof(std::uint64_t); }

private:
  void FaceAxes(int face, int& normalAxis, int& axisA, int& axisB, int& layer) const;

  GridIndexSpace Index;
  long long FaceOffsets[7] = { 0, 0, 0, 0, 0, 0, 0 };
  std::vector<std::uint64_t> InwardBits;
};

//------------------------------------------------------------------------------
template <typename GridT>
void BoundarySurface::Build(const GridT& grid)
{
  this->Index = grid;
  this->FaceOffsets[0] = 0;
  for (int face = 0; face < 6; ++face)
  {
    int normalAxis, axisA, axisB, layer;
    this->FaceAxes(face, normalAxis, axisA, axisB, layer);
    this->FaceOffsets[face + 1] =
      this->FaceOffsets[face] + static_cast<long long>(grid.CellDims[axisA]) * grid.CellDims[axisB];
  }
  const long long quads = this->NumberOfQuads();
  this->InwardBits.assign(static_cast<std::size_t>((quads + 63) / 64), 0);
  for (long long q = 0; q < quads; ++q)
  {
    long long corners[4], cell;
    this->Quad(q, corners, cell);
    const Vec3 c0 = grid.Point(corners[0]), c1 = grid.Point(corners[1]),
               c2 = grid.Point(corners[2]), c3 = grid.Point(corners[3]);
    // The patch normal at its centre (dB/du x dB/dv = (c2 - c0) x (c3 - c1) / 2), against
    // the direction from the face's centre to its cell's.
    const Vec3 normal = Cross(c2 - c0, c3 - c1);
    int cellIjk[3];
    grid.CellIndex(cell, cellIjk);
    Vec3 x[8];
    long long ids[8];
    grid.CornerIds(cellIjk[0], cellIjk[1], cellIjk[2], ids);
    for (int c = 0; c < 8; ++c)
    {
      x[c] = grid.Point(ids[c]);
    }
    const Vec3 center = 0.25 * (c0 + c1 + c2 + c3);
    Vec3 cellCenter;
    for (int c = 0; c < 8; ++c)
    {
      cellCenter = cellCenter + 0.125 * x[c];
    }
    const bool inward = Dot(normal, cellCenter - center) > 0.0;
    if (inward)
    {
      this->InwardBits[static_cast<std::size_t>(q >> 6)] |= (std::uint64_t(1) << (q & 63));
    }
  }
}

} // namespace vtkCurvilinear

#endif
