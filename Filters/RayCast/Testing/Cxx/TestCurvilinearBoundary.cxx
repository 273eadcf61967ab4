// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of where a ray is inside the grid: the ray/bilinear-patch test (orientation,
// two crossings of a saddle, rays through shared edges and vertices), the turning of
// crossings into intervals (seams, duplicates, grazing rays, rays starting inside), and,
// on a non-convex C-shaped grid that rays leave and re-enter and on strongly twisted
// cells, intervals against an exhaustive point-in-cell test along each ray. Then the
// point locator's global search: it finds every point of twisted cells, and rejects the
// points beside flat and needle-like cells without a Newton solve.
#include "CurvilinearTestUtilities.h"
#include "vtkCurvilinearBoundarySurface.h"
#include "vtkCurvilinearCellLocator.h"
#include "vtkCurvilinearGridView.h"

#include "vtkMath.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"

#include <cmath>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

using namespace vtkCurvilinear;

namespace
{
using curvilinear_test::Expect;

bool TestPatch()
{
  bool ok = true;
  const Vec3 square[4] = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0) };
  double t[2];
  bool facing[2];
  ok &= Expect(IntersectPatch(Vec3(0.7, 0.2, 1.0), Vec3(0, 0, -1), square, t, facing) == 1 &&
      std::fabs(t[0] - 1.0) < 1e-15 && facing[0],
    "ray against the normal hits at t = 1 and sees the front");
  ok &= Expect(IntersectPatch(Vec3(0.7, 0.2, -2.0), Vec3(0, 0, 1), square, t, facing) == 1 &&
      std::fabs(t[0] - 2.0) < 1e-15 && !facing[0],
    "ray along the normal sees the back");
  const Vec3 saddle[4] = { Vec3(0, 0, 0), Vec3(1, 0, 0.8), Vec3(1, 1, 0), Vec3(0, 1, 0.8) };
  // Along the diagonal the saddle's height is 1.6 s (1 - s): z = 0.3 at s = 1/4 and 3/4.
  const Vec3 diagonal = Normalized(Vec3(1, 1, 0));
  const int twice = IntersectPatch(Vec3(-0.5, -0.5, 0.3), diagonal, saddle, t, facing);
  const double first = std::min(t[0], t[1]), second = std::max(t[0], t[1]);
  ok &= Expect(twice == 2 && facing[0] != facing[1] &&
      std::fabs(first - 0.75 * std::sqrt(2.0)) < 1e-12 &&
      std::fabs(second - 1.25 * std::sqrt(2.0)) < 1e-12,
    "a line crosses a saddle twice, once each way, where it should");

  // A 2 x 2 patch of quads, bent at its centre vertex. Rays through its interior edges
  // and its centre vertex, in many directions that cross it, must hit at least one patch.
  Vec3 mesh[3][3];
  for (int j = 0; j < 3; ++j)
  {
    for (int i = 0; i < 3; ++i)
    {
      mesh[j][i] = Vec3(i, j, (i == 1 && j == 1) ? 0.3 : 0.05 * i * j);
    }
  }
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(7);
  int misses = 0;
  for (int n = 0; n < 20000; ++n)
  {
    const double s = random->GetNextRangeValue(0.0, 1.0);
    const Vec3& centre = mesh[1][1];
    const Vec3& other = (n % 3 == 0) ? mesh[0][0] : ((n % 3 == 1) ? mesh[1][2] : mesh[2][1]);
    const Vec3 target = (n % 5 == 0) ? centre : centre + s * (other - centre);
    // Steeper than the patches' slopes (at most 0.3), so the ray crosses them rather than
    // touching the peak from outside.
    const Vec3 direction = Normalized(
      Vec3(random->GetNextRangeValue(-0.4, 0.4), random->GetNextRangeValue(-0.4, 0.4), -1.0));
    const Vec3 origin = target - 3.0 * direction;
    bool hit = false;
    for (int j = 0; j < 2; ++j)
    {
      for (int i = 0; i < 2; ++i)
      {
        const Vec3 corners[4] = { mesh[j][i], mesh[j][i + 1], mesh[j + 1][i + 1], mesh[j + 1][i] };
        hit = hit || IntersectPatch(origin, direction, corners, t, facing) > 0;
      }
    }
    misses += !hit;
  }
  ok &= Expect(misses == 0,
    "no ray slips through a shared edge or vertex (" + std::to_string(misses) + " did)");
  return ok;
}

