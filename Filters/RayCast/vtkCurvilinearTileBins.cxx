// Per-frame binning of projected quads and boxes into image tiles (see the header).
#include "vtkCurvilinearTileBins.h"

#include <algorithm>
#include <cmath>

namespace vtkCurvilinear
{

//------------------------------------------------------------------------------
bool ProjectedRect(const RayCamera& camera, const Vec3* points, int count, PixelRect& rect)
{
  double lo[2] = { HUGE_VAL, HUGE_VAL }, hi[2] = { -HUGE_VAL, -HUGE_VAL };
  bool anyInFront = false, anyUnprojectable = false;
  for (int n = 0; n < count; ++n)
  {
    anyInFront = anyInFront || camera.Depth(points[n]) >= 0.0;
    double px, py;
    if (!camera.Project(points[n], px, py))
    {
      anyUnprojectable = true;
      continue;
    }
    lo[0] = std::min(lo[0], px);
    lo[1] = std::min(lo[1], py);
    hi[0] = std::max(hi[0], px);
    hi[1] = std::max(hi[1], py);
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
  // Pixel i's ray passes through x = i + 0.5; widen by a pixel against rounding.
  auto toPixel = [](double x, int size) {
    return static_cast<int>(std::max(-1.0, std::min(static_cast<double>(size), std::floor(x))));
  };
  rect.X0 = std::max(0, toPixel(lo[0] - 0.5, camera.Width) - 1);
  rect.Y0 = std::max(0, toPixel(lo[1] - 0.5, camera.Height) - 1);
  rect.X1 = std::min(camera.Width - 1, toPixel(hi[0] - 0.5, camera.Width) + 1);
  rect.Y1 = std::min(camera.Height - 1, toPixel(hi[1] - 0.5, camera.Height) + 1);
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
  auto forEachTile = [this](const PixelRect& rect, auto&& visit) {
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
    forEachTile(entry.Rect, [this, &fill, &entry](int tile) { this->Entries[fill[tile]++] = entry; });
  }
}

} // namespace vtkCurvilinear
