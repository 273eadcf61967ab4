// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkCurvilinearCellLocator.h
 * @brief  Finds the cell containing each sample of a ray, using the previous sample's cell.
 *
 * Internal header of CurvilinearVolume::RayCast. Consecutive samples of a ray are close, so
 * the cell of a sample is searched for from the previous one. Four strategies:
 *
 * - CellWalk (default): Newton's inverse trilinear map in the current cell, warm-started
 *   by a first-order prediction from the previous sample; if the parametric coordinates
 *   leave [0,1]^3, step (or jump, by the whole number of cells the extrapolation says) to
 *   the neighbour in that direction and repeat (a stencil walk).
 * - NearestPointHeuristic (the report's method): find the grid point nearest to the sample
 *   by searching a window of range 1 around the previous nearest point, doubling the range
 *   while the best point lies on the window's edge; then test the eight cells around it.
 * - NearestPointFixedStep (the report's small-step variant): as above with the range
 *   fixed at 1; the caller uses a small step so that one is enough.
 * - Exhaustive: the nearest grid point over the whole grid, then the cells around it.
 *
 * Whatever the strategy, a sample that is not found where it was expected is looked for
 * in every cell of every brick whose box contains it, so no sample inside the grid is
 * lost; those fallbacks are counted. Samples outside every cell are reported as such.
 */
#ifndef vtkCurvilinearCellLocator_h
#define vtkCurvilinearCellLocator_h

#include "vtkCurvilinearBricks.h"
#include "vtkCurvilinearGridView.h"
#include "vtkCurvilinearRayCaster.h" // for the locator strategies

#include <algorithm>
#include <cmath>

namespace vtkCurvilinear
{

/// The caster's point location strategies (vtkCurvilinearRayCaster::LocatorStrategies).
using LocatorStrategy = vtkCurvilinearRayCaster::LocatorStrategies;

/// Work counters of one thread; summed over threads after a frame.
struct LocatorCounters
{
  long long CellsVisited = 0;   // cells whose geometry was loaded
  long long WalkSteps = 0;      // moves from a cell to a neighbour
  long long GlobalSearches = 0; // samples that needed the brick search
  long long PointsCompared = 0; // grid points compared by nearest-point searches
};

template <typename GridT>
class CellLocator
{
public:
  CellLocator(
    const GridT& grid, const Bricks& bricks, LocatorStrategy strategy, LocatorCounters& counters)
    : Grid(grid)
    , BrickTree(bricks)
    , Strategy(strategy)
    , Counters(counters)
  {
  }

  /// The next sample starts a new stretch of ray, entering the grid through cell (or
  /// anywhere if cell is -1).
  void Restart(long long cell)
  {
    this->HasCell = false;
    this->HasNearestPoint = false;
    this->HintCell = cell;
  }

  /// Finds the cell containing p. On success, CellId/Ijk/R describe it.
  bool Locate(const Vec3& p)
  {
    bool found;
    if (!this->HasCell && this->HintCell >= 0)
    {
      int ijk[3];
      this->Grid.CellIndex(this->HintCell, ijk);
      this->Load(ijk);
      this->R = Vec3(0.5, 0.5, 0.5);
      this->HasInverse = false;
    }
    if (!this->HasCell)
    {
      found = this->LocateGlobally(p);
    }
    else if (this->Strategy == vtkCurvilinearRayCaster::CELL_WALK)
    {
      found = this->Walk(p);
    }
    else
    {
      found = this->NearestPointSearch(p);
    }
    this->LastPoint = p;
    return found;
  }

  long long CellId = -1;
  int Ijk[3] = { 0, 0, 0 };
  Vec3 R;
  TrilinearGeometry Geometry;
  /// Inverse Jacobian near R (at R after a Newton solve; one sample behind on the fast path).
  Mat3 InverseJacobian;
  bool HasInverse = false;
  /// Incremented whenever the current cell changes, so callers can cache per-cell data.
  long long CellGeneration = 0;

private:
  void Load(const int ijk[3])
  {
    if (this->HasCell && ijk[0] == this->Ijk[0] && ijk[1] == this->Ijk[1] && ijk[2] == this->Ijk[2])
    {
      return;
    }
    for (int a = 0; a < 3; ++a)
    {
      this->Ijk[a] = ijk[a];
    }
    this->CellId = this->Grid.CellId(ijk[0], ijk[1], ijk[2]);
    this->Grid.LoadGeometry(ijk[0], ijk[1], ijk[2], this->Geometry);
    this->HasCell = true;
    ++this->CellGeneration;
    ++this->Counters.CellsVisited;
  }

  /// Newton in the current cell from R; true if p is inside it.
  bool SolveInCurrentCell(const Vec3& p, bool& converged)
  {
    converged = this->HasInverse && this->SolveByChords(p);
    if (!converged)
    {
      converged = InverseMap(this->Geometry, p, this->R, this->InverseJacobian, this->HasInverse);
    }
    return converged && IsInside(this->R);
  }

  /**
   * Chord iterations r += J0^-1 (p - X(r)) from R with the inverse Jacobian already at hand
   * (from the previous sample, or from the neighbouring cell just left: structured grids
   * vary smoothly). They converge to the exact solution, only more slowly the staler J0
   * is; a true Newton step refreshes J0 when they are slow. False if they do not settle,
   * and the caller falls back to the damped Newton of InverseMap.
   */
  bool SolveByChords(const Vec3& p)
  {
    constexpr int MaxIterations = 6;
    Vec3 r = this->R;
    for (int iteration = 0; iteration < MaxIterations; ++iteration)
    {
      const Vec3 correction = this->InverseJacobian * (p - this->Geometry.Evaluate(r));
      r = r + correction;
      const double size = MaxAbs(correction);
      if (size < ChordTolerance)
      {
        this->R = r;
        return true;
      }
      if (!(MaxAbs(r) < 8.0))
      {
        return false; // diverging, or far outside this cell
      }
      // Clearly outside this cell: the walk only needs to know which way to go.
      const double outside = std::max(std::max(-r[0], r[0] - 1.0),
        std::max(std::max(-r[1], r[1] - 1.0), std::max(-r[2], r[2] - 1.0)));
      if (outside > 0.05 && size < 0.1 * outside)
      {
        this->R = r;
        return true;
      }
      if (iteration == 2 && !Invert(this->Geometry.Jacobian(r), this->InverseJacobian))
      {
        return false;
      }
    }
    return false;
  }

  bool Walk(const Vec3& p)
  {
    if (this->HasInverse)
    {
      // First-order prediction from the previous sample.
      this->R = this->R + this->InverseJacobian * (p - this->LastPoint);
      this->R = { std::max(-4.0, std::min(5.0, this->R[0])),
        std::max(-4.0, std::min(5.0, this->R[1])), std::max(-4.0, std::min(5.0, this->R[2])) };
    }
    return this->WalkFromCurrentCell(p);
  }

  bool WalkFromCurrentCell(const Vec3& p)
  {
    constexpr int MaxSteps = 48;
    constexpr int MaxJump = 16;
    long long recent[8];
    int recentCount = 0;
    for (int step = 0; step < MaxSteps; ++step)
    {
      bool converged;
      if (this->SolveInCurrentCell(p, converged))
      {
        return true;
      }
      int next[3];
      bool moved = false;
      for (int a = 0; a < 3; ++a)
      {
        int move = 0;
        const double r = this->R[a];
        if (r < -InsideTolerance)
        {
          move = converged ? std::max(-MaxJump, static_cast<int>(std::floor(r))) : -1;
        }
        else if (r > 1.0 + InsideTolerance)
        {
          move = converged ? std::min(MaxJump, static_cast<int>(std::floor(r))) : 1;
        }
        next[a] = std::max(0, std::min(this->Grid.CellDims[a] - 1, this->Ijk[a] + move));
        moved = moved || next[a] != this->Ijk[a];
      }
      if (!moved)
      {
        break; // p lies beyond the grid's index boundary from here
      }
      const long long nextId = this->Grid.CellId(next[0], next[1], next[2]);
      if (std::find(recent, recent + recentCount, nextId) != recent + recentCount)
      {
        break; // going round in circles (folded or collapsed cells)
      }
      recent[step % 8] = nextId;
      recentCount = std::min(recentCount + 1, 8);
      for (int a = 0; a < 3; ++a)
      {
        this->R[a] -= next[a] - this->Ijk[a];
        this->R[a] = std::max(-4.0, std::min(5.0, this->R[a]));
      }
      this->Load(next);
      // A fresh Jacobian in the new cell: chords with the old cell's would converge slowly.
      this->HasInverse = Invert(this->Geometry.Jacobian(this->R), this->InverseJacobian);
      ++this->Counters.WalkSteps;
    }
    return this->LocateGlobally(p);
  }

  /// The report's locator: nearest grid point, then the eight cells sharing it.
  bool NearestPointSearch(const Vec3& p)
  {
    if (!this->HasNearestPoint)
    {
      this->NearestPointOfCurrentCell(p);
    }
    if (this->Strategy == vtkCurvilinearRayCaster::EXHAUSTIVE)
    {
      this->SearchNearestPoint(p, 0, 0, 0, this->Grid.PointDims[0] - 1, this->Grid.PointDims[1] - 1,
        this->Grid.PointDims[2] - 1);
    }
    else
    {
      const bool widen = this->Strategy == vtkCurvilinearRayCaster::NEAREST_POINT_HEURISTIC;
      const int largest = std::max(
        this->Grid.PointDims[0], std::max(this->Grid.PointDims[1], this->Grid.PointDims[2]));
      for (int range = 1;; range *= 2)
      {
        const int* c = this->NearestPoint;
        int lo[3], hi[3];
        bool onEdge = false;
        for (int a = 0; a < 3; ++a)
        {
          lo[a] = std::max(0, c[a] - range);
          hi[a] = std::min(this->Grid.PointDims[a] - 1, c[a] + range);
        }
        this->SearchNearestPoint(p, lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
        for (int a = 0; a < 3; ++a)
        {
          onEdge = onEdge || (this->NearestPoint[a] == lo[a] && lo[a] > 0) ||
            (this->NearestPoint[a] == hi[a] && hi[a] < this->Grid.PointDims[a] - 1);
        }
        if (!widen || !onEdge || range >= largest)
        {
          break;
        }
      }
    }
    // The containing hexahedron among the (up to) eight cells around the nearest point.
    for (int corner = 0; corner < 8; ++corner)
    {
      int cell[3];
      bool valid = true;
      for (int a = 0; a < 3; ++a)
      {
        cell[a] = this->NearestPoint[a] - (((corner >> a) & 1) ? 1 : 0);
        valid = valid && cell[a] >= 0 && cell[a] < this->Grid.CellDims[a];
      }
      if (!valid)
      {
        continue;
      }
      this->Load(cell);
      this->R = Vec3(0.5, 0.5, 0.5);
      bool converged;
      if (this->SolveInCurrentCell(p, converged))
      {
        return true;
      }
    }
    // Not around the nearest point (skewed cells): walk from there.
    return this->WalkFromCurrentCell(p);
  }

  void NearestPointOfCurrentCell(const Vec3& p)
  {
    this->SearchNearestPoint(p, this->Ijk[0], this->Ijk[1], this->Ijk[2], this->Ijk[0] + 1,
      this->Ijk[1] + 1, this->Ijk[2] + 1);
    this->HasNearestPoint = true;
  }

  void SearchNearestPoint(const Vec3& p, int i0, int j0, int k0, int i1, int j1, int k1)
  {
    double best = HUGE_VAL;
    for (int k = k0; k <= k1; ++k)
    {
      for (int j = j0; j <= j1; ++j)
      {
        for (int i = i0; i <= i1; ++i)
        {
          const Vec3 d = this->Grid.Point(this->Grid.PointId(i, j, k)) - p;
          const double distance = Dot(d, d);
          if (distance < best)
          {
            best = distance;
            this->NearestPoint[0] = i;
            this->NearestPoint[1] = j;
            this->NearestPoint[2] = k;
          }
        }
      }
    }
    this->Counters.PointsCompared +=
      static_cast<long long>(i1 - i0 + 1) * (j1 - j0 + 1) * (k1 - k0 + 1);
  }

  /// Every cell of every brick whose box holds p, tested exhaustively (robust Newton).
  bool LocateGlobally(const Vec3& p)
  {
    ++this->Counters.GlobalSearches;
    const bool found = this->BrickTree.VisitBricksContaining(p,
      [this, &p](long long brick)
      {
        int lo[3], hi[3];
        this->BrickTree.CellRange(brick, lo, hi);
        for (int k = lo[2]; k < hi[2]; ++k)
        {
          for (int j = lo[1]; j < hi[1]; ++j)
          {
            for (int i = lo[0]; i < hi[0]; ++i)
            {
              if (this->CellMayContain(i, j, k, p))
              {
                const int ijk[3] = { i, j, k };
                this->Load(ijk);
                if (InverseMapInside(
                      this->Geometry, p, this->R, this->InverseJacobian, this->HasInverse))
                {
                  return true;
                }
              }
            }
          }
        }
        return false;
      });
    if (found && this->Strategy != vtkCurvilinearRayCaster::CELL_WALK)
    {
      this->NearestPointOfCurrentCell(p);
    }
    return found;
  }

  /**
   * False only when p is certainly outside cell (i,j,k), which spares the multi-start
   * Newton of InverseMapInside. The cell's points are convex combinations of its corners
   * (the trilinear weights are non-negative and sum to one), so p is outside when some
   * direction puts it beyond every corner: the axes (the cell's box) and the normals to
   * each pair of the cell's mean edges, which at once reject the points beside a flat or
   * needle-like cell, where Newton would iterate from every start in vain. Both keep a
   * margin of 1e-9 of the cell's size; a direction that overflows or vanishes (NaN, zero)
   * rejects nothing.
   */
  bool CellMayContain(int i, int j, int k, const Vec3& p) const
  {
    long long ids[8];
    this->Grid.CornerIds(i, j, k, ids);
    Vec3 x[8];
    Vec3 lo(HUGE_VAL, HUGE_VAL, HUGE_VAL), hi(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
    for (int c = 0; c < 8; ++c)
    {
      x[c] = this->Grid.Point(ids[c]);
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = std::min(lo[a], x[c][a]);
        hi[a] = std::max(hi[a], x[c][a]);
      }
    }
    const double size = hi[0] - lo[0] + hi[1] - lo[1] + hi[2] - lo[2];
    const double margin = 1e-9 * size;
    for (int a = 0; a < 3; ++a)
    {
      if (p[a] < lo[a] - margin || p[a] > hi[a] + margin)
      {
        return false;
      }
    }
    if (!(size > 0.0 && size < HUGE_VAL))
    {
      return true;
    }
    // Mean edge along each index direction (corner bit a is the step along axis a), in
    // units of the cell's size so that the products below cannot overflow.
    Vec3 edge[3];
    for (int a = 0; a < 3; ++a)
    {
      for (int c = 0; c < 8; ++c)
      {
        if (!((c >> a) & 1))
        {
          edge[a] = edge[a] + (0.25 / size) * (x[c | (1 << a)] - x[c]);
        }
      }
    }
    for (int a = 0; a < 3; ++a)
    {
      const Vec3 normal = Cross(edge[(a + 1) % 3], edge[(a + 2) % 3]);
      double low = HUGE_VAL, high = -HUGE_VAL;
      for (int c = 1; c < 8; ++c)
      {
        const double d = Dot(normal, x[c] - x[0]);
        low = std::min(low, d);
        high = std::max(high, d);
      }
      low = std::min(low, 0.0); // corner 0 itself
      high = std::max(high, 0.0);
      const double d = Dot(normal, p - x[0]), slack = margin * Norm(normal);
      if (d < low - slack || d > high + slack)
      {
        return false;
      }
    }
    return true;
  }

  const GridT& Grid;
  const Bricks& BrickTree;
  LocatorStrategy Strategy;
  LocatorCounters& Counters;
  bool HasCell = false;
  long long HintCell = -1;
  Vec3 LastPoint;
  bool HasNearestPoint = false;
  int NearestPoint[3] = { 0, 0, 0 };
};

/**
 * A cell locator with the located cell's scalar (its trilinear coefficients, or the cell's
 * value in C[0]), loaded once per cell: what the marchers that locate every point they
 * sample (the fixed-step marcher, the step integrator) read there.
 */
template <typename GridT>
class ScalarLocator
{
public:
  ScalarLocator(
    const GridT& grid, const Bricks& bricks, LocatorStrategy strategy, LocatorCounters& counters)
    : Grid(grid)
    , Locator(grid, bricks, strategy, counters)
  {
  }

  void Restart(long long hintCell) { this->Locator.Restart(hintCell); }

  /// Finds the cell that holds p (CellLocator::Locate).
  bool Locate(const Vec3& p) { return this->Locator.Locate(p); }

  /// Whether the located cell is shown (not blanked); then its scalar is loaded.
  bool Visible()
  {
    if (this->Grid.IsHidden(this->Locator.CellId))
    {
      return false;
    }
    if (this->Generation != this->Locator.CellGeneration)
    {
      this->Grid.LoadScalar(
        this->Locator.Ijk[0], this->Locator.Ijk[1], this->Locator.Ijk[2], this->Scalar);
      this->Generation = this->Locator.CellGeneration;
    }
    return true;
  }

  /// The scalar at the located point (of a Visible cell).
  double Value() const
  {
    return this->Grid.ScalarAssociation == Association::Cells
      ? this->Scalar.C[0]
      : this->Scalar.Evaluate(this->Locator.R);
  }

  /// The world gradient of the scalar at the located point (of a Visible cell).
  Vec3 Gradient() const
  {
    return WorldGradient(this->Locator.Geometry, this->Scalar, this->Locator.R);
  }

private:
  const GridT& Grid;
  CellLocator<GridT> Locator;
  TrilinearScalar Scalar;
  long long Generation = -1; // the locator's cell whose scalar is loaded
};

} // namespace vtkCurvilinear

#endif
