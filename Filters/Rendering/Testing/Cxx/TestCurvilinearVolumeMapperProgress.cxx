// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Progress and abort through the mapper, as ParaView uses them: a still frame must report
// its progress as ProgressEvents of the mapper (at least ten, rising from 0 to 1), and a
// render window that answers its abort check with "abort" must stop the frame early,
// without an error message, and draw nothing; the next frame must render again.
#include "CurvilinearMapperTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"

#include <vector>

int TestCurvilinearVolumeMapperProgress(int argc, char* argv[])
{
  using namespace mapper_test;
  View view;
  if (!view.SetupExample(argc, argv))
  {
    return EXIT_FAILURE;
  }
  vtkCurvilinearVolumeMapper* mapper = view.Mapper;
  Checks check;

  std::vector<double> fractions;
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(&fractions);
  progress->SetCallback([](vtkObject*, unsigned long, void* client, void* data)
    { static_cast<std::vector<double>*>(client)->push_back(*static_cast<double*>(data)); });
  mapper->AddObserver(vtkCommand::ProgressEvent, progress);
  view.Window->Render();
  std::printf("still frame: %zu progress events, last %.3f\n", fractions.size(),
    fractions.empty() ? -1.0 : fractions.back());
  check(fractions.size() >= 10, "at least ten progress events per frame");
  check(!fractions.empty() && fractions.front() == 0.0 && fractions.back() == 1.0,
    "progress goes from 0 to 1");
  bool rising = true;
  for (std::size_t k = 1; k < fractions.size(); ++k)
  {
    rising = rising && fractions[k] >= fractions[k - 1];
  }
  check(rising, "progress never goes back");
  const long long fullRays = mapper->GetRayCaster()->GetStatistics().Rays;

  // The window answers every abort check with "abort".
  int checks = 0;
  vtkNew<vtkCallbackCommand> abortCheck;
  abortCheck->SetClientData(&checks);
  abortCheck->SetCallback(
    [](vtkObject* caller, unsigned long, void* client, void*)
    {
      ++*static_cast<int*>(client);
      static_cast<vtkRenderWindow*>(caller)->SetAbortRender(1);
    });
  const unsigned long abortTag = view.Window->AddObserver(vtkCommand::AbortCheckEvent, abortCheck);
  fractions.clear();
  view.Renderer->GetActiveCamera()->Azimuth(10.0);
  view.Renderer->ResetCameraClippingRange();
  int errorCount = 0;
  vtkNew<vtkCallbackCommand> errors;
  errors->SetClientData(&errorCount);
  errors->SetCallback(
    [](vtkObject*, unsigned long, void* client, void*) { ++*static_cast<int*>(client); });
  mapper->AddObserver(vtkCommand::ErrorEvent, errors);
  view.Window->Render();
  std::printf("aborted frame: %d abort checks, %zu progress events, last %.3f, errors %d\n", checks,
    fractions.size(), fractions.empty() ? -1.0 : fractions.back(), errorCount);
  check(checks >= 1, "the mapper asks the window whether to abort");
  check(!fractions.empty() && fractions.back() < 1.0, "the aborted frame stops early");
  check(errorCount == 0, "an abort asked for is not an error");

  // Without the abort request the next frame renders in full again.
  view.Window->RemoveObserver(abortTag);
  view.Window->SetAbortRender(0);
  fractions.clear();
  view.Renderer->GetActiveCamera()->Azimuth(10.0);
  view.Renderer->ResetCameraClippingRange();
  view.Window->Render();
  check(!fractions.empty() && fractions.back() == 1.0, "the next frame renders in full");
  check(mapper->GetRayCaster()->GetStatistics().Rays == fullRays, "the next frame casts every ray");
  return check.Ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
