// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Fuzz targets for grid files read by vtkCurvilinearGridFileReader: the bytes are written
// to a temporary file and read. CURVILINEAR_FUZZ_FORMAT selects the target:
//   1  fuzz_grid_vts     VTK XML structured grid (.vts)
//   2  fuzz_grid_legacy  legacy VTK structured grid (.vtk)
//   3  fuzz_grid_plot3d  PLOT3D: byte 0 says whether there is a solution file and which
//                        function to compute, bytes 1-2 where the geometry file ends; the
//                        rest is geometry then solution
// A file that reads must give a grid whose points match its dimensions, and it is then
// rendered (first point array, or first cell array) into a small image that is checked
// like every other render. A bad file must give a message naming the file, never a crash
// or a hang.
#include "FuzzCommon.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCurvilinearGridFileReader.h"

#include <algorithm>

#ifndef CURVILINEAR_FUZZ_FORMAT
#error "define CURVILINEAR_FUZZ_FORMAT to 1 (.vts), 2 (.vtk) or 3 (PLOT3D)"
#endif

using namespace curvilinear_fuzz;

namespace
{
/// Hands the file(s) to the reader.
void Prepare(Bytes& in, vtkCurvilinearGridFileReader* reader)
{
  const std::string& folder = TemporaryFolder();
#if CURVILINEAR_FUZZ_FORMAT == 1
  WriteFile(folder + "/input.vts", in.Rest());
  reader->SetFileName(folder + "/input.vts");
#elif CURVILINEAR_FUZZ_FORMAT == 2
  WriteFile(folder + "/input.vtk", in.Rest());
  reader->SetFileName(folder + "/input.vtk");
#else
  static const int functions[] = { 100, 110, 111, 112, 113, 120, 130, 140, 144, 153, 163, 170, 184,
    200, 201, 202, 210, 211, 212, 0, -1, 999 };
  const int mode = in.Byte();
  const size_t split = in.Byte() | (static_cast<size_t>(in.Byte()) << 8);
  const std::string rest = in.Rest();
  const std::string xyz = rest.substr(0, std::min(split, rest.size()));
  WriteFile(folder + "/input.xyz", xyz);
  const bool solution = mode & 1;
  if (solution)
  {
    WriteFile(folder + "/input.q", rest.substr(xyz.size()));
  }
  const int function = functions[(mode >> 1) % (sizeof(functions) / sizeof(functions[0]))];
  reader->SetPlot3DFiles(
    folder + "/input.xyz", solution ? folder + "/input.q" : std::string(), function);
#endif
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  QuietVTK();
  Bytes in(data, size);
  vtkNew<vtkCurvilinearGridFileReader> reader;
  Prepare(in, reader);
  if (!reader->Read())
  {
    vtkStructuredGrid* empty = reader->GetOutput();
    if (reader->GetErrorMessage().empty() || empty->GetNumberOfPoints() != 0 ||
      empty->GetNumberOfCells() != 0)
    {
      Violation("a failed read must give a message and an empty grid");
    }
    // A clear error names the file it is about.
    if (reader->GetErrorMessage().find(TemporaryFolder() + "/input.") == std::string::npos)
    {
      Violation("the error does not name the file: " + reader->GetErrorMessage());
    }
    return 0;
  }
  vtkStructuredGrid* grid = reader->GetOutput();
  int dims[3];
  grid->GetDimensions(dims);
  if (!grid->GetPoints() ||
    grid->GetNumberOfPoints() != static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2])
  {
    Violation("the reader returned a grid whose points do not match its dimensions");
  }

  vtkNew<vtkCurvilinearRayCaster> caster;
  vtkNew<vtkCallbackCommand> ignore; // errors are expected; the checks read GetErrorMessage()
  caster->AddObserver(vtkCommand::ErrorEvent, ignore);
  caster->SetInputData(grid);
  const bool cells = grid->GetPointData()->GetNumberOfArrays() == 0;
  vtkDataSetAttributes* attributes =
    cells ? static_cast<vtkDataSetAttributes*>(grid->GetCellData()) : grid->GetPointData();
  const char* name = attributes->GetNumberOfArrays() > 0 ? attributes->GetArrayName(0) : nullptr;
  caster->SetArrayName(name ? name : "");
  caster->SetArrayAssociation(
    cells ? vtkDataObject::FIELD_ASSOCIATION_CELLS : vtkDataObject::FIELD_ASSOCIATION_POINTS);
  // Colour and opacity over the array's range (when it has a finite one), a camera that
  // sees the whole grid (when its bounds are finite).
  double range[2] = { 0.0, 1.0 };
  if (vtkDataArray* array = name ? attributes->GetArray(name) : nullptr)
  {
    array->GetRange(range, 0);
  }
  if (!(std::isfinite(range[0]) && std::isfinite(range[1]) && range[0] < range[1]))
  {
    range[0] = 0.0;
    range[1] = 1.0;
  }
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(range[0], 0.0, 0.0, 1.0);
  color->AddRGBPoint(range[1], 1.0, 0.0, 0.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(range[0], 0.1);
  opacity->AddPoint(range[1], 0.9);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  caster->SetVolumeProperty(property);
  auto camera = MakeTestCamera();
  double bounds[6];
  grid->GetBounds(bounds);
  bool finite = true;
  for (double b : bounds)
  {
    finite = finite && std::isfinite(b);
  }
  if (finite)
  {
    const double center[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
      0.5 * (bounds[4] + bounds[5]) };
    const double extent =
      std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4], 1e-30 });
    camera->SetFocalPoint(center);
    camera->SetPosition(
      center[0] + 2.0 * extent, center[1] - 1.5 * extent, center[2] + 1.2 * extent);
  }
  caster->SetCamera(camera);
  caster->SetImageSize(8, 6);
  RenderAndCheck(caster, true);
  return 0;
}
