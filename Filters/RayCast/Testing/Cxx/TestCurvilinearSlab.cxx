// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// A constant field in a slab: every pixel's opacity must be 1 - exp(-sigma L), with L the
// ray's length inside the slab and sigma = -ln(1 - a) / unitDistance. The slab's faces
// are planar but its interior points are displaced, so the grid is truly curvilinear and
// the rays cross many distorted cells; the midpoint sampling integrates a constant field
// exactly, so the bound is rounding, not step error.
#include "CurvilinearTestUtilities.h"

#include <algorithm>

using namespace curvilinear_test;

namespace
{
constexpr double Half = 1.0;      // slab spans [-Half, Half]^2 in x, y
constexpr double Thickness = 0.5; // and [0, Thickness] in z

/// Length of the ray origin + t d, t >= 0, inside the box (slab method).
double BoxLength(const Point& origin, const Point& d)
{
  const double lo[3] = { -Half, -Half, 0.0 }, hi[3] = { Half, Half, Thickness };
  double t0 = 0.0, t1 = HUGE_VAL;
  for (int a = 0; a < 3; ++a)
  {
    double ta = (lo[a] - origin[a]) / d[a], tb = (hi[a] - origin[a]) / d[a];
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return std::max(0.0, t1 - t0);
}

bool CheckView(vtkCurvilinearRayCaster* caster, vtkCamera* camera, int size, double sigma,
  const std::array<double, 3>& color, const char* name)
{
  caster->SetCamera(camera);
  caster->SetImageSize(size, size);
  const std::vector<float> image = RenderImage(caster);
  if (image.empty())
  {
    return false;
  }
  // Rays as scene-format.md defines them.
  Point d, up, right,
    position = { camera->GetPosition()[0], camera->GetPosition()[1], camera->GetPosition()[2] };
  camera->GetDirectionOfProjection(d.data());
  camera->OrthogonalizeViewUp();
  camera->GetViewUp(up.data());
  right = { d[1] * up[2] - d[2] * up[1], d[2] * up[0] - d[0] * up[2], d[0] * up[1] - d[1] * up[0] };
  const double tanHalf = std::tan(camera->GetViewAngle() * vtkMath::Pi() / 360.0);
  double worst = 0.0, worstColor = 0.0;
  int covered = 0;
  for (int j = 0; j < size; ++j)
  {
    for (int i = 0; i < size; ++i)
    {
      const double x = 2.0 * (i + 0.5) / size - 1.0, y = 2.0 * (j + 0.5) / size - 1.0;
      Point origin = position, direction = d;
      for (int a = 0; a < 3; ++a)
      {
        if (camera->GetParallelProjection())
        {
          origin[a] += camera->GetParallelScale() * (x * right[a] + y * up[a]);
        }
        else
        {
          direction[a] += tanHalf * (x * right[a] + y * up[a]);
        }
      }
      const double norm = std::sqrt(
        direction[0] * direction[0] + direction[1] * direction[1] + direction[2] * direction[2]);
      for (double& c : direction)
      {
        c /= norm;
      }
      const double expected = 1.0 - std::exp(-sigma * BoxLength(origin, direction));
      const float* rgba = &image[4 * (static_cast<std::size_t>(j) * size + i)];
      worst = std::max(worst, std::fabs(rgba[3] - expected));
      for (int c = 0; c < 3; ++c)
      {
        worstColor = std::max(worstColor, std::fabs(rgba[c] - color[c] * expected));
      }
      covered += expected > 0.0;
    }
  }
  std::cout << name << ": " << covered << " covered pixels, largest alpha error " << worst
            << ", largest colour error " << worstColor << "\n";
  return Expect(covered > size * size / 4, std::string(name) + ": slab visible") &&
    Expect(worst < 2e-6, std::string(name) + ": alpha = 1 - exp(-sigma L)") &&
    Expect(worstColor < 2e-6, std::string(name) + ": colour = c alpha");
}
} // namespace

int TestCurvilinearSlab(int, char*[])
{
  const int n[3] = { 13, 11, 7 };
  auto grid = MakeGrid(n[0], n[1], n[2],
    [&](int i, int j, int k)
    {
      const double u = static_cast<double>(i) / (n[0] - 1), v = static_cast<double>(j) / (n[1] - 1),
                   w = static_cast<double>(k) / (n[2] - 1);
      // Displacements vanish on the faces, which therefore stay planar.
      const double bump =
        std::sin(vtkMath::Pi() * u) * std::sin(vtkMath::Pi() * v) * std::sin(vtkMath::Pi() * w);
      return Point{ Half * (2 * u - 1) + 0.15 * bump, Half * (2 * v - 1) - 0.1 * bump,
        Thickness * w + 0.12 * bump * std::cos(3 * u) };
    });
  AddPointField(grid, "constant", [](const Point&) { return 0.5; });
  const double a = 0.3, unit = 0.2;
  const std::array<double, 3> color = { 1.0, 0.5, 0.25 };
  auto property =
    MakeProperty({ { 0.0, color[0], color[1], color[2] }, { 1.0, color[0], color[1], color[2] } },
      { { 0.0, a }, { 1.0, a } }, unit);
  const double sigma = -std::log(1.0 - a) / unit;

  vtkNew<vtkCurvilinearRayCaster> caster;
  caster->SetInputData(grid);
  caster->SetVolumeProperty(property);
  caster->SetSampleDistance(0.037);

  bool ok = true;
  auto headOn =
    MakeCamera({ 0.0, 0.0, 4.0 }, { 0.0, 0.0, 0.0 }, { 0.0, 1.0, 0.0 }, 30.0, true, 0.8);
  ok &= CheckView(caster, headOn, 48, sigma, color, "parallel, head-on");
  auto oblique = MakeCamera({ 1.7, -2.1, 2.4 }, { 0.0, 0.1, 0.2 }, { 0.0, 0.0, 1.0 }, 45.0);
  ok &= CheckView(caster, oblique, 64, sigma, color, "perspective, oblique");
  auto grazing = MakeCamera({ -3.0, 0.3, 0.25 }, { 0.0, 0.0, 0.25 }, { 0.0, 0.0, 1.0 }, 30.0);
  ok &= CheckView(caster, grazing, 64, sigma, color, "perspective, edge-on");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
