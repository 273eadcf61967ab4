// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Errors and array selection. Whatever is wrong (no input, unknown array, a component
// the array does not have, a grid too thin to hold a volume) the mapper reports it with
// vtkErrorMacro once per distinct message, draws nothing and does not crash; a good frame
// clears the last message, so the same mistake made again is reported again. Arrays are
// selected as in VTK's volume mappers: by name or by id, point or cell data, with a
// component or the magnitude of a multi-component array.
#include "CurvilinearMapperTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointDataToCellData.h"
#include "vtkPoints.h"

namespace
{
struct ErrorLog
{
  int Count = 0;
  std::string Last;
};

void OnError(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* log = static_cast<ErrorLog*>(clientData);
  ++log->Count;
  // Keep the message itself: "ERROR: In file, line n\nclass (address): message\n\n".
  std::string text = callData ? static_cast<const char*>(callData) : "";
  while (!text.empty() && text.back() == '\n')
  {
    text.pop_back();
  }
  const std::size_t line = text.rfind('\n');
  log->Last = line == std::string::npos ? text : text.substr(line + 1);
}
} // namespace

int TestCurvilinearVolumeMapperErrors(int argc, char* argv[])
{
  using namespace mapper_test;
  View view;
  if (!view.SetupExample(argc, argv))
  {
    return EXIT_FAILURE;
  }
  vtkCurvilinearScene* scene = view.Scene;
  vtkStructuredGrid* grid = view.Grid;
  vtkCurvilinearVolumeMapper* mapper = view.Mapper;
  ErrorLog log;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback(OnError);
  observer->SetClientData(&log);
  mapper->AddObserver(vtkCommand::ErrorEvent, observer);

  bool ok = true;
  auto expect = [&](int count, const char* containing, const char* what)
  {
    const bool good =
      log.Count == count && (!containing || log.Last.find(containing) != std::string::npos);
    std::printf("%-58s errors %d (expected %d)%s%s\n", what, log.Count, count,
      log.Last.empty() ? "" : ", last: ", log.Last.empty() ? "" : log.Last.c_str());
    if (!good)
    {
      std::cerr << "FAILED: " << what << "\n";
      ok = false;
    }
  };
  auto render = [&](int times)
  {
    for (int t = 0; t < times; ++t)
    {
      view.Window->Render();
    }
  };
  auto image = [&]() { return ReadWindow(view.Window); };
  auto showsPlume = [&](const std::vector<float>& rgb)
  {
    const double* background = scene->GetBackground();
    long long covered = 0;
    for (std::size_t p = 0; p < rgb.size() / 3; ++p)
    {
      covered += std::fabs(rgb[3 * p + 2] - background[2]) > 10.0 / 255.0 ? 1 : 0;
    }
    return covered > 2000;
  };

  // A good frame first.
  render(1);
  const std::vector<float> byName = image();
  expect(0, nullptr, "array 'conc' by name");
  if (!showsPlume(byName))
  {
    std::cerr << "FAILED: the plume is not visible\n";
    ok = false;
  }

  // Unknown array: one message however many frames.
  mapper->SelectScalarArray("no such array");
  render(3);
  expect(1, "no such array", "unknown array, three frames");
  if (showsPlume(image()))
  {
    std::cerr << "FAILED: a frame that cannot be rendered still shows the volume\n";
    ok = false;
  }

  // A component the array does not have: a new message, from the caster.
  mapper->SelectScalarArray("conc");
  mapper->SetArrayComponent(3);
  render(3);
  expect(2, "component", "component 3 of a 1-component array, three frames");

  // Fixed: no message, the plume is back.
  mapper->SetArrayComponent(0);
  render(2);
  expect(2, nullptr, "fixed again");
  const Difference same = Compare(image(), byName, 0.0);
  if (same.Over > 0)
  {
    std::cerr << "FAILED: after the errors the image differs from the first one\n";
    ok = false;
  }

  // The same mistake after a good frame is reported again.
  mapper->SetArrayComponent(3);
  render(2);
  expect(3, "component", "the same mistake after a good frame");
  mapper->SetArrayComponent(0);

  // By id: the same image as by name.
  int concId = -1;
  grid->GetPointData()->GetAbstractArray("conc", concId);
  mapper->SelectScalarArray(concId);
  render(1);
  expect(3, nullptr, "array 'conc' by id");
  if (Compare(image(), byName, 0.0).Over > 0)
  {
    std::cerr << "FAILED: selecting by id renders differently from selecting by name\n";
    ok = false;
  }

  // Components and magnitude of the 3-component "wind".
  mapper->SelectScalarArray("wind");
  vtkNew<vtkVolumeProperty> windProperty;
  windProperty->DeepCopy(scene->GetVolumeProperty());
  windProperty->GetScalarOpacity()->RemoveAllPoints();
  windProperty->GetScalarOpacity()->AddPoint(0.0, 0.0);
  windProperty->GetScalarOpacity()->AddPoint(8.0, 0.05);
  windProperty->GetRGBTransferFunction()->RemoveAllPoints();
  windProperty->GetRGBTransferFunction()->AddRGBPoint(0.0, 0.1, 0.1, 0.8);
  windProperty->GetRGBTransferFunction()->AddRGBPoint(8.0, 1.0, 0.9, 0.2);
  view.Volume->SetProperty(windProperty);
  mapper->SetArrayComponent(0);
  render(1);
  const std::vector<float> windX = image();
  mapper->SetArrayComponent(-1);
  render(1);
  const std::vector<float> windMagnitude = image();
  mapper->SetArrayComponent(2);
  render(1);
  const std::vector<float> windZ = image();
  expect(3, nullptr, "'wind' component 0, magnitude, component 2");
  if (Compare(windX, windZ, 1.0 / 255.0).Over == 0 || !showsPlume(windMagnitude))
  {
    std::cerr << "FAILED: the component of a multi-component array is not used\n";
    ok = false;
  }
  view.Volume->SetProperty(scene->GetVolumeProperty());
  mapper->SetArrayComponent(0);

  // Cell data.
  vtkNew<vtkPointDataToCellData> toCells;
  toCells->SetInputData(grid);
  toCells->Update();
  mapper->SetInputConnection(toCells->GetOutputPort());
  mapper->SetScalarModeToUseCellFieldData();
  mapper->SelectScalarArray("conc");
  render(1);
  expect(3, nullptr, "cell array 'conc' through a pipeline connection");
  if (!showsPlume(image()))
  {
    std::cerr << "FAILED: cell data is not rendered\n";
    ok = false;
  }

  // A grid one layer thick holds no volume: the caster's message, once.
  vtkNew<vtkStructuredGrid> thin;
  thin->SetDimensions(20, 20, 1);
  vtkNew<vtkPoints> thinPoints;
  vtkNew<vtkFloatArray> thinValues;
  thinValues->SetName("conc");
  for (int j = 0; j < 20; ++j)
  {
    for (int i = 0; i < 20; ++i)
    {
      thinPoints->InsertNextPoint(300.0 * i, 200.0 * j, 500.0);
      thinValues->InsertNextValue(0.5f);
    }
  }
  thin->SetPoints(thinPoints);
  thin->GetPointData()->AddArray(thinValues);
  mapper->SetInputData(thin);
  mapper->SetScalarModeToUsePointFieldData();
  render(2);
  expect(4, "at least 2 points", "grid with one layer of points");

  // No input at all: the renderer culls a volume without bounds, so nothing is drawn and
  // nothing is said; asked to render anyway, the mapper says why it cannot.
  mapper->SetInputData(nullptr);
  render(2);
  expect(4, nullptr, "no input, culled by the renderer");
  mapper->Render(view.Renderer, view.Volume);
  mapper->Render(view.Renderer, view.Volume);
  expect(5, "no input", "no input, rendered directly twice");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
