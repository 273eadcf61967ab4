// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkCurvilinearRayMarcher.h
 * @brief  Samples a stretch of ray through one grid and composites it front to back.
 *
 * Internal header of CurvilinearVolume::RayCast. Each stretch [T0, T1] of a ray inside
 * a grid is cut into n = ceil((T1 - T0) / step) equal segments of length h <= step and
 * sampled at their midpoints: a constant field then gives exactly 1 - exp(-sigma L), and
 * the error of any smooth field falls as h^2. Samples are composited front to back with
 * VTK's opacity correction a' = 1 - (1 - a)^(h / unitDistance):
 *   C += (1 - A) a' c,   A += (1 - A) a',
 * and the ray stops once A reaches the early-termination threshold. Samples that fall in
 * no non-transparent brick are not taken at all (their contribution is exactly zero, so
 * skipping them does not change the image); blanked cells and NaN values are empty;
 * transparent samples are neither coloured nor shaded; gradients are computed only for
 * shaded samples. Maximum and minimum intensity take the extreme scalar along the ray and
 * map it through the transfer function. A stretch is abandoned, as if the ray were opaque,
 * once the frame's abort flag is set (polled every AbortPollSamples samples: one ray of a
 * badly folded grid may take seconds).
 */
#ifndef vtkCurvilinearRayMarcher_h
#define vtkCurvilinearRayMarcher_h

#include "vtkCurvilinearBoundarySurface.h"
#include "vtkCurvilinearCellLocator.h"
#include "vtkCurvilinearMarchCounters.h"
#include "vtkCurvilinearShading.h"
#include "vtkCurvilinearTransferFunction.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <vector>

namespace vtkCurvilinear
{

/// The caster's blend modes (vtkCurvilinearRayCaster::BlendModes).
using BlendMode = vtkCurvilinearRayCaster::BlendModes;

/// A stretch of ray that may contain non-transparent samples.
struct Span
{
  double T0;
  double T1;
  long long Brick = -1; // the brick whose box starts the span (-1: none, no skipping)
};

struct MarchSettings
{
  double Step = 1.0;
  double UnitDistance = 1.0;
  double TerminationThreshold = 0.995;
  BlendMode Blend = vtkCurvilinearRayCaster::COMPOSITE_BLEND;
  double GradientScale = 0.0;               // gradients shorter than this count as vanished
  const Shading* Shader = nullptr;          // null when shading is off
  const std::atomic<bool>* Abort = nullptr; // set from any thread to stop the frame, or null
};

/// How many samples a stretch takes between two reads of the abort flag.
constexpr long long AbortPollSamples = 256;

/// Whether the frame's abort flag is set. Relaxed: the flag only asks to stop; nothing is
/// published through it.
inline bool AbortRequested(const MarchSettings& settings)
{
  return settings.Abort && settings.Abort->load(std::memory_order_relaxed);
}

/**
 * The number of equal steps of at most `step` that cut a stretch of `length`: at least 1;
 * 0 (the stretch is not sampled) where that would be more than 1e9 or is not a number, as
 * where a grid's coordinates are so large that lengths overflow to infinity.
 */
inline long long StepCount(double length, double step)
{
  const double steps = std::ceil(length / step - 1e-9);
  return steps <= 1e9 ? std::max(1LL, static_cast<long long>(steps)) : 0;
}

/// Per-thread work counters of the marcher.
struct MarchCounters
{
  long long Samples = 0; // samples taken (pieces of ray in a cell, for the cell walk)
  long long Jumps = 0;   // cell walks resumed after skipping, or after a lost step
  LocatorCounters Locator;
  WalkCounters Walk;
  IntegrationCounters Integration;
  StageClock Stages;
};

/// What a ray has gathered so far: composited colour and opacity, or the extreme value.
struct Accumulator
{
  double Color[3] = { 0.0, 0.0, 0.0 };
  double Alpha = 0.0;
  double Extreme = 0.0;
  bool HasExtreme = false;
  bool Aborted = false; // the frame's abort flag stopped this ray: the values are partial
  /// The estimated error, to first order (vtkCurvilinearPieceIntegrator.h): the sum of the
  /// optical depth errors, of the emission errors weighted by transmittance, and of the
  /// depth errors times the colour composited so far; and the transmittance left out by
  /// early termination.
  double DepthError = 0.0;
  double EmissionError[3] = { 0.0, 0.0, 0.0 };
  double DepthColorError[3] = { 0.0, 0.0, 0.0 };
  double LeftOut = 0.0;

  /// Keeps s if it is the most extreme value so far (maximum or minimum intensity); NaN
  /// values are skipped.
  void TakeExtreme(double s, BlendMode blend)
  {
    if (std::isnan(s))
    {
      return;
    }
    const bool better = blend == vtkCurvilinearRayCaster::MAXIMUM_INTENSITY_BLEND
      ? s > this->Extreme
      : s < this->Extreme;
    if (better)
    {
      this->Extreme = s;
    }
    this->HasExtreme = true;
  }

  void Reset(BlendMode blend)
  {
    this->Color[0] = this->Color[1] = this->Color[2] = this->Alpha = 0.0;
    this->DepthError = this->LeftOut = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      this->EmissionError[k] = this->DepthColorError[k] = 0.0;
    }
    this->HasExtreme = false;
    this->Aborted = false;
    this->Extreme =
      blend == vtkCurvilinearRayCaster::MINIMUM_INTENSITY_BLEND ? HUGE_VAL : -HUGE_VAL;
  }

