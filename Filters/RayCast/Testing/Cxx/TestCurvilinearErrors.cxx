// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Bad input gets a clear error naming the problem, never a crash or a silent image.
#include "CurvilinearTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkUnsignedCharArray.h"

using namespace curvilinear_test;

namespace
{
bool Fails(vtkCurvilinearRayCaster* caster, const std::string& expected)
{
  const bool rendered = caster->Render();
  const std::string message = caster->GetErrorMessage();
  std::cout << "error: " << message << "\n";
  return Expect(!rendered && message.find(expected) != std::string::npos,
    "expected an error mentioning '" + expected + "', got '" + message + "'");
}

vtkSmartPointer<vtkStructuredGrid> Box(int nx, int ny, int nz)
{
  auto grid = MakeGrid(nx, ny, nz,
    [](int i, int j, int k) {
      return Point{ 1.0 * i, 1.0 * j, 1.0 * k };
    });
  AddPointField(grid, "f", [](const Point& p) { return p[0]; });
  return grid;
}
} // namespace

int TestCurvilinearErrors(int, char*[])
{
  bool ok = true;
  vtkNew<vtkCurvilinearRayCaster> caster;
  // The errors are expected: observe them instead of printing them.
  vtkNew<vtkCallbackCommand> swallow;
  caster->AddObserver(vtkCommand::ErrorEvent, swallow);
  ok &= Fails(caster, "no input grid");
  auto grid = Box(4, 4, 4);
  caster->SetInputData(grid);
  ok &= Fails(caster, "no volume property");
  auto property = MakeProperty({ { 0, 1, 1, 1 }, { 3, 1, 1, 1 } }, { { 0, 0.5 }, { 3, 0.5 } }, 1.0);
  caster->SetVolumeProperty(property);
  ok &= Fails(caster, "no camera");
  auto camera = MakeCamera({ 1.5, 1.5, 10 }, { 1.5, 1.5, 0 }, { 0, 1, 0 }, 30.0);
  caster->SetCamera(camera);
  ok &= Expect(caster->Render(), "a valid setup renders");

  caster->SetArrayName("missing");
  ok &= Fails(caster, "no point array named 'missing'");
  caster->SetArrayName("f");
  caster->SetArrayAssociation(vtkDataObject::FIELD_ASSOCIATION_CELLS);
  ok &= Fails(caster, "check the association");
  caster->SetArrayAssociation(vtkDataObject::FIELD_ASSOCIATION_POINTS);
  caster->SetArrayComponent(2);
  ok &= Fails(caster, "component 2 does not exist");
  caster->SetArrayComponent(0);

  vtkNew<vtkFloatArray> shortArray;
  shortArray->SetName("short");
  shortArray->SetNumberOfTuples(10);
  grid->GetPointData()->AddArray(shortArray);
  caster->SetArrayName("short");
  ok &= Fails(caster, "has 10 tuples but the grid has 64 points");
  caster->SetArrayName("f");

  auto flat = Box(4, 4, 1);
  caster->SetInputData(flat);
  ok &= Fails(caster, "at least 2 points along each index axis");
  auto broken = Box(4, 4, 4);
  broken->GetPoints()->SetPoint(21, 1.0, std::nan(""), 1.0);
  caster->SetInputData(broken);
  ok &= Fails(caster, "grid point 21 (i=1, j=1, k=1) has a non-finite coordinate");
  caster->SetInputData(grid);

  caster->SetImageSize(0, 10);
  ok &= Fails(caster, "image size 0 x 10 is out of range");
  caster->SetImageSize(100000, 10);
  ok &= Fails(caster, "out of range");
  caster->SetImageSize(16, 16);
  property->SetScalarOpacityUnitDistance(0.0);
  ok &= Fails(caster, "unit distance must be positive");
  property->SetScalarOpacityUnitDistance(1.0);
  camera->SetFocalPoint(camera->GetPosition());
  ok &= Fails(caster, "does not define a view");
  camera->SetFocalPoint(1.5, 1.5, 0.0);
  vtkNew<vtkFloatArray> depths;
  depths->SetNumberOfValues(3);
  caster->SetRayEndDistances(depths);
  ok &= Fails(caster, "ray end distances have 3 values");
  caster->SetRayEndDistances(nullptr);
  caster->SetSampleDistance(1e-7);
  ok &= Fails(caster, "sample distance 0.000000 is too small for this grid");
  caster->SetSampleDistance(0.0);
  vtkNew<vtkUnsignedCharArray> ghosts;
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  ghosts->SetNumberOfValues(5);
  ghosts->Fill(0);
  auto ghosted = Box(4, 4, 4);
  ghosted->GetCellData()->AddArray(ghosts);
  caster->SetInputData(ghosted);
  ok &= Fails(caster, "the cell array 'vtkGhostType' has 5 values but the grid has 27 cells");
  caster->SetInputData(grid);
  ok &= Expect(caster->Render(), "the caster recovers after errors");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
