// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkCurvilinearPreintegration.h
 * @brief  The emission-absorption integral of a transfer function over linear scalar pieces.
 *
 * Internal header of CurvilinearVolume::RayCast. Along a stretch of ray of length L on
 * which the scalar goes linearly from s_a to s_b, the optical depth is
 *   tau = L (Sigma(s_b) - Sigma(s_a)) / (s_b - s_a),   Sigma(s) = integral of sigma ds,
 * with extinction sigma(s) = -ln(1 - a(s)) / unitDistance, whatever the transfer function
 * does between s_a and s_b: a narrow opaque peak crossed by the piece counts in full, a
 * step counts where it is. The colour the piece emits is weighted by extinction,
 *   c = (Pi(s_b) - Pi(s_a)) / (Sigma(s_b) - Sigma(s_a)),   Pi(s) = integral of sigma c ds,
 * and the attenuation inside the piece moves the emitted colour towards the front's
 * (Emitted: exact for constant extinction and linear colour, of third order in the optical
 * depth otherwise).
 *
 * Sigma and Pi are tabulated once per transfer function. Between the nodes of the opacity
 * and colour functions both a and c are linear, so sigma and sigma c are smooth there: each
 * such segment is cut into equal sub-intervals whose end values (integrated adaptively)
 * and end derivatives (sigma and sigma c themselves) define a cubic Hermite interpolant.
 * Sub-intervals are halved until the interpolant's error, checked at their midpoints
 * against direct integration, is below 1e-9 of the function's optical depth per unit of
 * scalar (or a size limit is reached); the largest error left is reported. A function
 * sampled from a smooth one (a colour map in another colour space) has thousands of
 * nodes but few breaks (its control points): pieces are judged smooth, and cut, only at
 * the breaks.
 * Where the opacity is 1 (within 1e-12) extinction is infinite: a ray is opaque the moment
 * its scalar enters such a range (the opaque set), with that scalar's colour. The tables
 * clamp sigma there (at 27.6 / unitDistance) only to stay finite; Linear and Constant stop
 * at the opaque set instead.
 */
#ifndef vtkCurvilinearPreintegration_h
#define vtkCurvilinearPreintegration_h

#include "vtkCurvilinearTransferFunction.h"

#include <array>
#include <cmath>
#include <vector>

namespace vtkCurvilinear
{

class Preintegration
{
public:
  /// The antiderivatives at one scalar value: Sigma and Pi (r, g, b).
  struct Integrals
  {
    double Sigma = 0.0;
    double Emission[3] = { 0.0, 0.0, 0.0 };
    double Color[3] = { 0.0, 0.0, 0.0 }; // the colour at the scalar itself
    /// The antiderivatives' slopes there: sigma and sigma c (r, g, b), from the table's
    /// interval holding the scalar (at a break, the segment's above it, also in AtBreak's
    /// below: pieces ending at a break are not taken whole, see PieceIntegrator).
    double Density[4] = { 0.0, 0.0, 0.0, 0.0 };
    /// Which stretch between the transfer functions' breaks (PiecewiseLinear::Breaks) the
    /// scalar is in (-1 below the first break, the number of stretches above the last).
    int Segment = -1;
  };

  /// What a piece contributes on its own: its optical depth and extinction-weighted colour.
  struct Piece
  {
    double Tau = 0.0;
    double Color[3] = { 0.0, 0.0, 0.0 };
    /// The colour at the piece's back end minus its front end's: what the light emitted
    /// in front dims behind it inside the piece (see Emitted).
    double ColorChange[3] = { 0.0, 0.0, 0.0 };
    /// The piece's scalar range holds no break of the transfer functions: extinction and
    /// colour are smooth along it (else its error falls only linearly with its length).
    bool Smooth = true;
    /// The piece reaches the opaque set: after Tau (the part before it) the ray is opaque,
    /// in OpaqueColor.
    bool Opaque = false;
    double OpaqueColor[3] = { 0.0, 0.0, 0.0 };
  };

  /// Tabulates transfer's opacity and colour for the given unit distance.
  void Build(const TransferFunction& transfer, double unitDistance);

  /// Sigma and Pi at s.
  Integrals At(double s) const;

