// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Renders that must agree: any number of threads (bitwise), empty-space skipping on or off
// (bitwise: skipped cells contribute exactly nothing), the report's locator strategies (same
// samples, so the same image to rounding; the cell walk within their error), the grid moved 1e6
// away from the origin with the camera, float or double scalars; and the cache between frames: an
// unchanged frame is not recomputed, a changed transfer function or camera is.
#include "TerrainScene.h"

#include "vtkCurvilinearSystem.h"
#include "vtkSMPTools.h"

using namespace curvilinear_test;

namespace
{
bool Agree(
  const std::vector<float>& a, const std::vector<float>& b, double bound, const std::string& what)
{
  double rmse, largest;
  Compare(a, b, rmse, largest);
  std::cout << what << ": largest difference " << largest << "\n";
  return Expect(!a.empty() && largest <= bound, what);
}
} // namespace

int TestCurvilinearConsistency(int, char*[])
{
  vtkCurvilinearSystem::UseThreadedBackend();
  bool ok = true;
  TerrainScene scene;
  scene.Property->ShadeOn();
  vtkNew<vtkCurvilinearRayCaster> caster;
  scene.Configure(caster, 80);
  const std::vector<float> image = RenderImage(caster);

  std::vector<float> oneThread, twoThreads;
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ 1, "STDThread", false },
    [&]()
    {
      caster->Modified();
      oneThread = RenderImage(caster);
    });
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ 2, "STDThread", false },
    [&]()
    {
      caster->Modified();
      twoThreads = RenderImage(caster);
    });
  ok &= Agree(oneThread, twoThreads, 0.0, "1 and 2 threads give the same image");
  ok &= Agree(oneThread, image, 0.0, "default threads give the same image");

  caster->EmptySpaceSkippingOff();
  ok &= Agree(RenderImage(caster), image, 0.0, "skipping transparent bricks changes nothing");
  caster->EmptySpaceSkippingOn();

  // The report's locators sample at fixed steps and find the same cells: the same image to
  // rounding (a sample within 1e-6 of a face may be given to either cell, which changes
  // nothing but the gradient, discontinuous across faces, so they are compared unshaded).
  // The cell walk integrates the same field: it agrees with them within their error.
  scene.Property->ShadeOff();
  const std::vector<float> walked = RenderImage(caster);
  caster->SetLocatorStrategy(vtkCurvilinearRayCaster::NEAREST_POINT_HEURISTIC);
  const std::vector<float> heuristic = RenderImage(caster);
  const double step = caster->GetEffectiveSampleDistance();
  ok &= Agree(heuristic, walked, 1e-2, "the cell walk against fixed steps");
  caster->SetLocatorStrategy(vtkCurvilinearRayCaster::NEAREST_POINT_FIXED_STEP);
  const std::vector<float> fixedStep = RenderImage(caster);
  const double smallStep = caster->GetEffectiveSampleDistance();
  caster->SetLocatorStrategy(vtkCurvilinearRayCaster::NEAREST_POINT_HEURISTIC);
  caster->SetSampleDistance(smallStep);
  ok &= Expect(smallStep < step, "the fixed-step strategy uses a smaller step");
  ok &= Agree(RenderImage(caster), fixedStep, 1e-6, "fixed-step locator at its own step");
  caster->SetSampleDistance(0.0);
  caster->SetImageSize(12, 12);
  const std::vector<float> small = RenderImage(caster);
  caster->SetLocatorStrategy(vtkCurvilinearRayCaster::EXHAUSTIVE);
  ok &= Agree(RenderImage(caster), small, 1e-6, "exhaustive locator");
  caster->SetLocatorStrategy(vtkCurvilinearRayCaster::CELL_WALK);
  caster->SetImageSize(80, 80);
  scene.Property->ShadeOn();

  // 1e6 from the origin: exact with double points; float points are themselves rounded
  // to 1/16 m there (cells are 13 m and more), which moves the image slightly.
  const Point offset = { 1.0e6, -2.0e6, 5.0e5 };
  TerrainScene farAway(offset, true), nearby({ 0, 0, 0 }, true);
  for (TerrainScene* s : { &farAway, &nearby })
  {
    s->Property->ShadeOn();
  }
  vtkNew<vtkCurvilinearRayCaster> farCaster, nearCaster;
  farAway.Configure(farCaster, 80);
  nearby.Configure(nearCaster, 80);
  const std::vector<float> nearImage = RenderImage(nearCaster);
  ok &= Agree(RenderImage(farCaster), nearImage, 1e-5, "double points 1e6 from the origin");
  ok &= Agree(image, nearImage, 2e-3, "float and double points");
  TerrainScene farFloat(offset, false);
  farFloat.Property->ShadeOn();
  vtkNew<vtkCurvilinearRayCaster> farFloatCaster;
  farFloat.Configure(farFloatCaster, 80);
  ok &= Agree(RenderImage(farFloatCaster), nearImage, 2e-2, "float points 1e6 from the origin");

  // Double scalars give the float image (values are the same floats).
  vtkNew<vtkDoubleArray> doubles;
  doubles->DeepCopy(scene.Grid->GetPointData()->GetArray("conc"));
  doubles->SetName("conc_double");
  scene.Grid->GetPointData()->AddArray(doubles);
  caster->SetArrayName("conc_double");
  ok &= Agree(RenderImage(caster), image, 1e-6, "double scalars");
  caster->SetArrayName("conc");

  // The cache: nothing changed, nothing recomputed; transfer function or camera changed,
  // a new image.
  RenderImage(caster);
  RenderImage(caster);
  ok &= Expect(caster->GetStatistics().Cached, "an unchanged frame reuses the image");
  scene.Property->GetScalarOpacity()->AddPoint(0.3, 0.9);
  const std::vector<float> opaque = RenderImage(caster);
  ok &= Expect(!caster->GetStatistics().Cached, "a new transfer function renders again");
  double rmse, largest;
  Compare(opaque, image, rmse, largest);
  ok &= Expect(largest > 0.05, "the new transfer function shows");
  scene.Camera->Azimuth(10.0);
  RenderImage(caster);
  ok &= Expect(!caster->GetStatistics().Cached && caster->GetStatistics().PrepareSeconds < 0.05,
    "a new camera renders again without rebuilding the grid's structures");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
