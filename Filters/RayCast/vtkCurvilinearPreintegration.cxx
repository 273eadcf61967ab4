// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Tables of the emission-absorption integral of a transfer function (see the header).
#include "vtkCurvilinearPreintegration.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vtkCurvilinear
{
namespace
{
/// Opacity is clamped below 1 by this much: sigma <= -ln(1e-12) / unitDistance.
constexpr double OpacityGap = 1e-12;
/// Relative accuracy of the tables' interpolant (of each channel's whole integral).
constexpr double TableTolerance = 1e-9;
/// Halvings of a segment between nodes, at most; and sub-intervals in all, at most.
constexpr int MaximumDepth = 14;
constexpr std::size_t MaximumIntervals = 1 << 16;
/// Integrand evaluations per table, at most: adaptive Simpson on an integrand it cannot
/// resolve to the tolerance (values that differ in the last bits only, as from a transfer
/// function with extreme nodes) would otherwise halve to its depth limit everywhere, 2^40
/// evaluations; with the cap such a table is built in about a second and stays as accurate
/// as its evaluations allowed (TableError reports what the interpolant then misses).
constexpr long long MaximumEvaluations = 1 << 22;

/// Adaptive Simpson integration of f's four channels over [a, b].
template <typename F>
void Simpson(const F& f, double a, double b, const double fa[4], const double fm[4],
  const double fb[4], const double whole[4], const double tolerance[4], int depth,
  long long& budget, double out[4])
{
  const double m = 0.5 * (a + b), h = b - a;
  double flm[4], frm[4];
  f(0.5 * (a + m), flm);
  f(0.5 * (m + b), frm);
  budget -= 2;
  double left[4], right[4];
  bool done = depth <= 0 || budget <= 0;
  for (int c = 0; c < 4; ++c)
  {
    left[c] = h / 12.0 * (fa[c] + 4.0 * flm[c] + fm[c]);
    right[c] = h / 12.0 * (fm[c] + 4.0 * frm[c] + fb[c]);
  }
  if (!done)
  {
    done = true;
    for (int c = 0; c < 4; ++c)
    {
      done = done && std::fabs(left[c] + right[c] - whole[c]) <= 15.0 * tolerance[c];
    }
  }
  if (done)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[c] = left[c] + right[c] + (left[c] + right[c] - whole[c]) / 15.0;
    }
    return;
  }
  double half[4], l[4], r[4];
  for (int c = 0; c < 4; ++c)
  {
    half[c] = 0.5 * tolerance[c];
  }
  Simpson(f, a, m, fa, flm, fm, left, half, depth - 1, budget, l);
  Simpson(f, m, b, fm, frm, fb, right, half, depth - 1, budget, r);
  for (int c = 0; c < 4; ++c)
  {
    out[c] = l[c] + r[c];
  }
}

template <typename F>
void Integrate(
  const F& f, double a, double b, const double tolerance[4], long long& budget, double out[4])
{
  double fa[4], fm[4], fb[4], whole[4];
  f(a, fa);
  f(0.5 * (a + b), fm);
  f(b, fb);
  budget -= 3;
  for (int c = 0; c < 4; ++c)
  {
    whole[c] = (b - a) / 6.0 * (fa[c] + 4.0 * fm[c] + fb[c]);
  }
  Simpson(f, a, b, fa, fm, fb, whole, tolerance, 40, budget, out);
}

/// Cubic Hermite interpolation on [0, 1] of values v0, v1 with slopes d0, d1 (per unit).
inline double Hermite(double theta, double v0, double v1, double d0, double d1)
{
  const double t2 = theta * theta, t3 = t2 * theta;
  return (2 * t3 - 3 * t2 + 1) * v0 + (t3 - 2 * t2 + theta) * d0 + (3 * t2 - 2 * t3) * v1 +
    (t3 - t2) * d1;
}

/// The slope (per unit theta) of Hermite(theta, v0, v1, d0, d1).
inline double HermiteSlope(double theta, double v0, double v1, double d0, double d1)
{
  const double t2 = theta * theta;
  return 6.0 * (t2 - theta) * (v0 - v1) + (3 * t2 - 4 * theta + 1) * d0 + (3 * t2 - 2 * theta) * d1;
}
} // namespace

//------------------------------------------------------------------------------
double Preintegration::Extinction(double s) const
{
  const double a = this->Transfer->Opacity.Evaluate(s)[0];
  return -std::log(std::max(OpacityGap, 1.0 - a)) * this->InverseUnitDistance;
}

//------------------------------------------------------------------------------
std::array<double, 3> Preintegration::Color(double s) const
{
  return this->Transfer->Color.Evaluate(s);
}

