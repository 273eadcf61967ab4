// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// The mapper's per-frame translations between VTK's rendering and the caster (see the
// header). Plain functions: everything they need comes in through their arguments.
#include "vtkCurvilinearVolumeMapperSupport.h"

#include "vtkAbstractMapper.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <cmath>

namespace
{
using vtkCurvilinearVolumeMapperSupport::Apply;

/// The grid with every point mapped by the row-major 4x4 matrix m (arrays shared).
vtkSmartPointer<vtkStructuredGrid> TransformedGrid(vtkStructuredGrid* input, const double m[16])
{
  auto grid = vtkSmartPointer<vtkStructuredGrid>::New();
  grid->ShallowCopy(input);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  const vtkIdType n = input->GetNumberOfPoints();
  points->SetNumberOfPoints(n);
  for (vtkIdType p = 0; p < n; ++p)
  {
    double x[4] = { 0.0, 0.0, 0.0, 1.0 }, y[4];
    input->GetPoint(p, x);
    Apply(m, x, y);
    points->SetPoint(p, y[0] / y[3], y[1] / y[3], y[2] / y[3]);
  }
  grid->SetPoints(points);
  return grid;
}
} // namespace

namespace vtkCurvilinearVolumeMapperSupport
{
//------------------------------------------------------------------------------
void Multiply(const double a[16], const double b[16], double c[16])
{
  vtkMatrix4x4::Multiply4x4(a, b, c);
}

//------------------------------------------------------------------------------
void Apply(const double m[16], const double in[4], double out[4])
{
  for (int r = 0; r < 4; ++r)
  {
    out[r] = m[4 * r] * in[0] + m[4 * r + 1] * in[1] + m[4 * r + 2] * in[2] + m[4 * r + 3] * in[3];
  }
}

//------------------------------------------------------------------------------
bool IsSimilarity(const double m[16], double& scale)
{
  const double tolerance = 1e-6;
  if (std::fabs(m[12]) > 1e-12 || std::fabs(m[13]) > 1e-12 || std::fabs(m[14]) > 1e-12 ||
    std::fabs(m[15] - 1.0) > 1e-12)
  {
    return false;
  }
  const double a[3][3] = { { m[0], m[1], m[2] }, { m[4], m[5], m[6] }, { m[8], m[9], m[10] } };
  const double det = vtkMath::Determinant3x3(a);
  if (!(det > 0.0))
  {
    return false;
  }
  scale = std::cbrt(det);
  const double s2 = scale * scale;
  // Columns must be orthogonal with equal lengths: A^T A = s^2 I.
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      const double dot = a[0][i] * a[0][j] + a[1][i] * a[1][j] + a[2][i] * a[2][j];
      if (std::fabs(dot - (i == j ? s2 : 0.0)) > tolerance * s2)
      {
        return false;
      }
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void Normalize3(double v[3])
{
  const double n = vtkMath::Norm(v);
  if (n > 0.0)
  {
    v[0] /= n;
    v[1] /= n;
    v[2] /= n;
  }
}

//------------------------------------------------------------------------------
vtkStructuredGrid* FirstGrid(vtkDataObject* input)
{
  if (auto* grid = vtkStructuredGrid::SafeDownCast(input))
  {
    return grid->GetNumberOfPoints() > 0 ? grid : nullptr;
  }
  auto* composite = vtkCompositeDataSet::SafeDownCast(input);
  if (!composite)
  {
    return nullptr;
  }
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(composite->NewIterator());
  it->SkipEmptyNodesOn();
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    auto* grid = vtkStructuredGrid::SafeDownCast(it->GetCurrentDataObject());
    if (grid && grid->GetNumberOfPoints() > 0)
    {
      return grid;
    }
  }
  return nullptr;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkDataObject> TransformedCopy(vtkDataObject* input, const double m[16])
{
  if (auto* grid = vtkStructuredGrid::SafeDownCast(input))
  {
    return TransformedGrid(grid, m);
  }
  auto* composite = vtkCompositeDataSet::SafeDownCast(input);
  vtkSmartPointer<vtkCompositeDataSet> copy;
  copy.TakeReference(composite->NewInstance());
  copy->CopyStructure(composite);
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(composite->NewIterator());
  it->SkipEmptyNodesOn();
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    vtkDataObject* leaf = it->GetCurrentDataObject();
    auto* grid = vtkStructuredGrid::SafeDownCast(leaf);
    copy->SetDataSet(it, grid ? TransformedGrid(grid, m).Get() : leaf);
  }
  return copy;
}

//------------------------------------------------------------------------------
std::string SelectArray(
  vtkStructuredGrid* grid, const ArraySelection& selection, std::string& arrayName, bool& cells)
{
  arrayName.clear();
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(grid, selection.ScalarMode,
    selection.ArrayAccessMode, selection.ArrayId, selection.ArrayName, cellFlag);
  cells = cellFlag == 1;
  if (cellFlag == 2)
  {
    return "the selected array is field data, which has no place in space to render";
  }
  if (!scalars)
  {
    if (selection.ScalarMode == VTK_SCALAR_MODE_USE_POINT_FIELD_DATA ||
      selection.ScalarMode == VTK_SCALAR_MODE_USE_CELL_FIELD_DATA)
    {
      const bool byName = selection.ArrayAccessMode == VTK_GET_ARRAY_BY_NAME;
      return std::string("the grid has no ") +
        (selection.ScalarMode == VTK_SCALAR_MODE_USE_CELL_FIELD_DATA ? "cell" : "point") +
        " array " +
        (byName ? std::string("named '") + (selection.ArrayName ? selection.ArrayName : "") + "'"
                : "number " + std::to_string(selection.ArrayId));
    }
    return std::string("the grid has no active ") +
      (selection.ScalarMode == VTK_SCALAR_MODE_USE_CELL_DATA
          ? "cell"
          : (selection.ScalarMode == VTK_SCALAR_MODE_USE_POINT_DATA ? "point" : "point or cell")) +
      " scalars; select an array with SelectScalarArray and ScalarModeToUsePointFieldData "
      "or ScalarModeToUseCellFieldData";
  }
  vtkDataSetAttributes* attributes = cells
    ? static_cast<vtkDataSetAttributes*>(grid->GetCellData())
    : static_cast<vtkDataSetAttributes*>(grid->GetPointData());
  arrayName = scalars->GetName() ? scalars->GetName() : "";
  if (arrayName.empty() || attributes->GetArray(arrayName.c_str()) != scalars)
  {
    arrayName.clear(); // the caster takes the active scalars
    if (attributes->GetScalars() != scalars)
    {
      return "the selected array cannot be found by name (it is unnamed, or another array "
             "has the same name); name it uniquely or make it the active scalars";
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
void CopyLights(vtkLightCollection* lights, const double worldToGrid[16], vtkCamera* gridCamera,
  vtkLightCollection* copies, std::vector<vtkSmartPointer<vtkLight>>& lightCopies)
{
  std::vector<vtkLight*> sources;
  lights->InitTraversal();
  while (vtkLight* light = lights->GetNextItem())
  {
    sources.push_back(light);
  }
  if (sources.size() != lightCopies.size())
  {
    copies->RemoveAllItems();
    lightCopies.clear();
    for (std::size_t l = 0; l < sources.size(); ++l)
    {
      lightCopies.push_back(vtkSmartPointer<vtkLight>::New());
      copies->AddItem(lightCopies.back());
    }
  }
  for (std::size_t l = 0; l < sources.size(); ++l)
  {
    vtkLight* source = sources[l];
    vtkLight* copy = lightCopies[l];
    copy->SetSwitch(source->GetSwitch());
    copy->SetIntensity(source->GetIntensity());
    copy->SetAmbientColor(source->GetAmbientColor());
    copy->SetDiffuseColor(source->GetDiffuseColor());
    copy->SetSpecularColor(source->GetSpecularColor());
    copy->SetPositional(source->GetPositional());
    copy->SetConeAngle(source->GetConeAngle());
    copy->SetExponent(source->GetExponent());
    copy->SetAttenuationValues(source->GetAttenuationValues());
    if (source->LightTypeIsHeadlight())
    {
      copy->SetLightTypeToHeadlight();
      copy->SetPosition(gridCamera->GetPosition());
      copy->SetFocalPoint(gridCamera->GetFocalPoint());
    }
    else
    {
      copy->SetLightTypeToSceneLight();
      double p[4] = { 0.0, 0.0, 0.0, 1.0 }, f[4] = { 0.0, 0.0, 0.0, 1.0 }, q[4], g[4];
      source->GetTransformedPosition(p);
      source->GetTransformedFocalPoint(f);
      Apply(worldToGrid, p, q);
      Apply(worldToGrid, f, g);
      copy->SetPosition(q[0] / q[3], q[1] / q[3], q[2] / q[3]);
      copy->SetFocalPoint(g[0] / g[3], g[1] / g[3], g[2] / g[3]);
    }
  }
}

//------------------------------------------------------------------------------
void RayEndsFromDepth(const float* depth, int width, int height, int nx, int ny, vtkCamera* camera,
  double aspect, double scale, std::vector<float>& ends)
{
  // Ray (i, j) passes through normalised (X, Y); unprojecting (X, Y, depth) gives the
  // surface point in eye coordinates.
  double projection[16], inverseProjection[16];
  vtkMatrix4x4::DeepCopy(projection, camera->GetProjectionTransformMatrix(aspect, -1.0, 1.0));
  vtkMatrix4x4::Invert(projection, inverseProjection);
  const bool parallel = camera->GetParallelProjection() != 0;
  ends.resize(static_cast<std::size_t>(nx) * ny);
  for (int j = 0; j < ny; ++j)
  {
    const double y = -1.0 + (2.0 * j + 1.0) / ny;
    const int py = std::min(height - 1, static_cast<int>(0.5 * (y + 1.0) * height));
    for (int i = 0; i < nx; ++i)
    {
      const double x = -1.0 + (2.0 * i + 1.0) / nx;
      const int px = std::min(width - 1, static_cast<int>(0.5 * (x + 1.0) * width));
      const double z = depth ? depth[static_cast<std::size_t>(py) * width + px] : 1.0;
      const double ndc[4] = { x, y, 2.0 * z - 1.0, 1.0 };
      double eye[4];
      Apply(inverseProjection, ndc, eye);
      const double ex = eye[0] / eye[3], ey = eye[1] / eye[3], ez = eye[2] / eye[3];
      const double t = parallel ? -ez : std::sqrt(ex * ex + ey * ey + ez * ez);
      ends[static_cast<std::size_t>(j) * nx + i] = static_cast<float>(t / scale);
    }
  }
}

//------------------------------------------------------------------------------
void FillTexture(
  const float* rgba, int nx, int ny, std::vector<unsigned short>& texture, int memorySize[2])
{
  const int used[2] = { 2 * nx + 1, 2 * ny + 1 };
  int size[2] = { 32, 32 };
  for (int a = 0; a < 2; ++a)
  {
    while (size[a] < used[a])
    {
      size[a] *= 2;
    }
  }
  if (memorySize[0] != size[0] || memorySize[1] != size[1])
  {
    texture.assign(4 * static_cast<std::size_t>(size[0]) * size[1], 0);
    memorySize[0] = size[0];
    memorySize[1] = size[1];
  }
  const std::size_t rowLength = 4 * static_cast<std::size_t>(size[0]);
  for (int j = 0; j < ny; ++j)
  {
    const float* source = rgba + 4 * static_cast<std::size_t>(j) * nx;
    unsigned short* row = texture.data() + (2 * static_cast<std::size_t>(j) + 1) * rowLength;
    for (int i = 0; i < nx; ++i)
    {
      for (int c = 0; c < 4; ++c)
      {
        const float v = std::min(1.0f, std::max(0.0f, source[4 * i + c]));
        row[4 * (2 * i + 1) + c] = static_cast<unsigned short>(v * 65535.0f + 0.5f);
      }
    }
    for (int c = 0; c < 4; ++c)
    {
      row[c] = row[4 + c];
      row[4 * (2 * nx) + c] = row[4 * (2 * nx - 1) + c];
    }
    for (int i = 1; i < nx; ++i)
    {
      for (int c = 0; c < 4; ++c)
      {
        row[4 * (2 * i) + c] = static_cast<unsigned short>(
          (row[4 * (2 * i - 1) + c] + row[4 * (2 * i + 1) + c] + 1) / 2);
      }
    }
  }
  const std::size_t usedLength = 4 * static_cast<std::size_t>(used[0]);
  unsigned short* base = texture.data();
  std::copy(base + rowLength, base + rowLength + usedLength, base);
  std::copy(base + (2 * ny - 1) * rowLength, base + (2 * ny - 1) * rowLength + usedLength,
    base + 2 * ny * rowLength);
  for (int j = 1; j < ny; ++j)
  {
    const unsigned short* below = base + (2 * j - 1) * rowLength;
    const unsigned short* above = base + (2 * j + 1) * rowLength;
    unsigned short* row = base + 2 * j * rowLength;
    for (std::size_t c = 0; c < usedLength; ++c)
    {
      row[c] = static_cast<unsigned short>((below[c] + above[c] + 1) / 2);
    }
  }
}
} // namespace vtkCurvilinearVolumeMapperSupport