  /**
   * The break (of either function) nearest the middle of those between two segments
   * (Integrals::Segment, below < above): break n is where segment n - 1 ends and segment n
   * begins.
   */
  static int MiddleBreak(int below, int above) { return (below + 1 + above) / 2; }
  double BreakPosition(int index) const { return this->Breaks[static_cast<std::size_t>(index)]; }

  /**
   * Sigma and Pi at a break as seen from the segment below it and from the one above: the
   * same antiderivatives, each side's segment and one-sided colour (a step of the colour
   * function has two), so that pieces ending there are smooth.
   */
  void AtBreak(int index, Integrals& below, Integrals& above) const;

  /// Extinction and colour at s, for pieces on which the scalar is constant.
  double Extinction(double s) const;
  std::array<double, 3> Color(double s) const;

  /**
   * The piece of length `length` on which the scalar goes linearly from sa (antiderivatives
   * ia) to sb (ib). Pieces whose scalar change is too small for the difference quotient
   * to be accurate are taken at their mean scalar.
   */
  Piece Linear(double sa, const Integrals& ia, double sb, const Integrals& ib, double length) const;

  /// The piece of constant scalar s.
  Piece Constant(double s, double length) const;

  /**
   * The colour a piece of opacity alpha emits (premultiplied by alpha: out is colour
   * times alpha): its extinction-weighted colour, corrected for the attenuation inside
   * the piece, which favours the colour in front. The correction is exact for constant
   * extinction and a colour linear along the piece (alpha c + dc (alpha / tau + alpha / 2
   * - 1), dc the colour change), and of third order in tau otherwise.
   */
  static void Emitted(const Piece& piece, double alpha, double out[3]);

  /// Whether every scalar in [low, high] has zero opacity (outside the opacity's support).
  bool Transparent(double low, double high) const
  {
    return high < this->VisibleLow || low > this->VisibleHigh;
  }

  /// The largest relative error of the tables found when they were built.
  double TableError() const { return this->LargestError; }

  /// Bytes held by the tables.
  std::size_t MemorySize() const;

private:
  struct Interval
  {
    double S0, Width;
    double Value0[4], Value1[4]; // Sigma, Pi r, g, b at the ends
    double Slope0[4], Slope1[4]; // sigma, sigma c at the ends (one-sided, inside the segment)
    int Segment;                 // between which two breaks
  };
  void AddSegment(
    double s0, double s1, int segment, const TransferFunction& transfer, Integrals& running);
  void FindSupport(const PiecewiseLinear<1>& opacity);
  /// Linear without the opaque set, into piece (as made by Piece()).
  void Transparent(double sa, const Integrals& ia, double sb, const Integrals& ib, double length,
    Piece& piece) const;
  void FindOpaqueSet(const PiecewiseLinear<1>& opacity);
  /// The first scalar of the opaque set met going linearly from sa to sb, if any.
  bool FirstOpaque(double sa, double sb, double& s) const;
  double HermiteError(
    const Interval& interval, double s0, double s1, const TransferFunction& transfer) const;
  void Integrand(const TransferFunction& transfer, double s, double out[4]) const;

  const TransferFunction* Transfer = nullptr;
  double InverseUnitDistance = 1.0;
  double Low = 0.0, High = 0.0; // the tabulated range; outside it sigma and c are constant
  double BelowIntegrand[4] = { 0, 0, 0, 0 }, AboveIntegrand[4] = { 0, 0, 0, 0 };
  Integrals AtHigh;
  double MinimumDifference = 0.0; // scalar differences below this use the mean scalar
  std::vector<Interval> Intervals;
  double BucketScale = 0.0;
  std::vector<int> BucketFirst;
  double LargestError = 0.0;
  long long Budget = 0;       // integrand evaluations left while the tables are built
  std::vector<double> Breaks; // of both functions, sorted, distinct
  int Segments = 0;           // stretches between breaks
  double VisibleLow = HUGE_VAL, VisibleHigh = -HUGE_VAL; // where opacity can be positive
  std::vector<std::array<double, 2>> OpaqueSet;          // sorted disjoint closed intervals
};

} // namespace vtkCurvilinear

#endif
