// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: the scene JSON (vtkCurvilinearScene::ReadString). A scene that parses is
// rendered: with the grid it names when that is one of the small files this target
// writes beside it (grid.vts, grid.vtk, grid.xyz + grid.q), otherwise with a built-in
// grid that has point array "f" and cell array "c"; the image is capped at 16 x 16
// pixels so that large, valid sizes stay fast. A scene must give a clear error or a
// correct render, never a crash, a hang or a NaN; a scene accepted must say what was
// read (integers are compared with the JSON itself, so that none is silently truncated).
#include "CurvilinearSceneCaster.h"
#include "FuzzCommon.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCurvilinearScene.h"
#include "vtkStructuredGridWriter.h"
#include "vtkXMLStructuredGridWriter.h"

#include "vtk_nlohmannjson.h"
#include VTK_NLOHMANN_JSON(json.hpp)

#include <algorithm>

using namespace curvilinear_fuzz;

namespace
{
/// PLOT3D single-block binary (no Fortran records, native byte order) of grid.
void WritePlot3D(vtkStructuredGrid* grid, const std::string& xyz, const std::string& q)
{
  int dims[3];
  grid->GetDimensions(dims);
  const vtkIdType points = grid->GetNumberOfPoints();
  std::string geometry(reinterpret_cast<const char*>(dims), sizeof(dims));
  for (int a = 0; a < 3; ++a)
  {
    for (vtkIdType n = 0; n < points; ++n)
    {
      const float x = static_cast<float>(grid->GetPoint(n)[a]);
      geometry.append(reinterpret_cast<const char*>(&x), sizeof(x));
    }
  }
  WriteFile(xyz, geometry);
  std::string solution(reinterpret_cast<const char*>(dims), sizeof(dims));
  const float header[4] = { 0.5f, 10.0f, 1e5f, 0.0f }; // Mach, alpha, Re, time
  solution.append(reinterpret_cast<const char*>(header), sizeof(header));
  vtkDataArray* f = grid->GetPointData()->GetArray("f");
  for (int c = 0; c < 5; ++c)
  {
    for (vtkIdType n = 0; n < points; ++n)
    {
      const float v = static_cast<float>(c == 0 ? 0.5 + f->GetTuple1(n) : (c == 4 ? 2.5 : 0.1 * c));
      solution.append(reinterpret_cast<const char*>(&v), sizeof(v));
    }
  }
  WriteFile(q, solution);
}

/// Writes the grid files a scene may name, once per process.
const std::string& SceneFolder()
{
  static std::string folder;
  if (folder.empty())
  {
    folder = TemporaryFolder();
    auto grid = MakeTestGrid(5, 4, 3);
    vtkNew<vtkXMLStructuredGridWriter> xml;
    xml->SetInputData(grid);
    xml->SetFileName((folder + "/grid.vts").c_str());
    xml->Write();
    vtkNew<vtkStructuredGridWriter> legacy;
    legacy->SetInputData(grid);
    legacy->SetFileName((folder + "/grid.vtk").c_str());
    legacy->Write();
    WritePlot3D(grid, folder + "/grid.xyz", folder + "/grid.q");
  }
  return folder;
}

/// Whether the scene names only files of this target's folder (never anything else).
bool NamesOwnFiles(vtkCurvilinearScene* scene, const std::string& folder)
{
  const std::string prefix = folder + "/";
  if (!scene->GetDataFile().empty())
  {
    return scene->GetDataFile() == prefix + "grid.vts" ||
      scene->GetDataFile() == prefix + "grid.vtk";
  }
  return scene->GetPlot3DGeometry() == prefix + "grid.xyz" &&
    scene->GetPlot3DSolution() == prefix + "grid.q";
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  QuietVTK();
  const std::string& folder = SceneFolder();
  static vtkSmartPointer<vtkStructuredGrid> builtIn = MakeTestGrid(5, 4, 3);
  const std::string text(reinterpret_cast<const char*>(data), size);
  vtkNew<vtkCurvilinearScene> scene;
  if (!scene->ReadString(text, folder))
  {
    if (scene->GetErrorMessage().empty())
    {
      Violation("ReadString failed without an error message");
    }
    return 0;
  }
  // What was accepted is what the JSON says.
  const auto json = nlohmann::json::parse(text);
  const auto& imageSize = json["image"]["size"];
  if (json["version"] != 1 || imageSize[0] != scene->GetImageSize()[0] ||
    imageSize[1] != scene->GetImageSize()[1])
  {
    Violation("the scene accepted another version or image size than the JSON gives");
  }
  const auto plot3d = json["data"].find("plot3d");
  if (plot3d != json["data"].end() && plot3d->contains("function") &&
    (*plot3d)["function"] != scene->GetPlot3DFunction())
  {
    Violation("the scene accepted another PLOT3D function number than the JSON gives");
  }
  vtkNew<vtkCurvilinearRayCaster> caster;
  vtkNew<vtkCallbackCommand> ignore; // errors are expected; the checks read GetErrorMessage()
  caster->AddObserver(vtkCommand::ErrorEvent, ignore);
  if (NamesOwnFiles(scene, folder))
  {
    if (!scene->LoadGrid())
    {
      if (scene->GetErrorMessage().empty())
      {
        Violation("LoadGrid failed without an error message");
      }
      return 0;
    }
    curvilinear::ConfigureCaster(scene, caster);
  }
  else
  {
    curvilinear::ConfigureCaster(scene, caster);
    caster->SetInputData(builtIn);
  }
  const int* requested = scene->GetImageSize();
  caster->SetImageSize(std::min(requested[0], 16), std::min(requested[1], 16));
  RenderAndCheck(caster, true);
  return 0;
}
