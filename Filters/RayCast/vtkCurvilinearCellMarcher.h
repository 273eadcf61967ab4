// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkCurvilinearCellMarcher.h
 * @brief  Marches a stretch of ray through one grid cell by cell and composites it.
 *
 * Internal header of CurvilinearVolume::RayCast; the default way of sampling
 * (vtkCurvilinearRayCaster::CELL_WALK). A stretch of ray inside the grid is cut at the cell
 * faces it crosses (vtkCurvilinearCellWalk.h) and each piece is integrated to the
 * tolerance (vtkCurvilinearPieceIntegrator.h), so the field's jumps at faces (cell data,
 * blanked cells, NaN values, block boundaries) are where they are, not within a step.
 *
 * Where the ray sees only bricks that the opacity function makes transparent, nothing is
 * walked: the walk stops at the end of a span of visible bricks and resumes at the next,
 * in the cell found there by Newton's method from the cell that starts that span (a
 * brick's cell, a few cells away), entered at its own face. A piece is the same whether
 * the walk arrived at its cell or jumped to it, so skipping never changes the image, and
 * pieces of transparent cells contribute exactly nothing.
 *
 * The walk runs in the frame's coordinates (relative to the camera, shared by all blocks
 * of a dataset), the point location for jumps in the grid's own (where its bricks are).
 */
#ifndef vtkCurvilinearCellMarcher_h
#define vtkCurvilinearCellMarcher_h

