// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// cvbench: speed against error of the curvilinear ray caster on the example scene.
//
//   cvbench [--sizes 128,256,512] [--frames N] [--table-4-1] [--reference-factor F]
//
// For each image size and locator strategy: the first frame's time (acceleration
// structures included), the median time of later frames over a camera orbit, samples
// per frame, and the error of the orbit's first frame against a converged reference
// render (the same scene with a step F times smaller, no early termination); plus memory.
// --table-4-1 re-measures the report's Table 4.1: exhaustive nearest-point search, small
// fixed step with search range 1, and heuristic widening, at 32 x 32, 64 x 64, 128 x 128.
// A benchmark, not a test: it prints figures and asserts nothing. Ratios between rows are
// meaningful; absolute times on a shared machine are not.
#include "vtkCurvilinearRayCaster.h"
#include "vtkCurvilinearSystem.h"
#include "vtkTerrainPlumeSource.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSMPTools.h"
#include "vtkStructuredGrid.h"
#include "vtkTimerLog.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <sstream>
#include <string>
#include <vector>

namespace
{
struct Error
{
  double Rmse, Largest, Psnr;
};

Error Compare(const std::vector<float>& image, const std::vector<float>& reference)
{
  double sum = 0.0, largest = 0.0;
  for (std::size_t n = 0; n < image.size(); ++n)
  {
    const double d = static_cast<double>(image[n]) - reference[n];
    sum += d * d;
    largest = std::max(largest, std::fabs(d));
  }
  const double rmse = std::sqrt(sum / image.size());
  return { rmse, largest, rmse > 0 ? 20.0 * std::log10(1.0 / rmse) : HUGE_VAL };
}

std::vector<float> Copy(vtkFloatArray* image)
{
  return std::vector<float>(
    image->GetPointer(0), image->GetPointer(0) + image->GetNumberOfValues());
}

/// The example scene of Data/terrain_plume.json.
void SetUpScene(vtkCamera* camera, vtkVolumeProperty* property)
{
  camera->SetPosition(-2600.0, -5200.0, 4600.0);
  camera->SetFocalPoint(3300.0, 2300.0, 350.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(30.0);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.1, 0.2, 0.7);
  color->AddRGBPoint(0.1, 0.0, 0.6, 0.9);
  color->AddRGBPoint(0.35, 0.3, 0.9, 0.3);
  color->AddRGBPoint(0.6, 1.0, 0.85, 0.1);
  color->AddRGBPoint(1.0, 0.9, 0.15, 0.05);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.02, 0.0);
  opacity->AddPoint(0.15, 0.15);
  opacity->AddPoint(0.5, 0.4);
  opacity->AddPoint(1.0, 0.8);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(100.0);
  property->SetAmbient(0.2);
  property->SetDiffuse(0.7);
  property->SetSpecular(0.1);
  property->SetSpecularPower(10.0);
}

const char* LocatorName(int strategy)
{
  switch (strategy)
  {
    case vtkCurvilinearRayCaster::CELL_WALK:
      return "cell walk";
    case vtkCurvilinearRayCaster::NEAREST_POINT_HEURISTIC:
      return "heuristic widening";
    case vtkCurvilinearRayCaster::NEAREST_POINT_FIXED_STEP:
      return "fixed step, range 1";
    default:
      return "exhaustive search";
  }
}

struct Measurement
{
  double First = 0.0, Median = 0.0, Step = 0.0;
  long long Samples = 0;
  Error Accuracy{ 0, 0, 0 };
};

/// Renders `frames` orbit frames with a fresh caster; the first one also builds the grid
/// structures.
Measurement Measure(vtkStructuredGrid* grid, vtkVolumeProperty* property, int size, int strategy,
  int frames, const std::vector<float>* reference)
{
  vtkNew<vtkCamera> camera;
  vtkNew<vtkVolumeProperty> unused;
  SetUpScene(camera, unused);
  vtkNew<vtkCurvilinearRayCaster> caster;
  caster->SetInputData(grid);
  caster->SetArrayName("conc");
  caster->SetVolumeProperty(property);
  caster->SetCamera(camera);
  caster->SetImageSize(size, size);
  caster->SetLocatorStrategy(strategy);
  Measurement m;
  std::vector<double> times;
  for (int frame = 0; frame < frames; ++frame)
  {
    if (frame > 0)
    {
      camera->Azimuth(360.0 / frames);
    }
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    if (!caster->Render())
    {
      std::fprintf(stderr, "cvbench: %s\n", caster->GetErrorMessage().c_str());
      std::exit(1);
    }
    timer->StopTimer();
    if (frame == 0)
    {
      m.First = timer->GetElapsedTime();
      m.Samples = caster->GetStatistics().Samples;
      m.Step = caster->GetEffectiveSampleDistance();
      if (reference)
      {
        m.Accuracy = Compare(Copy(caster->GetImage()), *reference);
      }
    }
    else
    {
      times.push_back(timer->GetElapsedTime());
    }
  }
  if (times.empty())
  {
    times.push_back(m.First);
  }
  std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
  m.Median = times[times.size() / 2];
  return m;
}

std::vector<float> Reference(
  vtkStructuredGrid* grid, vtkVolumeProperty* property, int size, double factor, double& step)
{
  vtkNew<vtkCamera> camera;
  vtkNew<vtkVolumeProperty> unused;
  SetUpScene(camera, unused);
  vtkNew<vtkCurvilinearRayCaster> caster;
  caster->SetInputData(grid);
  caster->SetArrayName("conc");
  caster->SetVolumeProperty(property);
  caster->SetCamera(camera);
  caster->SetImageSize(size, size);
  caster->Render();
  step = caster->GetEffectiveSampleDistance() / factor;
  caster->SetSampleDistance(step);
  caster->SetEarlyTerminationThreshold(1.0);
  caster->Render();
  return Copy(caster->GetImage());
}
} // namespace

