// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// The cell walk follows a ray through a face it crosses twice (CellWalk::MayCross). Two
// cells of a random bent grid (HardGrids.RandomScenes, seed 201: cells (2, 3, 1) and
// (2, 4, 1)) share a face so curved across the ray that the ray, entering the upper cell
// through its i = 1 face, leaves it through the shared face into the lower cell and comes
// back through the same face before it leaves through the i = 0 face. The face's edges
// do not enclose the ray (it crosses it an even number of times), so a walk that tested
// only the faces whose edges enclose it went from the i = 1 face straight to the i = 0
// face: the middle of that piece lay in the lower cell, outside the upper one, and the
// scalar there was the upper cell's extended beyond it.
#include "CurvilinearTestUtilities.h"
#include "vtkCurvilinearCellWalk.h"

#include <iostream>
#include <string>
#include <vector>

using namespace vtkCurvilinear;

namespace
{
using curvilinear_test::Expect;

using Grid = GridView<double, double>;

struct Crossing
{
  int J;    // the cell's j (0 the lower cell, 1 the upper)
  int Face; // the face the ray leaves it through
  double T; // where
};

/// The cells the ray visits from its entry into the upper cell, and the faces it leaves by.
std::vector<Crossing> Walk(const Grid& grid, const Vec3& origin, const Vec3& direction)
{
  WalkCounters counters;
  CellWalk<Grid> walk(grid, counters);
  walk.SetRay(origin, direction);
  const int upper[3] = { 0, 1, 0 };
  std::vector<Crossing> crossings;
  if (!walk.EnterThroughFace(upper, 1, 8.50209372026743))
  {
    return crossings;
  }
  for (int n = 0; n < 10 && walk.FindExit(); ++n)
  {
    crossings.push_back({ walk.Ijk[1], walk.Exit.Face, walk.Exit.T });
    if (!walk.Advance())
    {
      break;
    }
  }
  return crossings;
}
} // namespace

int TestCurvilinearCellWalk(int, char*[])
{
  // Points i = 2..3, j = 3..5, k = 1..2 of the grid (i fastest), as it was written.
  const double points[] = { 0.024063418557684346, 1.5677536735565156, 0.31301724504852313,
    -0.82069893688594742, 1.2398177978025351, 0.33853610455233429, 0.091814920616689388,
    1.6385556771781979, 0.26588399187699618, -0.76202213154645171, 1.3020441513407819,
    0.29083219888919776, 0.19453197005422757, 1.7461188782068775, 0.19325230179179265,
    -0.67286077982835768, 1.3968000574294139, 0.21733549012479969, -0.21706520092377399,
    1.5442060837995459, -1.08095620999561, -0.62012549652809568, 1.6374797560924308,
    -1.043964240592669, -0.13369997015465479, 1.6291505834500224, -1.1244781746994847,
    -0.54968891516299845, 1.7101636811547791, -1.0881150108719304, -0.0072870493598699571,
    1.7581671906622387, -1.1915877235688159, -0.44292098324648199, 1.8205518807483432,
    -1.1561862338531734 };
  const double scalars[12] = { 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 };
  Grid grid;
  const int dims[3] = { 2, 3, 2 };
  grid.SetPointDimensions(dims);
  grid.Points = points;
  grid.Scalars = scalars;
  // The scene's camera: the walk works relative to it, as in a frame.
  grid.Origin = Vec3(-2.068024737978228, -0.9988643006696676, 8.876029516613622);
  const Vec3 origin(-3.3056011370393108, 0.69247894670230825, -2.1001620194868269);
  const Vec3 direction(0.55518847423198603, 0.2076267815288575, -0.80539237497751814);

  // An independent computation (Newton's method on the upper cell's trilinear map along
  // the ray, bisection on its j coordinate, in numpy) puts the ray below the shared face,
  // in the lower cell, from depth 8.797944294 to 9.269828894.
  const std::vector<Crossing> crossings = Walk(grid, origin, direction);
  std::string path;
  for (const Crossing& c : crossings)
  {
    path += " (j " + std::to_string(c.J) + ", face " + std::to_string(c.Face) + ", t " +
      std::to_string(c.T) + ")";
  }
  bool ok = Expect(crossings.size() == 3, "three pieces, got" + path);
  if (ok)
  {
    ok &= Expect(crossings[0].J == 1 && crossings[0].Face == 2 &&
        std::fabs(crossings[0].T - 8.797944294) < 1e-8,
      "out of the upper cell through the shared face at 8.798:" + path);
    ok &= Expect(crossings[1].J == 0 && crossings[1].Face == 3 &&
        std::fabs(crossings[1].T - 9.269828894) < 1e-8,
      "back through the same face at 9.270:" + path);
    ok &= Expect(crossings[2].J == 1 && crossings[2].Face == 0 &&
        std::fabs(crossings[2].T - 9.5943749262675233) < 1e-9,
      "out through the i = 0 face at 9.594:" + path);
  }
  std::cout << (ok ? "cell walk: the doubly crossed face is followed" : "cell walk: FAILED")
            << "\n";
  return ok ? 0 : 1;
}
