// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Trilinear map, Jacobian and robust inversion of one cell (see the header).
#include "ReferenceTrilinearCell.h"

#include <algorithm>
#include <cmath>

namespace
{
/// Parametric tolerance of "inside the cell".
constexpr double ParametricTolerance = 1e-9;
/// Subdivision stops at sub-boxes of this side and runs Newton from their centres.
constexpr double SmallestSide = 1.0 / 32.0;
constexpr int NewtonIterations = 50;
constexpr int LineSearchHalvings = 30;

double Norm(const double v[3])
{
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

bool Inside(const double r[3])
{
  for (int k = 0; k < 3; ++k)
  {
    if (!(r[k] >= -ParametricTolerance && r[k] <= 1.0 + ParametricTolerance))
    {
      return false;
    }
  }
  return true;
}

double Determinant(const double m[3][3])
{
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
    m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
    m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}
} // namespace

//------------------------------------------------------------------------------
void ReferenceTrilinearCell::Weights(const double r[3], double weights[8])
{
  for (int n = 0; n < 8; ++n)
  {
    double w = 1.0;
    for (int k = 0; k < 3; ++k)
    {
      w *= ((n >> k) & 1) ? r[k] : 1.0 - r[k];
    }
    weights[n] = w;
  }
}

//------------------------------------------------------------------------------
void ReferenceTrilinearCell::WeightDerivatives(const double r[3], double derivatives[8][3])
{
  for (int n = 0; n < 8; ++n)
  {
    for (int k = 0; k < 3; ++k)
    {
      double d = 1.0;
      for (int m = 0; m < 3; ++m)
      {
        const bool upper = (n >> m) & 1;
        if (m == k)
        {
          d *= upper ? 1.0 : -1.0;
        }
        else
        {
          d *= upper ? r[m] : 1.0 - r[m];
        }
      }
      derivatives[n][k] = d;
    }
  }
}

//------------------------------------------------------------------------------
bool ReferenceTrilinearCell::Solve(const double matrix[3][3], const double b[3], double x[3])
{
  const double det = Determinant(matrix);
  double scale = 1.0;
  for (int k = 0; k < 3; ++k)
  {
    const double column[3] = { matrix[0][k], matrix[1][k], matrix[2][k] };
    scale *= Norm(column);
  }
  if (!std::isfinite(det) || !(std::abs(det) > 1e-13 * scale))
  {
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    double replaced[3][3];
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        replaced[i][j] = j == k ? b[i] : matrix[i][j];
      }
    }
    x[k] = Determinant(replaced) / det;
  }
  return true;
}

//------------------------------------------------------------------------------
void ReferenceTrilinearCell::Evaluate(const double r[3], double x[3]) const
{
  double weights[8];
  ReferenceTrilinearCell::Weights(r, weights);
  for (int i = 0; i < 3; ++i)
  {
    x[i] = 0.0;
    for (int n = 0; n < 8; ++n)
    {
      x[i] += weights[n] * this->Corners[n][i];
    }
  }
}

//------------------------------------------------------------------------------
void ReferenceTrilinearCell::Jacobian(const double r[3], double jacobian[3][3]) const
{
  double derivatives[8][3];
  ReferenceTrilinearCell::WeightDerivatives(r, derivatives);
  for (int i = 0; i < 3; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      jacobian[i][k] = 0.0;
      for (int n = 0; n < 8; ++n)
      {
        jacobian[i][k] += derivatives[n][k] * this->Corners[n][i];
      }
    }
  }
}

//------------------------------------------------------------------------------
ReferenceTrilinearCell::Tolerances ReferenceTrilinearCell::ComputeTolerances(
  const double p[3]) const
{
  double diagonal2 = 0.0, magnitude = std::max({ std::abs(p[0]), std::abs(p[1]), std::abs(p[2]) });
  for (int i = 0; i < 3; ++i)
  {
    double low = this->Corners[0][i], high = low;
    for (int n = 1; n < 8; ++n)
    {
      low = std::min(low, this->Corners[n][i]);
      high = std::max(high, this->Corners[n][i]);
    }
    diagonal2 += (high - low) * (high - low);
    magnitude = std::max({ magnitude, std::abs(low), std::abs(high) });
  }
  Tolerances tolerances;
  // Relative to the cell, with room for the rounding of coordinates far from the origin.
  tolerances.Position = 1e-11 * std::sqrt(diagonal2) + 1e-14 * magnitude;
  tolerances.Padding = ParametricTolerance * std::sqrt(diagonal2) + tolerances.Position;
  return tolerances;
}

