// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: any vtkStructuredGrid handed to vtkCurvilinearRayCaster. The bytes build a
// small grid (dimensions, point type, point counts that may not match the dimensions,
// NaN/Inf/huge coordinates, collapsed and inverted cells, the rendered array's type,
// association, components and length, NaN values, ghost arrays of any length, one or two
// blocks) and choose the camera, blend mode, locator, shading, step and image size.
// Every render must fail with a message or give a sane image (FuzzCommon.h). Two oracles
// check the image itself: on an unperturbed grid, empty-space skipping on and off agree;
// and a caster re-rendering after a change agrees bit for bit with a fresh caster.
#include "FuzzCommon.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>

using namespace curvilinear_fuzz;

namespace
{
struct Scene
{
  vtkSmartPointer<vtkDataObject> Input;
  vtkSmartPointer<vtkStructuredGrid> Grid; // the first block
  std::string ArrayName;
  int Association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  int Component = 0;
  bool Perturbed = false; // coordinates changed after the lattice was laid
  double Scale = 1.0;
  double Offset = 0.0;
};

vtkSmartPointer<vtkDataArray> NewArray(int type)
{
  switch (type)
  {
    case 0:
      return vtkSmartPointer<vtkFloatArray>::New();
    case 1:
      return vtkSmartPointer<vtkDoubleArray>::New();
    case 2:
      return vtkSmartPointer<vtkIntArray>::New();
    default:
      return vtkSmartPointer<vtkUnsignedCharArray>::New();
  }
}

/// Number of tuples an array meant to have `expected` gets: mostly right, sometimes not.
vtkIdType Length(Bytes& in, vtkIdType expected)
{
  switch (in.Pick(8))
  {
    case 0:
      return expected + 1;
    case 1:
      return std::max<vtkIdType>(0, expected - 1);
    case 2:
      return expected / 2;
    default:
      return expected;
  }
}

void BuildGrid(Bytes& in, Scene& scene)
{
  int dims[3];
  for (int& d : dims)
  {
    d = 1 + in.Pick(6);
  }
  auto grid = vtkSmartPointer<vtkStructuredGrid>::New();
  grid->SetDimensions(dims);
  const vtkIdType expected = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];

  static const double scales[] = { 1.0, 1e-6, 1e6, 1e-300, 1e150, 0.37 };
  static const double offsets[] = { 0.0, 1e6, 1e12, -1e15, 0.5 };
  scene.Scale = in.From(scales);
  scene.Offset = in.From(offsets);
  vtkNew<vtkPoints> points;
  const int pointType = in.Pick(3);
  points->SetDataType(pointType == 0 ? VTK_FLOAT : (pointType == 1 ? VTK_DOUBLE : VTK_INT));
  const vtkIdType count = Length(in, expected);
  points->SetNumberOfPoints(count);
  const double shear = (in.Byte() - 128) / 256.0;
  for (vtkIdType n = 0; n < count; ++n)
  {
    const double i = n % dims[0], j = (n / dims[0]) % dims[1], k = n / (dims[0] * dims[1]);
    points->SetPoint(n, scene.Offset + scene.Scale * (i + shear * j),
      scene.Offset + scene.Scale * (j + 0.1 * i * k), scene.Offset + scene.Scale * k);
  }
  // Perturbations: non-finite or extreme coordinates, collapsed, inverted, folded cells.
  const int perturbations = count > 0 ? in.Pick(6) : 0;
  scene.Perturbed = perturbations > 0;
  for (int p = 0; p < perturbations; ++p)
  {
    const vtkIdType id = in.Pick(256) % count;
    const vtkIdType other = in.Pick(256) % count;
    double x[3], y[3];
    points->GetPoint(id, x);
    points->GetPoint(other, y);
    switch (in.Pick(5))
    {
      case 0: // a nasty coordinate
      {
        const int axis = in.Pick(3);
        x[axis] = in.From(Nasty);
        points->SetPoint(id, x);
        break;
      }
      case 1: // collapse onto another point (zero-volume cells, poles)
        points->SetPoint(id, y);
        break;
      case 2: // mirror through the grid's middle (inverted cells)
      {
        const int a = in.Pick(3);
        x[a] = 2.0 * scene.Offset + scene.Scale * (dims[a] - 1) - x[a];
        points->SetPoint(id, x);
        break;
      }
      case 3: // swap (folded cells)
        points->SetPoint(id, y);
        points->SetPoint(other, x);
        break;
      default: // flatten a whole k-slice onto k = 0
        for (vtkIdType n = id - id % (dims[0] * dims[1]);
             n < std::min(count, id - id % (dims[0] * dims[1]) + dims[0] * dims[1]); ++n)
        {
          points->GetPoint(n, y);
          y[2] = scene.Offset;
          points->SetPoint(n, y);
        }
    }
  }
  grid->SetPoints(points);

