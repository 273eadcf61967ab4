// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkCurvilinearBricks.h
 * @brief  Bricks of cells with their world bounds and scalar ranges, and a tree over them.
 *
 * Internal header of CurvilinearVolume::RayCast. The grid's cells are grouped into bricks
 * of BrickCells^3 cells (fewer at the far ends). Each brick keeps its bounding box (floats
 * relative to the grid's local origin, rounded outwards so the box never cuts a cell) and
 * the range of the scalar values its cells can produce (trilinear interpolation stays
 * within the range of a cell's corners; blanked cells and NaN values are left out). With a
 * transfer function this says which bricks are certainly transparent: rays skip them. A
 * binary tree over the bricks, split in index space, finds the cells that may contain a
 * point anywhere in the grid, which is the point locator's last resort.
 */
#ifndef vtkCurvilinearBricks_h
#define vtkCurvilinearBricks_h

#include "vtkCurvilinearGridView.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace vtkCurvilinear
{

/// An axis-aligned box in float precision, relative to the grid's local origin.
struct Box
{
  float Min[3] = { std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
    std::numeric_limits<float>::max() };
  float Max[3] = { -std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(),
    -std::numeric_limits<float>::max() };

  /// The float box around a double box, rounded outwards so it contains it.
  void Set(const Vec3& lo, const Vec3& hi)
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Min[a] = std::nextafter(static_cast<float>(lo[a]), -HUGE_VALF);
      this->Max[a] = std::nextafter(static_cast<float>(hi[a]), HUGE_VALF);
    }
  }
  void Add(const Box& b)
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Min[a] = std::min(this->Min[a], b.Min[a]);
      this->Max[a] = std::max(this->Max[a], b.Max[a]);
    }
  }
  /// Whether nothing has been added (Intersect must not be asked then).
  bool Empty() const { return this->Min[0] > this->Max[0]; }
  bool Contains(const Vec3& p) const
  {
    return p[0] >= this->Min[0] && p[0] <= this->Max[0] && p[1] >= this->Min[1] &&
      p[1] <= this->Max[1] && p[2] >= this->Min[2] && p[2] <= this->Max[2];
  }
  /// Slab test: the ray's parameter range inside the box, false when it misses.
  bool Intersect(const Vec3& origin, const Vec3& inverseDirection, double& t0, double& t1) const
  {
    double lo = -HUGE_VAL, hi = HUGE_VAL;
    for (int a = 0; a < 3; ++a)
    {
      double ta = (this->Min[a] - origin[a]) * inverseDirection[a];
      double tb = (this->Max[a] - origin[a]) * inverseDirection[a];
      if (std::isnan(ta) || std::isnan(tb))
      {
        // The ray is parallel to this slab and starts on its plane: inside along it.
        if (origin[a] < this->Min[a] || origin[a] > this->Max[a])
        {
          return false;
        }
        continue;
      }
      if (ta > tb)
      {
        std::swap(ta, tb);
      }
      lo = std::max(lo, ta);
      hi = std::min(hi, tb);
    }
    t0 = lo;
    t1 = hi;
    return lo <= hi;
  }
  Vec3 Corner(int c) const
  {
    return { (c & 1) ? this->Max[0] : this->Min[0], (c & 2) ? this->Max[1] : this->Min[1],
      (c & 4) ? this->Max[2] : this->Min[2] };
  }
};

class Bricks
{
public:
  static constexpr int BrickCells = 4;

  /// Brick boxes and the tree over them; depends on the grid's points only.
  template <typename GridT>
  void BuildGeometry(const GridT& grid);

  /// Scalar range of every brick; depends on the rendered array and the blanking.
  template <typename GridT>
  void BuildRanges(const GridT& grid);

  long long NumberOfBricks() const
  {
    return static_cast<long long>(this->BrickDims[0]) * this->BrickDims[1] * this->BrickDims[2];
  }
  const Box& Bounds(long long brick) const { return this->Boxes[static_cast<std::size_t>(brick)]; }
  /// The box around every brick (empty for a grid without cells).
  const Box& GridBounds() const
  {
    return this->Nodes.empty() ? this->EmptyBox : this->Nodes[0].Bounds;
  }
  float RangeMin(long long brick) const { return this->Ranges[2 * brick]; }
  float RangeMax(long long brick) const { return this->Ranges[2 * brick + 1]; }
  /// Cell index range [lo, hi) of a brick.
  void CellRange(long long brick, int lo[3], int hi[3]) const;
  /// The brick holding cell ijk.
  long long BrickOfCell(const int ijk[3]) const
  {
    return this->BrickId(ijk[0] / BrickCells, ijk[1] / BrickCells, ijk[2] / BrickCells);
  }

  /**
   * Calls visit(brick) for each brick whose box contains p, in a fixed order, until
   * visit returns true. Returns whether some visit returned true.
   */
  template <typename Visitor>
  bool VisitBricksContaining(const Vec3& p, Visitor&& visit) const;

  std::size_t MemorySize() const
  {
    return this->Boxes.size() * sizeof(Box) + this->Ranges.size() * sizeof(float) +
      this->Nodes.size() * sizeof(Node);
  }

private:
  struct Node
  {
    Box Bounds;
    int Left;  // child node, or -1 for a leaf
    int Right; // child node, or the brick id of a leaf
  };
  int BuildNode(const int lo[3], const int hi[3]);
  long long BrickId(int i, int j, int k) const
  {
    return i +
      static_cast<long long>(this->BrickDims[0]) *
      (j + static_cast<long long>(this->BrickDims[1]) * k);
  }

  GridIndexSpace Index;
  int BrickDims[3] = { 0, 0, 0 };
  std::vector<Box> Boxes;
  std::vector<float> Ranges; // min, max per brick; min > max for a brick with no values
  std::vector<Node> Nodes;
  Box EmptyBox;
};