bool TestIntervals()
{
  bool ok = true;
  std::vector<RayInterval> intervals;
  auto build = [&](std::vector<BoundaryHit> hits, double tNear = 0.0)
  {
    BuildIntervals(hits, tNear, HUGE_VAL, 1e-9, intervals);
    return intervals;
  };
  auto same = [](double x, double y) { return std::fabs(x - y) < 1e-12; };

  build({ { 1.0, false, 5 }, { 0.5, true, 3 } });
  ok &= Expect(intervals.size() == 1 && same(intervals[0].T0, 0.5) && same(intervals[0].T1, 1.0) &&
      intervals[0].EntryCell == 3,
    "one stretch from entry to exit, with its entry cell");
  build({ { 0.5, true, 1 }, { 1.0, false, 1 }, { 1.0, true, 9 }, { 2.0, false, 9 } });
  ok &= Expect(intervals.size() == 2 && same(intervals[0].T1, 1.0) && same(intervals[1].T0, 1.0) &&
      intervals[1].EntryCell == 9,
    "a seam ends one stretch and starts the next in the cell across it");
  build({ { 0.5, true, 1 }, { 0.5 + 1e-12, true, 2 }, { 1.5, false, 1 }, { 1.5, false, 2 } });
  ok &= Expect(intervals.size() == 1 && same(intervals[0].T0, 0.5) && same(intervals[0].T1, 1.5),
    "crossings counted twice on a shared edge are one crossing");
  build({ { 0.8, true, 1 }, { 0.8, false, 1 } });
  ok &= Expect(intervals.empty(), "a ray grazing an edge is inside nowhere");
  build({ { 1.0, false, 1 }, { 2.0, true, 4 }, { 3.0, false, 4 } }, 0.25);
  ok &= Expect(intervals.size() == 2 && same(intervals[0].T0, 0.25) &&
      intervals[0].EntryCell == -1 && same(intervals[1].T0, 2.0),
    "a ray starting inside has a first stretch from its start, then re-enters");
  build({ { -1.0, true, 1 }, { 0.5, false, 1 } }, 0.0);
  ok &= Expect(intervals.size() == 1 && same(intervals[0].T0, 0.0) && same(intervals[0].T1, 0.5),
    "crossings behind the ray's start are ignored");

  // The box of inverted cells adds only what the boundary intervals leave out.
  build({ { 1.0, true, 3 }, { 2.0, false, 3 }, { 3.0, true, 7 }, { 4.0, false, 7 } });
  AddUncovered({ 0.5, 3.5, -1 }, intervals);
  ok &= Expect(intervals.size() == 4 && same(intervals[0].T0, 0.5) && same(intervals[0].T1, 1.0) &&
      intervals[0].EntryCell == -1 && same(intervals[1].T0, 1.0) && same(intervals[1].T1, 2.0) &&
      intervals[1].EntryCell == 3 && same(intervals[2].T0, 2.0) && same(intervals[2].T1, 3.0) &&
      intervals[2].EntryCell == -1 && same(intervals[3].T0, 3.0) && same(intervals[3].T1, 4.0) &&
      intervals[3].EntryCell == 7,
    "a box across two stretches adds the gaps before and between them, which keep their ends");
  AddUncovered({ 1.2, 1.8, -1 }, intervals);
  ok &= Expect(intervals.size() == 4, "a box within a stretch adds nothing");
  intervals.clear();
  AddUncovered({ 0.5, 0.25, -1 }, intervals);
  AddUncovered({ 0.25, 0.75, -1 }, intervals);
  ok &= Expect(intervals.size() == 1 && same(intervals[0].T0, 0.25) && same(intervals[0].T1, 0.75),
    "an empty box adds nothing; a box on a ray that misses the boundary is one stretch");
  return ok;
}

/// A small grid given by a point function, with an exhaustive point-in-cell test.
struct TestGrid
{
  std::vector<double> Coordinates;
  GridView<double, double> View;

  TestGrid(const int dims[3], const std::function<Vec3(int, int, int)>& position)
  {
    View.SetPointDimensions(dims);
    for (int k = 0; k < dims[2]; ++k)
    {
      for (int j = 0; j < dims[1]; ++j)
      {
        for (int i = 0; i < dims[0]; ++i)
        {
          const Vec3 p = position(i, j, k);
          Coordinates.insert(Coordinates.end(), { p[0], p[1], p[2] });
        }
      }
    }
    View.Points = Coordinates.data();
  }