//------------------------------------------------------------------------------
void Preintegration::Integrand(const TransferFunction& transfer, double s, double out[4]) const
{
  const double a = transfer.Opacity.Evaluate(s)[0];
  const auto c = transfer.Color.Evaluate(s);
  out[0] = -std::log(std::max(OpacityGap, 1.0 - a)) * this->InverseUnitDistance;
  for (int k = 0; k < 3; ++k)
  {
    out[k + 1] = out[0] * c[k];
  }
}

//------------------------------------------------------------------------------
void Preintegration::Build(const TransferFunction& transfer, double unitDistance)
{
  this->Transfer = &transfer;
  this->InverseUnitDistance = 1.0 / unitDistance;
  this->Intervals.clear();
  this->LargestError = 0.0;
  this->Budget = MaximumEvaluations;
  // The tables' nodes are every node of both functions; the segments that pieces are
  // judged smooth in and cut at (Integrals::Segment) lie between their breaks only.
  std::vector<double> breaks = transfer.Opacity.Breaks();
  const auto& colorBreaks = transfer.Color.Breaks();
  breaks.insert(breaks.end(), colorBreaks.begin(), colorBreaks.end());
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  std::vector<double> nodes = transfer.Opacity.NodePositions();
  const auto& colorNodes = transfer.Color.NodePositions();
  nodes.insert(nodes.end(), colorNodes.begin(), colorNodes.end());
  nodes.insert(nodes.end(), breaks.begin(), breaks.end());
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  this->Low = nodes.front();
  this->High = nodes.back();
  this->Integrand(transfer, std::nextafter(this->Low, -HUGE_VAL), this->BelowIntegrand);
  this->Integrand(transfer, std::nextafter(this->High, HUGE_VAL), this->AboveIntegrand);
  this->MinimumDifference = 1e-9 * (this->High - this->Low) + 1e-300;

  Integrals running;
  int segment = -1;
  for (std::size_t n = 0; n + 1 < nodes.size(); ++n)
  {
    while (segment + 1 < static_cast<int>(breaks.size()) &&
      breaks[static_cast<std::size_t>(segment + 1)] <= nodes[n])
    {
      ++segment;
    }
    this->AddSegment(nodes[n], nodes[n + 1], segment, transfer, running);
  }
  this->AtHigh = running;
  this->Segments = static_cast<int>(breaks.size()) - 1;
  this->Breaks = std::move(breaks);
  this->FindSupport(transfer.Opacity);
  this->FindOpaqueSet(transfer.Opacity);

  const std::size_t count = this->Intervals.size();
  const int buckets = static_cast<int>(std::min<std::size_t>(1 << 16, 4 * count + 1));
  const double width = this->High - this->Low;
  this->BucketScale = width > 0.0 ? buckets / width : 0.0;
  this->BucketFirst.assign(static_cast<std::size_t>(buckets), 0);
  std::size_t k = 0;
  for (int b = 0; b < buckets && count > 0; ++b)
  {
    const double edge = this->Low + b * (width / buckets);
    while (k + 1 < count && this->Intervals[k + 1].S0 <= edge)
    {
      ++k;
    }
    this->BucketFirst[static_cast<std::size_t>(b)] = static_cast<int>(k);
  }
}

//------------------------------------------------------------------------------
void Preintegration::FindSupport(const PiecewiseLinear<1>& opacity)
{
  // Opacity is linear between nodes: it is positive inside a segment iff at its middle;
  // at a node (a step's values included) iff there; beyond the ends as below and above.
  const auto& x = opacity.NodePositions();
  this->VisibleLow = HUGE_VAL;
  this->VisibleHigh = -HUGE_VAL;
  auto include = [this](double low, double high)
  {
    this->VisibleLow = std::min(this->VisibleLow, low);
    this->VisibleHigh = std::max(this->VisibleHigh, high);
  };
  if (opacity.Evaluate(-HUGE_VAL)[0] > 0.0)
  {
    include(-HUGE_VAL, x.front());
  }
  if (opacity.Evaluate(HUGE_VAL)[0] > 0.0)
  {
    include(x.back(), HUGE_VAL);
  }
  for (std::size_t n = 0; n < x.size(); ++n)
  {
    if (opacity.Evaluate(x[n])[0] > 0.0)
    {
      include(x[n], x[n]);
    }
    if (n + 1 < x.size() && x[n + 1] > x[n] && opacity.Evaluate(0.5 * (x[n] + x[n + 1]))[0] > 0.0)
    {
      include(x[n], x[n + 1]);
    }
  }
}

