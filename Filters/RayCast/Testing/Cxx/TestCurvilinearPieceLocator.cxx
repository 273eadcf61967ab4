// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Where a ray is inside one cell along the piece the walk cut (PieceLocator): every
// position asked for is found on the ray. The cell is the combustor's cell (43, 31, 23)
// (Data/Real/combustor), crossed from its i = 1 face to its k = 1 face: its Jacobian
// varies so much along the piece that chord iterations with the middle's inverse diverge
// near the ends. Where no position was found the scalar was taken linear between the
// piece's ends and its error estimate saw nothing: that pixel of the combustor was 1/255
// off its reference, with an estimate of 0.1/255.
#include "CurvilinearTestUtilities.h"
#include "vtkCurvilinearCellMarcher.h"

#include <cmath>
#include <iostream>
#include <string>

using namespace vtkCurvilinear;

namespace
{
using curvilinear_test::Expect;

/// What PieceLocator reads of a walk: the current cell's map and size.
struct OneCell
{
  TrilinearGeometry Map;
  double Size = 0.0;
  const TrilinearGeometry& Geometry() const { return this->Map; }
};

/// The straight ray through the cell's points at entry.R and exit.R, with their depths set.
FramedRay RayThrough(const OneCell& cell, PieceEnd& entry, PieceEnd& exit)
{
  const Vec3 from = cell.Map.Evaluate(entry.R), to = cell.Map.Evaluate(exit.R);
  FramedRay ray;
  ray.Origin = from;
  ray.Direction = Normalized(to - from);
  entry.T = 0.0;
  exit.T = Norm(to - from);
  return ray;
}

bool TestDistortedCell()
{
  // Corners in binary order (i fastest), from combxyz.bin.
  const Vec3 corners[8] = { Vec3(12.50247859954834, 5.169748306274414, 34.878082275390625),
    Vec3(12.737119674682617, 5.199818134307861, 35.0082893371582),
    Vec3(12.487190246582031, 5.511647701263428, 34.82080841064453),
    Vec3(12.726261138916016, 5.543706893920898, 34.95214080810547),
    Vec3(12.522198677062988, 5.199097156524658, 35.04948806762695),
    Vec3(12.649198532104492, 5.228911876678467, 35.250492095947266),
    Vec3(12.522198677062988, 5.542938232421875, 34.996761322021484),
    Vec3(12.649198532104492, 5.5747246742248535, 35.19746017456055) };
  OneCell cell;
  cell.Map.SetCorners(corners);
  cell.Size = cell.Map.Size();
  // The piece: from a point of the i = 1 face to a point of the k = 1 face, straight.
  PieceEnd entry, exit;
  entry.R = Vec3(1.0, 0.04048105, 0.5709765);
  entry.Face = 1;
  exit.R = Vec3(0.01373622, 0.85850093, 1.0);
  exit.Face = 5;
  const FramedRay ray = RayThrough(cell, entry, exit);
  PieceLocator locate(cell, ray, entry, exit, false);
  bool ok = true;
  for (int n = 1; n < 20; ++n)
  {
    const double theta = n / 20.0;
    bool found = false;
    const Vec3 r = locate.At(theta, found);
    const Vec3 onRay = ray.Origin + (theta * exit.T) * ray.Direction;
    const double miss = MaxAbs(cell.Map.Evaluate(r) - onRay) / cell.Size;
    // PieceLocator takes a position within 1e-6 of the cell's size of the ray.
    ok &= Expect(found && miss <= 1.01e-6 && MaxAbs(r - Vec3(0.5, 0.5, 0.5)) <= 0.5 + 1e-9,
      "theta " + std::to_string(theta) + ": found " + std::to_string(found) + ", off the ray by " +
        std::to_string(miss) + " of the cell");
  }
  return ok;
}
/**
 * The first-order middle (Estimate, which judges pieces taken whole) of a piece across a
 * unit cell whose corners are moved by epsilon times fixed offsets: one chord step from the
 * straight path's middle, off the middle found on the ray by the map's nonlinearity
 * (order epsilon) times the step squared (order epsilon^2), so an eighth when epsilon
 * halves, while the bend itself is of first order.
 */
bool TestFirstOrderMiddle()
{
  const Vec3 offsets[8] = { Vec3(0.3, -0.2, 0.1), Vec3(-0.1, 0.4, 0.2), Vec3(0.2, 0.1, -0.3),
    Vec3(-0.4, -0.1, 0.2), Vec3(0.1, 0.3, 0.4), Vec3(-0.2, -0.3, 0.1), Vec3(0.4, 0.2, -0.1),
    Vec3(0.1, -0.4, -0.2) };
  double previous = 0.0;
  bool ok = true;
  for (int level = 0; level < 4; ++level)
  {
    const double epsilon = 0.2 / (1 << level);
    Vec3 corners[8];
    for (int c = 0; c < 8; ++c)
    {
      corners[c] = Vec3(c & 1, (c >> 1) & 1, (c >> 2) & 1) + epsilon * offsets[c];
    }
    OneCell cell;
    cell.Map.SetCorners(corners);
    cell.Size = cell.Map.Size();
    PieceEnd entry, exit;
    entry.R = Vec3(0.0, 0.3, 0.2);
    exit.R = Vec3(1.0, 0.8, 0.7);
    const FramedRay ray = RayThrough(cell, entry, exit);
    PieceLocator locate(cell, ray, entry, exit, false);
    bool estimated = false, found = false;
    const Vec3 estimate = locate.Estimate(0.5, estimated);
    const Vec3 middle = locate.At(0.5, found);
    const double error = MaxAbs(estimate - middle);
    const double bend = MaxAbs(middle - 0.5 * (entry.R + exit.R));
    ok &= Expect(estimated && found && bend > 0.01 * epsilon,
      "epsilon " + std::to_string(epsilon) + ": middle found, bent by " + std::to_string(bend));
    if (level > 0)
    {
      const double ratio = previous / error;
      ok &= Expect(ratio > 6.0 && ratio < 10.0,
        "epsilon " + std::to_string(epsilon) + ": estimate off by " + std::to_string(error) + ", " +
          std::to_string(ratio) + " times less than at twice the distortion");
    }
    previous = error;
  }
  return ok;
}
} // namespace

int TestCurvilinearPieceLocator(int, char*[])
{
  bool ok = TestDistortedCell();
  ok &= TestFirstOrderMiddle();
  std::cout << (ok ? "piece locator: every position found" : "piece locator: FAILED") << "\n";
  return ok ? 0 : 1;
}
