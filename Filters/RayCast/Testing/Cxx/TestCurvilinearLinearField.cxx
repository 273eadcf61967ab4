// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// A field linear in x, y, z is reproduced exactly by trilinear interpolation on any grid
// (the field and the geometry use the same weights), so every sample the ray caster takes
// on a strongly distorted grid must carry the exact linear value. The field is chosen
// constant along the (parallel) rays, so each pixel's colour tells the value of every
// sample on its ray, to float rounding, whatever the step. Checked for the maximum and
// minimum intensity and the composite blend modes, with double and float points.
#include "CurvilinearTestUtilities.h"

#include <algorithm>

using namespace curvilinear_test;

namespace
{
// Gradient of the field, orthogonal to the view direction below: a . d = 0.
const Point Gradient = { 3.0, 0.0, 1.0 };
const Point View = { 1.0, 0.5, -3.0 };

double Field(const Point& p)
{
  return 0.2 + Gradient[0] * p[0] + Gradient[1] * p[1] + Gradient[2] * p[2];
}

bool Check(bool doublePoints, int blend)
{
  const int n[3] = { 15, 12, 10 };
  auto grid = MakeGrid(
    n[0], n[1], n[2],
    [&](int i, int j, int k)
    {
      // Curved, sheared and stretched, but with a positive Jacobian everywhere.
      const double u = i / (n[0] - 1.0), v = j / (n[1] - 1.0), w = k / (n[2] - 1.0);
      const double r = 1.0 + 0.8 * u * u;
      const double angle = 0.9 * v + 0.25 * w;
      return Point{ r * std::cos(angle), r * std::sin(angle) + 0.2 * w,
        0.6 * w * w + 0.1 * u + 0.15 * std::sin(3 * v) };
    },
    doublePoints);
  double range[2] = { HUGE_VAL, -HUGE_VAL };
  AddPointField(grid, "linear",
    [&](const Point& p)
    {
      const double f = Field(p);
      range[0] = std::min(range[0], f);
      range[1] = std::max(range[1], f);
      return f;
    });
  // Gray ramp over the field's range, opaque enough to see, constant opacity.
  auto property = MakeProperty({ { range[0], 0.0, 0.0, 0.0 }, { range[1], 1.0, 1.0, 1.0 } },
    { { range[0], 0.4 }, { range[1], 0.4 } }, 0.3);

  Point d = View;
  const double norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  for (double& c : d)
  {
    c /= norm;
  }
  const Point focal = { 1.0, 1.0, 0.3 };
  const Point position = { focal[0] - 5 * d[0], focal[1] - 5 * d[1], focal[2] - 5 * d[2] };
  auto camera = MakeCamera(position, focal, { 0.0, 0.0, 1.0 }, 30.0, true, 1.4);
  vtkNew<vtkCurvilinearRayCaster> caster;
  caster->SetInputData(grid);
  caster->SetVolumeProperty(property);
  caster->SetCamera(camera);
  caster->SetBlendMode(blend);
  caster->SetEarlyTerminationThreshold(1.0);
  const int size = 64;
  caster->SetImageSize(size, size);
  const std::vector<float> image = RenderImage(caster);
  if (image.empty())
  {
    return false;
  }
  Point up, right;
  camera->OrthogonalizeViewUp();
  camera->GetViewUp(up.data());
  right = { d[1] * up[2] - d[2] * up[1], d[2] * up[0] - d[0] * up[2], d[0] * up[1] - d[1] * up[0] };
  double worst = 0.0;
  int covered = 0;
  for (int j = 0; j < size; ++j)
  {
    for (int i = 0; i < size; ++i)
    {
      const float* rgba = &image[4 * (static_cast<std::size_t>(j) * size + i)];
      if (rgba[3] <= 0.0f)
      {
        continue;
      }
      ++covered;
      const double x = 2.0 * (i + 0.5) / size - 1.0, y = 2.0 * (j + 0.5) / size - 1.0;
      Point origin = position;
      for (int a = 0; a < 3; ++a)
      {
        origin[a] += 1.4 * (x * right[a] + y * up[a]);
      }
      const double expected = (Field(origin) - range[0]) / (range[1] - range[0]);
      // Premultiplied colour over alpha is the ramp value of the samples.
      worst = std::max(worst, std::fabs(rgba[0] / rgba[3] - expected));
    }
  }
  const char* mode = blend == vtkCurvilinearRayCaster::COMPOSITE_BLEND ? "composite"
    : blend == vtkCurvilinearRayCaster::MAXIMUM_INTENSITY_BLEND        ? "maximum"
                                                                       : "minimum";
  std::cout << mode << (doublePoints ? ", double" : ", float") << " points: " << covered
            << " covered pixels, largest value error " << worst << "\n";
  // Float points round the geometry (1e-7 relative), float output rounds the colour.
  const double bound = doublePoints ? 2e-6 : 2e-5;
  return Expect(covered > size * size / 5, "grid visible") &&
    Expect(worst < bound, "linear field exact");
}
} // namespace

int TestCurvilinearLinearField(int, char*[])
{
  bool ok = true;
  for (int blend :
    { vtkCurvilinearRayCaster::MAXIMUM_INTENSITY_BLEND,
      vtkCurvilinearRayCaster::MINIMUM_INTENSITY_BLEND, vtkCurvilinearRayCaster::COMPOSITE_BLEND })
  {
    ok &= Check(true, blend);
  }
  ok &= Check(false, vtkCurvilinearRayCaster::MAXIMUM_INTENSITY_BLEND);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