//------------------------------------------------------------------------------
void Preintegration::FindOpaqueSet(const PiecewiseLinear<1>& opacity)
{
  // Opacity is linear between nodes, so where it is at least 1 - OpacityGap is a union of
  // closed intervals: within each segment the part above the level, and beyond the ends.
  this->OpaqueSet.clear();
  const double level = 1.0 - OpacityGap;
  auto add = [this](double low, double high)
  {
    if (!this->OpaqueSet.empty() && low <= this->OpaqueSet.back()[1])
    {
      this->OpaqueSet.back()[1] = std::max(this->OpaqueSet.back()[1], high);
    }
    else
    {
      this->OpaqueSet.push_back({ low, high });
    }
  };
  const auto& x = opacity.NodePositions();
  if (opacity.Evaluate(-HUGE_VAL)[0] >= level)
  {
    add(-HUGE_VAL, x.front());
  }
  for (std::size_t n = 0; n < x.size(); ++n)
  {
    if (opacity.Evaluate(x[n])[0] >= level)
    {
      add(x[n], x[n]);
    }
    if (n + 1 < x.size() && x[n + 1] > x[n])
    {
      // One-sided values at the segment's ends, from its linear function.
      const double w = x[n + 1] - x[n];
      const double q1 = opacity.Evaluate(x[n] + 0.25 * w)[0];
      const double q3 = opacity.Evaluate(x[n] + 0.75 * w)[0];
      const double a0 = q1 - 0.5 * (q3 - q1), a1 = q3 + 0.5 * (q3 - q1);
      if (a0 >= level && a1 >= level)
      {
        add(x[n], x[n + 1]);
      }
      else if (a0 >= level || a1 >= level)
      {
        const double crossing = x[n] + w * (level - a0) / (a1 - a0);
        a0 >= level ? add(x[n], crossing) : add(crossing, x[n + 1]);
      }
    }
  }
  if (opacity.Evaluate(HUGE_VAL)[0] >= level)
  {
    add(x.back(), HUGE_VAL);
  }
}

//------------------------------------------------------------------------------
bool Preintegration::FirstOpaque(double sa, double sb, double& s) const
{
  const double low = std::min(sa, sb), high = std::max(sa, sb);
  bool found = false;
  for (const auto& interval : this->OpaqueSet)
  {
    if (interval[0] > high || interval[1] < low)
    {
      continue;
    }
    // Going up the first such interval is met at its low end, going down at its high end.
    const double entry = sb >= sa ? std::max(interval[0], sa) : std::min(interval[1], sa);
    if (!found || (sb >= sa ? entry < s : entry > s))
    {
      s = entry;
      found = true;
    }
  }
  return found;
}

