// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkCurvilinearTransferFunction.h
 * @brief  Exact, fast evaluation of a volume property's colour and opacity functions.
 *
 * Internal header of CurvilinearVolume::RayCast. vtkColorTransferFunction and
 * vtkPiecewiseFunction are too slow to call per sample and their GetTable() quantises.
 * When a function is piecewise linear in RGB (the usual case, and what scene files
 * describe) its nodes are copied and evaluated exactly, with a bucket table that finds the
 * segment in one step. Other functions (midpoint/sharpness edits, HSV/Lab/diverging colour
 * spaces) are sampled densely into such a piecewise linear function instead. The opacity
 * function also answers the largest opacity over a scalar range, which is exact for a
 * piecewise linear function and tells which bricks are transparent.
 */
#ifndef vtkCurvilinearTransferFunction_h
#define vtkCurvilinearTransferFunction_h

#include <array>
#include <cmath>
#include <string>
#include <vector>

class vtkColorTransferFunction;
class vtkVolumeProperty;
class vtkPiecewiseFunction;

namespace vtkCurvilinear
{

/// y(x) with Channels values per node, linear between nodes.
template <int Channels>
class PiecewiseLinear
{
public:
  using Value = std::array<double, Channels>;

  /// Nodes must be sorted by x. Outside the node range the end values apply if clamping,
  /// else below/above (zero by default).
  void Set(std::vector<double> x, std::vector<Value> y, bool clamping);
  void SetOutOfRangeValues(const Value& below, const Value& above)
  {
    this->Below = below;
    this->Above = above;
  }

  Value Evaluate(double x) const
  {
    Value result;
    this->Evaluate(x, result.data());
    return result;
  }

  /// y(x) into out (Channels values): where the caller keeps it, with no copy of a value
  /// just stored (in the integration's table look-up such a copy stalled 1% of a frame).
  void Evaluate(double x, double* out) const
  {
    const Value* value = &this->Above;
    if (!(x >= this->X.front()))
    {
      value = &this->Below;
    }
    else if (x < this->X.back())
    {
      // Clamped before the conversion: with extreme nodes (a span that overflows to inf,
      // so a scale of 0) the position can be NaN, whose conversion to int is undefined.
      // Any bucket is a correct start: the loops below find the segment.
      const double position = (x - this->X.front()) * this->BucketScale;
      const int bucket =
        position >= 0.0 ? (position < Buckets ? static_cast<int>(position) : Buckets - 1) : 0;
      std::size_t segment = this->BucketSegment[bucket];
      while (segment > 0 && x < this->X[segment])
      {
        --segment; // x rounded into the next bucket
      }
      while (x >= this->X[segment + 1])
      {
        ++segment;
      }
      const double x0 = this->X[segment], x1 = this->X[segment + 1];
      const double f = x1 > x0 ? (x - x0) / (x1 - x0) : 0.0;
      for (int c = 0; c < Channels; ++c)
      {
        out[c] = this->Y[segment][c] + f * (this->Y[segment + 1][c] - this->Y[segment][c]);
      }
      return;
    }
    else if (x == this->X.back())
    {
      value = &this->Y.back();
    }
    for (int c = 0; c < Channels; ++c)
    {
      out[c] = (*value)[c];
    }
  }

  /// Largest value of channel c over [low, high] (exact: maxima are at ends or nodes).
  double Maximum(double low, double high, int c = 0) const;

  bool Empty() const { return this->X.empty(); }

  /// Node positions (sorted; equal neighbours make a step).
  const std::vector<double>& NodePositions() const { return this->X; }

  /**
   * Where the function may stop being smooth: its nodes, or, for a function sampled from
   * another (SetBreaks), that function's own control points; between two breaks the
   * samples follow a smooth curve, so integration need not cut a ray at every sample.
   */
  const std::vector<double>& Breaks() const { return this->BreakPositions; }
  void SetBreaks(std::vector<double> breaks) { this->BreakPositions = std::move(breaks); }

private:
  static constexpr int Buckets = 512;
  std::vector<double> X;
  std::vector<double> BreakPositions;
  std::vector<Value> Y;
  Value Below{};
  Value Above{};
  double BucketScale = 0.0;
  std::vector<std::size_t> BucketSegment;
};

/// Colour (RGB) and opacity of a scalar, from a volume property's component 0.
struct TransferFunction
{
  PiecewiseLinear<3> Color;
  PiecewiseLinear<1> Opacity;

  /// Copies vtkColorTransferFunction nodes (exactly when they are linear in RGB). Colours
  /// are clamped to [0, 1]. Returns an error naming the node, copying nothing, unless
  /// every node's scalar and r, g, b are finite.
  std::string SetColor(vtkColorTransferFunction* color);
  /// Gray functions give r = g = b (clamped to [0, 1]; finite nodes, or an error).
  std::string SetGray(vtkPiecewiseFunction* gray);
  /// Opacities are clamped to [0, 1]; finite nodes, or an error.
  std::string SetOpacity(vtkPiecewiseFunction* opacity);
  /// Colour (or gray) and opacity of the property's component 0; the first error.
  std::string Set(vtkVolumeProperty* property);
};

} // namespace vtkCurvilinear

#endif