  // The rendered array.
  const int where = in.Pick(5);
  scene.Association = where == 4 ? vtkDataObject::FIELD_ASSOCIATION_NONE
                                 : (where < 3 ? vtkDataObject::FIELD_ASSOCIATION_POINTS
                                              : vtkDataObject::FIELD_ASSOCIATION_CELLS);
  const bool cells = scene.Association == vtkDataObject::FIELD_ASSOCIATION_CELLS;
  auto values = NewArray(in.Pick(4));
  values->SetName("s");
  values->SetNumberOfComponents(1 + in.Pick(3));
  const vtkIdType tuples = Length(in, cells ? grid->GetNumberOfCells() : expected);
  values->SetNumberOfTuples(tuples);
  for (vtkIdType n = 0; n < tuples; ++n)
  {
    for (int c = 0; c < values->GetNumberOfComponents(); ++c)
    {
      values->SetComponent(n, c, 0.5 + 0.5 * std::sin(0.7 * n + c));
    }
  }
  const int nasty = tuples > 0 ? in.Pick(4) : 0;
  for (int v = 0; v < nasty; ++v)
  {
    const vtkIdType tuple = in.Pick(256) % tuples;
    const int component = in.Pick(values->GetNumberOfComponents());
    values->SetComponent(tuple, component, in.From(Nasty));
  }
  vtkDataSetAttributes* attributes =
    cells ? static_cast<vtkDataSetAttributes*>(grid->GetCellData()) : grid->GetPointData();
  switch (in.Pick(3))
  {
    case 0: // active scalars, selected by name
      attributes->SetScalars(values);
      scene.ArrayName = "s";
      break;
    case 1: // active scalars, selected as such
      attributes->SetScalars(values);
      break;
    default: // a named array that is not the active one, or a missing name
      attributes->AddArray(values);
      scene.ArrayName = in.Flag() ? "s" : "missing";
  }
  scene.Component = in.Pick(5) - 1;

  // Ghost arrays (blanking), of any length and occasionally of the wrong type.
  const int ghosts = in.Pick(4);
  for (int kind = 0; kind < 2; ++kind)
  {
    if (!(ghosts & (1 << kind)))
    {
      continue;
    }
    const bool cellGhosts = kind == 0;
    auto ghost = in.Pick(8) == 0
      ? NewArray(0)
      : vtkSmartPointer<vtkDataArray>(vtkSmartPointer<vtkUnsignedCharArray>::New());
    ghost->SetName(vtkDataSetAttributes::GhostArrayName());
    const vtkIdType length = Length(in, cellGhosts ? grid->GetNumberOfCells() : expected);
    ghost->SetNumberOfTuples(length);
    for (vtkIdType n = 0; n < length; ++n)
    {
      const int value = in.Byte();
      ghost->SetComponent(n, 0, in.Flag() ? value : 0);
    }
    (cellGhosts ? static_cast<vtkDataSetAttributes*>(grid->GetCellData()) : grid->GetPointData())
      ->AddArray(ghost);
  }
  scene.Grid = grid;
  scene.Input = grid;