//------------------------------------------------------------------------------
inline void Bricks::CellRange(long long brick, int lo[3], int hi[3]) const
{
  const long long bi = brick % this->BrickDims[0];
  const long long rest = brick / this->BrickDims[0];
  const long long brickIjk[3] = { bi, rest % this->BrickDims[1], rest / this->BrickDims[1] };
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = static_cast<int>(brickIjk[a]) * BrickCells;
    hi[a] = std::min(lo[a] + BrickCells, this->Index.CellDims[a]);
  }
}

//------------------------------------------------------------------------------
template <typename GridT>
void Bricks::BuildGeometry(const GridT& grid)
{
  this->Index = grid;
  for (int a = 0; a < 3; ++a)
  {
    this->BrickDims[a] = (grid.CellDims[a] + BrickCells - 1) / BrickCells;
  }
  this->Boxes.assign(static_cast<std::size_t>(this->NumberOfBricks()), Box());
  for (long long brick = 0; brick < this->NumberOfBricks(); ++brick)
  {
    int lo[3], hi[3];
    this->CellRange(brick, lo, hi);
    Vec3 low(HUGE_VAL, HUGE_VAL, HUGE_VAL), high(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
    for (int k = lo[2]; k <= hi[2]; ++k)
    {
      for (int j = lo[1]; j <= hi[1]; ++j)
      {
        for (int i = lo[0]; i <= hi[0]; ++i)
        {
          const Vec3 x = grid.Point(grid.PointId(i, j, k));
          for (int a = 0; a < 3; ++a)
          {
            low[a] = std::min(low[a], x[a]);
            high[a] = std::max(high[a], x[a]);
          }
        }
      }
    }
    this->Boxes[static_cast<std::size_t>(brick)].Set(low, high);
  }
  this->Nodes.clear();
  this->Nodes.reserve(static_cast<std::size_t>(2 * this->NumberOfBricks()));
  const int lo[3] = { 0, 0, 0 };
  this->BuildNode(lo, this->BrickDims);
}

//------------------------------------------------------------------------------
inline int Bricks::BuildNode(const int lo[3], const int hi[3])
{
  const int index = static_cast<int>(this->Nodes.size());
  this->Nodes.push_back(Node());
  int axis = 0;
  for (int a = 1; a < 3; ++a)
  {
    if (hi[a] - lo[a] > hi[axis] - lo[axis])
    {
      axis = a;
    }
  }
  if (hi[axis] - lo[axis] == 1)
  {
    const long long brick = this->BrickId(lo[0], lo[1], lo[2]);
    this->Nodes[index].Bounds = this->Boxes[static_cast<std::size_t>(brick)];
    this->Nodes[index].Left = -1;
    this->Nodes[index].Right = static_cast<int>(brick);
    return index;
  }
  int midHi[3] = { hi[0], hi[1], hi[2] }, midLo[3] = { lo[0], lo[1], lo[2] };
  midHi[axis] = midLo[axis] = (lo[axis] + hi[axis]) / 2;
  const int left = this->BuildNode(lo, midHi);
  const int right = this->BuildNode(midLo, hi);
  Box bounds = this->Nodes[left].Bounds;
  bounds.Add(this->Nodes[right].Bounds);
  this->Nodes[index].Bounds = bounds;
  this->Nodes[index].Left = left;
  this->Nodes[index].Right = right;
  return index;
}

//------------------------------------------------------------------------------
template <typename GridT>
void Bricks::BuildRanges(const GridT& grid)
{
  const bool cellData = grid.ScalarAssociation == Association::Cells;
  this->Ranges.assign(static_cast<std::size_t>(2 * this->NumberOfBricks()), 0.0f);
  for (long long brick = 0; brick < this->NumberOfBricks(); ++brick)
  {
    int lo[3], hi[3];
    this->CellRange(brick, lo, hi);
    double low = HUGE_VAL, high = -HUGE_VAL;
    auto add = [&low, &high](double value)
    {
      if (!std::isnan(value))
      {
        low = std::min(low, value);
        high = std::max(high, value);
      }
    };
    for (int k = lo[2]; k < hi[2]; ++k)
    {
      for (int j = lo[1]; j < hi[1]; ++j)
      {
        for (int i = lo[0]; i < hi[0]; ++i)
        {
          const long long cell = grid.CellId(i, j, k);
          if (grid.IsHidden(cell))
          {
            continue;
          }
          if (cellData)
          {
            add(grid.Scalar(cell));
            continue;
          }
          long long ids[8];
          grid.CornerIds(i, j, k, ids);
          for (long long id : ids)
          {
            add(grid.Scalar(id));
          }
        }
      }
    }
    // Round outwards so that float ranges still contain every double value.
    this->Ranges[2 * brick] =
      low <= high ? std::nextafter(static_cast<float>(low), -HUGE_VALF) : HUGE_VALF;
    this->Ranges[2 * brick + 1] =
      low <= high ? std::nextafter(static_cast<float>(high), HUGE_VALF) : -HUGE_VALF;
  }
}

//------------------------------------------------------------------------------
template <typename Visitor>
bool Bricks::VisitBricksContaining(const Vec3& p, Visitor&& visit) const
{
  if (this->Nodes.empty())
  {
    return false;
  }
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const Node& node = this->Nodes[stack[--top]];
    if (!node.Bounds.Contains(p))
    {
      continue;
    }
    if (node.Left < 0)
    {
      if (visit(static_cast<long long>(node.Right)))
      {
        return true;
      }
      continue;
    }
    stack[top++] = node.Right;
    stack[top++] = node.Left;
  }
  return false;
}

} // namespace vtkCurvilinear

#endif
