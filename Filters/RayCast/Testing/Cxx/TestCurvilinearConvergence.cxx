// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Convergence on the example scene. The report's fixed steps (nearest-point heuristic): the
// error against a render with a 32 times smaller step falls as the step is halved, at the
// rate of the midpoint rule (about 4 per halving) without shading, and at least linearly
// with shading (the gradient of the trilinear field, hence the shaded colour, jumps across
// cell faces, and the midpoint rule is first order across a jump); the automatic step is
// within RMSE 1/255. The cell walk: the error against a render at a tolerance 64 times
// smaller stays within the tolerance asked for (largest pixel error), falls as it is
// tightened, and the frame's error estimate bounds the RMSE without exceeding it more than
// threefold.
#include "TerrainScene.h"

#include "vtkCurvilinearSystem.h"

using namespace curvilinear_test;

namespace
{
bool FixedSteps(TerrainScene& scene, vtkCurvilinearRayCaster* caster, bool shade)
{
  caster->SetLocatorStrategy(vtkCurvilinearRayCaster::NEAREST_POINT_HEURISTIC);
  caster->SetSampleDistance(0.0);
  RenderImage(caster);
  const double automatic = caster->GetEffectiveSampleDistance();
  caster->SetSampleDistance(automatic / 32);
  const std::vector<float> reference = RenderImage(caster);
  std::vector<double> errors;
  for (double factor : { 2.0, 1.0, 0.5, 0.25 })
  {
    caster->SetSampleDistance(automatic * factor);
    double rmse, largest;
    Compare(RenderImage(caster), reference, rmse, largest);
    errors.push_back(rmse);
    std::cout << (shade ? "shaded" : "unshaded") << " step " << automatic * factor << ": RMSE "
              << rmse * 255 << "/255, max " << largest * 255 << "/255\n";
  }
  bool ok = true;
  for (std::size_t n = 1; n < errors.size(); ++n)
  {
    ok &= Expect(errors[n] < errors[n - 1], "error falls when the step is halved");
  }
  const double order = shade ? 1.6 : 2.5;
  ok &= Expect(errors[2] / errors[3] > order,
    "convergence (error ratio " + std::to_string(errors[2] / errors[3]) +
      " when the step is halved)");
  ok &= Expect(errors[1] <= 1.0 / 255, "automatic step within RMSE 1/255");
  caster->SetSampleDistance(0.0);
  (void)scene;
  return ok;
}

bool Tolerances(vtkCurvilinearRayCaster* caster, bool shade)
{
  caster->SetLocatorStrategy(vtkCurvilinearRayCaster::CELL_WALK);
  caster->SetTolerance(1.0 / 64);
  const std::vector<float> reference = RenderImage(caster);
  bool ok = true;
  double previous = HUGE_VAL;
  for (double tolerance : { 4.0, 1.0, 0.25 })
  {
    caster->SetTolerance(tolerance);
    double rmse, largest;
    Compare(RenderImage(caster), reference, rmse, largest);
    const double estimate = caster->GetStatistics().EstimatedRMSE;
    std::cout << (shade ? "shaded" : "unshaded") << " tolerance " << tolerance << "/255: RMSE "
              << rmse * 255 << "/255, max " << largest * 255 << "/255, estimated RMSE " << estimate
              << "/255\n";
    ok &= Expect(largest * 255 <= tolerance, "the largest error within the tolerance");
    ok &= Expect(rmse <= previous, "the error falls as the tolerance is tightened");
    ok &= Expect(estimate >= rmse * 255 && estimate <= 3 * rmse * 255,
      "the estimate bounds the RMSE, within three times");
    previous = rmse;
  }
  caster->SetTolerance(0.25);
  return ok;
}
} // namespace

int TestCurvilinearConvergence(int, char*[])
{
  vtkCurvilinearSystem::UseThreadedBackend();
  TerrainScene scene;
  vtkNew<vtkCurvilinearRayCaster> caster;
  scene.Configure(caster, 96);
  bool ok = true;
  for (bool shade : { false, true })
  {
    scene.Property->SetShade(shade);
    ok &= FixedSteps(scene, caster, shade);
    ok &= Tolerances(caster, shade);
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