//------------------------------------------------------------------------------
bool ReferenceTrilinearCell::Newton(
  const double p[3], const double start[3], const Tolerances& tolerances, double r[3]) const
{
  double x[3], f[3];
  std::copy(start, start + 3, r);
  this->Evaluate(r, x);
  for (int i = 0; i < 3; ++i)
  {
    f[i] = x[i] - p[i];
  }
  double residual = Norm(f);
  for (int iteration = 0; iteration < NewtonIterations; ++iteration)
  {
    if (residual <= tolerances.Position)
    {
      return true;
    }
    double jacobian[3][3], step[3];
    this->Jacobian(r, jacobian);
    if (!ReferenceTrilinearCell::Solve(jacobian, f, step))
    {
      return false;
    }
    // Damping: halve the step until the residual decreases.
    bool decreased = false;
    double length = 1.0, trial[3], trialF[3];
    for (int halving = 0; halving < LineSearchHalvings && !decreased; ++halving, length *= 0.5)
    {
      for (int k = 0; k < 3; ++k)
      {
        trial[k] = r[k] - length * step[k];
      }
      this->Evaluate(trial, x);
      for (int i = 0; i < 3; ++i)
      {
        trialF[i] = x[i] - p[i];
      }
      const double trialResidual = Norm(trialF);
      if (trialResidual < residual)
      {
        decreased = true;
        residual = trialResidual;
        std::copy(trial, trial + 3, r);
        std::copy(trialF, trialF + 3, f);
      }
    }
    if (!decreased || std::abs(r[0] - 0.5) > 10.0 || std::abs(r[1] - 0.5) > 10.0 ||
      std::abs(r[2] - 0.5) > 10.0)
    {
      return false;
    }
  }
  return residual <= tolerances.Position;
}

//------------------------------------------------------------------------------
bool ReferenceTrilinearCell::Subdivide(const double p[3], const double low[3], double side,
  const Tolerances& tolerances, double r[3]) const
{
  double boxLow[3], boxHigh[3];
  for (int n = 0; n < 8; ++n)
  {
    const double corner[3] = { low[0] + (n & 1) * side, low[1] + ((n >> 1) & 1) * side,
      low[2] + ((n >> 2) & 1) * side };
    double x[3];
    this->Evaluate(corner, x);
    for (int i = 0; i < 3; ++i)
    {
      boxLow[i] = n == 0 ? x[i] : std::min(boxLow[i], x[i]);
      boxHigh[i] = n == 0 ? x[i] : std::max(boxHigh[i], x[i]);
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    if (!(p[i] >= boxLow[i] - tolerances.Padding && p[i] <= boxHigh[i] + tolerances.Padding))
    {
      return false;
    }
  }
  if (side <= SmallestSide)
  {
    const double centre[3] = { low[0] + 0.5 * side, low[1] + 0.5 * side, low[2] + 0.5 * side };
    return this->Newton(p, centre, tolerances, r) && Inside(r);
  }
  const double half = 0.5 * side;
  for (int n = 0; n < 8; ++n)
  {
    const double childLow[3] = { low[0] + (n & 1) * half, low[1] + ((n >> 1) & 1) * half,
      low[2] + ((n >> 2) & 1) * half };
    if (this->Subdivide(p, childLow, half, tolerances, r))
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
bool ReferenceTrilinearCell::Invert(const double p[3], double r[3]) const
{
  const Tolerances tolerances = this->ComputeTolerances(p);
  double starts[9][3] = { { 0.5, 0.5, 0.5 } };
  for (int n = 0; n < 8; ++n)
  {
    for (int k = 0; k < 3; ++k)
    {
      starts[n + 1][k] = ((n >> k) & 1) ? 0.9 : 0.1;
    }
  }
  for (const auto& start : starts)
  {
    if (this->Newton(p, start, tolerances, r) && Inside(r))
    {
      return true;
    }
  }
  const double origin[3] = { 0.0, 0.0, 0.0 };
  return this->Subdivide(p, origin, 1.0, tolerances, r);
}