  if (in.Pick(4) == 0)
  {
    // Two blocks: this grid and a well-formed one beside it.
    vtkNew<vtkMultiBlockDataSet> blocks;
    blocks->SetNumberOfBlocks(2);
    blocks->SetBlock(0, grid);
    auto neighbour = MakeTestGrid(3, 4, 3);
    neighbour->GetPointData()->GetScalars()->SetName("s");
    neighbour->GetCellData()->GetScalars()->SetName("s");
    blocks->SetBlock(1, neighbour);
    scene.Input = blocks;
  }
}

void ConfigureCaster(
  Bytes& in, const Scene& scene, vtkCurvilinearRayCaster* caster, vtkCamera* camera)
{
  caster->SetInputData(scene.Input);
  caster->SetArrayName(scene.ArrayName.c_str());
  caster->SetArrayAssociation(scene.Association);
  caster->SetArrayComponent(scene.Component);
  const double c = scene.Offset + 2.5 * scene.Scale;
  const double s = scene.Scale;
  switch (in.Pick(6))
  {
    case 0: // inside the grid
      camera->SetPosition(c, c - 0.3 * s, c + 0.1 * s);
      camera->SetFocalPoint(c + s, c + 2.0 * s, c);
      break;
    case 1: // parallel projection
      camera->SetPosition(c + 9 * s, c - 7 * s, c + 5 * s);
      camera->SetFocalPoint(c, c, c);
      camera->ParallelProjectionOn();
      camera->SetParallelScale(in.From(Nasty));
      break;
    case 2: // along an index axis: rays graze faces and run through grid points
      camera->SetPosition(scene.Offset + s, scene.Offset + s, c + 20 * s);
      camera->SetFocalPoint(scene.Offset + s, scene.Offset + s, c);
      camera->SetViewUp(0.0, 1.0, 0.0);
      break;
    case 3: // a nasty position
    {
      const double x = in.From(Nasty), z = in.From(Nasty);
      camera->SetPosition(x, c, z);
      camera->SetFocalPoint(c, c, c);
      break;
    }
    default:
      camera->SetPosition(c + 9 * s, c - 7 * s, c + 5 * s);
      camera->SetFocalPoint(c, c, c);
  }
  if (in.Pick(4) == 0)
  {
    static const double angles[] = { 1e-6, 179.0, 0.0, 90.0, 30.0 };
    camera->SetViewAngle(in.From(angles));
  }
  caster->SetCamera(camera);
  const int width = 1 + in.Pick(10), height = 1 + in.Pick(10);
  caster->SetImageSize(width, height);
  caster->SetBlendMode(in.Pick(3));
  caster->SetLocatorStrategy(in.Pick(4));
  static const double steps[] = { 0.0, 0.0, 0.1, 0.37, 2.0 };
  caster->SetSampleDistance(in.From(steps) * scene.Scale);
  static const double thresholds[] = { 0.995, 1.0, 0.0, 0.5 };
  caster->SetEarlyTerminationThreshold(in.From(thresholds));
  if (in.Pick(8) == 0)
  {
    caster->SetNearPlaneDistance(in.From(Nasty));
  }
}

