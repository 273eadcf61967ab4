// Unit tests of where a ray is inside the grid: the watertight triangle test (orientation,
// rays through shared edges and vertices), the turning of crossings into intervals
// (seams, duplicates, grazing rays, rays starting inside), and, on a non-convex C-shaped
// grid that rays leave and re-enter, intervals against an exhaustive point-in-cell test
// along each ray.
#include "vtkCurvilinearBoundarySurface.h"
#include "vtkCurvilinearGridView.h"

#include "vtkMath.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

using namespace vtkCurvilinear;

namespace
{
bool Expect(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::cerr << "FAILED: " << what << "\n";
  }
  return condition;
}

bool TestTriangle()
{
  bool ok = true;
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(1, 1, 0);
  WatertightRay down, up;
  down.Set(Vec3(0.7, 0.2, 1.0), Vec3(0, 0, -1));
  up.Set(Vec3(0.7, 0.2, -2.0), Vec3(0, 0, 1));
  double t, weights[3];
  bool facing;
  ok &= Expect(IntersectTriangle(down, a, b, c, t, weights, facing) && std::fabs(t - 1.0) < 1e-15 && facing,
    "ray against the normal hits at t = 1 and sees the front");
  ok &= Expect(IntersectTriangle(up, a, b, c, t, weights, facing) && std::fabs(t - 2.0) < 1e-15 && !facing,
    "ray along the normal sees the back");
  // A 2 x 2 patch of quads, bent at its centre vertex, split into eight triangles the way
  // the boundary is. Rays through its interior edges and its centre vertex, in many
  // directions that cross it, must hit at least one triangle.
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
    // Steeper than the patch's slopes (at most 0.3), so the ray crosses it rather than
    // touching its peak or ridge from outside.
    const Vec3 direction = Normalized(Vec3(random->GetNextRangeValue(-0.4, 0.4),
      random->GetNextRangeValue(-0.4, 0.4), -1.0));
    WatertightRay ray;
    ray.Set(target - 3.0 * direction, direction);
    bool hit = false;
    for (int j = 0; j < 2; ++j)
    {
      for (int i = 0; i < 2; ++i)
      {
        const Vec3& c0 = mesh[j][i];
        const Vec3& c1 = mesh[j][i + 1];
        const Vec3& c2 = mesh[j + 1][i + 1];
        const Vec3& c3 = mesh[j + 1][i];
        hit = hit || IntersectTriangle(ray, c0, c1, c2, t, weights, facing) ||
          IntersectTriangle(ray, c0, c2, c3, t, weights, facing);
      }
    }
    misses += !hit;
  }
  ok &= Expect(misses == 0, "no ray slips through a shared edge or vertex (" + std::to_string(misses) + " did)");
  return ok;
}

bool TestIntervals()
{
  bool ok = true;
  std::vector<RayInterval> intervals;
  auto build = [&](std::vector<BoundaryHit> hits, double tNear = 0.0) {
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
  ok &= Expect(intervals.size() == 2 && same(intervals[0].T0, 0.25) && intervals[0].EntryCell == -1 &&
      same(intervals[1].T0, 2.0),
    "a ray starting inside has a first stretch from its start, then re-enters");
  build({ { -1.0, true, 1 }, { 0.5, false, 1 } }, 0.0);
  ok &= Expect(intervals.size() == 1 && same(intervals[0].T0, 0.0) && same(intervals[0].T1, 0.5),
    "crossings behind the ray's start are ignored");
  return ok;
}

/// A C-shaped grid: three quarters of an annulus, radii 1..2, z in [0, 1].
struct CGrid
{
  std::vector<double> Coordinates;
  GridView<double, double> View;

  CGrid()
  {
    const int dims[3] = { 25, 5, 5 }; // odd layers displaced, faces (even) planar
    View.SetPointDimensions(dims);
    for (int k = 0; k < dims[2]; ++k)
    {
      for (int j = 0; j < dims[1]; ++j)
      {
        for (int i = 0; i < dims[0]; ++i)
        {
          const double angle = 1.5 * vtkMath::Pi() * i / (dims[0] - 1);
          const double r = 1.0 + j / (dims[1] - 1.0) + 0.05 * std::sin(3.0 * angle) * (j % 2);
          Coordinates.push_back(r * std::cos(angle));
          Coordinates.push_back(r * std::sin(angle));
          Coordinates.push_back(k / (dims[2] - 1.0) + 0.05 * (k % 2) * std::cos(angle));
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

bool TestNonConvexGrid()
{
  CGrid grid;
  BoundarySurface boundary;
  boundary.Build(grid.View);
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(11);
  int rays = 0, reentering = 0, mismatches = 0;
  std::vector<BoundaryHit> hits;
  std::vector<RayInterval> intervals;
  for (int n = 0; n < 200; ++n)
  {
    // Rays through the grid's neighbourhood from outside, in random directions.
    const Vec3 target(random->GetNextRangeValue(-2, 2), random->GetNextRangeValue(-2, 2),
      random->GetNextRangeValue(0.1, 0.9));
    const Vec3 direction = Normalized(Vec3(random->GetNextRangeValue(-1, 1),
      random->GetNextRangeValue(-1, 1), random->GetNextRangeValue(-0.3, 0.3)));
    const Vec3 origin = target - 5.0 * direction;
    WatertightRay ray;
    ray.Set(origin, direction);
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
      boundary.IntersectQuad(q, ray, points, cell, hits);
    }
    BuildIntervals(hits, 0.0, HUGE_VAL, 1e-9, intervals);
    ++rays;
    reentering += intervals.size() > 1;
    for (double t = 0.0; t < 10.0; t += 0.02)
    {
      bool byIntervals = false, nearEnd = false;
      for (const RayInterval& interval : intervals)
      {
        byIntervals = byIntervals || (t >= interval.T0 && t <= interval.T1);
        nearEnd = nearEnd || std::fabs(t - interval.T0) < 1e-6 || std::fabs(t - interval.T1) < 1e-6;
      }
      if (!nearEnd && byIntervals != grid.Inside(origin + t * direction))
      {
        ++mismatches;
      }
    }
  }
  std::cout << rays << " rays, " << reentering << " leave and re-enter, " << mismatches
            << " samples where intervals and cells disagree\n";
  return Expect(reentering > 10, "rays re-enter the C-shaped grid") &&
    Expect(mismatches == 0, "intervals match the cells exactly");
}
} // namespace

int TestCurvilinearBoundary(int, char*[])
{
  bool ok = TestTriangle();
  ok &= TestIntervals();
  ok &= TestNonConvexGrid();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