  /// Premultiplied RGBA: the composited colour, or the extreme value through the
  /// transfer functions (no opacity correction) for maximum and minimum intensity.
  void Finish(const TransferFunction& transfer, BlendMode blend, float rgba[4]) const
  {
    double color[3] = { this->Color[0], this->Color[1], this->Color[2] };
    double alpha = this->Alpha;
    if (blend != vtkCurvilinearRayCaster::COMPOSITE_BLEND)
    {
      alpha = 0.0;
      color[0] = color[1] = color[2] = 0.0;
      if (this->HasExtreme)
      {
        alpha = std::min(1.0, std::max(0.0, transfer.Opacity.Evaluate(this->Extreme)[0]));
        const auto c = transfer.Color.Evaluate(this->Extreme);
        for (int k = 0; k < 3; ++k)
        {
          color[k] = c[k] * alpha;
        }
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      rgba[k] = static_cast<float>(color[k]);
    }
    rgba[3] = static_cast<float>(alpha);
  }

  /**
   * The estimated error of the composited RGBA: an error d_k in piece k's optical depth
   * dims everything behind it, so dC = sum T_k dE_k - C sum d_k + sum d_k C_k (C_k the
   * colour composited up to k) and dA = (1 - A) sum d_k; plus what early termination left
   * out, at the mean colour so far.
   */
  void Estimate(float error[4]) const
  {
    const double mean = this->Alpha > 0.0 ? 1.0 / this->Alpha : 0.0;
    for (int k = 0; k < 3; ++k)
    {
      const double colour =
        this->EmissionError[k] - this->Color[k] * this->DepthError + this->DepthColorError[k];
      error[k] = static_cast<float>(std::fabs(colour) + this->LeftOut * this->Color[k] * mean);
    }
    error[3] =
      static_cast<float>(std::fabs((1.0 - this->Alpha) * this->DepthError) + this->LeftOut);
  }
};

template <typename GridT>
class RayMarcher
{
public:
  RayMarcher(const GridT& grid, const Bricks& bricks, const TransferFunction& transfer,
    const MarchSettings& settings, LocatorStrategy strategy, MarchCounters& counters)
    : Grid(grid)
    , Transfer(transfer)
    , Settings(settings)
    , Counters(counters)
    , Locator(grid, bricks, strategy, counters.Locator)
  {
  }

  /**
   * Samples one stretch of a ray (origin, unit direction, in the grid's local
   * coordinates) where it overlaps spans (sorted, disjoint), compositing into result.
   * Returns true when the ray is opaque enough to stop, or when the frame's abort flag
   * is set (then result.Aborted is set too).
   */
  bool March(const Vec3& origin, const Vec3& direction, const RayInterval& interval,
    const std::vector<Span>& spans, Accumulator& result)
  {
    const double length = interval.T1 - interval.T0;
    const long long n = StepCount(length, this->Settings.Step);
    if (n == 0)
    {
      return false;
    }
    const double h = length / n;
    this->Exponent = h / this->Settings.UnitDistance;
    this->Locator.Restart(interval.EntryCell);
    auto span = std::lower_bound(
      spans.begin(), spans.end(), interval.T0, [](const Span& s, double t) { return s.T1 < t; });
    for (; span != spans.end() && span->T0 <= interval.T1; ++span)
    {
      // Sample indices whose midpoints fall in the span (clipped to the interval first,
      // as spans may be unbounded).
      const double s0 = std::max(span->T0, interval.T0) - interval.T0;
      const double s1 = std::min(span->T1, interval.T1) - interval.T0;
      const long long m0 = std::max(0LL, static_cast<long long>(std::ceil(s0 / h - 0.5)));
      const long long m1 = std::min(n - 1, static_cast<long long>(std::floor(s1 / h - 0.5)));
      for (long long m = m0; m <= m1; ++m)
      {
        if ((m - m0) % AbortPollSamples == 0 && AbortRequested(this->Settings))
        {
          result.Aborted = true;
          return true;
        }
        if (this->Sample(origin + (interval.T0 + (m + 0.5) * h) * direction, result))
        {
          return true;
        }
      }
    }
    return false;
  }

private:
  /// Takes one sample; returns true when the ray is opaque enough to stop.
  bool Sample(const Vec3& p, Accumulator& result)
  {
    if (!this->Locator.Locate(p))
    {
      return false;
    }
    ++this->Counters.Samples;
    if (!this->Locator.Visible())
    {
      return false;
    }
    const double s = this->Locator.Value();
    if (std::isnan(s))
    {
      return false;
    }
    if (this->Settings.Blend != vtkCurvilinearRayCaster::COMPOSITE_BLEND)
    {
      result.TakeExtreme(s, this->Settings.Blend);
      return false;
    }
    const double a = this->Transfer.Opacity.Evaluate(s)[0];
    if (!(a > 0.0))
    {
      return false;
    }
    const double corrected = a >= 1.0 ? 1.0 : -std::expm1(this->Exponent * std::log1p(-a));
    auto c = this->Transfer.Color.Evaluate(s);
    if (this->Settings.Shader)
    {
      // Cell data is constant in each cell: no gradient.
      const bool cellData = this->Grid.ScalarAssociation == Association::Cells;
      c = this->Settings.Shader->Shade(
        c, cellData ? Vec3() : this->Locator.Gradient(), p, this->Settings.GradientScale);
    }
    const double weight = (1.0 - result.Alpha) * corrected;
    for (int k = 0; k < 3; ++k)
    {
      result.Color[k] += weight * c[k];
    }
    result.Alpha += weight;
    return result.Alpha >= this->Settings.TerminationThreshold;
  }

  const GridT& Grid;
  const TransferFunction& Transfer;
  const MarchSettings& Settings;
  MarchCounters& Counters;
  ScalarLocator<GridT> Locator;
  double Exponent = 1.0;
};

} // namespace vtkCurvilinear

#endif