/// A change between two renders of the same caster.
void Change(Bytes& in, Scene& scene, vtkCurvilinearRayCaster* caster, vtkVolumeProperty* property,
  vtkCamera* camera)
{
  switch (in.Pick(5))
  {
    case 0: // scalar values edited in place
    {
      vtkDataSetAttributes* attributes = scene.Association == vtkDataObject::FIELD_ASSOCIATION_CELLS
        ? static_cast<vtkDataSetAttributes*>(scene.Grid->GetCellData())
        : scene.Grid->GetPointData();
      if (vtkDataArray* values = attributes->GetArray("s"))
      {
        for (vtkIdType n = 0; n < values->GetNumberOfTuples(); n += 2)
        {
          values->SetComponent(n, 0, 1.0 - values->GetComponent(n, 0));
        }
        values->Modified();
      }
      break;
    }
    case 1: // points moved in place
    {
      vtkPoints* points = scene.Grid->GetPoints();
      for (vtkIdType n = 0; points && n < points->GetNumberOfPoints(); n += 3)
      {
        double x[3];
        points->GetPoint(n, x);
        x[0] += 0.2 * scene.Scale;
        points->SetPoint(n, x);
      }
      if (points)
      {
        points->Modified();
      }
      break;
    }
    case 2: // opacity function edited
      property->GetScalarOpacity()->AddPoint(0.6, 1.0);
      break;
    case 3: // camera moved
      camera->Azimuth(25.0);
      break;
    default: // another component
      caster->SetArrayComponent(caster->GetArrayComponent() == 0 ? -1 : 0);
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  QuietVTK();
  Bytes in(data, size);
  Scene scene;
  BuildGrid(in, scene);
  auto property = MakeTestProperty();
  property->SetShade(in.Flag());
  vtkNew<vtkCamera> camera;
  vtkNew<vtkCurvilinearRayCaster> caster;
  vtkNew<vtkCallbackCommand> ignore; // errors are expected; the checks read GetErrorMessage()
  caster->AddObserver(vtkCommand::ErrorEvent, ignore);
  caster->SetVolumeProperty(property);
  ConfigureCaster(in, scene, caster, camera);
  const bool rendered = RenderAndCheck(caster, true) == Outcome::Rendered;

  auto fresh = [&]()
  {
    auto other = vtkSmartPointer<vtkCurvilinearRayCaster>::New();
    other->AddObserver(vtkCommand::ErrorEvent, ignore);
    other->SetInputData(caster->GetInput());
    other->SetArrayName(caster->GetArrayName());
    other->SetArrayAssociation(caster->GetArrayAssociation());
    other->SetArrayComponent(caster->GetArrayComponent());
    other->SetVolumeProperty(property);
    other->SetCamera(camera);
    other->SetImageSize(caster->GetImageSize());
    other->SetBlendMode(caster->GetBlendMode());
    other->SetLocatorStrategy(caster->GetLocatorStrategy());
    other->SetSampleDistance(caster->GetSampleDistance());
    other->SetEarlyTerminationThreshold(caster->GetEarlyTerminationThreshold());
    other->SetNearPlaneDistance(caster->GetNearPlaneDistance());
    return other;
  };

  // Oracle 1: skipping never changes the image of a well-formed grid.
  if (rendered && !scene.Perturbed && scene.Scale >= 1e-6 && scene.Scale <= 1e6 &&
    std::fabs(scene.Offset) <= 1e4 * scene.Scale)
  {
    auto unskipped = fresh();
    unskipped->EmptySpaceSkippingOff();
    const Outcome outcome = RenderAndCheck(unskipped, true);
    if (outcome == Outcome::Failed)
    {
      Violation("renders with skipping but fails without: " + unskipped->GetErrorMessage());
    }
    const float* a = caster->GetImage()->GetPointer(0);
    const float* b = unskipped->GetImage()->GetPointer(0);
    const vtkIdType compared =
      outcome == Outcome::Rendered ? caster->GetImage()->GetNumberOfValues() : 0;
    for (vtkIdType v = 0; v < compared; ++v)
    {
      if (std::fabs(a[v] - b[v]) > 1e-4f)
      {
        Violation("skipping changes value " + std::to_string(v) + ": " + std::to_string(a[v]) +
          " against " + std::to_string(b[v]));
      }
    }
  }

  // Oracle 2: what changed between frames is seen; the result equals a fresh render.
  Change(in, scene, caster, property, camera);
  const Outcome againOutcome = RenderAndCheck(caster, true);
  auto reference = fresh();
  const Outcome referenceOutcome = RenderAndCheck(reference, true);
  if (againOutcome == Outcome::Aborted || referenceOutcome == Outcome::Aborted)
  {
    return 0;
  }
  const bool again = againOutcome == Outcome::Rendered;
  const bool referenceRendered = referenceOutcome == Outcome::Rendered;
  if (again != referenceRendered)
  {
    Violation(std::string("after a change the caster ") + (again ? "renders" : "fails") +
      " but a fresh caster " + (referenceRendered ? "renders" : "fails: ") +
      reference->GetErrorMessage() + caster->GetErrorMessage());
  }
  if (again && !SameImage(caster, reference))
  {
    Violation("after a change the caster's image differs from a fresh caster's");
  }
  return 0;
}
