// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkCurvilinearTileBins.h
 * @brief  Sorts boundary quads and brick boxes into the image tiles they may cover.
 *
 * Internal header of CurvilinearVolume::RayCast. Intersecting every ray with a tree of
 * boundary faces would cost a traversal per pixel; instead, once per frame, each quad (and
 * each non-transparent brick box) is projected, its conservative pixel rectangle computed,
 * and its index appended to the bins of the tiles that rectangle overlaps. A pixel then
 * tests only the items of its tile whose rectangle contains it, with the exact 3-D test,
 * so the projection only culls and can never lose a hit. Items that straddle the eye plane
 * of a perspective camera cover the whole image; items entirely behind it cover nothing.
 */
#ifndef vtkCurvilinearTileBins_h
#define vtkCurvilinearTileBins_h

#include "vtkCurvilinearRayCamera.h"

#include <vector>

namespace vtkCurvilinear
{

/// Inclusive pixel index rectangle.
struct PixelRect
{
  int X0, Y0, X1, Y1;
  bool Contains(int i, int j) const { return i >= X0 && i <= X1 && j >= Y0 && j <= Y1; }
};

constexpr int TileSize = 16;

/**
 * Conservative pixel rectangle of the points' convex hull as the camera sees it. Returns
 * false when no pixel can see any of them.
 */
bool ProjectedRect(const RayCamera& camera, const Vec3* points, int count, PixelRect& rect);

/**
 * The same from points already projected: (pixel x, pixel y, depth), with NaN pixel
 * coordinates for points the camera cannot project.
 */
bool RectOfProjected(
  const RayCamera& camera, const Vec3* const* projected, int count, PixelRect& rect);

class TileBins
{
public:
  /// Starts a frame: image of width x height pixels, items numbered 0..count-1.
  void Reset(int width, int height, int count);

  /// Records item's rectangle (call for each visible item, in increasing item order).
  void Add(int item, const PixelRect& rect);

  /// Builds the per-tile lists after all Add() calls.
  void Finish();

  int TilesX() const { return this->NumberOfTilesX; }
  int TilesY() const { return this->NumberOfTilesY; }
  int NumberOfTiles() const { return this->NumberOfTilesX * this->NumberOfTilesY; }

  /// Items binned to tile t: [Begin(t), End(t)) index into Item()/Rect().
  int Begin(int tile) const { return this->Offsets[tile]; }
  int End(int tile) const { return this->Offsets[tile + 1]; }
  int Item(int n) const { return this->Entries[n].Item; }
  const PixelRect& Rect(int n) const { return this->Entries[n].Rect; }

private:
  struct Entry
  {
    int Item;
    PixelRect Rect;
  };
  int NumberOfTilesX = 0;
  int NumberOfTilesY = 0;
  std::vector<Entry> Added;
  std::vector<int> Offsets;
  std::vector<Entry> Entries;
};

} // namespace vtkCurvilinear

#endif
