// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Long renders report progress (vtkCommand::ProgressEvent with the fraction done, rising
// to 1) and can be aborted from an observer; an aborted frame is not kept, so the next
// render is complete and equals an uninterrupted one. A frame of one very slow ray (so no
// progress event before its end) is aborted from another thread; left alone, that frame
// takes tens of seconds (over ten measured), so it stops only if rays read the flag.
#include "TerrainScene.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCurvilinearSystem.h"

#include <atomic>
#include <chrono>
#include <thread>

using namespace curvilinear_test;

namespace
{
struct Progress
{
  std::vector<double> Fractions;
  double AbortAt = 2.0;
};

void OnProgress(vtkObject* caller, unsigned long, void* clientData, void* callData)
{
  auto* progress = static_cast<Progress*>(clientData);
  const double fraction = *static_cast<double*>(callData);
  progress->Fractions.push_back(fraction);
  if (fraction >= progress->AbortAt)
  {
    static_cast<vtkCurvilinearRayCaster*>(caller)->AbortRenderOn();
  }
}
} // namespace

int TestCurvilinearProgress(int, char*[])
{
  vtkCurvilinearSystem::UseThreadedBackend();
  bool ok = true;
  TerrainScene scene;
  vtkNew<vtkCurvilinearRayCaster> caster;
  // 400 tiles: frames report progress between bands of at least 32 tiles.
  scene.Configure(caster, 320);
  Progress progress;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback(OnProgress);
  observer->SetClientData(&progress);
  caster->AddObserver(vtkCommand::ProgressEvent, observer);

  const std::vector<float> complete = RenderImage(caster);
  bool rising = !progress.Fractions.empty();
  for (std::size_t n = 1; n < progress.Fractions.size(); ++n)
  {
    rising = rising && progress.Fractions[n] > progress.Fractions[n - 1];
  }
  std::cout << progress.Fractions.size() << " progress events, last "
            << (progress.Fractions.empty() ? 0.0 : progress.Fractions.back()) << "\n";
  ok &= Expect(progress.Fractions.size() >= 10 && rising && progress.Fractions.back() == 1.0,
    "progress rises to 1 in at least ten steps");

  progress.Fractions.clear();
  progress.AbortAt = 0.3;
  caster->Modified();
  const bool rendered = caster->Render();
  ok &= Expect(!rendered && caster->GetErrorMessage() == "the render was aborted" &&
      progress.Fractions.back() < 0.5,
    "an observer aborts the render early");
  progress.AbortAt = 2.0;
  double rmse, largest;
  Compare(RenderImage(caster), complete, rmse, largest);
  ok &= Expect(!caster->GetStatistics().Cached && largest == 0.0,
    "the next render is complete, not the aborted one");

  // One ray of a few hundred thousand samples, all taken (no skipping, no opacity), each
  // compared with every one of the grid's 116,513 points.
  vtkNew<vtkCurvilinearRayCaster> slow;
  scene.Configure(slow, 1);
  slow->EmptySpaceSkippingOff();
  slow->SetLocatorStrategy(vtkCurvilinearRayCaster::EXHAUSTIVE);
  slow->SetSampleDistance(scene.Grid->GetLength() / 0.9e6);
  slow->SetVolumeProperty(MakeProperty({ { 0.0, 1.0, 1.0, 1.0 } }, { { 0.0, 0.0 } }, 100.0));
  std::atomic<bool> returned{ false };
  // Keeps asking, as a render clears the flag when it starts.
  std::thread watchdog(
    [&]()
    {
      while (!returned)
      {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        slow->AbortRenderOn();
      }
    });
  const bool slowRendered = slow->Render();
  returned = true;
  watchdog.join();
  ok &= Expect(!slowRendered && slow->GetErrorMessage() == "the render was aborted",
    "another thread aborts a frame of one slow ray: " + slow->GetErrorMessage());
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