#include "vtkCurvilinearCellLocator.h"
#include "vtkCurvilinearCellWalk.h"
#include "vtkCurvilinearPieceIntegrator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace vtkCurvilinear
{

/// A ray in both frames: the grid's (for point location) and the frame's (for the walk).
struct FramedRay
{
  Vec3 GridOrigin, GridDirection;
  Vec3 Origin, Direction;
};

/**
 * Where the ray is inside the current cell of a walk, along the piece from its entry to
 * its exit: the parametric path through the two face points and, where the cell is not
 * affine, through the true position of the piece's middle, corrected onto the ray (to
 * 1e-10 of the cell's size) by chord iterations with the inverse Jacobian at the middle.
 * The middle is found when a position first needs it: a piece taken whole on its
 * first-order estimate (Estimate) needs none.
 */
class PieceLocator
{
public:
  template <typename WalkT>
  PieceLocator(const WalkT& walk, const FramedRay& ray, const PieceEnd& entry, const PieceEnd& exit,
    bool gradients)
    : Geometry(walk.Geometry())
    , Ray(ray)
    , T0(entry.T)
    , Length(exit.T - entry.T)
    , Tolerance(1e-10 * walk.Size)
    , Path{ entry.R, exit.R, Vec3() }
  {
    const Vec3 straight = this->Path.At(0.5);
    this->MiddleResidual = this->Residual(straight, 0.5);
    this->Affine = !(MaxAbs(this->MiddleResidual) > this->Tolerance);
    this->MiddleKnown = this->Affine;
    if (!this->Affine || gradients)
    {
      this->HasInverse = Invert(this->Geometry.Jacobian(straight), this->Inverse);
    }
  }

  /// The parametric position at theta of the piece; found is false where none is.
  Vec3 At(double theta, bool& found)
  {
    this->FindMiddle();
    Vec3 r = this->Path.At(theta);
    found = theta == 0.0 || theta == 1.0 || this->Affine || (theta == 0.5 && this->MiddleFound);
    if (!found && theta != 0.5)
    {
      Vec3 residual = this->Residual(r, theta);
      found = this->OnRay(r, theta, residual);
    }
    return r;
  }

  /**
   * The parametric position at theta to first order in the path's bend: the straight
   * path's, moved by one chord step (exact where the cell is affine). Its error, second
   * order in the bend, is enough to judge a piece, not to integrate it. Where the step is
   * too long to trust, the position At finds.
   */
  Vec3 Estimate(double theta, bool& found)
  {
    const Vec3 straight = this->Path.At(theta);
    found = true;
    if (this->Affine || theta == 0.0 || theta == 1.0)
    {
      return straight;
    }
    if (this->HasInverse && !this->MiddleKnown)
    {
      const Vec3 step =
        this->Inverse * (theta == 0.5 ? this->MiddleResidual : this->Residual(straight, theta));
      if (MaxAbs(step) < 0.5)
      {
        return straight + step;
      }
    }
    return this->At(theta, found);
  }

  /**
   * The parametric position at theta of the path through the piece's ends and middle, not
   * corrected onto the ray: off it by the path's third-order deviation, which moves a
   * gradient (linear in r for a trilinear field) by much less than the lighting's own
   * variation over the piece. Where lighting is all a position is for, the chord
   * iterations of At are not worth their cost (a tenth of a shaded frame).
   */
  Vec3 Near(double theta)
  {
    this->FindMiddle();
    return this->Path.At(theta);
  }

  /// The world gradient of scalar at r (zero where the Jacobian is singular): through the
  /// inverse Jacobian at r, which is the middle's where the cell is affine.
  Vec3 Gradient(const TrilinearScalar& scalar, const Vec3& r) const
  {
    if (!this->Affine)
    {
      return WorldGradient(this->Geometry, scalar, r);
    }
    return this->HasInverse ? this->Inverse.TransposeTimes(scalar.ParametricGradient(r)) : Vec3();
  }

private:
  /// Finds the piece's middle on the ray once, and bends the path through it.
  void FindMiddle()
  {
    if (this->MiddleKnown)
    {
      return;
    }
    this->MiddleKnown = true;
    const Vec3 straight = this->Path.At(0.5);
    Vec3 middle = straight;
    this->MiddleFound =
      this->OnRay(middle, 0.5, this->MiddleResidual) && MaxAbs(middle - straight) < 0.5;
    if (this->MiddleFound)
    {
      this->Path.Bend = middle - straight;
    }
  }

  Vec3 Residual(const Vec3& r, double theta) const
  {
    return this->Ray.Origin + (this->T0 + theta * this->Length) * this->Ray.Direction -
      this->Geometry.Evaluate(r);
  }

  /**
   * Moves r, at theta of the path, onto the ray: chord iterations with the middle's inverse
   * Jacobian, which converge where the Jacobian varies little over the piece; where it
   * varies too much for them (a piece across a strongly distorted cell), Newton's method
   * from the path's position, with the Jacobian where it is.
   */
  bool OnRay(Vec3& r, double theta, const Vec3& start) const
  {
    Vec3 x = r, residual = start;
    if (this->HasInverse)
    {
      for (int iteration = 0; iteration < 8 && MaxAbs(residual) > this->Tolerance; ++iteration)
      {
        x = x + this->Inverse * residual;
        residual = this->Residual(x, theta);
      }
      if (MaxAbs(residual) <= 1e4 * this->Tolerance)
      {
        r = x;
        return true;
      }
    }
    x = r;
    residual = start;
    for (int iteration = 0; iteration < 16 && MaxAbs(residual) > this->Tolerance; ++iteration)
    {
      Mat3 inverse;
      if (!Invert(this->Geometry.Jacobian(x), inverse))
      {
        return false;
      }
      x = x + inverse * residual;
      residual = this->Residual(x, theta);
    }
    // A position far outside the cell is a solution of the trilinear map's extension,
    // not of the cell.
    if (!(MaxAbs(residual) <= 1e4 * this->Tolerance) || MaxAbs(x - r) > 1.0)
    {
      return false;
    }
    r = x;
    return true;
  }

  const TrilinearGeometry& Geometry;
  const FramedRay& Ray;
  double T0, Length, Tolerance;
  PiecePath Path;
  Vec3 MiddleResidual; // the ray's point at the middle minus the straight path's
  bool Affine = true;
  bool MiddleKnown = true; // the middle has been looked for (or needs no search)
  bool MiddleFound = true; // the piece's middle is on the ray (the path passes through it)
  Mat3 Inverse;
  bool HasInverse = false;
};

template <typename GridT>
class CellMarcher
{
public:
  /**
   * frameGrid reads the grid in the frame's coordinates, grid in its own; visibleBricks
   * has one bit per brick (set when the opacity function can make it visible), or is null
   * when every brick counts as visible.
   */
  CellMarcher(const GridT& frameGrid, const GridT& grid, const Bricks& bricks,
    const std::vector<std::uint64_t>* visibleBricks, const IntegrationSettings& integration,
    const MarchSettings& settings, MarchCounters& counters)
    : FrameGrid(frameGrid)
    , BrickSet(bricks)
    , VisibleBricks(visibleBricks)
    , Integration(integration)
    , Settings(settings)
    , Counters(counters)
    , Walk(frameGrid, counters.Walk)
    , Locator(grid, bricks, vtkCurvilinearRayCaster::CELL_WALK, counters.Locator)
    , Integrator(integration, counters.Integration, counters.Stages)
  {
  }

  /**
   * Composites the stretch `interval` of ray where spans (sorted, disjoint) may see
   * something. Returns true when the ray is opaque enough to stop, or when the frame's
   * abort flag is set (result.Aborted then).
   */
  bool March(const FramedRay& ray, const RayInterval& interval, const std::vector<Span>& spans,
    Accumulator& result)
  {
    this->Ray = &ray;
    this->Walk.SetRay(ray.Origin, ray.Direction);
    const double tEnd = interval.T1;
    auto span = std::lower_bound(
      spans.begin(), spans.end(), interval.T0, [](const Span& s, double t) { return s.T1 < t; });
    if (span == spans.end() || span->T0 > tEnd)
    {
      return false;
    }
    this->Counters.Stages.Switch(Stage::FirstSample);
    if (!this->Enter(interval, *span))
    {
      return false;
    }
    this->Counters.Stages.Switch(Stage::Walk);
    long long pieces = 0;
    int standing = 0; // pieces in a row that did not advance (rays through edges)
    int failures = 0; // exits not found in a row
    for (;;)
    {
      if (++pieces % AbortPollSamples == 0 && this->AbortRequested())
      {
        result.Aborted = true;
        return true;
      }
      if (!this->Walk.FindExit())
      {
        // No face after the entry: a ray in the plane of a face (the walk went to the cell
        // on its other side), rounding beside an edge, or a flat cell seen edge-on (the
        // walk goes on a little further, further each time it fails in a row).
        if (this->Walk.Entry.Face < 0 && this->AcrossFace())
        {
          continue;
        }
        const double nudge = std::ldexp(1e-6, std::min(failures++, 30)) * this->Walk.Size;
        if (!this->JumpTo(this->Walk.Entry.T + nudge, this->Walk.CellId, true))
        {
          return false;
        }
        continue;
      }
      failures = 0;
      this->Counters.Stages.Switch(Stage::Colour);
      if (this->Piece(this->Walk.Entry.T, std::min(this->Walk.Exit.T, tEnd), result))
      {
        return true;
      }
      this->Counters.Stages.Switch(Stage::Walk);
      const double t = this->Walk.Exit.T;
      if (t >= tEnd)
      {
        return false;
      }
      standing = t > this->Walk.Entry.T ? 0 : standing + 1;
      while (span != spans.end() && span->T1 < t)
      {
        ++span;
      }
      if (span == spans.end() || span->T0 > tEnd)
      {
        return false;
      }
      const bool far = span->T0 > t + 2.0 * this->Walk.Size;
      if (far || standing > 8)
      {
        const bool jumped = far ? this->JumpTo(span->T0, this->CellOf(*span), false)
                                : this->JumpTo(this->Nudged(t), this->Walk.CellId, true);
        if (!jumped)
        {
          return false;
        }
        standing = 0;
        continue;
      }
      if (!this->Walk.Advance())
      {
        // Out through a boundary face: where the stretch ends (the boundary test found the
        // same crossing by another formula), or before (it merged a graze of the boundary):
        // then carry on where the ray is inside the grid again, if it is.
        if (t >= tEnd - 1e-6 * this->Walk.Size ||
          !this->JumpTo(this->Nudged(t), this->Walk.CellId, true))
        {
          return false;
        }
      }
    }
  }

private:
  /// Relaxed: the flag only asks to stop; nothing is published through it.
  bool AbortRequested() const
  {
    return this->Settings.Abort && this->Settings.Abort->load(std::memory_order_relaxed);
  }

  /**
   * The walk starts inside the current cell on one of its faces (or edges) and finds no
   * exit ahead: the ray runs in that face's plane. Tries the cells on the other side.
   */
  bool AcrossFace()
  {
    const PieceEnd start = this->Walk.Entry;
    const int ijk[3] = { this->Walk.Ijk[0], this->Walk.Ijk[1], this->Walk.Ijk[2] };
    for (int move = 1; move < 8; ++move)
    {
      int next[3] = { ijk[0], ijk[1], ijk[2] };
      Vec3 r = start.R;
      bool valid = true;
      for (int a = 0; a < 3 && valid; ++a)
      {
        if (!((move >> a) & 1))
        {
          continue;
        }
        const bool low = start.R[a] <= InsideTolerance, high = start.R[a] >= 1.0 - InsideTolerance;
        next[a] += low ? -1 : 1;
        r[a] = low ? 1.0 : 0.0;
        valid = (low || high) && next[a] >= 0 && next[a] < this->FrameGrid.CellDims[a];
      }
      if (valid)
      {
        this->Walk.EnterAround(next, r, start.T, start.T);
        if (this->Walk.FindExit())
        {
          return true;
        }
      }
    }
    this->Walk.Load(ijk);
    this->Walk.Entry = start;
    return false;
  }

  /// A depth just beyond t, by a millionth of the current cell's size.
  double Nudged(double t) const { return t + 1e-6 * this->Walk.Size; }

  /// A cell of the brick that starts a span, to search from.
  long long CellOf(const Span& span) const
  {
    if (span.Brick < 0)
    {
      return this->Walk.CellId;
    }
    int lo[3], hi[3];
    this->BrickSet.CellRange(span.Brick, lo, hi);
    return this->FrameGrid.CellId((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2);
  }

  /// Starts the walk for a stretch: through its entry face, or in the cell at its first span.
  bool Enter(const RayInterval& interval, const Span& span)
  {
    this->Position = interval.T0;
    if (interval.EntryCell >= 0 && interval.EntryFace >= 0)
    {
      int ijk[3];
      this->FrameGrid.CellIndex(interval.EntryCell, ijk);
      const bool near = span.T0 <= interval.T0 + 2.0 * this->CellSize(ijk);
      if (near && this->Walk.EnterThroughFace(ijk, interval.EntryFace, interval.T0))
      {
        return true;
      }
    }
    const long long hint = interval.EntryCell >= 0 ? interval.EntryCell : this->LastStart;
    const bool found = this->JumpTo(
      std::max(interval.T0, span.T0), span.T0 > interval.T0 ? this->CellOf(span) : hint, false);
    if (found && !(span.T0 > interval.T0))
    {
      this->LastStart = this->Walk.CellId;
    }
    return found;
  }

  double CellSize(const int ijk[3]) const
  {
    TrilinearGeometry geometry;
    this->FrameGrid.LoadGeometry(ijk[0], ijk[1], ijk[2], geometry);
    return geometry.Size();
  }

  /**
   * Continues the walk in the cell holding the ray's point at depth t: from where the ray
   * enters that cell (not before what is integrated already), or, to get past a place
   * where the walk could not go on (inside), from t itself.
   */
  bool JumpTo(double t, long long hint, bool inside)
  {
    ++this->Counters.Jumps;
    const Stage stage = this->Counters.Stages.Now();
    this->Counters.Stages.Switch(Stage::FirstSample);
    const FramedRay& ray = *this->Ray;
    this->Locator.Restart(hint);
    if (!this->Locator.Locate(ray.GridOrigin + t * ray.GridDirection))
    {
      return false;
    }
    this->Walk.EnterAround(this->Locator.Ijk, this->Locator.R, t, inside ? t : this->Position);
    this->Counters.Stages.Switch(stage);
    return true;
  }

  bool Visible() const
  {
    if (this->Walk.Empty ||
      (this->Settings.Blend == vtkCurvilinearRayCaster::COMPOSITE_BLEND &&
        this->Integration.Table->Transparent(this->Walk.Low, this->Walk.High)))
    {
      return false;
    }
    if (!this->VisibleBricks)
    {
      return true;
    }
    const long long brick = this->BrickSet.BrickOfCell(this->Walk.Ijk);
    return ((*this->VisibleBricks)[static_cast<std::size_t>(brick >> 6)] >> (brick & 63)) & 1u;
  }

  /// Integrates the current cell's piece from depth t0 to t1 (within its entry and exit).
  bool Piece(double t0, double t1, Accumulator& result)
  {
    this->Position = std::max(this->Position, t1);
    const double length = t1 - t0;
    if (!(length > 0.0) || !this->Visible())
    {
      return false;
    }
    ++this->Counters.Samples;
    if (this->FrameGrid.ScalarAssociation == Association::Cells)
    {
      if (this->Settings.Blend != vtkCurvilinearRayCaster::COMPOSITE_BLEND)
      {
        result.TakeExtreme(this->Walk.Values[0], this->Settings.Blend);
        return false;
      }
      return this->Integrator.Constant(this->Walk.Values[0], length, result);
    }
    const PieceEnd& entry = this->Walk.Entry;
    const PieceEnd& exit = this->Walk.Exit;
    const double full = exit.T - entry.T;
    // The clipped part of the cell's piece, as parameters of its path.
    const double theta0 = full > 0.0 ? (t0 - entry.T) / full : 0.0;
    const double theta1 = full > 0.0 ? (t1 - entry.T) / full : 1.0;
    const TrilinearScalar& scalar = this->Walk.Scalar();
    PieceLocator locate(this->Walk, *this->Ray, entry, exit, this->Integration.Shader != nullptr);
    // Where the ray is at theta of the clipped piece. Where the cell is so distorted that
    // no position is found, the scalar is taken linear between the piece's ends.
    auto positionAt = [&](double theta, bool& found)
    { return locate.At(theta0 + theta * (theta1 - theta0), found); };
    double s0 = entry.S, s1 = exit.S;
    auto scalarAt = [&](double theta)
    {
      bool found;
      const Vec3 r = positionAt(theta, found);
      if (!found)
      {
        ++this->Counters.Integration.Unlocated;
        return s0 + theta * (s1 - s0);
      }
      return scalar.Evaluate(r);
    };
    if (theta0 > 0.0)
    {
      s0 = scalarAt(0.0);
    }
    if (theta1 < 1.0)
    {
      s1 = scalarAt(1.0);
    }
    if (this->Settings.Blend != vtkCurvilinearRayCaster::COMPOSITE_BLEND)
    {
      const int samples = std::max(
        2, static_cast<int>(std::min(1e4, std::ceil(length / this->Integration.MaximumStep))));
      result.TakeExtreme(s0, this->Settings.Blend);
      result.TakeExtreme(s1, this->Settings.Blend);
      for (int n = 0; n < samples; ++n)
      {
        bool found;
        const Vec3 r = positionAt((n + 0.5) / samples, found);
        if (found)
        {
          result.TakeExtreme(scalar.Evaluate(r), this->Settings.Blend);
        }
      }
      return false;
    }
    auto estimateAt = [&](double theta)
    {
      bool found;
      const Vec3 r = locate.Estimate(theta0 + theta * (theta1 - theta0), found);
      return found ? scalar.Evaluate(r) : s0 + theta * (s1 - s0);
    };
    auto gradientAt = [&](double theta)
    { return locate.Gradient(scalar, locate.Near(theta0 + theta * (theta1 - theta0))); };
    const FramedRay& ray = *this->Ray;
    auto pointAt = [&](double theta) { return ray.Origin + (t0 + theta * length) * ray.Direction; };
    // The exit's integrals are the next piece's entry's: one table look-up per face.
    const Preintegration& table = *this->Integration.Table;
    const Preintegration::Integrals i0 = s0 == this->LastS ? this->LastIntegrals : table.At(s0);
    this->LastS = s1;
    this->LastIntegrals = table.At(s1);
    return this->Integrator.Trilinear(
      s0, i0, s1, this->LastIntegrals, length, scalarAt, estimateAt, gradientAt, pointAt, result);
  }

  const GridT& FrameGrid;
  const Bricks& BrickSet;
  const std::vector<std::uint64_t>* VisibleBricks;
  const IntegrationSettings& Integration;
  const MarchSettings& Settings;
  MarchCounters& Counters;
  CellWalk<GridT> Walk;
  CellLocator<GridT> Locator;
  PieceIntegrator Integrator;
  const FramedRay* Ray = nullptr;
  double Position = 0.0;       // how far the ray has been integrated
  long long LastStart = -1;    // the cell the previous stretch started in, when it started inside
  double LastS = std::nan(""); // the scalar at the last piece's end, and its integrals
  Preintegration::Integrals LastIntegrals;
};

} // namespace vtkCurvilinear

#endif