int main(int argc, char* argv[])
{
  std::vector<int> sizes = { 128, 256, 512 };
  int frames = 9;
  bool table41 = false;
  double factor = 16.0;
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if (arg == "--sizes" && a + 1 < argc)
    {
      sizes.clear();
      std::stringstream list(argv[++a]);
      for (std::string item; std::getline(list, item, ',');)
      {
        sizes.push_back(std::atoi(item.c_str()));
      }
    }
    else if (arg == "--frames" && a + 1 < argc)
    {
      frames = std::max(1, std::atoi(argv[++a]));
    }
    else if (arg == "--reference-factor" && a + 1 < argc)
    {
      factor = std::max(2.0, std::atof(argv[++a]));
    }
    else if (arg == "--table-4-1")
    {
      table41 = true;
    }
    else
    {
      std::fprintf(stderr,
        "usage: cvbench [--sizes 128,256,512] [--frames N] [--table-4-1] "
        "[--reference-factor F]\n");
      return 1;
    }
  }
  const std::string backend = vtkCurvilinearSystem::UseThreadedBackend();
  vtkSMPTools::Initialize();
  vtkNew<vtkTerrainPlumeSource> source;
  source->Update();
  vtkStructuredGrid* grid = source->GetOutput();
  const int* dims = source->GetDimensions();
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof(date), "%Y-%m-%d", std::localtime(&now));
  std::printf("cvbench %s: example scene %d x %d x %d points (%.2f MB), %d threads (%s)\n", date,
    dims[0], dims[1], dims[2], grid->GetActualMemorySize() / 1024.0,
    vtkSMPTools::GetEstimatedNumberOfThreads(), backend.c_str());
  std::printf(
    "error against the same scene with a %g times smaller step, no early termination\n"
    "(RMSE and max in 1/255 of premultiplied RGBA; median frame over a %d-frame orbit)\n\n",
    factor, frames);

  for (bool shade : { false, true })
  {
    vtkNew<vtkCamera> unusedCamera;
    vtkNew<vtkVolumeProperty> property;
    SetUpScene(unusedCamera, property);
    property->SetShade(shade);
    std::printf("%s\n", shade ? "shaded" : "unshaded");
    std::printf("  %-9s %-20s %8s %10s %10s %10s %9s %8s %8s\n", "size", "locator", "step",
      "first ms", "frame ms", "samples", "RMSE", "max", "PSNR dB");
    for (int size : sizes)
    {
      double referenceStep;
      const std::vector<float> reference = Reference(grid, property, size, factor, referenceStep);
      for (int strategy :
        { vtkCurvilinearRayCaster::CELL_WALK, vtkCurvilinearRayCaster::NEAREST_POINT_HEURISTIC,
          vtkCurvilinearRayCaster::NEAREST_POINT_FIXED_STEP })
      {
        const Measurement m = Measure(grid, property, size, strategy, frames, &reference);
        std::printf("  %4dx%-4d %-20s %8.2f %10.1f %10.1f %10lld %9.3f %8.2f %8.1f\n", size, size,
          LocatorName(strategy), m.Step, 1000.0 * m.First, 1000.0 * m.Median, m.Samples,
          255.0 * m.Accuracy.Rmse, 255.0 * m.Accuracy.Largest, m.Accuracy.Psnr);
      }
    }
    std::printf("\n");
  }

  vtkNew<vtkCurvilinearRayCaster> probe;
  probe->SetInputData(grid);
  probe->SetArrayName("conc");
  vtkNew<vtkCamera> camera;
  vtkNew<vtkVolumeProperty> property;
  SetUpScene(camera, property);
  probe->SetVolumeProperty(property);
  probe->SetCamera(camera);
  probe->Render();
  std::printf("memory: grid %.0f kB, acceleration structures %.0f kB (%.0f%% of the grid)\n\n",
    grid->GetActualMemorySize() * 1.0, probe->GetStatistics().AccelerationBytes / 1024.0,
    100.0 * probe->GetStatistics().AccelerationBytes / 1024.0 / grid->GetActualMemorySize());

  if (table41)
  {
    std::printf("Table 4.1 re-measured (unshaded, one frame each; the report: 61 s for 128 x 128\n"
                "with heuristic widening on one vector processor)\n");
    std::printf("  %-9s %-20s %12s %12s\n", "size", "locator", "time s", "grid points compared");
    vtkNew<vtkVolumeProperty> unshaded;
    SetUpScene(camera, unshaded);
    for (int size : { 32, 64, 128 })
    {
      for (int strategy :
        { vtkCurvilinearRayCaster::EXHAUSTIVE, vtkCurvilinearRayCaster::NEAREST_POINT_FIXED_STEP,
          vtkCurvilinearRayCaster::NEAREST_POINT_HEURISTIC, vtkCurvilinearRayCaster::CELL_WALK })
      {
        vtkNew<vtkCurvilinearRayCaster> caster;
        caster->SetInputData(grid);
        caster->SetArrayName("conc");
        caster->SetVolumeProperty(unshaded);
        caster->SetCamera(camera);
        caster->SetImageSize(size, size);
        caster->SetLocatorStrategy(strategy);
        vtkNew<vtkTimerLog> timer;
        timer->StartTimer();
        caster->Render();
        timer->StopTimer();
        std::printf("  %4dx%-4d %-20s %12.3f %12lld\n", size, size, LocatorName(strategy),
          timer->GetElapsedTime(), caster->GetStatistics().PointsCompared);
      }
    }
  }
  return 0;
}
