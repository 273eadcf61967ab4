// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// cvrender: renders a scene file (Docs/scene-format.md) with the curvilinear ray caster.
//
//   cvrender SCENE.json [--png OUT.png] [--raw OUT.npy] [--stats OUT.json] [--threads N]
//            [--sample-distance D] [--locator walk|heuristic|fixed-step|exhaustive]
//            [--early-termination T] [--blend composite|maximum|minimum] [--no-skipping]
//            [--tolerance E] [--error-image OUT.npy]
//
// Needs no display. Any problem with the scene, the grid or the options is one message
// on stderr and exit status 1.
#include "CurvilinearSceneCaster.h"
#include "vtkCurvilinearImageWriter.h"
#include "vtkCurvilinearRayCaster.h"
#include "vtkCurvilinearScene.h"

#include "vtkCurvilinearSystem.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkSMPTools.h"
#include "vtkStringOutputWindow.h"
#include "vtkStructuredGrid.h"
#include "vtkTimerLog.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

namespace
{
int Fail(const std::string& message)
{
  std::cerr << "cvrender: error: " << message << "\n";
  return 1;
}

const char* Usage =
  "usage: cvrender SCENE.json [--png OUT.png] [--raw OUT.npy] [--stats OUT.json]\n"
  "         [--threads N] [--sample-distance D]\n"
  "         [--locator walk|heuristic|fixed-step|exhaustive]\n"
  "         [--early-termination T] [--blend composite|maximum|minimum]\n"
  "         [--no-skipping] [--tolerance E] [--error-image OUT.npy]\n";

bool ParseNumber(const std::string& text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end && *end == '\0' && std::isfinite(value);
}

const std::map<std::string, int> Locators = {
  { "walk", vtkCurvilinearRayCaster::CELL_WALK },
  { "heuristic", vtkCurvilinearRayCaster::NEAREST_POINT_HEURISTIC },
  { "fixed-step", vtkCurvilinearRayCaster::NEAREST_POINT_FIXED_STEP },
  { "exhaustive", vtkCurvilinearRayCaster::EXHAUSTIVE },
};
const std::map<std::string, int> Blends = {
  { "composite", vtkCurvilinearRayCaster::COMPOSITE_BLEND },
  { "maximum", vtkCurvilinearRayCaster::MAXIMUM_INTENSITY_BLEND },
  { "minimum", vtkCurvilinearRayCaster::MINIMUM_INTENSITY_BLEND },
};
/// A number for JSON: null when it is not finite (an unbounded step).
std::string JsonNumber(double value)
{
  std::ostringstream text;
  if (std::isfinite(value))
  {
    text << value;
  }
  else
  {
    text << "null";
  }
  return text.str();
}
} // namespace

