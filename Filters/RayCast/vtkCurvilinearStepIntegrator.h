// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkCurvilinearStepIntegrator.h
 * @brief  Integrates a stretch of ray that no cell walk follows in steps, to the tolerance.
 *
 * Internal header of CurvilinearVolume::RayCast. Where cells fold over one another no walk
 * from face to face follows a ray, and where folded cells reach out through the boundary
 * faces no boundary crossing bounds the grid (vtkCurvilinearBlockTracer.h): such stretches
 * are cut into equal steps (the block's step, from the stretch's start, as the report's
 * marcher samples them), the scalar is found at any depth by locating the point among the
 * cells, and each step is integrated like a cell's piece (vtkCurvilinearPieceIntegrator.h):
 * pre-integrated between the scalars at its ends and halved while its error estimate
 * exceeds its share of the tolerance. So these rays get the same contract and the same
 * estimate as walked ones, where they used to be sampled at the steps' middles with no
 * estimate (up to 1/255 off on the combustor's folds).
 *
 * Where the scalar has no value at a step's end (outside every cell, a hidden cell or a
 * NaN value) the step is taken as constant at its middle's value (the midpoint rule, as
 * before), or left out when the middle has none either; a point inside a step that has no
 * value takes the linear value between the step's ends, as in a walked piece whose
 * position cannot be found.
 */
#ifndef vtkCurvilinearStepIntegrator_h
#define vtkCurvilinearStepIntegrator_h

#include "vtkCurvilinearCellLocator.h"
#include "vtkCurvilinearCellMarcher.h"
#include "vtkCurvilinearPieceIntegrator.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace vtkCurvilinear
{

template <typename GridT>
class StepIntegrator
{
public:
  StepIntegrator(const GridT& grid, const Bricks& bricks, const IntegrationSettings& integration,
    const MarchSettings& settings, MarchCounters& counters)
    : Integration(integration)
    , Settings(settings)
    , Counters(counters)
    , Locator(grid, bricks, vtkCurvilinearRayCaster::CELL_WALK, counters.Locator)
    , Integrator(integration, counters.Integration, counters.Stages)
  {
  }

  /**
   * Composites the stretch `interval` of ray where spans (sorted, disjoint) may see
   * something: the steps that overlap a span. Returns true when the ray is opaque enough
   * to stop, or when the frame's abort flag is set (result.Aborted then).
   */
  bool March(const FramedRay& ray, const RayInterval& interval, const std::vector<Span>& spans,
    Accumulator& result)
  {
    this->Ray = &ray;
    this->LastDepth = std::nan("");
    const double length = interval.T1 - interval.T0;
    const long long n = StepCount(length, this->Settings.Step);
    if (n == 0)
    {
      return false;
    }
    const double h = length / n;
    this->Locator.Restart(interval.EntryCell);
    long long next = -1; // the step whose start's scalar is known (the last one's end)
    double sNext = 0.0;
    Preintegration::Integrals iNext;
    auto span = std::lower_bound(
      spans.begin(), spans.end(), interval.T0, [](const Span& s, double t) { return s.T1 < t; });
    for (; span != spans.end() && span->T0 <= interval.T1; ++span)
    {
      const double s0 = std::max(span->T0, interval.T0) - interval.T0;
      const double s1 = std::min(span->T1, interval.T1) - interval.T0;
      const long long m0 = std::max(next, static_cast<long long>(std::floor(s0 / h)));
      const long long m1 = std::min(n - 1, static_cast<long long>(std::ceil(s1 / h)) - 1);
      for (long long m = std::max(0LL, m0); m <= m1; ++m)
      {
        // Every step: one may take hundreds of point locations (halvings, breaks).
        if (AbortRequested(this->Settings))
        {
          result.Aborted = true;
          return true;
        }
        const double ta = interval.T0 + m * h, tb = interval.T0 + (m + 1) * h;
        const double sa = m == next ? sNext : this->ScalarAt(ta);
        const Preintegration::Integrals ia = m == next ? iNext : this->Integration.Table->At(sa);
        sNext = this->ScalarAt(tb);
        this->Counters.Integration.Evaluations += m == next ? 1 : 2;
        iNext = this->Integration.Table->At(sNext);
        next = m + 1;
        if (this->Step(ta, h, sa, ia, sNext, iNext, result))
        {
          return true;
        }
      }
    }
    return false;
  }

private:
  /// Integrates the step of length h from depth ta, with the scalars at its ends.
  bool Step(double ta, double h, double sa, const Preintegration::Integrals& ia, double sb,
    const Preintegration::Integrals& ib, Accumulator& result)
  {
    ++this->Counters.Samples;
    if (std::isnan(sa) || std::isnan(sb))
    {
      const double middle = this->ScalarAt(ta + 0.5 * h);
      ++this->Counters.Integration.Evaluations;
      return !std::isnan(middle) && this->Integrator.Constant(middle, h, result);
    }
    const FramedRay& ray = *this->Ray;
    auto scalarAt = [&](double theta)
    {
      const double s = this->ScalarAt(ta + theta * h);
      return std::isnan(s) ? sa + theta * (sb - sa) : s;
    };
    auto gradientAt = [&](double theta) { return this->GradientAt(ta + theta * h); };
    auto pointAt = [&](double theta) { return ray.Origin + (ta + theta * h) * ray.Direction; };
    return this->Integrator.Trilinear(
      sa, ia, sb, ib, h, scalarAt, scalarAt, gradientAt, pointAt, result);
  }

  /// Locates the ray's point at depth t; false where no cell holds it.
  bool Locate(double t)
  {
    const FramedRay& ray = *this->Ray;
    return this->Locator.Locate(ray.GridOrigin + t * ray.GridDirection) && this->Locator.Visible();
  }

  /**
   * The scalar at depth t: NaN where no visible cell holds the point. The last one is
   * kept: a step not taken whole asks again for its middle's.
   */
  double ScalarAt(double t)
  {
    if (t != this->LastDepth)
    {
      this->LastDepth = t;
      this->LastScalar = this->Locate(t) ? this->Locator.Value() : std::nan("");
    }
    return this->LastScalar;
  }

  /// The world gradient at depth t (zero where there is none).
  Vec3 GradientAt(double t) { return this->Locate(t) ? this->Locator.Gradient() : Vec3(); }

  const IntegrationSettings& Integration;
  const MarchSettings& Settings;
  MarchCounters& Counters;
  ScalarLocator<GridT> Locator;
  PieceIntegrator Integrator;
  const FramedRay* Ray = nullptr;
  double LastDepth = std::nan(""), LastScalar = std::nan(""); // ScalarAt's last
};

} // namespace vtkCurvilinear

#endif
