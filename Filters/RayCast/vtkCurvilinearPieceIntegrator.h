// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkCurvilinearPieceIntegrator.h
 * @brief  Integrates the piece of a ray inside one cell, to a tolerance, front to back.
 *
 * Internal header of CurvilinearVolume::RayCast. The cell walk cuts a ray into pieces that
 * each lie in one cell (vtkCurvilinearCellWalk.h). On a piece of a cell with a constant
 * value (cell data) the integral is exact: alpha = 1 - exp(-sigma L) and the colour of
 * that value. On a piece of a trilinear field the scalar follows s(r(theta)), r the piece's
 * parametric path (through its two ends and, where the cell is not affine, its true
 * midpoint), and is integrated as a chain of linear sub-pieces by Preintegration: their
 * optical depth and extinction-weighted colour are exact whatever the transfer function
 * does over a sub-piece's range (narrow peaks, steps). What is left is the scalar's
 * deviation from linear, the attenuation inside a sub-piece (exact only where extinction
 * is smooth, so a part that contributes is first cut where the scalar meets the transfer
 * functions' breaks) and, shaded, the lighting's variation. Unshaded, a piece between two
 * breaks is first judged whole, to first order from the scalar's deviation at its middle
 * (TakeWhole): most pieces of smooth fields are taken so, without the halves' three table
 * look-ups and two pre-integrated pieces. Otherwise the error is estimated per
 * sub-piece by comparing it with its two halves
 * (Richardson: the halves' error is a share of their difference, see ErrorShare), and a
 * sub-piece is halved again while the estimate, times
 * the transmittance in front of it, exceeds its share of the tolerance (its length's
 * share of the reference length plus its share of what it contributes). A sub-piece is
 * never longer than the maximum step (the scene's sample distance, if it gives one).
 * Every decision depends on the piece alone, so pieces are integrated alike whatever the
 * blocks, ranks or empty-space skipping around them.
 *
 * The estimates are kept with their signs and propagated to the pixel to first order
 * (an error in a piece's optical depth also dims everything behind it), so the pixel's
 * estimate reflects cancellation like the true error does. Early termination leaves out
 * at most the transmittance at which the ray stops; that, too, counts in the estimate.
 *
 * Shading multiplies each sub-piece's colour by the Phong terms at its midpoint (the world
 * gradient through the cell's inverse Jacobian at the piece's midpoint), the whole's by
 * those at its own, so the halves-against-whole difference, and the refinement, see the
 * lighting's variation as well as the scalar's.
 */
#ifndef vtkCurvilinearPieceIntegrator_h
#define vtkCurvilinearPieceIntegrator_h

#include "vtkCurvilinearMarchCounters.h"
#include "vtkCurvilinearPreintegration.h"
#include "vtkCurvilinearRayMarcher.h"

#include <algorithm>
#include <cmath>

namespace vtkCurvilinear
{

/// What the integration of a ray needs besides the cell.
struct IntegrationSettings
{
  const Preintegration* Table = nullptr;
  double Tolerance = 0.5 / 255.0; // per pixel, in premultiplied RGBA
  double MaximumStep = HUGE_VAL;  // longest sub-piece
  /// The length over which the tolerance is shared out (the whole dataset's diagonal, the
  /// same for every block, rank and ray, so that no decision depends on where they end).
  double ReferenceLength = 1.0;
  double StopTransmittance = 0.0; // the ray stops once its transmittance is this low
  const Shading* Shader = nullptr;
  double GradientScale = 0.0;
  /// Shaded, a sub-piece is halved while the normal turns by more than this (its cosine)
  /// between its middle and its halves' middles, where it contributes: the specular lobe
  /// is about 1 / sqrt(power) wide.
  double NormalCosine = -1.0;
};

/// The parametric path of a piece: its ends and the deviation of its midpoint.
struct PiecePath
{
  Vec3 R0, R1, Bend; // r(theta) = (1 - theta) R0 + theta R1 + 4 theta (1 - theta) Bend

  Vec3 At(double theta) const
  {
    const double bend = 4.0 * theta * (1.0 - theta);
    return { R0[0] + theta * (R1[0] - R0[0]) + bend * Bend[0],
      R0[1] + theta * (R1[1] - R0[1]) + bend * Bend[1],
      R0[2] + theta * (R1[2] - R0[2]) + bend * Bend[2] };
  }
};

/**
 * The halves' error as a share of their difference from the whole: 1/3 for a second-order
 * rule whose error falls fourfold per halving; 1/2 allows for a threefold fall (pieces
 * across a kink of the transfer function or the field), so the estimate errs on the side
 * of bounding the error.
 */
constexpr double ErrorShare = 0.5;

/// Halvings of a piece, at most; and cuts at the transfer functions' breaks, at most (enough
/// to reach each of a thousand breaks in its range).
constexpr int MaximumDepth = 8;
/// The largest optical depth of a piece taken whole on its first-order estimate.
constexpr double MaximumLinearDepth = 0.25;
constexpr int MaximumBreakCuts = 10;

class PieceIntegrator
{
public:
  PieceIntegrator(
    const IntegrationSettings& settings, IntegrationCounters& counters, StageClock& stages)
    : Settings(settings)
    , Counters(counters)
    , Stages(stages)
  {
  }

  /**
   * Composites the piece of length `length` of a cell of constant value s (exact).
   * Returns true when the ray is opaque enough to stop.
   */
  bool Constant(double s, double length, Accumulator& result) const
  {
    ++this->Counters.Pieces;
    const auto piece = this->Settings.Table->Constant(s, length);
    if (!(piece.Tau > 0.0) && !piece.Opaque)
    {
      return false;
    }
    double color[3] = { piece.Color[0], piece.Color[1], piece.Color[2] };
    if (this->Settings.Shader)
    {
      for (double& c : color)
      {
        c = std::min(1.0, c * this->Settings.Shader->Ambient);
      }
    }
    return this->Composite(piece.Opaque ? 1.0 : -std::expm1(-piece.Tau), color, result);
  }

  /**
   * Composites a piece of a trilinear field: `scalar(theta)` and, for shading,
   * `gradient(theta)` (world gradient) along it, from s0 at theta 0 to s1 at 1 (i0 and i1
   * their Preintegration::At), `length` long; `estimate(theta)` is the scalar to first
   * order, enough to judge the piece. Returns true when the ray is opaque enough to stop.
   */
  template <typename ScalarAt, typename EstimateAt, typename GradientAt, typename PointAt>
  bool Trilinear(double s0, const Preintegration::Integrals& i0, double s1,
    const Preintegration::Integrals& i1, double length, const ScalarAt& scalar,
    const EstimateAt& estimate, const GradientAt& gradient, const PointAt& point,
    Accumulator& result) const
  {
    ++this->Counters.Pieces;
    const Preintegration& table = *this->Settings.Table;
    const bool shaded = this->Settings.Shader != nullptr;
    auto light = [&](double theta, Lighting& out)
    {
      if (shaded)
      {
        const Stage stage = this->Stages.Now();
        this->Stages.Switch(Stage::Shading);
        this->Light(gradient(theta), point(theta), out);
        this->Stages.Switch(stage);
      }
    };
    // Unshaded, a piece that is linear enough is taken whole, its error estimated to first
    // order from its middle; else (or shaded) it is compared with its halves.
    bool stops = false;
    if (!shaded && this->TakeWhole(s0, i0, s1, i1, length, estimate, result, stops))
    {
      return stops;
    }
    Part* stack = this->Stack;
    int top = 0;
    {
      Part& whole = stack[top++];
      whole = { 0.0, 1.0, s0, s1, i0, i1, table.Linear(s0, i0, s1, i1, length), {}, 0, 0 };
      light(0.5, whole.Light);
    }
    while (top > 0)
    {
      // Read in place: most parts are never cut, and a copy of one cost 4% of a frame.
      // Cutting one writes its halves over its slot, so it is copied first.
      const Part& part = stack[--top];
      if (part.I0.Segment != part.I1.Segment && part.BreakCuts < MaximumBreakCuts &&
        this->Contributes(part, length, result))
      {
        const Part whole = part;
        Part& back = stack[top++];
        Part& front = stack[top++];
        this->SplitAtBreak(whole, length, scalar, front, back);
        light(0.5 * (front.Theta0 + front.Theta1), front.Light);
        light(0.5 * (back.Theta0 + back.Theta1), back.Light);
        continue;
      }
      const double thetaM = 0.5 * (part.Theta0 + part.Theta1);
      const double sM = scalar(thetaM);
      ++this->Counters.Evaluations;
      const auto iM = table.At(sM);
      const double half = 0.5 * length * (part.Theta1 - part.Theta0);
      const auto front = table.Linear(part.S0, part.I0, sM, iM, half);
      const auto back = table.Linear(sM, iM, part.S1, part.I1, half);
      // Each half lit at its own middle, the whole at its own.
      Lighting frontLight, backLight;
      light(0.5 * (part.Theta0 + thetaM), frontLight);
      light(0.5 * (thetaM + part.Theta1), backLight);
      const double alphaFront = -std::expm1(-front.Tau), alphaBack = -std::expm1(-back.Tau);
      if (front.Opaque || back.Opaque)
      {
        return this->CompositeOpaque(
          part, front, alphaFront, frontLight, back, alphaBack, backLight, shaded, result);
      }
      // The halves against the whole, per channel (first order in the depth difference).
      const double alpha = 1.0 - (1.0 - alphaFront) * (1.0 - alphaBack);
      const double depthDifference = front.Tau + back.Tau - part.Whole.Tau;
      const double alphaWhole = alpha - (1.0 - alpha) * depthDifference;
      double frontEmission[3], backEmission[3], wholeEmission[3];
      this->Emission(front, alphaFront, frontLight, shaded, frontEmission);
      this->Emission(back, alphaBack, backLight, shaded, backEmission);
      this->Emission(part.Whole, alphaWhole, part.Light, shaded, wholeEmission);
      double emissionDifference[3], largest = std::fabs(alpha - alphaWhole);
      for (int k = 0; k < 3; ++k)
      {
        const double fine = frontEmission[k] + (1.0 - alphaFront) * backEmission[k];
        emissionDifference[k] = fine - wholeEmission[k];
        largest = std::max(largest, std::fabs(emissionDifference[k]));
      }
      const double transmittance = 1.0 - result.Alpha;
      // Across a break of the transfer functions the halves' error need not fall faster
      // than their length: then it is their whole difference.
      const double share = front.Smooth && back.Smooth && part.Whole.Smooth ? ErrorShare : 1.0;
      const double error = transmittance * largest * share;
      const double budget = this->Settings.Tolerance *
        (2.0 * half / this->Settings.ReferenceLength + transmittance * alpha);
      // Shaded, a normal that turns fast may hide a highlight between the lit points.
      const bool turns = shaded && transmittance * alpha > budget &&
        (this->Turns(frontLight, part.Light) || this->Turns(part.Light, backLight));
      if (part.Depth < MaximumDepth &&
        (error > budget || turns || 2.0 * half > this->Settings.MaximumStep))
      {
        // The front half first, into the slot above: the back one then replaces the part.
        stack[top + 1] = { part.Theta0, thetaM, part.S0, sM, part.I0, iM, front, frontLight,
          part.Depth + 1, part.BreakCuts };
        stack[top] = { thetaM, part.Theta1, sM, part.S1, iM, part.I1, back, backLight,
          part.Depth + 1, part.BreakCuts };
        top += 2;
        continue;
      }
      this->Counters.SubPieces += 2;
      const bool stops = this->CompositeEmission(alphaFront, frontEmission, result) ||
        this->CompositeEmission(alphaBack, backEmission, result);
      RecordError(transmittance, depthDifference, emissionDifference, share, result);
      if (stops)
      {
        return true;
      }
    }
    return false;
  }

private:
  /// The Phong factors at a point: diffuse (3), then specular (3).
  struct Lighting
  {
    double Factors[6] = { 0, 0, 0, 0, 0, 0 };
    Vec3 Normal; // the unit normal there (zero where the gradient vanishes)
  };

  /// Whether the normal turns between two lit points by more than the integration's limit.
  bool Turns(const Lighting& a, const Lighting& b) const
  {
    return Dot(a.Normal, b.Normal) < this->Settings.NormalCosine;
  }

  /// A part of a piece still to integrate: its range of the path, the scalar and its
  /// integrals at its ends, its integral as one linear piece, its lighting at its middle.
  struct Part
  {
    double Theta0, Theta1, S0, S1;
    Preintegration::Integrals I0, I1;
    Preintegration::Piece Whole;
    Lighting Light;
    int Depth;     // halvings
    int BreakCuts; // cuts at the transfer functions' breaks
  };

  /**
   * Composites the piece as one linear piece if that is within its share of the tolerance,
   * judged from the scalar's deviation from linear at its middle (`estimate(0.5)`).
   * Where the scalar stays inside one segment of the transfer functions, extinction and
   * colour are smooth along the piece, so to first order the deviation, taken parabolic
   * (4 theta (1 - theta) times the middle's), changes its optical depth by 2/3 L d times
   * the slope of sigma (the secant of its end values Density, d the middle's deviation over
   * the scalar's change) and its emission alike, less the light the change of depth absorbs
   * inside it. What pre-integration leaves (the attenuation inside the piece, exact for
   * constant extinction) is at most tau dtau dc / 120 there (dtau the change of L sigma
   * along the piece, dc the colour's; measured for linear sigma and colour and tau up to 3)
   * and counts in the decision with a tenfold margin. The piece is taken only where the
   * estimate is reliable: the deviation at most a quarter of the scalar's change (so the
   * middle stays in the segment) and an optical depth of at most MaximumLinearDepth (the
   * first-order coupling with attenuation holds to a few percent). Returns false, having
   * composited nothing, where it is not taken; stops says whether the ray is then opaque
   * enough to stop.
   */
  template <typename EstimateAt>
  bool TakeWhole(double s0, const Preintegration::Integrals& i0, double s1,
    const Preintegration::Integrals& i1, double length, const EstimateAt& estimate,
    Accumulator& result, bool& stops) const
  {
    const double ds = s1 - s0;
    if (i0.Segment != i1.Segment || length > this->Settings.MaximumStep || !(std::fabs(ds) > 0.0))
    {
      return false;
    }
    ++this->Counters.Evaluations;
    const double deviation = estimate(0.5) - 0.5 * (s0 + s1);
    if (!(std::fabs(deviation) <= 0.25 * std::fabs(ds)))
    {
      return false;
    }
    const Preintegration::Piece whole = this->Settings.Table->Linear(s0, i0, s1, i1, length);
    if (whole.Opaque || !(whole.Tau <= MaximumLinearDepth))
    {
      return false;
    }
    const double alpha = -std::expm1(-whole.Tau);
    const double weight = (2.0 / 3.0) * length * deviation / ds;
    const double depthChange = weight * (i1.Density[0] - i0.Density[0]);
    double emissionChange[3], largest = std::fabs((1.0 - alpha) * depthChange), colorChange = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      emissionChange[k] =
        weight * (i1.Density[k + 1] - i0.Density[k + 1]) * (1.0 - 0.5 * whole.Tau) -
        0.5 * whole.Tau * whole.Color[k] * depthChange;
      largest = std::max(largest, std::fabs(emissionChange[k]));
      colorChange = std::max(colorChange, std::fabs(whole.ColorChange[k]));
    }
    const double attenuation =
      whole.Tau * length * std::fabs(i1.Density[0] - i0.Density[0]) * colorChange / 12.0;
    const double transmittance = 1.0 - result.Alpha;
    const double budget =
      this->Settings.Tolerance * (length / this->Settings.ReferenceLength + transmittance * alpha);
    if (transmittance * (largest + attenuation) > budget)
    {
      return false;
    }
    ++this->Counters.SubPieces;
    double emission[3];
    this->Emission(whole, alpha, Lighting(), false, emission);
    stops = this->CompositeEmission(alpha, emission, result);
    RecordError(transmittance, depthChange, emissionChange, 1.0, result);
    return true;
  }

  /// Whether a part could contribute more than its length's share of the tolerance.
  bool Contributes(const Part& part, double length, const Accumulator& result) const
  {
    const double alpha = part.Whole.Opaque ? 1.0 : -std::expm1(-part.Whole.Tau);
    return (1.0 - result.Alpha) * alpha > this->Settings.Tolerance * length *
      (part.Theta1 - part.Theta0) / this->Settings.ReferenceLength;
  }

  /**
   * Cuts a part whose ends lie in different segments of the transfer functions where the
   * scalar meets the break nearest the middle of those between them (regula falsi, Illinois
   * variant: one step where the scalar is linear along the part), so that the cuts end
   * where extinction and colour stop being smooth. Met to rounding, the break is taken
   * exactly, each side with its own segment; else the cut is where the search ended and
   * the parts are cut again.
   */
  template <typename ScalarAt>
  void SplitAtBreak(
    const Part& part, double length, const ScalarAt& scalar, Part& front, Part& back) const
  {
    const Preintegration& table = *this->Settings.Table;
    const int index = Preintegration::MiddleBreak(
      std::min(part.I0.Segment, part.I1.Segment), std::max(part.I0.Segment, part.I1.Segment));
    const double target = table.BreakPosition(index);
    const double close = 1e-12 * std::fabs(part.S1 - part.S0);
    double ta = part.Theta0, fa = part.S0 - target, tb = part.Theta1, fb = part.S1 - target;
    double theta = ta, f = fa;
    for (int iteration = 0; iteration < 8 && fb != fa; ++iteration)
    {
      theta = tb - fb * (tb - ta) / (fb - fa);
      f = scalar(theta) - target;
      ++this->Counters.Evaluations;
      if (std::fabs(f) <= close)
      {
        break;
      }
      if ((f < 0.0) != (fb < 0.0))
      {
        ta = tb;
        fa = fb;
      }
      else
      {
        fa *= 0.5;
      }
      tb = theta;
      fb = f;
    }
    theta = std::min(part.Theta1, std::max(part.Theta0, theta));
    Preintegration::Integrals frontEnd, backStart;
    double s = target;
    if (std::fabs(f) <= close)
    {
      Preintegration::Integrals below, above;
      table.AtBreak(index, below, above);
      const bool rising = part.S0 < target;
      frontEnd = rising ? below : above;
      backStart = rising ? above : below;
    }
    else
    {
      s = f + target;
      frontEnd = backStart = table.At(s);
    }
    const double frontLength = length * (theta - part.Theta0);
    const double backLength = length * (part.Theta1 - theta);
    front = { part.Theta0, theta, part.S0, s, part.I0, frontEnd,
      table.Linear(part.S0, part.I0, s, frontEnd, frontLength), {}, part.Depth,
      part.BreakCuts + 1 };
    back = { theta, part.Theta1, s, part.S1, backStart, part.I1,
      table.Linear(s, backStart, part.S1, part.I1, backLength), {}, part.Depth,
      part.BreakCuts + 1 };
  }

  void Light(const Vec3& g, const Vec3& p, Lighting& out) const
  {
    ++this->Counters.Shaded;
    const double length = Norm(g);
    out.Normal = length > this->Settings.GradientScale ? (1.0 / length) * g : Vec3();
    this->Settings.Shader->Factors(
      g, p, this->Settings.GradientScale, out.Factors, out.Factors + 3);
  }

  /**
   * What a piece of opacity alpha emits, premultiplied by alpha (Preintegration::Emitted),
   * lit. Unshaded it stays premultiplied: the division by alpha and the product with it
   * again cost 4% of a frame.
   */
  static void Emission(const Preintegration::Piece& piece, double alpha, const Lighting& light,
    bool shaded, double out[3])
  {
    double color[3] = { piece.Color[0], piece.Color[1], piece.Color[2] };
    if (alpha > 0.0)
    {
      Preintegration::Emitted(piece, alpha, shaded ? color : out);
      if (!shaded)
      {
        return;
      }
      for (double& c : color)
      {
        c /= alpha;
      }
    }
    double lit[3];
    Lit(color, light, shaded, lit);
    for (int k = 0; k < 3; ++k)
    {
      out[k] = alpha * lit[k];
    }
  }

  /// Colour c through the Phong factors, clamped to [0, 1] per channel as per sample.
  static void Lit(const double c[3], const Lighting& light, bool shaded, double out[3])
  {
    for (int k = 0; k < 3; ++k)
    {
      out[k] = shaded ? std::min(1.0, std::max(0.0, c[k] * light.Factors[k] + light.Factors[k + 3]))
                      : c[k];
    }
  }

  /// Composites a piece of opacity alpha and premultiplied colour `emission`.
  bool CompositeEmission(double alpha, const double emission[3], Accumulator& result) const
  {
    const double transmittance = 1.0 - result.Alpha;
    for (int k = 0; k < 3; ++k)
    {
      result.Color[k] += transmittance * emission[k];
    }
    result.Alpha += transmittance * alpha;
    return this->Stops(result);
  }

  bool Composite(double alpha, const double color[3], Accumulator& result) const
  {
    const double emission[3] = { alpha * color[0], alpha * color[1], alpha * color[2] };
    return this->CompositeEmission(alpha, emission, result);
  }

  /**
   * Composites two halves one of which reaches the opaque set: the first up to where it
   * does, then opaque in the colour there. The ray stops. The error is estimated against
   * the whole taken alike (when it reaches the opaque set too).
   */
  bool CompositeOpaque(const Part& part, const Preintegration::Piece& front, double alphaFront,
    const Lighting& frontLight, const Preintegration::Piece& back, double alphaBack,
    const Lighting& backLight, bool shaded, Accumulator& result) const
  {
    const double transmittance = 1.0 - result.Alpha;
    double fine[3], emission[3], color[3];
    this->Emission(front, alphaFront, frontLight, shaded, fine);
    this->CompositeEmission(alphaFront, fine, result);
    if (!front.Opaque)
    {
      this->Emission(back, alphaBack, backLight, shaded, emission);
      for (int k = 0; k < 3; ++k)
      {
        fine[k] += (1.0 - alphaFront) * emission[k];
      }
      this->CompositeEmission(alphaBack, emission, result);
    }
    const double left = front.Opaque ? 1.0 - alphaFront : (1.0 - alphaFront) * (1.0 - alphaBack);
    this->Lit(front.Opaque ? front.OpaqueColor : back.OpaqueColor,
      front.Opaque ? frontLight : backLight, shaded, color);
    for (int k = 0; k < 3; ++k)
    {
      fine[k] += left * color[k];
    }
    this->Composite(1.0, color, result);
    this->Counters.SubPieces += 2;
    if (part.Whole.Opaque)
    {
      const double alphaWhole = -std::expm1(-part.Whole.Tau);
      double whole[3], opaque[3], difference[3];
      this->Emission(part.Whole, alphaWhole, part.Light, shaded, whole);
      this->Lit(part.Whole.OpaqueColor, part.Light, shaded, opaque);
      for (int k = 0; k < 3; ++k)
      {
        difference[k] = fine[k] - (whole[k] + (1.0 - alphaWhole) * opaque[k]);
      }
      RecordError(transmittance, 0.0, difference, ErrorShare, result);
    }
    return true;
  }

  bool Stops(Accumulator& result) const
  {
    const double left = 1.0 - result.Alpha;
    if (left <= this->Settings.StopTransmittance)
    {
      result.LeftOut = left;
      return true;
    }
    return false;
  }

  /// Adds a composited sub-piece pair's error (a share of halves minus whole) to the pixel's.
  static void RecordError(double transmittance, double depthDifference, const double emission[3],
    double share, Accumulator& result)
  {
    const double depth = depthDifference * share;
    result.DepthError += depth;
    for (int k = 0; k < 3; ++k)
    {
      result.EmissionError[k] += transmittance * emission[k] * share;
      result.DepthColorError[k] += depth * result.Color[k];
    }
  }

  const IntegrationSettings& Settings;
  IntegrationCounters& Counters;
  StageClock& Stages;
  /// The parts still to integrate. A member, not a local: a Part's members initialise
  /// themselves, and a local array of them cost a 6 kB fill per piece (7% of a frame).
  mutable Part Stack[MaximumDepth + MaximumBreakCuts + 2];
};

} // namespace vtkCurvilinear

#endif
