// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkCurvilinearBlockTracer.h
 * @brief  Per-frame work of one grid (block): binning, a ray's stretches, and sampling.
 *
 * Internal header of CurvilinearVolume::RayCast. A frame may render several grids (the
 * blocks of a multi-block dataset) whose stretches interleave along a ray; the frame
 * renderer (vtkCurvilinearFrame.h) asks each block, through this type-erased interface,
 * where a pixel's ray is inside it, orders all stretches by depth and has each block
 * sample its own. The typed implementation binds one GridView (point and scalar types)
 * to the hot loops.
 *
 * Binning: once per frame each boundary quad (and each non-transparent brick box) is
 * projected, its conservative pixel rectangle computed and its index appended to the
 * bins of the tiles it overlaps; the boundary points of each face are projected once, in
 * parallel, and shared by the quads around them. A pixel then tests only the items of its
 * tile whose rectangle contains it, with the exact 3-D test, so the projection only culls
 * and never loses a hit. Quads are binned only to tiles that some visible brick box
 * reaches: elsewhere no ray has anything to sample.
 */
#ifndef vtkCurvilinearBlockTracer_h
#define vtkCurvilinearBlockTracer_h

#include "vtkCurvilinearBoundarySurface.h"
#include "vtkCurvilinearBricks.h"
#include "vtkCurvilinearCellMarcher.h"
#include "vtkCurvilinearRayMarcher.h"
#include "vtkCurvilinearStepIntegrator.h"
#include "vtkCurvilinearTileBins.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace vtkCurvilinear
{

/// A block's view of one pixel's ray, filled by BlockTracer::Trace.
struct BlockRay
{
  FramedRay Ray; // in the block's local coordinates (Grid*) and in the frame's
  /// The ray crosses the box of the block's inverted cells: sampled at fixed steps.
  bool NearFolds = false;
  std::vector<BoundaryHit> Hits;
  std::vector<RayInterval> Intervals;
  std::vector<Span> Spans;
};

/// Samples stretches of rays through one block; one per block and thread.
class BlockMarcher
{
public:
  virtual ~BlockMarcher() = default;
  /// Samples interval of ray into result; true when the ray is opaque enough to stop.
  virtual bool March(const BlockRay& ray, const RayInterval& interval, Accumulator& result) = 0;
};

/// Everything one block needs for a frame, besides its grid.
struct BlockFrame
{
  const BoundarySurface* Boundary = nullptr;
  const Bricks* BrickSet = nullptr;
  const std::vector<long long>* VisibleBricks = nullptr; // null: no empty-space skipping
  RayCamera Camera;                                      // in the block's local coordinates
  Shading Lighting;                                      // lights in the block's local coordinates
  MarchSettings Settings; // Settings.Shader is set by the tracer (to its Lighting, if on)
  /// The cell walk (CELL_WALK) runs in the frame's coordinates, relative to FrameOrigin
  /// (world coordinates, the camera's position) for every block alike.
  Vec3 FrameOrigin;
  RayCamera FrameCamera;
  Shading FrameLighting;
  IntegrationSettings Integration; // Integration.Shader is set by the tracer
  const std::vector<std::uint64_t>* VisibleBrickBits = nullptr; // null: no skipping
  LocatorStrategy Strategy = vtkCurvilinearRayCaster::CELL_WALK;
  double DepthTolerance = 0.0; // crossings closer than this are one crossing
  /// The box of the cells turned inside out, empty unless cells fold over one another.
  /// Such cells can reach out through the boundary faces, and the fold, not a boundary
  /// face, then bounds the grid: rays are sampled throughout this box, besides between
  /// their boundary crossings.
  Box InvertedCells;
};

class BlockTracer
{
public:
  virtual ~BlockTracer() = default;

  /// Bins the block's quads and boxes into the image tiles for this frame.
  virtual void Bin() = 0;

  /**
   * Where pixel (i, j)'s ray (in tile) is inside the block and may see something, within
   * [tNear, tFar]. Returns false when there is nothing to sample.
   */
  virtual bool Trace(int tile, int i, int j, double tNear, double tFar, BlockRay& ray,
    long long& boundaryTests) const = 0;

  /// A marcher for one thread, counting into counters.
  virtual std::unique_ptr<BlockMarcher> NewMarcher(
    const TransferFunction& transfer, MarchCounters& counters) const = 0;
};

template <typename GridT>
class TypedBlockTracer : public BlockTracer
{
public:
  /// Keeps copies of the grid's view and the block's frame for the frame's duration.
  TypedBlockTracer(const GridT& grid, const BlockFrame& frame)
    : Grid(grid)
    , FrameGrid(grid)
    , Frame(frame)
  {
    this->Frame.Settings.Shader = this->Frame.Lighting.Enabled ? &this->Frame.Lighting : nullptr;
    this->Frame.Integration.Shader =
      this->Frame.FrameLighting.Enabled ? &this->Frame.FrameLighting : nullptr;
    this->FrameGrid.Origin = frame.FrameOrigin;
  }

  void Bin() override
  {
    this->BinBricks();
    this->BinQuads();
  }

  bool Trace(int tile, int i, int j, double tNear, double tFar, BlockRay& ray,
    long long& boundaryTests) const override
  {
    this->Frame.Camera.Ray(i, j, ray.Ray.GridOrigin, ray.Ray.GridDirection);
    const Vec3& origin = ray.Ray.GridOrigin;
    const Vec3& direction = ray.Ray.GridDirection;
    // No cell lies outside the grid's box: a stretch that the boundary crossings leave
    // open (folded or degenerate boundaries) must not run on to the far plane.
    double tBoxNear, tBoxFar;
    const Vec3 inverse(1.0 / direction[0], 1.0 / direction[1], 1.0 / direction[2]);
    if (!this->Frame.BrickSet->GridBounds().Intersect(origin, inverse, tBoxNear, tBoxFar))
    {
      return false;
    }
    tNear = std::max(tNear, tBoxNear);
    tFar = std::min(tFar, tBoxFar);
    if (!(tNear <= tFar))
    {
      return false;
    }
    if (!this->FindSpans(tile, i, j, ray, inverse, tNear, tFar))
    {
      return false; // the ray sees no brick that could be visible
    }
    this->FindIntervals(tile, i, j, ray, inverse, tNear, tFar, boundaryTests);
    if (ray.Intervals.empty())
    {
      return false;
    }
    if (this->Frame.Strategy == vtkCurvilinearRayCaster::CELL_WALK)
    {
      this->Frame.FrameCamera.Ray(i, j, ray.Ray.Origin, ray.Ray.Direction);
    }
    return true;
  }

  std::unique_ptr<BlockMarcher> NewMarcher(
    const TransferFunction& transfer, MarchCounters& counters) const override
  {
    if (this->Frame.Strategy == vtkCurvilinearRayCaster::CELL_WALK)
    {
      return std::unique_ptr<BlockMarcher>(
        new WalkMarcher(this->FrameGrid, this->Grid, this->Frame, transfer, counters));
    }
    return std::unique_ptr<BlockMarcher>(
      new SampleMarcher(this->Grid, this->Frame, transfer, counters));
  }

private:
  /// The report's locators and fixed steps (vtkCurvilinearRayMarcher.h).
  class SampleMarcher : public BlockMarcher
  {
  public:
    SampleMarcher(const GridT& grid, const BlockFrame& frame, const TransferFunction& transfer,
      MarchCounters& counters)
      : Implementation(grid, *frame.BrickSet, transfer, frame.Settings, frame.Strategy, counters)
      , Stages(counters.Stages)
    {
    }
    bool March(const BlockRay& ray, const RayInterval& interval, Accumulator& result) override
    {
      this->Stages.Switch(Stage::FixedSteps);
      return this->Implementation.March(
        ray.Ray.GridOrigin, ray.Ray.GridDirection, interval, ray.Spans, result);
    }

  private:
    RayMarcher<GridT> Implementation;
    StageClock& Stages;
  };

  /**
   * The cell walk (vtkCurvilinearCellMarcher.h). Rays that cross the box of the grid's
   * inverted cells are cut into fixed steps as the report does, the scalar located among
   * the cells point by point, and each step integrated to the tolerance
   * (vtkCurvilinearStepIntegrator.h; cell data and maximum or minimum intensity are
   * sampled at the steps' middles): where cells fold over one another no walk from face
   * to face follows the ray, and the boundary faces may not bound the grid (the stretches
   * that no boundary face bounds, where folded cells reach out of it, are stepped too).
   */
  class WalkMarcher : public BlockMarcher
  {
  public:
    WalkMarcher(const GridT& frameGrid, const GridT& grid, const BlockFrame& frame,
      const TransferFunction& transfer, MarchCounters& counters)
      : Walk(frameGrid, grid, *frame.BrickSet, frame.VisibleBrickBits, frame.Integration,
          frame.Settings, counters)
      , Samples(grid, *frame.BrickSet, transfer, frame.Settings, frame.Strategy, counters)
      , Steps(grid, *frame.BrickSet, frame.Integration, frame.Settings, counters)
      , Stages(counters.Stages)
      , Stepped(grid.ScalarAssociation == Association::Points &&
          frame.Settings.Blend == vtkCurvilinearRayCaster::COMPOSITE_BLEND)
    {
    }
    bool March(const BlockRay& ray, const RayInterval& interval, Accumulator& result) override
    {
      if (interval.Uncovered || ray.NearFolds)
      {
        this->Stages.Switch(Stage::FixedSteps);
        return this->Stepped ? this->Steps.March(ray.Ray, interval, ray.Spans, result)
                             : this->Samples.March(ray.Ray.GridOrigin, ray.Ray.GridDirection,
                                 interval, ray.Spans, result);
      }
      return this->Walk.March(ray.Ray, interval, ray.Spans, result);
    }

  private:
    CellMarcher<GridT> Walk;
    RayMarcher<GridT> Samples;
    StepIntegrator<GridT> Steps; // point data, composited: integrated to the tolerance
    StageClock& Stages;
    bool Stepped;
  };

  void BinBricks()
  {
    const RayCamera& camera = this->Frame.Camera;
    this->Boxes.Reset(camera.Width, camera.Height, 0);
    this->TileHasBoxes.assign(static_cast<std::size_t>(this->Boxes.NumberOfTiles()), 1);
    if (!this->Frame.VisibleBricks)
    {
      this->Boxes.Finish();
      return;
    }
    const auto& visible = *this->Frame.VisibleBricks;
    for (std::size_t n = 0; n < visible.size(); ++n)
    {
      const Box& box = this->Frame.BrickSet->Bounds(visible[n]);
      Vec3 corners[8];
      for (int c = 0; c < 8; ++c)
      {
        corners[c] = box.Corner(c);
      }
      PixelRect rect;
      if (ProjectedRect(camera, corners, 8, rect))
      {
        this->Boxes.Add(static_cast<int>(n), rect);
      }
    }
    this->Boxes.Finish();
    for (int t = 0; t < this->Boxes.NumberOfTiles(); ++t)
    {
      this->TileHasBoxes[t] = this->Boxes.Begin(t) < this->Boxes.End(t);
    }
  }

  void BinQuads()
  {
    const RayCamera& camera = this->Frame.Camera;
    const BoundarySurface& boundary = *this->Frame.Boundary;
    this->Quads.Reset(camera.Width, camera.Height, static_cast<int>(boundary.NumberOfQuads()));
    std::vector<Vec3> projected; // per face point: pixel x, pixel y, depth (NaN: unprojectable)
    for (int face = 0; face < 6; ++face)
    {
      const int pointsA = boundary.FaceCells(face, 0) + 1,
                pointsB = boundary.FaceCells(face, 1) + 1;
      projected.resize(static_cast<std::size_t>(pointsA) * pointsB);
      vtkSMPTools::For(0, pointsB,
        [&](vtkIdType first, vtkIdType last)
        {
          for (vtkIdType b = first; b < last; ++b)
          {
            for (int a = 0; a < pointsA; ++a)
            {
              const Vec3 p = this->Grid.Point(boundary.FacePoint(face, a, static_cast<int>(b)));
              Vec3& out = projected[static_cast<std::size_t>(b) * pointsA + a];
              if (!camera.Project(p, out[0], out[1]))
              {
                out[0] = out[1] = std::nan("");
              }
              out[2] = camera.Depth(p);
            }
          }
        });
      const long long firstQuad = boundary.FirstQuad(face);
      for (int b = 0; b + 1 < pointsB; ++b)
      {
        for (int a = 0; a + 1 < pointsA; ++a)
        {
          const Vec3* corner[4] = { &projected[static_cast<std::size_t>(b) * pointsA + a],
            &projected[static_cast<std::size_t>(b) * pointsA + a + 1],
            &projected[static_cast<std::size_t>(b + 1) * pointsA + a + 1],
            &projected[static_cast<std::size_t>(b + 1) * pointsA + a] };
          PixelRect rect;
          if (RectOfProjected(camera, corner, 4, rect) && this->ReachesBoxes(rect))
          {
            this->Quads.Add(
              static_cast<int>(firstQuad + static_cast<long long>(b) * (pointsA - 1) + a), rect);
          }
        }
      }
    }
    this->Quads.Finish();
  }

  /// Whether some tile under rect has a visible brick box.
  bool ReachesBoxes(const PixelRect& rect) const
  {
    for (int ty = rect.Y0 / TileSize; ty <= rect.Y1 / TileSize; ++ty)
    {
      for (int tx = rect.X0 / TileSize; tx <= rect.X1 / TileSize; ++tx)
      {
        if (this->TileHasBoxes[tx + ty * this->Boxes.TilesX()])
        {
          return true;
        }
      }
    }
    return false;
  }

  /// Stretches of the ray inside non-transparent brick boxes; false if there are none.
  bool FindSpans(
    int tile, int i, int j, BlockRay& ray, const Vec3& inverse, double tNear, double tFar) const
  {
    std::vector<Span>& spans = ray.Spans;
    spans.clear();
    if (!this->Frame.VisibleBricks)
    {
      spans.push_back({ tNear, tFar });
      return true;
    }
    const auto& visible = *this->Frame.VisibleBricks;
    for (int n = this->Boxes.Begin(tile); n < this->Boxes.End(tile); ++n)
    {
      if (!this->Boxes.Rect(n).Contains(i, j))
      {
        continue;
      }
      double t0, t1;
      const Box& box = this->Frame.BrickSet->Bounds(visible[this->Boxes.Item(n)]);
      if (box.Intersect(ray.Ray.GridOrigin, inverse, t0, t1))
      {
        t0 = std::max(t0, tNear);
        t1 = std::min(t1, tFar);
        if (t0 <= t1)
        {
          spans.push_back({ t0, t1, visible[this->Boxes.Item(n)] });
        }
      }
    }
    if (spans.empty())
    {
      return false;
    }
    std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.T0 < b.T0; });
    std::size_t merged = 0;
    for (std::size_t n = 1; n < spans.size(); ++n)
    {
      if (spans[n].T0 <= spans[merged].T1)
      {
        spans[merged].T1 = std::max(spans[merged].T1, spans[n].T1);
      }
      else
      {
        spans[++merged] = spans[n];
      }
    }
    spans.resize(merged + 1);
    return true;
  }

  /// Where the ray is inside the block: between its crossings of the boundary faces, and
  /// wherever it is in the box of inverted cells (BlockFrame::InvertedCells), where each
  /// sample is located among the cells (one in none is empty).
  void FindIntervals(int tile, int i, int j, BlockRay& ray, const Vec3& inverse, double tNear,
    double tFar, long long& boundaryTests) const
  {
    const BoundarySurface& boundary = *this->Frame.Boundary;
    ray.Hits.clear();
    for (int n = this->Quads.Begin(tile); n < this->Quads.End(tile); ++n)
    {
      if (!this->Quads.Rect(n).Contains(i, j))
      {
        continue;
      }
      const long long q = this->Quads.Item(n);
      long long corners[4], cell;
      boundary.Quad(q, corners, cell);
      Vec3 points[4];
      for (int c = 0; c < 4; ++c)
      {
        points[c] = this->Grid.Point(corners[c]);
      }
      boundary.IntersectQuad(q, ray.Ray.GridOrigin, ray.Ray.GridDirection, points, cell, ray.Hits);
      ++boundaryTests;
    }
    BuildIntervals(ray.Hits, tNear, tFar, this->Frame.DepthTolerance, ray.Intervals);
    double t0, t1;
    ray.NearFolds = !this->Frame.InvertedCells.Empty() &&
      this->Frame.InvertedCells.Intersect(ray.Ray.GridOrigin, inverse, t0, t1) &&
      std::max(t0, tNear) <= std::min(t1, tFar);
    if (ray.NearFolds)
    {
      AddUncovered(RayInterval{ std::max(t0, tNear), std::min(t1, tFar), -1 }, ray.Intervals);
    }
  }

  const GridT Grid;
  GridT FrameGrid; // the same grid, in the frame's coordinates
  BlockFrame Frame;
  TileBins Quads;
  TileBins Boxes;
  std::vector<char> TileHasBoxes;
};

} // namespace vtkCurvilinear

#endif