//------------------------------------------------------------------------------
void Preintegration::AddSegment(
  double s0, double s1, int segment, const TransferFunction& transfer, Integrals& running)
{
  // Inside the segment a and c are linear: the one-sided limits at its ends come from the
  // linear function through two inner points.
  const double a1 = transfer.Opacity.Evaluate(s0 + 0.25 * (s1 - s0))[0];
  const double a3 = transfer.Opacity.Evaluate(s0 + 0.75 * (s1 - s0))[0];
  const auto c1 = transfer.Color.Evaluate(s0 + 0.25 * (s1 - s0));
  const auto c3 = transfer.Color.Evaluate(s0 + 0.75 * (s1 - s0));
  auto inside = [&](double s, double out[4])
  {
    const double theta = (s - s0) / (s1 - s0);
    const double w = 2.0 * (theta - 0.25); // 0 at the first inner point, 1 at the second
    const double a = a1 + w * (a3 - a1);
    out[0] = -std::log(std::max(OpacityGap, 1.0 - a)) * this->InverseUnitDistance;
    for (int k = 0; k < 3; ++k)
    {
      out[k + 1] = out[0] * std::min(1.0, std::max(0.0, c1[k] + w * (c3[k] - c1[k])));
    }
  };
  // Tolerance per channel, from the segment's own integral (the scale its pieces see): a
  // tenth of the interpolant's, so that the quadrature's error stays below what the Hermite
  // check below measures. (A thousandth took 3 s to resolve -log(1 - a) near opacity 1 for
  // an opaque transfer function, beyond the budget; a tenth takes 1.3 million evaluations,
  // 46 ms, and the images are the same to the bit.)
  double scale[4], tolerance[4];
  {
    double rough[4];
    const double crude[4] = { HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL };
    Integrate(inside, s0, s1, crude, this->Budget, rough);
    for (int c = 0; c < 4; ++c)
    {
      scale[c] = std::fabs(rough[c]) + 1e-300;
      tolerance[c] = 0.1 * TableTolerance * scale[c];
    }
  }
  // Halve [s0, s1] until the Hermite interpolant is accurate at the midpoints.
  struct Pending
  {
    double A, B;
    int Depth;
  };
  std::vector<Pending> stack{ { s0, s1, 0 } };
  while (!stack.empty())
  {
    const Pending p = stack.back();
    stack.pop_back();
    Interval interval;
    interval.S0 = p.A;
    interval.Width = p.B - p.A;
    interval.Segment = segment;
    double fa[4], fb[4], value[4];
    inside(p.A, fa);
    inside(p.B, fb);
    Integrate(inside, p.A, p.B, tolerance, this->Budget, value);
    const double mid = 0.5 * (p.A + p.B);
    double half[4];
    Integrate(inside, p.A, mid, tolerance, this->Budget, half);
    double error = 0.0;
    for (int c = 0; c < 4; ++c)
    {
      interval.Value0[c] = 0.0;
      interval.Value1[c] = value[c];
      interval.Slope0[c] = fa[c] * interval.Width;
      interval.Slope1[c] = fb[c] * interval.Width;
      const double estimate = Hermite(0.5, 0.0, value[c], interval.Slope0[c], interval.Slope1[c]);
      error = std::max(error, std::fabs(estimate - half[c]) / scale[c]);
    }
    if (error > TableTolerance && p.Depth<MaximumDepth&& this->Budget> 0 &&
      this->Intervals.size() + stack.size() < MaximumIntervals)
    {
      stack.push_back({ mid, p.B, p.Depth + 1 });
      stack.push_back({ p.A, mid, p.Depth + 1 });
      continue;
    }
    this->LargestError = std::max(this->LargestError, error);
    interval.Value0[0] = running.Sigma;
    for (int c = 0; c < 3; ++c)
    {
      interval.Value0[c + 1] = running.Emission[c];
    }
    for (int c = 0; c < 4; ++c)
    {
      interval.Value1[c] += interval.Value0[c];
    }
    running.Sigma = interval.Value1[0];
    for (int c = 0; c < 3; ++c)
    {
      running.Emission[c] = interval.Value1[c + 1];
    }
    this->Intervals.push_back(interval);
  }
}

//------------------------------------------------------------------------------
Preintegration::Integrals Preintegration::At(double s) const
{
  Integrals out;
  if (std::isnan(s))
  {
    return out;
  }
  this->Transfer->Color.Evaluate(s, out.Color);
  if (s <= this->Low)
  {
    out.Segment = -1;
    const double below = s - this->Low;
    out.Sigma = below * this->BelowIntegrand[0];
    for (int c = 0; c < 3; ++c)
    {
      out.Emission[c] = below * this->BelowIntegrand[c + 1];
    }
    std::copy(this->BelowIntegrand, this->BelowIntegrand + 4, out.Density);
    return out;
  }
  if (s >= this->High)
  {
    out.Segment = this->Segments;
    const double above = s - this->High;
    out.Sigma = this->AtHigh.Sigma + above * this->AboveIntegrand[0];
    for (int c = 0; c < 3; ++c)
    {
      out.Emission[c] = this->AtHigh.Emission[c] + above * this->AboveIntegrand[c + 1];
    }
    std::copy(this->AboveIntegrand, this->AboveIntegrand + 4, out.Density);
    return out;
  }
  const double position = (s - this->Low) * this->BucketScale;
  const int buckets = static_cast<int>(this->BucketFirst.size());
  const int bucket = position < buckets ? static_cast<int>(position) : buckets - 1;
  std::size_t k = static_cast<std::size_t>(this->BucketFirst[static_cast<std::size_t>(bucket)]);
  while (k > 0 && s < this->Intervals[k].S0)
  {
    --k;
  }
  while (k + 1 < this->Intervals.size() && s >= this->Intervals[k + 1].S0)
  {
    ++k;
  }
  const Interval& in = this->Intervals[k];
  out.Segment = in.Segment;
  const double theta = std::min(1.0, std::max(0.0, (s - in.S0) / in.Width));
  out.Sigma = Hermite(theta, in.Value0[0], in.Value1[0], in.Slope0[0], in.Slope1[0]);
  for (int c = 0; c < 3; ++c)
  {
    out.Emission[c] =
      Hermite(theta, in.Value0[c + 1], in.Value1[c + 1], in.Slope0[c + 1], in.Slope1[c + 1]);
  }
  const double perScalar = 1.0 / in.Width;
  for (int c = 0; c < 4; ++c)
  {
    out.Density[c] =
      perScalar * HermiteSlope(theta, in.Value0[c], in.Value1[c], in.Slope0[c], in.Slope1[c]);
  }
  return out;
}