  /// Exhaustive: is p in some cell?
  bool Inside(const Vec3& p) const
  {
    for (long long id = 0; id < View.NumberOfCells(); ++id)
    {
      int ijk[3];
      View.CellIndex(id, ijk);
      long long ids[8];
      View.CornerIds(ijk[0], ijk[1], ijk[2], ids);
      bool outside[6] = { true, true, true, true, true, true };
      for (long long point : ids)
      {
        const Vec3 x = View.Point(point);
        for (int a = 0; a < 3; ++a)
        {
          outside[2 * a] = outside[2 * a] && x[a] < p[a] - 1e-9;
          outside[2 * a + 1] = outside[2 * a + 1] && x[a] > p[a] + 1e-9;
        }
      }
      if (outside[0] || outside[1] || outside[2] || outside[3] || outside[4] || outside[5])
      {
        continue;
      }
      TrilinearGeometry cell;
      View.LoadGeometry(ijk[0], ijk[1], ijk[2], cell);
      Vec3 r;
      Mat3 inverse;
      bool hasInverse;
      if (InverseMapInside(cell, p, r, inverse, hasInverse))
      {
        return true;
      }
    }
    return false;
  }
};

/**
 * Random rays through grid's neighbourhood: the intervals from the boundary patches
 * against an exhaustive point-in-cell test at dense samples along each ray.
 */
bool CheckIntervals(const TestGrid& grid, const Vec3& lo, const Vec3& hi, int minimumReentering,
  const std::string& name)
{
  BoundarySurface boundary;
  boundary.Build(grid.View);
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(11);
  int reentering = 0, mismatches = 0, inside = 0;
  std::vector<BoundaryHit> hits;
  std::vector<RayInterval> intervals;
  const double size = Norm(hi - lo);
  for (int n = 0; n < 200; ++n)
  {
    const Vec3 target(random->GetNextRangeValue(lo[0], hi[0]),
      random->GetNextRangeValue(lo[1], hi[1]), random->GetNextRangeValue(lo[2], hi[2]));
    const Vec3 direction = Normalized(Vec3(random->GetNextRangeValue(-1, 1),
      random->GetNextRangeValue(-1, 1), random->GetNextRangeValue(-0.5, 0.5)));
    const Vec3 origin = target - size * direction;
    hits.clear();
    for (long long q = 0; q < boundary.NumberOfQuads(); ++q)
    {
      long long corners[4], cell;
      boundary.Quad(q, corners, cell);
      Vec3 points[4];
      for (int c = 0; c < 4; ++c)
      {
        points[c] = grid.View.Point(corners[c]);
      }
      boundary.IntersectQuad(q, origin, direction, points, cell, hits);
    }
    BuildIntervals(hits, 0.0, HUGE_VAL, 1e-9, intervals);
    reentering += intervals.size() > 1;
    for (double t = 0.0; t < 2.0 * size; t += 0.01 * size)
    {
      bool byIntervals = false, nearEnd = false;
      for (const RayInterval& interval : intervals)
      {
        byIntervals = byIntervals || (t >= interval.T0 && t <= interval.T1);
        nearEnd = nearEnd || std::fabs(t - interval.T0) < 1e-6 * size ||
          std::fabs(t - interval.T1) < 1e-6 * size;
      }
      inside += byIntervals;
      if (!nearEnd && byIntervals != grid.Inside(origin + t * direction))
      {
        ++mismatches;
      }
    }
  }
  std::cout << name << ": 200 rays, " << reentering << " leave and re-enter, " << inside
            << " samples inside, " << mismatches << " where intervals and cells disagree\n";
  return Expect(reentering >= minimumReentering, name + ": rays re-enter") &&
    Expect(inside > 1000, name + ": rays cross the grid") &&
    Expect(mismatches == 0, name + ": intervals match the cells exactly");
}

/// Where the points of a column whose layers turn 6 degrees more each are.
Vec3 TwistedColumn(int i, int j, int k)
{
  const double angle = k * 6.0 * vtkMath::Pi() / 180.0, x = i - 1.5, y = j - 1.5;
  return Vec3(
    x * std::cos(angle) - y * std::sin(angle), x * std::sin(angle) + y * std::cos(angle), 0.5 * k);
}

bool TestGrids()
{
  bool ok = true;
  // Three quarters of an annulus (a C shape), radii 1..2, odd layers displaced, so rays
  // leave and re-enter and faces are non-planar.
  const int annulus[3] = { 25, 5, 5 };
  ok &= CheckIntervals(TestGrid(annulus,
                         [](int i, int j, int k)
                         {
                           const double angle = 1.5 * vtkMath::Pi() * i / 24.0;
                           const double r = 1.0 + j / 4.0 + 0.05 * std::sin(3.0 * angle) * (j % 2);
                           return Vec3(r * std::cos(angle), r * std::sin(angle),
                             k / 4.0 + 0.05 * (k % 2) * std::cos(angle));
                         }),
    Vec3(-2, -2, 0.1), Vec3(2, 2, 0.9), 10, "C-shaped grid");
  // One cell whose top is turned 40 degrees: strongly twisted side faces.
  const int cell[3] = { 2, 2, 2 };
  ok &= CheckIntervals(TestGrid(cell,
                         [](int i, int j, int k)
                         {
                           const double angle = k * 40.0 * vtkMath::Pi() / 180.0, x = 4.0 * i - 2.0,
                                        y = 4.0 * j - 2.0;
                           return Vec3(x * std::cos(angle) - y * std::sin(angle),
                             x * std::sin(angle) + y * std::cos(angle), 0.5 * k);
                         }),
    Vec3(-2, -2, 0), Vec3(2, 2, 0.5), 0, "twisted cell");
  // A column whose layers turn 6 degrees more each.
  const int column[3] = { 4, 4, 8 };
  ok &= CheckIntervals(
    TestGrid(column, TwistedColumn), Vec3(-1.5, -1.5, 0), Vec3(1.5, 1.5, 3.5), 0, "twisted column");
  return ok;
}