int main(int argc, char* argv[])
{
  // VTK's own messages are collected, not printed: failures get one message below.
  vtkNew<vtkStringOutputWindow> quiet;
  vtkOutputWindow::SetInstance(quiet);

  std::string scenePath, pngPath, rawPath, statsPath, errorPath;
  int threads = 0;
  double sampleDistance = -1.0, termination = -1.0, tolerance = -1.0;
  int locator = vtkCurvilinearRayCaster::CELL_WALK, blend = -1;
  bool skipping = true;
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    auto value = [&](std::string& out)
    {
      if (a + 1 >= argc)
      {
        return false;
      }
      out = argv[++a];
      return true;
    };
    std::string text;
    double number;
    if (arg == "--help" || arg == "-h")
    {
      std::cout << Usage;
      return 0;
    }
    else if (arg == "--png" || arg == "--raw" || arg == "--stats" || arg == "--error-image")
    {
      if (!value(text))
      {
        return Fail(arg + " needs a file name");
      }
      (arg == "--png"        ? pngPath
          : arg == "--raw"   ? rawPath
          : arg == "--stats" ? statsPath
                             : errorPath) = text;
    }
    else if (arg == "--tolerance")
    {
      if (!value(text) || !ParseNumber(text, number) || !(number >= 1e-6) || number > 255.0)
      {
        return Fail("--tolerance needs a number from 1e-6 to 255 (in 1/255 of RGBA)");
      }
      tolerance = number;
    }
    else if (arg == "--threads")
    {
      if (!value(text) || !ParseNumber(text, number) || number < 1 || number > 1024 ||
        number != static_cast<int>(number))
      {
        return Fail("--threads needs a whole number from 1 to 1024");
      }
      threads = static_cast<int>(number);
    }
    else if (arg == "--sample-distance")
    {
      if (!value(text) || !ParseNumber(text, number) || !(number > 0.0))
      {
        return Fail("--sample-distance needs a positive number");
      }
      sampleDistance = number;
    }
    else if (arg == "--early-termination")
    {
      if (!value(text) || !ParseNumber(text, number) || number <= 0.0 || number > 1.0)
      {
        return Fail("--early-termination needs a number in (0, 1]");
      }
      termination = number;
    }
    else if (arg == "--locator")
    {
      if (!value(text) || !Locators.count(text))
      {
        return Fail("--locator must be walk, heuristic, fixed-step or exhaustive");
      }
      locator = Locators.at(text);
    }
    else if (arg == "--blend")
    {
      if (!value(text) || !Blends.count(text))
      {
        return Fail("--blend must be composite, maximum or minimum");
      }
      blend = Blends.at(text);
    }
    else if (arg == "--no-skipping")
    {
      skipping = false;
    }
    else if (!arg.empty() && arg[0] == '-')
    {
      return Fail("unknown option '" + arg + "'\n" + Usage);
    }
    else if (scenePath.empty())
    {
      scenePath = arg;
    }
    else
    {
      return Fail("more than one scene file given ('" + scenePath + "', '" + arg + "')");
    }
  }
  if (scenePath.empty())
  {
    return Fail(std::string("no scene file given\n") + Usage);
  }

  const std::string backend = vtkCurvilinearSystem::UseThreadedBackend();
  vtkSMPTools::Initialize(threads);

  vtkNew<vtkTimerLog> total;
  total->StartTimer();
  vtkNew<vtkTimerLog> load;
  load->StartTimer();
  vtkNew<vtkCurvilinearScene> scene;
  if (!scene->ReadFile(scenePath) || !scene->LoadGrid())
  {
    return Fail(scene->GetErrorMessage());
  }
  load->StopTimer();

  vtkNew<vtkCurvilinearRayCaster> caster;
  curvilinear::ConfigureCaster(scene, caster);
  caster->SetLocatorStrategy(locator);
  caster->SetEmptySpaceSkipping(skipping);
  if (sampleDistance > 0.0)
  {
    caster->SetSampleDistance(sampleDistance);
  }
  if (termination > 0.0)
  {
    caster->SetEarlyTerminationThreshold(termination);
  }
  if (tolerance > 0.0)
  {
    caster->SetTolerance(tolerance);
  }
  caster->SetErrorEstimateOutput(!errorPath.empty());
  if (blend >= 0)
  {
    caster->SetBlendMode(blend);
  }
  if (!caster->Render())
  {
    return Fail(caster->GetErrorMessage());
  }
  const auto& stats = caster->GetStatistics();

  vtkNew<vtkCurvilinearImageWriter> writer;
  const int* size = scene->GetImageSize();
  writer->SetImage(caster->GetImage(), size[0], size[1]);
  writer->SetBackground(const_cast<double*>(scene->GetBackground()));
  if ((!pngPath.empty() && !writer->WritePNG(pngPath)) ||
    (!rawPath.empty() && !writer->WriteNPY(rawPath)))
  {
    return Fail(writer->GetErrorMessage());
  }
  if (!errorPath.empty())
  {
    vtkNew<vtkCurvilinearImageWriter> errors;
    errors->SetImage(caster->GetErrorEstimate(), size[0], size[1]);
    if (!errors->WriteNPY(errorPath))
    {
      return Fail(errors->GetErrorMessage());
    }
  }
  total->StopTimer();

  const double loadTime = load->GetElapsedTime(), totalTime = total->GetElapsedTime();
  vtkStructuredGrid* grid = scene->GetGrid();
  if (!statsPath.empty())
  {
    std::ofstream out(statsPath);
    if (!out)
    {
      return Fail("cannot write stats file '" + statsPath + "'");
    }
    out << "{\n"
        << "  \"time_s\": {\"load\": " << loadTime << ", \"prepare\": " << stats.PrepareSeconds
        << ", \"render\": " << stats.RenderSeconds << ", \"total\": " << totalTime << "},\n"
        << "  \"counts\": {\"rays\": " << stats.Rays << ", \"samples\": " << stats.Samples
        << ", \"rays_terminated_early\": " << stats.RaysTerminatedEarly
        << ", \"cells_visited\": " << stats.CellsVisited << ", \"walk_steps\": " << stats.WalkSteps
        << ", \"global_searches\": " << stats.GlobalSearches
        << ", \"points_compared\": " << stats.PointsCompared
        << ", \"boundary_tests\": " << stats.BoundaryTests << ", \"jumps\": " << stats.Jumps
        << ", \"face_tests\": " << stats.FaceTests << ", \"all_face_tests\": " << stats.AllFaceTests
        << ", \"sub_pieces\": " << stats.SubPieces << ", \"evaluations\": " << stats.Evaluations
        << ", \"shaded_samples\": " << stats.ShadedSamples
        << ", \"unlocated_positions\": " << stats.UnlocatedPositions << "},\n"
        << "  \"stage_thread_s\": {";
    for (int k = 0; k < vtkCurvilinearRayCaster::Statistics::NumberOfStages; ++k)
    {
      out << (k ? ", " : "") << "\"" << vtkCurvilinearRayCaster::GetStageName(k)
          << "\": " << stats.StageSeconds[k];
    }
    out << "},\n"
        << "  \"estimated_error\": {\"rmse\": " << stats.EstimatedRMSE
        << ", \"max\": " << stats.EstimatedMaximum << ", \"table\": " << stats.TableError << "},\n"
        << "  \"tolerance\": " << caster->GetTolerance() << ",\n"
        << "  \"termination_threshold\": " << caster->GetEffectiveTerminationThreshold() << ",\n"
        << "  \"image_size\": [" << size[0] << ", " << size[1] << "],\n"
        << "  \"grid_points\": " << grid->GetNumberOfPoints() << ",\n"
        << "  \"grid_bytes\": " << grid->GetActualMemorySize() * 1024 << ",\n"
        << "  \"acceleration_bytes\": " << stats.AccelerationBytes << ",\n"
        << "  \"sample_distance\": " << JsonNumber(caster->GetEffectiveSampleDistance()) << ",\n"
        << "  \"locator\": " << caster->GetLocatorStrategy() << ",\n"
        << "  \"smp_backend\": \"" << backend << "\",\n"
        << "  \"threads\": " << vtkSMPTools::GetEstimatedNumberOfThreads() << "\n"
        << "}\n";
  }
  std::cout << "cvrender: " << size[0] << " x " << size[1] << " in " << 1000.0 * stats.RenderSeconds
            << " ms (prepare " << 1000.0 * stats.PrepareSeconds << " ms, load " << 1000.0 * loadTime
            << " ms, total " << 1000.0 * totalTime << " ms), " << stats.Samples << " samples, "
            << vtkSMPTools::GetEstimatedNumberOfThreads() << " threads (" << backend << ")\n";
  return 0;
}
