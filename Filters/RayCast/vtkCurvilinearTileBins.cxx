// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Per-frame binning of projected quads and boxes into image tiles (see the header).
#include "vtkCurvilinearTileBins.h"

#include <algorithm>
#include <cmath>

namespace vtkCurvilinear
{

//------------------------------------------------------------------------------
bool ProjectedRect(const RayCamera& camera, const Vec3* points, int count, PixelRect& rect)
{
  Vec3 projected[8];
  const Vec3* pointers[8];
  for (int n = 0; n < count; ++n)
  {
    if (!camera.Project(points[n], projected[n][0], projected[n][1]))
    {
      projected[n][0] = projected[n][1] = std::nan("");
    }
    projected[n][2] = camera.Depth(points[n]);
    pointers[n] = &projected[n];
  }
  return RectOfProjected(camera, pointers, count, rect);
}

//------------------------------------------------------------------------------
bool RectOfProjected(
  const RayCamera& camera, const Vec3* const* projected, int count, PixelRect& rect)
{
  double lo[2] = { HUGE_VAL, HUGE_VAL }, hi[2] = { -HUGE_VAL, -HUGE_VAL };
  bool anyInFront = false, anyUnprojectable = false;
  for (int n = 0; n < count; ++n)
  {
    const Vec3& p = *projected[n];
    anyInFront = anyInFront || p[2] >= 0.0;
    if (std::isnan(p[0]))
    {
      anyUnprojectable = true;
      continue;
    }
    lo[0] = std::min(lo[0], p[0]);
    lo[1] = std::min(lo[1], p[1]);
    hi[0] = std::max(hi[0], p[0]);
    hi[1] = std::max(hi[1], p[1]);
  }
  if (!anyInFront)
  {
    return false;
  }
  if (anyUnprojectable)
  {
    rect = { 0, 0, camera.Width - 1, camera.Height - 1 };
    return true;
  }
  // Pixel i's ray passes through x = i + 0.5: the pixels whose centres are inside the
  // projected hull, widened by a margin far above the rounding of the projection (a ray
  // through the item has its pixel centre inside the projection of the item's points).
  constexpr double margin = 1e-4;
  auto clampToImage = [](double x, int size)
  { return std::max(-1.0, std::min(static_cast<double>(size), x)); };
  rect.X0 =
    std::max(0, static_cast<int>(std::ceil(clampToImage(lo[0] - 0.5 - margin, camera.Width))));
  rect.Y0 =
    std::max(0, static_cast<int>(std::ceil(clampToImage(lo[1] - 0.5 - margin, camera.Height))));
  rect.X1 = std::min(camera.Width - 1,
    static_cast<int>(std::floor(clampToImage(hi[0] - 0.5 + margin, camera.Width))));
  rect.Y1 = std::min(camera.Height - 1,
    static_cast<int>(std::floor(clampToImage(hi[1] - 0.5 + margin, camera.Height))));
  return rect.X0 <= rect.X1 && rect.Y0 <= rect.Y1;
}

//------------------------------------------------------------------------------
void TileBins::Reset(int width, int height, int count)
{
  this->NumberOfTilesX = (width + TileSize - 1) / TileSize;
  this->NumberOfTilesY = (height + TileSize - 1) / TileSize;
  this->Added.clear();
  this->Added.reserve(static_cast<std::size_t>(count));
}

//------------------------------------------------------------------------------
void TileBins::Add(int item, const PixelRect& rect)
{
  this->Added.push_back({ item, rect });
}

//------------------------------------------------------------------------------
void TileBins::Finish()
{
  // Counting sort by tile; items keep their order within a tile, so results are the
  // same whatever the thread count.
  this->Offsets.assign(static_cast<std::size_t>(this->NumberOfTiles()) + 1, 0);
  auto forEachTile = [this](const PixelRect& rect, auto&& visit)
  {
    for (int ty = rect.Y0 / TileSize; ty <= rect.Y1 / TileSize; ++ty)
    {
      for (int tx = rect.X0 / TileSize; tx <= rect.X1 / TileSize; ++tx)
      {
        visit(tx + ty * this->NumberOfTilesX);
      }
    }
  };
  for (const Entry& entry : this->Added)
  {
    forEachTile(entry.Rect, [this](int tile) { ++this->Offsets[tile + 1]; });
  }
  for (int t = 0; t < this->NumberOfTiles(); ++t)
  {
    this->Offsets[t + 1] += this->Offsets[t];
  }
  this->Entries.resize(static_cast<std::size_t>(this->Offsets.back()));
  std::vector<int> fill(this->Offsets.begin(), this->Offsets.end() - 1);
  for (const Entry& entry : this->Added)
  {
    forEachTile(
      entry.Rect, [this, &fill, &entry](int tile) { this->Entries[fill[tile]++] = entry; });
  }
}

} // namespace vtkCurvilinear
