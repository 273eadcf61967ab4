// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Scene JSON parsing and checking (see the header and Docs/scene-format.md).
#include "vtkCurvilinearScene.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkCurvilinearGridFileReader.h"
#include "vtkDataObject.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkStructuredGrid.h"
#include "vtkVolumeProperty.h"

#include "vtk_nlohmannjson.h"
#include VTK_NLOHMANN_JSON(json.hpp)

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkCurvilinearScene);

namespace
{
using Json = nlohmann::json;

/// A problem with one key of the scene; its path ("camera.view_angle") is in the message.
struct SceneError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// Largest image side a scene may ask for.
constexpr int MaximumImageSide = 16384;

std::string Join(const std::string& path, const std::string& key)
{
  return path.empty() ? key : path + "." + key;
}

void CheckKeys(const Json& object, const std::string& path, const std::set<std::string>& allowed)
{
  if (!object.is_object())
  {
    throw SceneError("'" + path + "' must be an object");
  }
  for (auto it = object.begin(); it != object.end(); ++it)
  {
    if (!allowed.count(it.key()))
    {
      std::string expected;
      for (const std::string& key : allowed)
      {
        expected += (expected.empty() ? "" : ", ") + key;
      }
      throw SceneError(
        "unknown key '" + Join(path, it.key()) + "' (expected one of: " + expected + ")");
    }
  }
}

const Json* Optional(const Json& object, const char* key)
{
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

const Json& Required(const Json& object, const std::string& path, const char* key)
{
  const Json* value = Optional(object, key);
  if (!value)
  {
    throw SceneError("missing key '" + Join(path, key) + "'");
  }
  return *value;
}

double Number(const Json& value, const std::string& path)
{
  if (!value.is_number())
  {
    throw SceneError("'" + path + "' must be a number");
  }
  const double number = value.get<double>();
  if (!std::isfinite(number))
  {
    throw SceneError("'" + path + "' must be finite");
  }
  return number;
}

/// An integer in [low, high]; any other value (a fraction, a number beyond the range,
/// one too large for 64 bits) is refused with `rule`, never truncated.
long long Integer(const Json& value, const std::string& path, long long low, long long high,
  const std::string& rule)
{
  const bool fits = value.is_number_integer() &&
    (!value.is_number_unsigned() ||
      value.get<unsigned long long>() <= static_cast<unsigned long long>(high));
  const long long number = fits ? value.get<long long>() : 0;
  if (!fits || number < low || number > high)
  {
    throw SceneError("'" + path + "' is " + value.dump() + "; " + rule);
  }
  return number;
}

double NumberIn(
  const Json& value, const std::string& path, double low, double high, bool openLow = false)
{
  const double number = Number(value, path);
  if (number < low || number > high || (openLow && number == low))
  {
    std::ostringstream message;
    message << "'" << path << "' is " << number << "; it must be " << (openLow ? "> " : ">= ")
            << low << (high < HUGE_VAL ? " and <= " + std::to_string(high) : std::string());
    throw SceneError(message.str());
  }
  return number;
}

std::vector<double> Numbers(const Json& value, const std::string& path, std::size_t count)
{
  if (!value.is_array() || value.size() != count)
  {
    throw SceneError("'" + path + "' must be an array of " + std::to_string(count) + " numbers");
  }
  std::vector<double> numbers;
  for (std::size_t n = 0; n < count; ++n)
  {
    numbers.push_back(Number(value[n], path + "[" + std::to_string(n) + "]"));
  }
  return numbers;
}

bool Boolean(const Json& value, const std::string& path)
{
  if (!value.is_boolean())
  {
    throw SceneError("'" + path + "' must be true or false");
  }
  return value.get<bool>();
}

std::string String(const Json& value, const std::string& path)
{
  if (!value.is_string() || value.get<std::string>().empty())
  {
    throw SceneError("'" + path + "' must be a non-empty string");
  }
  return value.get<std::string>();
}

/// Rows [scalar, v1, ...] with values in [0, 1], sorted by scalar.
std::vector<std::vector<double>> Rows(const Json& value, const std::string& path, std::size_t width)
{
  if (!value.is_array() || value.empty())
  {
    throw SceneError("'" + path + "' must be a non-empty array of rows");
  }
  std::vector<std::vector<double>> rows;
  for (std::size_t n = 0; n < value.size(); ++n)
  {
    const std::string row = path + "[" + std::to_string(n) + "]";
    std::vector<double> numbers = Numbers(value[n], row, width);
    for (std::size_t c = 1; c < width; ++c)
    {
      NumberIn(value[n][c], row + "[" + std::to_string(c) + "]", 0.0, 1.0);
    }
    if (!rows.empty() && numbers[0] < rows.back()[0])
    {
      std::ostringstream message;
      message << "'" << path << "' rows must be sorted by scalar: row " << n << " has "
              << numbers[0] << " after " << rows.back()[0];
      throw SceneError(message.str());
    }
    rows.push_back(numbers);
  }
  return rows;
}

std::string Resolve(const std::string& base, const std::string& path)
{
  if (path.empty() || path[0] == '/' || base.empty())
  {
    return path;
  }
  return base + "/" + path;
}

std::string DirectoryOf(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}
} // namespace

//------------------------------------------------------------------------------
vtkCurvilinearScene::vtkCurvilinearScene()
  : ArrayAssociation(vtkDataObject::FIELD_ASSOCIATION_POINTS)
{
}

//------------------------------------------------------------------------------
vtkCurvilinearScene::~vtkCurvilinearScene() = default;

//------------------------------------------------------------------------------
bool vtkCurvilinearScene::ReadFile(const std::string& path)
{
  std::ifstream file(path);
  if (!file)
  {
    this->ErrorMessage = "cannot open scene file '" + path + "'";
    return false;
  }
  std::stringstream text;
  text << file.rdbuf();
  if (!this->ReadString(text.str(), DirectoryOf(path)))
  {
    this->ErrorMessage = "scene '" + path + "': " + this->ErrorMessage;
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearScene::ReadString(const std::string& text, const std::string& base)
{
  this->ErrorMessage.clear();
  this->Grid = nullptr;
  Json scene;
  try
  {
    scene = Json::parse(text);
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = std::string("not valid JSON: ") + e.what();
    return false;
  }
  try
  {
    CheckKeys(scene, "",
      { "version", "data", "image", "camera", "transfer_function", "shading", "render" });
    const Json& version = Required(scene, "", "version");
    Integer(version, "version", 1, 1, "it must be 1");

    // data
    const Json& data = Required(scene, "", "data");
    CheckKeys(data, "data", { "file", "plot3d", "array", "association" });
    const Json* file = Optional(data, "file");
    const Json* plot3d = Optional(data, "plot3d");
    if (!file == !plot3d)
    {
      throw SceneError("'data' needs exactly one of 'file' and 'plot3d'");
    }
    this->DataFile.clear();
    this->Plot3DGeometry.clear();
    this->Plot3DSolution.clear();
    if (file)
    {
      this->DataFile = Resolve(base, String(*file, "data.file"));
    }
    else
    {
      CheckKeys(*plot3d, "data.plot3d", { "xyz", "q", "function" });
      this->Plot3DGeometry =
        Resolve(base, String(Required(*plot3d, "data.plot3d", "xyz"), "data.plot3d.xyz"));
      this->Plot3DSolution =
        Resolve(base, String(Required(*plot3d, "data.plot3d", "q"), "data.plot3d.q"));
      const Json* function = Optional(*plot3d, "function");
      this->Plot3DFunction = 100;
      if (function)
      {
        // The function numbers vtkMultiBlockPLOT3DReader computes.
        static const int known[] = { 100, 110, 111, 112, 113, 120, 130, 140, 144, 153, 163, 170,
          184, 200, 201, 202, 210, 211, 212 };
        std::string list;
        for (const int k : known)
        {
          list += (list.empty() ? "" : ", ") + std::to_string(k);
        }
        const std::string rule = "it must be one of VTK's PLOT3D function numbers (" + list +
          "; 100 density, 110 pressure, ...)";
        const long long number = Integer(*function, "data.plot3d.function", 0, 1000, rule);
        if (std::find(std::begin(known), std::end(known), number) == std::end(known))
        {
          throw SceneError("'data.plot3d.function' is " + function->dump() + "; " + rule);
        }
        this->Plot3DFunction = static_cast<int>(number);
      }
    }
    const Json* array = Optional(data, "array");
    this->ArrayName = array ? String(*array, "data.array") : std::string();
    const Json* association = Optional(data, "association");
    const std::string where = association ? String(*association, "data.association") : "point";
    if (where != "point" && where != "cell")
    {
      throw SceneError("'data.association' is '" + where + "'; it must be 'point' or 'cell'");
    }
    this->ArrayAssociation = where == "cell" ? vtkDataObject::FIELD_ASSOCIATION_CELLS
                                             : vtkDataObject::FIELD_ASSOCIATION_POINTS;

    // image
    const Json& image = Required(scene, "", "image");
    CheckKeys(image, "image", { "size", "background" });
    const Json& size = Required(image, "image", "size");
    if (!size.is_array() || size.size() != 2)
    {
      throw SceneError("'image.size' must be two integers [width, height]");
    }
    for (int a = 0; a < 2; ++a)
    {
      this->ImageSize[a] = static_cast<int>(Integer(size[a],
        "image.size[" + std::to_string(a) + "]", 1, MaximumImageSide,
        "each side must be an integer from 1 to " + std::to_string(MaximumImageSide) + " pixels"));
    }
    this->Background[0] = this->Background[1] = this->Background[2] = 0.0;
    if (const Json* background = Optional(image, "background"))
    {
      Numbers(*background, "image.background", 3);
      for (int c = 0; c < 3; ++c)
      {
        this->Background[c] =
          NumberIn((*background)[c], "image.background[" + std::to_string(c) + "]", 0.0, 1.0);
      }
    }

    // camera
    const Json& camera = Required(scene, "", "camera");
    CheckKeys(camera, "camera",
      { "position", "focal_point", "view_up", "view_angle", "parallel_projection",
        "parallel_scale" });
    const std::vector<double> position =
      Numbers(Required(camera, "camera", "position"), "camera.position", 3);
    const std::vector<double> focal =
      Numbers(Required(camera, "camera", "focal_point"), "camera.focal_point", 3);
    const std::vector<double> up =
      Numbers(Required(camera, "camera", "view_up"), "camera.view_up", 3);
    const double dx = focal[0] - position[0], dy = focal[1] - position[1],
                 dz = focal[2] - position[2];
    const double distance = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (!(distance > 0.0))
    {
      throw SceneError("'camera.position' and 'camera.focal_point' coincide");
    }
    const double cx = up[1] * dz - up[2] * dy, cy = up[2] * dx - up[0] * dz,
                 cz = up[0] * dy - up[1] * dx;
    const double upLength = std::sqrt(up[0] * up[0] + up[1] * up[1] + up[2] * up[2]);
    if (!(std::sqrt(cx * cx + cy * cy + cz * cz) > 1e-9 * distance * upLength))
    {
      throw SceneError("'camera.view_up' is zero or parallel to the view direction");
    }
    this->Camera->SetPosition(position.data());
    this->Camera->SetFocalPoint(focal.data());
    this->Camera->SetViewUp(up.data());
    const Json* angle = Optional(camera, "view_angle");
    this->Camera->SetViewAngle(
      angle ? NumberIn(*angle, "camera.view_angle", 0.0, 179.0, true) : 30.0);
    const Json* parallel = Optional(camera, "parallel_projection");
    this->Camera->SetParallelProjection(
      parallel && Boolean(*parallel, "camera.parallel_projection"));
    const Json* scale = Optional(camera, "parallel_scale");
    this->Camera->SetParallelScale(
      scale ? NumberIn(*scale, "camera.parallel_scale", 0.0, HUGE_VAL, true) : 1.0);

    // transfer function
    const Json& transfer = Required(scene, "", "transfer_function");
    CheckKeys(transfer, "transfer_function", { "color", "opacity", "unit_distance" });
    vtkNew<vtkColorTransferFunction> color;
    color->AllowDuplicateScalarsOn();
    for (const auto& row :
      Rows(Required(transfer, "transfer_function", "color"), "transfer_function.color", 4))
    {
      color->AddRGBPoint(row[0], row[1], row[2], row[3]);
    }
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AllowDuplicateScalarsOn();
    for (const auto& row :
      Rows(Required(transfer, "transfer_function", "opacity"), "transfer_function.opacity", 2))
    {
      opacity->AddPoint(row[0], row[1]);
    }
    const Json* unit = Optional(transfer, "unit_distance");
    const double unitDistance =
      unit ? NumberIn(*unit, "transfer_function.unit_distance", 0.0, HUGE_VAL, true) : 1.0;
    this->Property->SetColor(color);
    this->Property->SetScalarOpacity(opacity);
    this->Property->SetScalarOpacityUnitDistance(unitDistance);
    this->Property->SetInterpolationTypeToLinear();

    // shading
    this->Property->ShadeOff();
    this->Property->SetAmbient(0.1);
    this->Property->SetDiffuse(0.7);
    this->Property->SetSpecular(0.2);
    this->Property->SetSpecularPower(10.0);
    if (const Json* shading = Optional(scene, "shading"))
    {
      CheckKeys(
        *shading, "shading", { "enabled", "ambient", "diffuse", "specular", "specular_power" });
      if (const Json* enabled = Optional(*shading, "enabled"))
      {
        this->Property->SetShade(Boolean(*enabled, "shading.enabled"));
      }
      if (const Json* value = Optional(*shading, "ambient"))
      {
        this->Property->SetAmbient(NumberIn(*value, "shading.ambient", 0.0, 1.0));
      }
      if (const Json* value = Optional(*shading, "diffuse"))
      {
        this->Property->SetDiffuse(NumberIn(*value, "shading.diffuse", 0.0, 1.0));
      }
      if (const Json* value = Optional(*shading, "specular"))
      {
        this->Property->SetSpecular(NumberIn(*value, "shading.specular", 0.0, 1.0));
      }
      if (const Json* value = Optional(*shading, "specular_power"))
      {
        this->Property->SetSpecularPower(NumberIn(*value, "shading.specular_power", 0.0, 128.0));
      }
    }

    // render
    this->SampleDistance = 0.0;
    this->Tolerance = 0.0;
    if (const Json* render = Optional(scene, "render"))
    {
      CheckKeys(*render, "render", { "sample_distance", "tolerance" });
      if (const Json* step = Optional(*render, "sample_distance"))
      {
        this->SampleDistance = NumberIn(*step, "render.sample_distance", 0.0, HUGE_VAL, true);
      }
      if (const Json* tolerance = Optional(*render, "tolerance"))
      {
        this->Tolerance = NumberIn(*tolerance, "render.tolerance", 1e-6, 255.0);
      }
    }
  }
  catch (const SceneError& e)
  {
    this->ErrorMessage = e.what();
    return false;
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = std::string("unexpected value: ") + e.what();
    return false;
  }
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearScene::LoadGrid()
{
  vtkNew<vtkCurvilinearGridFileReader> reader;
  if (this->DataFile.empty())
  {
    reader->SetPlot3DFiles(this->Plot3DGeometry, this->Plot3DSolution, this->Plot3DFunction);
  }
  else
  {
    reader->SetFileName(this->DataFile);
  }
  if (!reader->Read())
  {
    this->ErrorMessage = reader->GetErrorMessage();
    return false;
  }
  vtkStructuredGrid* grid = reader->GetOutput();
  const bool cells = this->ArrayAssociation == vtkDataObject::FIELD_ASSOCIATION_CELLS;
  vtkDataSetAttributes* attributes =
    cells ? static_cast<vtkDataSetAttributes*>(grid->GetCellData()) : grid->GetPointData();
  const std::string file = this->DataFile.empty() ? this->Plot3DGeometry : this->DataFile;
  vtkDataArray* array = this->ArrayName.empty() ? attributes->GetScalars()
                                                : attributes->GetArray(this->ArrayName.c_str());
  if (!array)
  {
    std::string names;
    for (int a = 0; a < attributes->GetNumberOfArrays(); ++a)
    {
      names += (a ? ", '" : "'") +
        std::string(attributes->GetArrayName(a) ? attributes->GetArrayName(a) : "") + "'";
    }
    this->ErrorMessage = "grid file '" + file + "' has no " + (cells ? "cell" : "point") +
      (this->ArrayName.empty() ? std::string(" scalars") : " array '" + this->ArrayName + "'") +
      " (its " + (cells ? "cell" : "point") + " arrays: " + (names.empty() ? "none" : names) + ")";
    return false;
  }
  if (array->GetNumberOfComponents() != 1)
  {
    this->ErrorMessage = "array '" + this->ArrayName + "' in '" + file + "' has " +
      std::to_string(array->GetNumberOfComponents()) +
      " components; a scene renders a scalar array";
    return false;
  }
  this->Grid = grid;
  return true;
}

//------------------------------------------------------------------------------
vtkStructuredGrid* vtkCurvilinearScene::GetGrid()
{
  return this->Grid;
}

//------------------------------------------------------------------------------
void vtkCurvilinearScene::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DataFile: " << this->DataFile << "\n";
  os << indent << "Plot3DGeometry: " << this->Plot3DGeometry << "\n";
  os << indent << "Plot3DSolution: " << this->Plot3DSolution << "\n";
  os << indent << "Plot3DFunction: " << this->Plot3DFunction << "\n";
  os << indent << "ArrayName: " << this->ArrayName << "\n";
  os << indent << "ArrayAssociation: " << this->ArrayAssociation << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "Background: " << this->Background[0] << ", " << this->Background[1] << ", "
     << this->Background[2] << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "Camera: " << this->Camera.Get() << "\n";
  os << indent << "Property: " << this->Property.Get() << "\n";
  os << indent << "Grid: " << this->Grid.Get() << "\n";
}