/**
 * The locator's last resort searches every cell whose box holds a point. Its prefilter
 * must keep every point of a cell (here random points of twisted cells, each found again
 * from no hint), and should reject the points beside flat and needle-like cells, whose
 * boxes are large but which hold nothing, before any Newton solve (each cell whose
 * geometry is loaded counts in CellsVisited): with the box test alone such grids took
 * seconds for a few pixels (Testing/Fuzz/README.md, finding 21).
 */
bool TestGlobalSearch()
{
  bool ok = true;
  using Locator = CellLocator<GridView<double, double>>;
  const int column[3] = { 4, 4, 8 };
  const TestGrid twisted(column, TwistedColumn);
  Bricks bricks;
  bricks.BuildGeometry(twisted.View);
  LocatorCounters counters;
  Locator locator(twisted.View, bricks, vtkCurvilinearRayCaster::CELL_WALK, counters);
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(5);
  int found = 0;
  for (int n = 0; n < 2000; ++n)
  {
    int ijk[3];
    twisted.View.CellIndex(static_cast<long long>(n % twisted.View.NumberOfCells()), ijk);
    TrilinearGeometry cell;
    twisted.View.LoadGeometry(ijk[0], ijk[1], ijk[2], cell);
    const Vec3 p = cell.Evaluate(Vec3(random->GetNextRangeValue(0, 1),
      random->GetNextRangeValue(0, 1), random->GetNextRangeValue(0, 1)));
    locator.Restart(-1);
    found += locator.Locate(p) && IsInside(locator.R) &&
      MaxAbs(locator.Geometry.Evaluate(locator.R) - p) < 1e-9;
  }
  std::cout << "twisted column: " << found << " of 2000 points found by the global search\n";
  ok &= Expect(found == 2000, "the global search finds every point of twisted cells");

  // Cells of zero thickness on the plane z = x + y (both layers of points on it), and one
  // cell whose corners lie near the diagonal of the unit cube: points in their boxes, off
  // the plane and the diagonal, are in no cell.
  const int layer[3] = { 3, 3, 2 };
  const TestGrid flat(layer, [](int i, int j, int) { return Vec3(i, j, i + j); });
  const int single[3] = { 2, 2, 2 };
  const TestGrid needle(single,
    [](int i, int j, int k)
    {
      const double t = (i + 2 * j + 4 * k) / 7.0;
      return Vec3(t, t + 1e-3 * i, t + 1e-3 * j);
    });
  for (const TestGrid* grid : { &flat, &needle })
  {
    Bricks gridBricks;
    gridBricks.BuildGeometry(grid->View);
    LocatorCounters work;
    Locator search(grid->View, gridBricks, vtkCurvilinearRayCaster::CELL_WALK, work);
    const double extent = grid == &flat ? 2.0 : 1.0;
    int located = 0;
    for (int n = 0; n < 500; ++n)
    {
      const double x = random->GetNextRangeValue(0, extent),
                   y = random->GetNextRangeValue(0, extent);
      const Vec3 p = grid == &flat ? Vec3(x, y, x + y + (n % 2 ? 0.3 : -0.3))
                                   : Vec3(x, y, random->GetNextRangeValue(0, 1));
      search.Restart(-1);
      located += search.Locate(p);
    }
    const std::string name = grid == &flat ? "flat cells" : "needle cell";
    std::cout << name << ": 500 points beside them, " << located << " located, "
              << work.GlobalSearches << " global searches, " << work.CellsVisited
              << " cells loaded\n";
    ok &= Expect(located == 0 && work.GlobalSearches == 500 && work.CellsVisited == 0,
      name + ": points beside them are rejected without loading a cell");
  }
  return ok;
}
} // namespace

int TestCurvilinearBoundary(int, char*[])
{
  bool ok = TestPatch();
  ok &= TestIntervals();
  ok &= TestGrids();
  ok &= TestGlobalSearch();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