//------------------------------------------------------------------------------
void Preintegration::AtBreak(int index, Integrals& below, Integrals& above) const
{
  const double s = this->BreakPosition(index);
  below = above = this->At(s);
  below.Segment = index - 1;
  above.Segment = index;
  const auto before = this->Transfer->Color.Evaluate(std::nextafter(s, -HUGE_VAL));
  const auto after = this->Transfer->Color.Evaluate(std::nextafter(s, HUGE_VAL));
  for (int c = 0; c < 3; ++c)
  {
    below.Color[c] = before[c];
    above.Color[c] = after[c];
  }
}

//------------------------------------------------------------------------------
Preintegration::Piece Preintegration::Constant(double s, double length) const
{
  Piece piece;
  double opaque;
  if (!this->OpaqueSet.empty() && this->FirstOpaque(s, s, opaque))
  {
    piece.Opaque = true;
    const auto c = this->Color(s);
    for (int k = 0; k < 3; ++k)
    {
      piece.Color[k] = piece.OpaqueColor[k] = c[k];
    }
    return piece;
  }
  piece.Tau = length * this->Extinction(s);
  const auto c = this->Color(s);
  for (int k = 0; k < 3; ++k)
  {
    piece.Color[k] = c[k];
  }
  return piece;
}

//------------------------------------------------------------------------------
Preintegration::Piece Preintegration::Linear(
  double sa, const Integrals& ia, double sb, const Integrals& ib, double length) const
{
  // One named result on every path, so that it is built in the caller's (a copy cost
  // stalls of the store-to-load forwarding: 5% of a frame).
  Piece piece;
  double opaque;
  if (!this->OpaqueSet.empty() && this->FirstOpaque(sa, sb, opaque))
  {
    // The part before the opaque set, then opaque in the colour where it is met.
    if (opaque != sa)
    {
      this->Transparent(
        sa, ia, opaque, this->At(opaque), length * (opaque - sa) / (sb - sa), piece);
    }
    piece.Opaque = true;
    const auto c = this->Color(opaque);
    for (int k = 0; k < 3; ++k)
    {
      piece.OpaqueColor[k] = c[k];
    }
    return piece;
  }
  this->Transparent(sa, ia, sb, ib, length, piece);
  return piece;
}

//------------------------------------------------------------------------------
void Preintegration::Transparent(
  double sa, const Integrals& ia, double sb, const Integrals& ib, double length, Piece& piece) const
{
  const double ds = sb - sa;
  if (!(std::fabs(ds) > this->MinimumDifference))
  {
    piece = this->Constant(0.5 * (sa + sb), length);
    return;
  }
  const double dSigma = ib.Sigma - ia.Sigma;
  piece.Tau = std::max(0.0, length * dSigma / ds);
  if (!(std::fabs(dSigma) > 1e-300))
  {
    const auto c = this->Color(0.5 * (sa + sb));
    for (int k = 0; k < 3; ++k)
    {
      piece.Color[k] = c[k];
    }
    return;
  }
  const double inverse = 1.0 / dSigma;
  // Across a node the colour need not change linearly with depth: no correction there.
  piece.Smooth = ia.Segment == ib.Segment;
  for (int k = 0; k < 3; ++k)
  {
    piece.Color[k] = std::min(1.0, std::max(0.0, (ib.Emission[k] - ia.Emission[k]) * inverse));
    piece.ColorChange[k] = piece.Smooth ? ib.Color[k] - ia.Color[k] : 0.0;
  }
}

//------------------------------------------------------------------------------
void Preintegration::Emitted(const Piece& piece, double alpha, double out[3])
{
  // g = alpha / tau + alpha / 2 - 1, by its series where that cancels.
  const double tau = piece.Tau;
  const double g = tau < 1e-2 ? tau * tau * (-1.0 / 12.0 + tau * (1.0 / 24.0 - tau / 80.0))
                              : alpha / tau + 0.5 * alpha - 1.0;
  for (int k = 0; k < 3; ++k)
  {
    const double emitted = alpha * piece.Color[k] + g * piece.ColorChange[k];
    out[k] = std::min(alpha, std::max(0.0, emitted));
  }
}

//------------------------------------------------------------------------------
std::size_t Preintegration::MemorySize() const
{
  return this->Intervals.size() * sizeof(Interval) + this->BucketFirst.size() * sizeof(int) +
    this->Breaks.size() * sizeof(double);
}

} // namespace vtkCurvilinear
