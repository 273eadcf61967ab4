/**
 * @file   vtkCurvilinearRayMarcher.h
 * @brief  Samples one ray through the grid and composites it front to back.
 *
 * Internal header of CurvilinearVolume::RayCast. Each stretch [T0, T1] of the ray inside
 * the grid is cut into n = ceil((T1 - T0) / step) equal segments of length h <= step and
 * sampled at their midpoints: a constant field then gives exactly 1 - exp(-sigma L), and
 * the error of any smooth field falls as h^2. Samples are composited front to back with
 * VTK's opacity correction a' = 1 - (1 - a)^(h / unitDistance):
 *   C += (1 - A) a' c,   A += (1 - A) a',
 * and the ray stops once A reaches the early-termination threshold. Samples that fall in
 * no non-transparent brick are not taken at all (their contribution is exactly zero, so
 * skipping them does not change the image); blanked cells and NaN values are empty;
 * transparent samples are neither coloured nor shaded; gradients are computed only for
 * shaded samples. Maximum and minimum intensity take the extreme scalar along the ray and
 * map it through the transfer function.
 */
#ifndef vtkCurvilinearRayMarcher_h
#define vtkCurvilinearRayMarcher_h

#include "vtkCurvilinearBoundarySurface.h"
#include "vtkCurvilinearCellLocator.h"
#include "vtkCurvilinearShading.h"
#include "vtkCurvilinearTransferFunction.h"

#include <cmath>
#include <vector>

namespace vtkCurvilinear
{

enum class BlendMode
{
  Composite = 0,
  MaximumIntensity = 1,
  MinimumIntensity = 2
};

/// A stretch of ray that may contain non-transparent samples.
struct Span
{
  double T0;
  double T1;
};

struct MarchSettings
{
  double Step = 1.0;
  double UnitDistance = 1.0;
  double TerminationThreshold = 0.995;
  BlendMode Blend = BlendMode::Composite;
  double GradientScale = 0.0; // gradients shorter than this count as vanished
  const Shading* Shader = nullptr; // null when shading is off
};

/// Per-thread work counters of the marcher.
struct MarchCounters
{
  long long Samples = 0;
  long long RaysTerminatedEarly = 0;
  LocatorCounters Locator;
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
   * Marches one ray. spans are sorted, disjoint and limit where samples are taken; rgba
   * receives premultiplied colour and opacity.
   */
  void March(const Vec3& origin, const Vec3& direction, const std::vector<RayInterval>& intervals,
    const std::vector<Span>& spans, float rgba[4])
  {
    this->Color[0] = this->Color[1] = this->Color[2] = this->Alpha = 0.0;
    this->HasExtreme = false;
    this->Extreme = this->Settings.Blend == BlendMode::MinimumIntensity ? HUGE_VAL : -HUGE_VAL;
    std::size_t firstSpan = 0;
    bool terminated = false;
    for (const RayInterval& interval : intervals)
    {
      const double length = interval.T1 - interval.T0;
      const long long n =
        std::max(1LL, static_cast<long long>(std::ceil(length / this->Settings.Step - 1e-9)));
      const double h = length / n;
      this->Exponent = h / this->Settings.UnitDistance;
      this->Locator.Restart(interval.EntryCell);
      while (firstSpan < spans.size() && spans[firstSpan].T1 < interval.T0)
      {
        ++firstSpan;
      }
      for (std::size_t s = firstSpan; s < spans.size() && spans[s].T0 <= interval.T1; ++s)
      {
        // Sample indices whose midpoints fall in the span (clipped to the interval first,
        // as spans may be unbounded).
        const double s0 = std::max(spans[s].T0, interval.T0) - interval.T0;
        const double s1 = std::min(spans[s].T1, interval.T1) - interval.T0;
        const long long m0 = std::max(0LL, static_cast<long long>(std::ceil(s0 / h - 0.5)));
        const long long m1 = std::min(n - 1, static_cast<long long>(std::floor(s1 / h - 0.5)));
        for (long long m = m0; m <= m1; ++m)
        {
          const double t = interval.T0 + (m + 0.5) * h;
          if (this->Sample(origin + t * direction))
          {
            terminated = true;
            break;
          }
        }
        if (terminated)
        {
          break;
        }
      }
      if (terminated)
      {
        ++this->Counters.RaysTerminatedEarly;
        break;
      }
    }
    if (this->Settings.Blend != BlendMode::Composite && this->HasExtreme)
    {
      const double a = std::min(1.0, std::max(0.0, this->Transfer.Opacity.Evaluate(this->Extreme)[0]));
      const auto c = this->Transfer.Color.Evaluate(this->Extreme);
      for (int k = 0; k < 3; ++k)
      {
        this->Color[k] = c[k] * a;
      }
      this->Alpha = a;
    }
    for (int k = 0; k < 3; ++k)
    {
      rgba[k] = static_cast<float>(this->Color[k]);
    }
    rgba[3] = static_cast<float>(this->Alpha);
  }

private:
  /// Takes one sample; returns true when the ray is opaque enough to stop.
  bool Sample(const Vec3& p)
  {
    if (!this->Locator.Locate(p))
    {
      return false;
    }
    ++this->Counters.Samples;
    if (this->Grid.IsHidden(this->Locator.CellId))
    {
      return false;
    }
    if (this->ScalarGeneration != this->Locator.CellGeneration)
    {
      this->Grid.LoadScalar(this->Locator.Ijk[0], this->Locator.Ijk[1], this->Locator.Ijk[2],
        this->Scalar);
      this->ScalarGeneration = this->Locator.CellGeneration;
    }
    const bool cellData = this->Grid.ScalarAssociation == Association::Cells;
    const double s = cellData ? this->Scalar.C[0] : this->Scalar.Evaluate(this->Locator.R);
    if (std::isnan(s))
    {
      return false;
    }
    if (this->Settings.Blend != BlendMode::Composite)
    {
      const bool better = this->Settings.Blend == BlendMode::MaximumIntensity ? s > this->Extreme
                                                                               : s < this->Extreme;
      if (better)
      {
        this->Extreme = s;
      }
      this->HasExtreme = true;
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
      c = this->Settings.Shader->Shade(c, this->WorldGradient(cellData), p,
        this->Settings.GradientScale);
    }
    const double weight = (1.0 - this->Alpha) * corrected;
    for (int k = 0; k < 3; ++k)
    {
      this->Color[k] += weight * c[k];
    }
    this->Alpha += weight;
    return this->Alpha >= this->Settings.TerminationThreshold;
  }

  /// Gradient of the interpolated scalar in world space, through the inverse Jacobian at
  /// the sample (zero for cell data, constant in each cell, and at singular points).
  Vec3 WorldGradient(bool cellData) const
  {
    if (cellData)
    {
      return Vec3();
    }
    Mat3 inverse;
    if (!Invert(this->Locator.Geometry.Jacobian(this->Locator.R), inverse))
    {
      return Vec3();
    }
    return inverse.TransposeTimes(this->Scalar.ParametricGradient(this->Locator.R));
  }

  const GridT& Grid;
  const TransferFunction& Transfer;
  const MarchSettings& Settings;
  MarchCounters& Counters;
  CellLocator<GridT> Locator;
  TrilinearScalar Scalar;
  long long ScalarGeneration = -1;
  double Exponent = 1.0;
  double Color[3] = { 0.0, 0.0, 0.0 };
  double Alpha = 0.0;
  double Extreme = 0.0;
  bool HasExtreme = false;
};

} // namespace vtkCurvilinear

#endif
