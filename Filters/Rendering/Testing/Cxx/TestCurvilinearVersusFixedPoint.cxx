// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Cross-check against VTK's own CPU ray caster. A rectilinear grid (anisotropic spacing,
// smooth two-blob field) is rendered twice with the same transfer functions, camera,
// sample distance and no shading: stored as a vtkStructuredGrid through
// vtkCurvilinearVolumeMapper, and as the equivalent vtkImageData through
// vtkFixedPointVolumeRayCastMapper. The images cannot be identical: the fixed-point mapper
// quantises positions and scalars to 15 bits and colour and opacity tables to 15 bits,
// starts its samples on its own grid rather than at the volume's boundary, and stops at
// 0.99 opacity instead of 0.995. The test measures the RMSE between the two windows and
// requires it below a bound set from that measurement with a margin (see Bound below);
// it also checks that the bound is not trivially met (the images differ from an empty
// window far more than from each other).
#include "CurvilinearMapperTestUtilities.h"

#include "vtkColorTransferFunction.h"
#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPoints.h"

namespace
{
constexpr int Dimensions[3] = { 48, 40, 32 };
constexpr double Spacing[3] = { 1.0, 1.25, 1.5 };
constexpr double Step = 0.25; // world units, both mappers

double Field(double x, double y, double z)
{
  auto blob = [](double dx, double dy, double dz, double s)
  { return std::exp(-(dx * dx + dy * dy + dz * dz) / (2.0 * s * s)); };
  return 0.9 * blob(x - 18.0, y - 22.0, z - 20.0, 7.0) +
    0.6 * blob(x - 32.0, y - 28.0, z - 26.0, 5.0) + 0.3 * blob(x - 26.0, y - 14.0, z - 16.0, 9.0);
}
} // namespace

int TestCurvilinearVersusFixedPoint(int, char*[])
{
  using namespace mapper_test;

  // The same points and values as image data and as a structured grid.
  vtkNew<vtkImageData> image;
  image->SetDimensions(Dimensions[0], Dimensions[1], Dimensions[2]);
  image->SetSpacing(Spacing[0], Spacing[1], Spacing[2]);
  vtkNew<vtkFloatArray> values;
  values->SetName("f");
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(image->GetNumberOfPoints());
  for (vtkIdType id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    double x[3];
    image->GetPoint(id, x);
    points->SetPoint(id, x);
    values->SetValue(id, static_cast<float>(Field(x[0], x[1], x[2])));
  }
  image->GetPointData()->SetScalars(values);
  vtkNew<vtkStructuredGrid> grid;
  grid->SetDimensions(Dimensions[0], Dimensions[1], Dimensions[2]);
  grid->SetPoints(points);
  grid->GetPointData()->SetScalars(values);

  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.0, 0.1, 0.6);
  color->AddRGBPoint(0.4, 0.1, 0.8, 0.6);
  color->AddRGBPoint(0.9, 1.0, 0.8, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.1, 0.0);
  opacity->AddPoint(0.5, 0.3);
  opacity->AddPoint(0.9, 0.7);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(2.0);
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();

  const double background[3] = { 0.1, 0.1, 0.15 };
  auto setupWindow = [&](vtkRenderWindow* window, vtkRenderer* renderer, vtkVolume* volume)
  {
    window->SetSize(WindowSize, WindowSize);
    window->SetMultiSamples(0);
    window->AddRenderer(renderer);
    renderer->SetBackground(const_cast<double*>(background));
    volume->SetProperty(property);
    renderer->AddVolume(volume);
  };

  vtkNew<vtkRenderWindow> oursWindow;
  vtkNew<vtkRenderer> oursRenderer;
  vtkNew<vtkVolume> oursVolume;
  vtkNew<vtkCurvilinearVolumeMapper> ours;
  ours->SetInputData(grid);
  ours->SetSampleDistance(Step);
  oursVolume->SetMapper(ours);
  setupWindow(oursWindow, oursRenderer, oursVolume);

  vtkNew<vtkRenderWindow> fixedWindow;
  vtkNew<vtkRenderer> fixedRenderer;
  vtkNew<vtkVolume> fixedVolume;
  vtkNew<vtkFixedPointVolumeRayCastMapper> fixed;
  fixed->SetInputData(image);
  fixed->SetSampleDistance(Step);
  fixed->SetInteractiveSampleDistance(Step);
  fixed->AutoAdjustSampleDistancesOff();
  fixed->LockSampleDistanceToInputSpacingOff();
  fixed->SetImageSampleDistance(1.0f);
  fixedVolume->SetMapper(fixed);
  setupWindow(fixedWindow, fixedRenderer, fixedVolume);

  vtkCamera* camera = oursRenderer->GetActiveCamera();
  oursRenderer->ResetCamera();
  camera->Azimuth(30.0);
  camera->Elevation(20.0);
  camera->Dolly(1.2);
  oursRenderer->ResetCameraClippingRange();
  fixedRenderer->GetActiveCamera()->DeepCopy(camera);

  oursWindow->Render();
  fixedWindow->Render();
  const std::vector<float> a = ReadWindow(oursWindow);
  const std::vector<float> b = ReadWindow(fixedWindow);

  std::vector<float> empty(a.size());
  std::vector<char> covered(a.size() / 3, 0);
  long long coveredCount = 0;
  for (std::size_t p = 0; p < covered.size(); ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      empty[3 * p + c] = static_cast<float>(background[c]);
    }
    for (int c = 0; c < 3; ++c)
    {
      if (std::fabs(a[3 * p + c] - background[c]) > 2.0 / 255.0 ||
        std::fabs(b[3 * p + c] - background[c]) > 2.0 / 255.0)
      {
        covered[p] = 1;
      }
    }
    coveredCount += covered[p];
  }
  const Difference all = Compare(a, b, 8.0 / 255.0);
  const Difference inside = Compare(a, b, 8.0 / 255.0, &covered);
  const Difference signal = Compare(a, empty, 8.0 / 255.0, &covered);
  std::printf("pixels covered by the volume: %lld of %d\n", coveredCount, WindowSize * WindowSize);
  Print("curvilinear vs fixed point, whole window", all);
  Print("curvilinear vs fixed point, covered pixels", inside);
  Print("curvilinear vs empty window, covered pixels", signal);

  // Bound on the RMSE over the covered pixels. Measured: 1.0/255 (max 3/255) in a Release
  // build with Mesa llvmpipe (Filters/Rendering/Testing/README.md). Both mappers composite
  // the same field with the same opacity correction, so what remains is the fixed-point
  // mapper's quantisation and sample placement, which moves each sample by up to a step
  // and its colour by a 15-bit table entry; the bound allows twice the measurement for
  // other compilers, thread counts and drivers. It stays far below the signal (the RMSE
  // against an empty window, about 76/255), so a wrong image cannot pass.
  const double Bound = 2.0 / 255.0;
  bool ok = true;
  if (coveredCount < 10000)
  {
    std::cerr << "FAILED: the volume covers too little of the window\n";
    ok = false;
  }
  if (!(inside.Rmse < Bound))
  {
    std::cerr << "FAILED: RMSE " << 255.0 * inside.Rmse << "/255 exceeds the bound "
              << 255.0 * Bound << "/255\n";
    ok = false;
  }
  if (!(signal.Rmse > 5.0 * Bound))
  {
    std::cerr << "FAILED: the images are too faint for the bound to mean anything\n";
    ok = false;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
