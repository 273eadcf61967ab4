// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Reduced resolution while interacting. With the render window asking for 30 frames per
// second (as an interactor does while the camera is dragged), the mapper must cast fewer
// rays (image sample distance > 1) and take less time than a full-resolution frame; a
// still render (desired update rate 0.0001, the interactor's still rate) must go back to
// one ray per pixel. With AutoAdjustSampleDistances off, ImageSampleDistance is obeyed.
// A frame in which nothing changed must reuse the caster's previous image (the mapper
// must not touch the caster's camera, lights or ray ends when they did not change).
#include "CurvilinearMapperTestUtilities.h"

int TestCurvilinearVolumeMapperInteractive(int argc, char* argv[])
{
  using namespace mapper_test;
  View view;
  if (!view.SetupExample(argc, argv))
  {
    return EXIT_FAILURE;
  }
  vtkCurvilinearVolumeMapper* mapper = view.Mapper;
  vtkCamera* camera = view.Renderer->GetActiveCamera();
  Checks check;
  auto frame = [&](const char* label)
  {
    camera->Azimuth(1.0); // a new view each frame, as while interacting
    view.Renderer->ResetCameraClippingRange();
    view.Window->Render();
    std::printf("%-12s allocated %8.4f s: image sample distance %5.2f, %3d x %3d rays, %.4f s\n",
      label, view.Volume->GetAllocatedRenderTime(), mapper->GetLastImageSampleDistance(),
      mapper->GetLastImageSize()[0], mapper->GetLastImageSize()[1], mapper->GetTimeToDraw());
  };

  // Still renders: full resolution. The first frame also builds the grid's structures,
  // so the time of the second one is the reference.
  view.Window->SetDesiredUpdateRate(0.0001);
  frame("still");
  frame("still");
  const double stillTime = mapper->GetTimeToDraw();
  check(mapper->GetLastImageSampleDistance() == 1.0f, "still render at image sample distance 1");
  check(mapper->GetLastImageSize()[0] == WindowSize && mapper->GetLastImageSize()[1] == WindowSize,
    "still render casts one ray per pixel");

  // Nothing changed: the caster returns its previous image.
  view.Window->Render();
  check(mapper->GetRayCaster()->GetStatistics().Cached, "an unchanged frame reuses the image");
  std::printf("unchanged frame: %.4f s (cached: %s)\n", mapper->GetTimeToDraw(),
    mapper->GetRayCaster()->GetStatistics().Cached ? "yes" : "no");

  // Interactive renders: the sample distance adapts to the allocated time.
  view.Window->SetDesiredUpdateRate(30.0);
  double interactiveTime = 0.0;
  float interactiveDistance = 0.0f;
  for (int f = 0; f < 6; ++f)
  {
    frame("interactive");
    interactiveTime = mapper->GetTimeToDraw();
    interactiveDistance = mapper->GetLastImageSampleDistance();
  }
  check(view.Volume->GetAllocatedRenderTime() < 1.0, "the volume gets less than a second");
  check(interactiveDistance > 1.0f, "interactive render at image sample distance > 1");
  check(mapper->GetLastImageSize()[0] < WindowSize, "interactive render casts fewer rays");
  check(interactiveTime < 0.7 * stillTime, "interactive render is faster");
  std::printf("full resolution %.4f s, reduced (distance %.2f) %.4f s: %.1f times faster\n",
    stillTime, interactiveDistance, interactiveTime, stillTime / std::max(interactiveTime, 1e-9));

  // Back to still: full resolution again.
  view.Window->SetDesiredUpdateRate(0.0001);
  frame("still again");
  check(mapper->GetLastImageSampleDistance() == 1.0f && mapper->GetLastImageSize()[0] == WindowSize,
    "still render after interaction is back to full resolution");

  // Without automatic adjustment the image sample distance is what was set.
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetImageSampleDistance(2.0f);
  view.Window->SetDesiredUpdateRate(30.0);
  frame("fixed 2");
  check(
    mapper->GetLastImageSampleDistance() == 2.0f && mapper->GetLastImageSize()[0] == WindowSize / 2,
    "AutoAdjustSampleDistances off obeys ImageSampleDistance");
  return check.Ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
