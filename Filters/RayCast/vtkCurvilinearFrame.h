/**
 * @file   vtkCurvilinearFrame.h
 * @brief  Renders one frame: bins the scene into tiles, then casts every pixel's ray.
 *
 * Internal header of CurvilinearVolume::RayCast. Binning (boundary quads, non-transparent
 * brick boxes) runs once per frame; the tiles are then rendered in parallel with
 * vtkSMPTools, each thread with its own scratch buffers and counters. A pixel's result
 * depends only on its own ray, so the image is the same for any number of threads.
 */
#ifndef vtkCurvilinearFrame_h
#define vtkCurvilinearFrame_h

#include "vtkCurvilinearBoundarySurface.h"
#include "vtkCurvilinearBricks.h"
#include "vtkCurvilinearRayMarcher.h"
#include "vtkCurvilinearTileBins.h"

#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace vtkCurvilinear
{

/// Everything a frame needs besides the grid; built by vtkCurvilinearRayCaster.
struct FrameInputs
{
  const BoundarySurface* Boundary = nullptr;
  const Bricks* BrickSet = nullptr;
  const std::vector<long long>* VisibleBricks = nullptr; // null: no empty-space skipping
  const TransferFunction* Transfer = nullptr;
  MarchSettings Settings;
  LocatorStrategy Strategy = LocatorStrategy::CellWalk;
  RayCamera Camera;
  double NearPlaneDistance = 0.0;
  const float* RayEnd = nullptr; // per pixel, or null
  double DepthTolerance = 0.0;   // crossings closer than this are one crossing
};

/// Summed work counters of a frame.
struct FrameCounters
{
  MarchCounters March;
  long long Rays = 0;
  long long BoundaryTests = 0;

  void Add(const FrameCounters& other)
  {
    this->March.Samples += other.March.Samples;
    this->March.RaysTerminatedEarly += other.March.RaysTerminatedEarly;
    this->March.Locator.CellsVisited += other.March.Locator.CellsVisited;
    this->March.Locator.WalkSteps += other.March.Locator.WalkSteps;
    this->March.Locator.GlobalSearches += other.March.Locator.GlobalSearches;
    this->March.Locator.PointsCompared += other.March.Locator.PointsCompared;
    this->Rays += other.Rays;
    this->BoundaryTests += other.BoundaryTests;
  }
};

template <typename GridT>
class FrameRenderer
{
public:
  FrameRenderer(const GridT& grid, const FrameInputs& inputs, float* image)
    : Grid(grid)
    , Inputs(inputs)
    , Image(image)
  {
  }

  FrameCounters Render()
  {
    this->BinQuads();
    this->BinBricks();
    vtkSMPTools::For(0, this->Quads.NumberOfTiles(), 1, *this);
    FrameCounters total;
    for (const Scratch& scratch : this->Local)
    {
      total.Add(scratch.Counters);
    }
    return total;
  }

  // vtkSMPTools functor interface.
  void Initialize() {}
  void operator()(vtkIdType begin, vtkIdType end)
  {
    Scratch& scratch = this->Local.Local();
    RayMarcher<GridT> marcher(this->Grid, *this->Inputs.BrickSet, *this->Inputs.Transfer,
      this->Inputs.Settings, this->Inputs.Strategy, scratch.Counters.March);
    for (vtkIdType tile = begin; tile < end; ++tile)
    {
      this->RenderTile(static_cast<int>(tile), marcher, scratch);
    }
  }
  void Reduce() {}

private:
  struct Scratch
  {
    std::vector<BoundaryHit> Hits;
    std::vector<RayInterval> Intervals;
    std::vector<Span> Spans;
    FrameCounters Counters;
  };

  void BinQuads()
  {
    const RayCamera& camera = this->Inputs.Camera;
    const BoundarySurface& boundary = *this->Inputs.Boundary;
    const int quads = static_cast<int>(boundary.NumberOfQuads());
    this->Quads.Reset(camera.Width, camera.Height, quads);
    for (int q = 0; q < quads; ++q)
    {
      long long corners[4], cell;
      boundary.Quad(q, corners, cell);
      Vec3 points[4];
      for (int c = 0; c < 4; ++c)
      {
        points[c] = this->Grid.Point(corners[c]);
      }
      PixelRect rect;
      if (ProjectedRect(camera, points, 4, rect))
      {
        this->Quads.Add(q, rect);
      }
    }
    this->Quads.Finish();
  }

  void BinBricks()
  {
    const RayCamera& camera = this->Inputs.Camera;
    this->Boxes.Reset(camera.Width, camera.Height, 0);
    if (this->Inputs.VisibleBricks)
    {
      const auto& visible = *this->Inputs.VisibleBricks;
      for (std::size_t n = 0; n < visible.size(); ++n)
      {
        const Box& box = this->Inputs.BrickSet->Bounds(visible[n]);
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
    }
    this->Boxes.Finish();
  }

  void RenderTile(int tile, RayMarcher<GridT>& marcher, Scratch& scratch)
  {
    const RayCamera& camera = this->Inputs.Camera;
    const int tx = tile % this->Quads.TilesX(), ty = tile / this->Quads.TilesX();
    const int i0 = tx * TileSize, j0 = ty * TileSize;
    const int i1 = std::min(camera.Width, i0 + TileSize);
    const int j1 = std::min(camera.Height, j0 + TileSize);
    for (int j = j0; j < j1; ++j)
    {
      for (int i = i0; i < i1; ++i)
      {
        float* rgba = this->Image + 4 * (static_cast<long long>(j) * camera.Width + i);
        rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0.0f;
        ++scratch.Counters.Rays;
        Vec3 origin, direction;
        camera.Ray(i, j, origin, direction);
        const double tNear = camera.Parallel
          ? this->Inputs.NearPlaneDistance
          : this->Inputs.NearPlaneDistance / Dot(direction, camera.Direction);
        const double tFar = this->Inputs.RayEnd
          ? static_cast<double>(this->Inputs.RayEnd[static_cast<long long>(j) * camera.Width + i])
          : HUGE_VAL;
        if (!(tFar > tNear))
        {
          continue;
        }
        if (!this->FindSpans(tile, i, j, origin, direction, tNear, tFar, scratch.Spans))
        {
          continue; // the ray sees no brick that could be visible
        }
        this->FindIntervals(tile, i, j, origin, direction, tNear, tFar, scratch);
        if (!scratch.Intervals.empty())
        {
          marcher.March(origin, direction, scratch.Intervals, scratch.Spans, rgba);
        }
      }
    }
  }

  /// Stretches of the ray inside non-transparent brick boxes; false if there are none.
  bool FindSpans(int tile, int i, int j, const Vec3& origin, const Vec3& direction,
    double tNear, double tFar, std::vector<Span>& spans) const
  {
    spans.clear();
    if (!this->Inputs.VisibleBricks)
    {
      spans.push_back({ tNear, tFar });
      return true;
    }
    const Vec3 inverse(1.0 / direction[0], 1.0 / direction[1], 1.0 / direction[2]);
    const auto& visible = *this->Inputs.VisibleBricks;
    for (int n = this->Boxes.Begin(tile); n < this->Boxes.End(tile); ++n)
    {
      if (!this->Boxes.Rect(n).Contains(i, j))
      {
        continue;
      }
      double t0, t1;
      const Box& box = this->Inputs.BrickSet->Bounds(visible[this->Boxes.Item(n)]);
      if (box.Intersect(origin, inverse, t0, t1))
      {
        t0 = std::max(t0, tNear);
        t1 = std::min(t1, tFar);
        if (t0 <= t1)
        {
          spans.push_back({ t0, t1 });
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

  /// Where the ray is inside the grid, from its crossings of the boundary faces.
  void FindIntervals(int tile, int i, int j, const Vec3& origin, const Vec3& direction,
    double tNear, double tFar, Scratch& scratch) const
  {
    const BoundarySurface& boundary = *this->Inputs.Boundary;
    WatertightRay ray;
    ray.Set(origin, direction);
    scratch.Hits.clear();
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
      boundary.IntersectQuad(q, ray, points, cell, scratch.Hits);
      ++scratch.Counters.BoundaryTests;
    }
    BuildIntervals(scratch.Hits, tNear, tFar, this->Inputs.DepthTolerance, scratch.Intervals);
  }

  const GridT& Grid;
  const FrameInputs& Inputs;
  float* Image;
  TileBins Quads;
  TileBins Boxes;
  vtkSMPThreadLocal<Scratch> Local;
};

} // namespace vtkCurvilinear

#endif
