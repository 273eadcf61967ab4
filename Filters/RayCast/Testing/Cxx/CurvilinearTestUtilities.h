// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Small builders shared by the ray-casting core's unit tests: grids from a point
// function, scalar arrays from a field function, transfer functions, cameras, and image
// comparisons. Test code only.
#ifndef CurvilinearTestUtilities_h
#define CurvilinearTestUtilities_h

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCurvilinearRayCaster.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"
#include "vtkVolumeProperty.h"

#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace curvilinear_test
{
using Point = std::array<double, 3>;

/// A structured grid whose point (i, j, k) is at position(i, j, k).
inline vtkSmartPointer<vtkStructuredGrid> MakeGrid(int nx, int ny, int nz,
  const std::function<Point(int, int, int)>& position, bool doublePoints = true)
{
  auto grid = vtkSmartPointer<vtkStructuredGrid>::New();
  grid->SetDimensions(nx, ny, nz);
  vtkNew<vtkPoints> points;
  points->SetDataType(doublePoints ? VTK_DOUBLE : VTK_FLOAT);
  points->SetNumberOfPoints(static_cast<vtkIdType>(nx) * ny * nz);
  vtkIdType id = 0;
  for (int k = 0; k < nz; ++k)
  {
    for (int j = 0; j < ny; ++j)
    {
      for (int i = 0; i < nx; ++i, ++id)
      {
        const Point p = position(i, j, k);
        points->SetPoint(id, p.data());
      }
    }
  }
  grid->SetPoints(points);
  return grid;
}

/// Adds point scalars field(x, y, z) named name, as the active scalars.
inline void AddPointField(vtkStructuredGrid* grid, const std::string& name,
  const std::function<double(const Point&)>& field, bool doubleValues = true)
{
  vtkSmartPointer<vtkDataArray> values;
  if (doubleValues)
  {
    values = vtkSmartPointer<vtkDoubleArray>::New();
  }
  else
  {
    values = vtkSmartPointer<vtkFloatArray>::New();
  }
  values->SetName(name.c_str());
  values->SetNumberOfTuples(grid->GetNumberOfPoints());
  for (vtkIdType n = 0; n < grid->GetNumberOfPoints(); ++n)
  {
    Point p;
    grid->GetPoint(n, p.data());
    values->SetTuple1(n, field(p));
  }
  grid->GetPointData()->SetScalars(values);
}

/// Piecewise linear transfer functions from rows {scalar, r, g, b} and {scalar, a}.
inline vtkSmartPointer<vtkVolumeProperty> MakeProperty(
  const std::vector<std::array<double, 4>>& color,
  const std::vector<std::array<double, 2>>& opacity, double unitDistance)
{
  vtkNew<vtkColorTransferFunction> ctf;
  for (const auto& row : color)
  {
    ctf->AddRGBPoint(row[0], row[1], row[2], row[3]);
  }
  vtkNew<vtkPiecewiseFunction> otf;
  for (const auto& row : opacity)
  {
    otf->AddPoint(row[0], row[1]);
  }
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(ctf);
  property->SetScalarOpacity(otf);
  property->SetScalarOpacityUnitDistance(unitDistance);
  return property;
}

inline vtkSmartPointer<vtkCamera> MakeCamera(const Point& position, const Point& focal,
  const Point& up, double viewAngle, bool parallel = false, double parallelScale = 1.0)
{
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetPosition(position.data());
  camera->SetFocalPoint(focal.data());
  camera->SetViewUp(up.data());
  camera->SetViewAngle(viewAngle);
  camera->SetParallelProjection(parallel);
  camera->SetParallelScale(parallelScale);
  return camera;
}

/// Renders and returns a copy of the image (RGBA per pixel, bottom row first).
inline std::vector<float> RenderImage(vtkCurvilinearRayCaster* caster)
{
  if (!caster->Render())
  {
    std::cerr << "render failed: " << caster->GetErrorMessage() << "\n";
    return {};
  }
  vtkFloatArray* image = caster->GetImage();
  return std::vector<float>(
    image->GetPointer(0), image->GetPointer(0) + image->GetNumberOfValues());
}

/// Root mean square and largest difference between two images of equal size.
inline void Compare(
  const std::vector<float>& a, const std::vector<float>& b, double& rmse, double& largest)
{
  double sum = 0.0;
  largest = 0.0;
  for (std::size_t n = 0; n < a.size() && n < b.size(); ++n)
  {
    const double d = static_cast<double>(a[n]) - b[n];
    sum += d * d;
    largest = std::max(largest, std::fabs(d));
  }
  rmse = a.size() == b.size() && !a.empty() ? std::sqrt(sum / a.size()) : HUGE_VAL;
}

/// Prints a failure and returns false when condition does not hold.
inline bool Expect(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::cerr << "FAILED: " << what << "\n";
  }
  return condition;
}
} // namespace curvilinear_test

#endif
