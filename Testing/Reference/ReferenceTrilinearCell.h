// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// ReferenceTrilinearCell: the trilinear map of one hexahedral cell of a structured grid,
// its Jacobian and a robust inverse, for the reference renderer cvreference.
//
// Double precision, written from the definition of the trilinear map. It must not use
// anything from Filters/RayCast: it is what the fast renderer is checked against.
#ifndef ReferenceTrilinearCell_h
#define ReferenceTrilinearCell_h

/**
 * One cell of a structured grid. Corner (a, b, c), a, b, c in {0, 1}, is
 * Corners[a + 2 b + 4 c], the grid point (i + a, j + b, k + c) of cell (i, j, k); the
 * parametric coordinates r in [0, 1]^3 run along i, j and k.
 */
class ReferenceTrilinearCell
{
public:
  double Corners[8][3];

  /// Trilinear weights of the 8 corners at r.
  static void Weights(const double r[3], double weights[8]);

  /// Derivatives of the weights: derivatives[n][k] = d weights[n] / d r[k].
  static void WeightDerivatives(const double r[3], double derivatives[8][3]);

  /**
   * Solves matrix x = b by Cramer's rule; false when the matrix is singular, that is when
   * |det| <= 1e-13 times the product of its column lengths (or not finite).
   */
  static bool Solve(const double matrix[3][3], const double b[3], double x[3]);

  /// The world position X(r).
  void Evaluate(const double r[3], double x[3]) const;

  /// The Jacobian: jacobian[i][k] = d X_i / d r_k.
  void Jacobian(const double r[3], double jacobian[3][3]) const;

  /**
   * Finds r in [0, 1]^3 (each coordinate within 1e-9) with X(r) = p; false when there is
   * none. Damped Newton runs from the centre and from the 8 points with coordinates 0.1 or
   * 0.9. If none of them ends inside the cell, the parametric cube is bisected recursively,
   * keeping only the sub-boxes whose corners' bounding box contains p (the image of a
   * sub-box lies in the convex hull of its corners, since trilinear weights are positive,
   * so no solution is lost), and Newton runs from the centre of every sub-box that
   * survives down to a side of 1/32.
   */
  bool Invert(const double p[3], double r[3]) const;

private:
  /// Largest distance |X(r) - p| accepted as a solution, and the padding of sub-box bounds.
  struct Tolerances
  {
    double Position;
    double Padding;
  };

  Tolerances ComputeTolerances(const double p[3]) const;
  bool Newton(
    const double p[3], const double start[3], const Tolerances& tolerances, double r[3]) const;
  bool Subdivide(const double p[3], const double low[3], double side, const Tolerances& tolerances,
    double r[3]) const;
};

#endif
