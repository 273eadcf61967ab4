// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// One frame over one or more blocks, and fragment compositing (see the header).
#include "vtkCurvilinearFrame.h"

#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace vtkCurvilinear
{

//------------------------------------------------------------------------------
void FrameCounters::Add(const FrameCounters& other)
{
  this->March.Samples += other.March.Samples;
  this->March.Jumps += other.March.Jumps;
  this->March.Walk.Add(other.March.Walk);
  this->March.Integration.Add(other.March.Integration);
  this->March.Stages.Add(other.March.Stages);
  this->EstimateSquares += other.EstimateSquares;
  this->EstimateMaximum = std::max(this->EstimateMaximum, other.EstimateMaximum);
  this->March.Locator.CellsVisited += other.March.Locator.CellsVisited;
  this->March.Locator.WalkSteps += other.March.Locator.WalkSteps;
  this->March.Locator.GlobalSearches += other.March.Locator.GlobalSearches;
  this->March.Locator.PointsCompared += other.March.Locator.PointsCompared;
  this->Rays += other.Rays;
  this->RaysTerminatedEarly += other.RaysTerminatedEarly;
  this->BoundaryTests += other.BoundaryTests;
}

namespace
{
/// A stretch of the current ray: its depth, block and index in that block's list.
struct Stretch
{
  double T0;
  int Block;
  int Index;
};

class TileRenderer
{
public:
  TileRenderer(const std::vector<const BlockTracer*>& blocks, const FrameSettings& settings,
    float* image, bool fragments)
    : Blocks(blocks)
    , Settings(settings)
    , Image(image)
    , KeepFragments(fragments)
  {
    const RayCamera& camera = settings.Camera;
    this->TilesX = (camera.Width + TileSize - 1) / TileSize;
    const int tiles = this->TilesX * ((camera.Height + TileSize - 1) / TileSize);
    if (fragments)
    {
      this->TileFragments.resize(static_cast<std::size_t>(tiles));
      this->PixelCounts.assign(static_cast<std::size_t>(camera.Width) * camera.Height, 0);
    }
  }

  int NumberOfTiles() const
  {
    return this->TilesX * ((this->Settings.Camera.Height + TileSize - 1) / TileSize);
  }

  void Initialize() {}
  void operator()(vtkIdType begin, vtkIdType end)
  {
    Scratch& scratch = this->Local.Local();
    if (scratch.Marchers.empty())
    {
      scratch.Rays.resize(this->Blocks.size());
      for (const BlockTracer* block : this->Blocks)
      {
        scratch.Marchers.push_back(
          block->NewMarcher(*this->Settings.Transfer, scratch.Counters.March));
      }
    }
    for (vtkIdType tile = begin; tile < end; ++tile)
    {
      this->RenderTile(static_cast<int>(tile), scratch);
    }
  }
  void Reduce() {}

  /**
   * Whether the abort flag is set; a pixel that sees it is left unfinished, and so is the
   * frame. Relaxed: the flag only asks to stop; nothing is published through it.
   */
  bool SeesAbort()
  {
    const bool abort =
      this->Settings.Abort && this->Settings.Abort->load(std::memory_order_relaxed);
    if (abort)
    {
      this->Unfinished = true;
    }
    return abort;
  }

  /// Whether some pixel was left unfinished (black, or with its fragments missing).
  bool IsUnfinished() const { return this->Unfinished; }

  FrameCounters Counters()
  {
    FrameCounters total;
    for (const Scratch& scratch : this->Local)
    {
      total.Add(scratch.Counters);
    }
    return total;
  }

  /// Gathers the tiles' fragments in pixel order.
  void Collect(FragmentImage& out) const
  {
    const RayCamera& camera = this->Settings.Camera;
    const std::size_t pixels = static_cast<std::size_t>(camera.Width) * camera.Height;
    out.Offsets.assign(pixels + 1, 0);
    for (std::size_t p = 0; p < pixels; ++p)
    {
      out.Offsets[p + 1] = out.Offsets[p] + this->PixelCounts[p];
    }
    out.Fragments.resize(static_cast<std::size_t>(out.Offsets.back()));
    // Within a tile, fragments are stored pixel by pixel in row-major order.
    for (std::size_t tile = 0; tile < this->TileFragments.size(); ++tile)
    {
      const int tx = static_cast<int>(tile) % this->TilesX,
                ty = static_cast<int>(tile) / this->TilesX;
      std::size_t next = 0;
      for (int j = ty * TileSize; j < std::min(camera.Height, (ty + 1) * TileSize); ++j)
      {
        for (int i = tx * TileSize; i < std::min(camera.Width, (tx + 1) * TileSize); ++i)
        {
          const std::size_t p = static_cast<std::size_t>(j) * camera.Width + i;
          for (long long f = out.Offsets[p]; f < out.Offsets[p + 1]; ++f)
          {
            out.Fragments[static_cast<std::size_t>(f)] = this->TileFragments[tile][next++];
          }
        }
      }
    }
  }

private:
  struct Scratch
  {
    std::vector<BlockRay> Rays;
    std::vector<std::shared_ptr<BlockMarcher>>
      Marchers; // shared_ptr: scratch is copied from an empty exemplar
    std::vector<Stretch> Stretches;
    FrameCounters Counters;
  };

  void RenderTile(int tile, Scratch& scratch)
  {
    const RayCamera& camera = this->Settings.Camera;
    const int tx = tile % this->TilesX, ty = tile / this->TilesX;
    const int i1 = std::min(camera.Width, (tx + 1) * TileSize);
    const int j1 = std::min(camera.Height, (ty + 1) * TileSize);
    for (int j = ty * TileSize; j < j1; ++j)
    {
      for (int i = tx * TileSize; i < i1; ++i)
      {
        this->RenderPixel(tile, i, j, scratch);
      }
    }
  }

  void RenderPixel(int tile, int i, int j, Scratch& scratch)
  {
    const RayCamera& camera = this->Settings.Camera;
    const std::size_t pixel = static_cast<std::size_t>(j) * camera.Width + i;
    float* rgba = this->Image + 4 * pixel;
    rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0.0f;
    float* error = this->Settings.ErrorImage ? this->Settings.ErrorImage + 4 * pixel : nullptr;
    if (error)
    {
      error[0] = error[1] = error[2] = error[3] = 0.0f;
    }
    if (this->SeesAbort())
    {
      return;
    }
    ++scratch.Counters.Rays;
    StageClock& stages = scratch.Counters.March.Stages;
    stages.StartRay(StageClock::Sampled(i, j));
    this->RenderRay(tile, i, j, pixel, rgba, error, scratch);
    stages.EndRay();
  }

  /// RenderPixel's work on the pixel's ray, once its image values (rgba, error) are cleared.
  void RenderRay(
    int tile, int i, int j, std::size_t pixel, float* rgba, float* error, Scratch& scratch)
  {
    const RayCamera& camera = this->Settings.Camera;
    Vec3 origin, direction;
    camera.Ray(i, j, origin, direction);
    const double tNear = camera.Parallel
      ? this->Settings.NearPlaneDistance
      : this->Settings.NearPlaneDistance / Dot(direction, camera.Direction);
    const double tFar =
      this->Settings.RayEnd ? static_cast<double>(this->Settings.RayEnd[pixel]) : HUGE_VAL;
    if (!(tFar > tNear))
    {
      return;
    }
    scratch.Stretches.clear();
    for (std::size_t b = 0; b < this->Blocks.size(); ++b)
    {
      BlockRay& ray = scratch.Rays[b];
      if (this->Blocks[b]->Trace(tile, i, j, tNear, tFar, ray, scratch.Counters.BoundaryTests))
      {
        for (std::size_t k = 0; k < ray.Intervals.size(); ++k)
        {
          scratch.Stretches.push_back(
            { ray.Intervals[k].T0, static_cast<int>(b), static_cast<int>(k) });
        }
      }
    }
    if (scratch.Stretches.empty())
    {
      return;
    }
    std::sort(scratch.Stretches.begin(), scratch.Stretches.end(),
      [](const Stretch& x, const Stretch& y)
      {
        return x.T0 != y.T0 ? x.T0 < y.T0
                            : (x.Block != y.Block ? x.Block < y.Block : x.Index < y.Index);
      });
    Accumulator result;
    result.Reset(this->Settings.Blend);
    for (const Stretch& stretch : scratch.Stretches)
    {
      const BlockRay& ray = scratch.Rays[stretch.Block];
      const RayInterval& interval = ray.Intervals[stretch.Index];
      if (this->KeepFragments)
      {
        result.Reset(this->Settings.Blend);
      }
      const bool opaque = scratch.Marchers[stretch.Block]->March(ray, interval, result);
      scratch.Counters.March.Stages.Switch(Stage::Rays);
      if (result.Aborted)
      {
        // Told by the marcher, not read again: the flag may have been cleared since.
        this->Unfinished = true;
        return;
      }
      if (this->KeepFragments)
      {
        this->AddFragment(tile, pixel, interval, result);
      }
      else if (opaque)
      {
        ++scratch.Counters.RaysTerminatedEarly;
        break;
      }
    }
    if (!this->KeepFragments)
    {
      result.Finish(*this->Settings.Transfer, this->Settings.Blend, rgba);
      this->AddEstimate(result, error, scratch.Counters);
    }
  }

  /// The pixel's estimated error, into the image of estimates (if any) and the counters.
  void AddEstimate(const Accumulator& result, float* error, FrameCounters& counters) const
  {
    if (this->Settings.Blend != vtkCurvilinearRayCaster::COMPOSITE_BLEND)
    {
      return;
    }
    float estimate[4];
    result.Estimate(estimate);
    for (int k = 0; k < 4; ++k)
    {
      counters.EstimateSquares += static_cast<double>(estimate[k]) * estimate[k];
      counters.EstimateMaximum =
        std::max(counters.EstimateMaximum, static_cast<double>(estimate[k]));
      if (error)
      {
        error[k] = estimate[k];
      }
    }
  }

  void AddFragment(
    int tile, std::size_t pixel, const RayInterval& interval, const Accumulator& result)
  {
    Fragment fragment{ interval.T0, interval.T1, { 0, 0, 0, 0 } };
    if (this->Settings.Blend == vtkCurvilinearRayCaster::COMPOSITE_BLEND)
    {
      if (!(result.Alpha > 0.0))
      {
        return;
      }
      for (int k = 0; k < 3; ++k)
      {
        fragment.Value[k] = result.Color[k];
      }
      fragment.Value[3] = result.Alpha;
    }
    else
    {
      if (!result.HasExtreme)
      {
        return;
      }
      fragment.Value[0] = result.Extreme;
      fragment.Value[3] = 1.0;
    }
    this->TileFragments[static_cast<std::size_t>(tile)].push_back(fragment);
    ++this->PixelCounts[pixel];
  }

  const std::vector<const BlockTracer*>& Blocks;
  const FrameSettings& Settings;
  float* Image;
  bool KeepFragments;
  int TilesX = 0;
  std::vector<std::vector<Fragment>> TileFragments;
  std::vector<long long> PixelCounts;
  vtkSMPThreadLocal<Scratch> Local;
  std::atomic<bool> Unfinished{ false };
};
} // namespace

//------------------------------------------------------------------------------
FrameCounters RenderFrame(const std::vector<const BlockTracer*>& blocks,
  const FrameSettings& settings, float* image, FragmentImage* fragments,
  const std::function<bool(double)>& progress, bool& completed)
{
  TileRenderer renderer(blocks, settings, image, fragments != nullptr);
  // Progress is reported between bands of tiles, up to twenty a frame. Each band is a
  // parallel loop whose threads wait for each other at its end, so it needs many tiles:
  // with one tile a band (a 96 x 96 image has 36 tiles, as the mapper renders while the
  // camera moves) only one thread worked. At least 32 whatever the thread count, so that
  // how often progress is reported does not depend on the machine.
  const int tiles = renderer.NumberOfTiles();
  const int bands = std::max(1, std::min(20, tiles / 32));
  const int band = (tiles + bands - 1) / bands;
  int last = 0;
  while (last < tiles)
  {
    const int first = last;
    last = std::min(tiles, first + band);
    vtkSMPTools::For(first, last, 1, renderer);
    if (renderer.IsUnfinished() || !progress(static_cast<double>(last) / tiles))
    {
      break;
    }
  }
  completed = last == tiles && !renderer.IsUnfinished();
  if (fragments && completed)
  {
    renderer.Collect(*fragments);
  }
  return renderer.Counters();
}

//------------------------------------------------------------------------------
void CompositeFragments(const std::vector<const FragmentImage*>& parts, int pixels,
  const TransferFunction& transfer, BlendMode blend, float* image)
{
  vtkSMPTools::For(0, pixels,
    [&](vtkIdType first, vtkIdType last)
    {
      std::vector<const Fragment*> sorted;
      for (vtkIdType p = first; p < last; ++p)
      {
        sorted.clear();
        for (const FragmentImage* part : parts)
        {
          for (long long f = part->Offsets[p]; f < part->Offsets[p + 1]; ++f)
          {
            sorted.push_back(&part->Fragments[static_cast<std::size_t>(f)]);
          }
        }
        // Stable: equal depths keep the order of the parts.
        std::stable_sort(sorted.begin(), sorted.end(),
          [](const Fragment* a, const Fragment* b) { return a->T0 < b->T0; });
        Accumulator result;
        result.Reset(blend);
        for (const Fragment* fragment : sorted)
        {
          if (blend == vtkCurvilinearRayCaster::COMPOSITE_BLEND)
          {
            const double weight = 1.0 - result.Alpha;
            for (int k = 0; k < 3; ++k)
            {
              result.Color[k] += weight * fragment->Value[k];
            }
            result.Alpha += weight * fragment->Value[3];
          }
          else
          {
            const double value = fragment->Value[0];
            const bool better = blend == vtkCurvilinearRayCaster::MAXIMUM_INTENSITY_BLEND
              ? value > result.Extreme
              : value < result.Extreme;
            result.Extreme = better ? value : result.Extreme;
            result.HasExtreme = true;
          }
        }
        result.Finish(transfer, blend, image + 4 * p);
      }
    });
}

} // namespace vtkCurvilinear
