// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// One piece of ray through a trilinear field (PieceIntegrator::Trilinear) against the
// emission-absorption integral by direct quadrature. The scalar along the piece bends off
// linear by a parabola. Where the tolerance allows, the piece is taken whole and its
// first-order error estimate must match its true error (within 10%, per channel); at a
// tight tolerance it is refined and far nearer the integral; where the scalar bends by
// more than a quarter of its change the first-order estimate is not trusted and the piece
// is refined at any tolerance.
#include "CurvilinearTestUtilities.h"
#include "vtkCurvilinearPieceIntegrator.h"
#include "vtkCurvilinearPreintegration.h"
#include "vtkCurvilinearTransferFunction.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

using namespace vtkCurvilinear;

namespace
{
using curvilinear_test::Expect;

constexpr double S0 = 0.2, S1 = 0.7, Length = 0.3;

TransferFunction Ramp()
{
  TransferFunction transfer;
  transfer.Color.Set({ 0.0, 1.0 }, { { 0.2, 0.4, 0.9 }, { 1.0, 0.6, 0.1 } }, true);
  transfer.Opacity.Set({ 0.0, 1.0 }, { { 0.05 }, { 0.6 } }, true);
  return transfer;
}

/// The scalar at theta of the piece: linear from S0 to S1, bent by `bend` at the middle.
double Scalar(double theta, double bend)
{
  return S0 + theta * (S1 - S0) + 4.0 * bend * theta * (1.0 - theta);
}

/// Premultiplied RGBA of the piece by the midpoint rule on 200000 steps.
void Quadrature(const TransferFunction& transfer, double bend, double rgba[4])
{
  constexpr int Steps = 200000;
  const double h = Length / Steps;
  double depth = 0.0;
  std::fill(rgba, rgba + 4, 0.0);
  for (int n = 0; n < Steps; ++n)
  {
    const double s = Scalar((n + 0.5) / Steps, bend);
    double c[3], a;
    transfer.Color.Evaluate(s, c);
    transfer.Opacity.Evaluate(s, &a);
    const double sigma = -std::log(1.0 - a);
    const double absorbed = -std::expm1(-sigma * h); // this step's opacity, exactly
    for (int k = 0; k < 3; ++k)
    {
      rgba[k] += std::exp(-depth) * absorbed * c[k];
    }
    depth += sigma * h;
  }
  rgba[3] = -std::expm1(-depth);
}

struct Outcome
{
  double Rgba[4];
  float Estimate[4];
  long long SubPieces;
};

Outcome Integrate(const Preintegration& table, double bend, double tolerance)
{
  IntegrationSettings settings;
  settings.Table = &table;
  settings.Tolerance = tolerance;
  IntegrationCounters counters;
  StageClock stages;
  PieceIntegrator integrator(settings, counters, stages);
  auto scalar = [&](double theta) { return Scalar(theta, bend); };
  auto none = [](double) { return Vec3(); };
  Accumulator result;
  integrator.Trilinear(
    S0, table.At(S0), S1, table.At(S1), Length, scalar, scalar, none, none, result);
  Outcome outcome;
  std::copy(result.Color, result.Color + 3, outcome.Rgba);
  outcome.Rgba[3] = result.Alpha;
  result.Estimate(outcome.Estimate);
  outcome.SubPieces = counters.SubPieces;
  return outcome;
}

bool TestBentPiece(const TransferFunction& transfer, const Preintegration& table)
{
  constexpr double Bend = 0.02;
  double exact[4];
  Quadrature(transfer, Bend, exact);
  const Outcome whole = Integrate(table, Bend, 1.0);
  bool ok = Expect(whole.SubPieces == 1,
    "loose tolerance: taken whole (" + std::to_string(whole.SubPieces) + " sub-pieces)");
  double largest = 0.0;
  for (int k = 0; k < 4; ++k)
  {
    const double error = std::fabs(exact[k] - whole.Rgba[k]);
    largest = std::max(largest, error);
    ok &= Expect(error > 1e-5 && std::fabs(whole.Estimate[k] - error) <= 0.1 * error,
      "channel " + std::to_string(k) + ": true error " + std::to_string(error) + ", estimated " +
        std::to_string(whole.Estimate[k]));
  }
  const Outcome refined = Integrate(table, Bend, 1e-6);
  double refinedLargest = 0.0;
  for (int k = 0; k < 4; ++k)
  {
    refinedLargest = std::max(refinedLargest, std::fabs(exact[k] - refined.Rgba[k]));
  }
  ok &= Expect(refined.SubPieces > 2 && refinedLargest < 0.01 * largest,
    "tight tolerance: " + std::to_string(refined.SubPieces) + " sub-pieces, error " +
      std::to_string(refinedLargest) + " against " + std::to_string(largest) + " whole");
  return ok;
}

bool TestStronglyBentPiece(const Preintegration& table)
{
  // A bend of 0.2 is more than a quarter of the change (0.5): refined however loose.
  const Outcome outcome = Integrate(table, 0.2, 1e3);
  return Expect(outcome.SubPieces > 1,
    "strong bend: " + std::to_string(outcome.SubPieces) + " sub-pieces at tolerance 1000");
}
} // namespace

int TestCurvilinearPieceIntegrator(int, char*[])
{
  const TransferFunction transfer = Ramp();
  Preintegration table;
  table.Build(transfer, 1.0);
  bool ok = TestBentPiece(transfer, table);
  ok &= TestStronglyBentPiece(table);
  std::cout << (ok ? "piece integrator: estimates and refinement as expected"
                   : "piece integrator: FAILED")
            << "\n";
  return ok ? 0 : 1;
}
