// The rendering core: input checks, caching between frames, and frame setup.
// No OpenGL here: this file must build and run without a display.
#include "vtkCurvilinearRayCaster.h"

#include "vtkCurvilinearFrame.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkStructuredGrid.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <type_traits>
#include <vector>

using namespace vtkCurvilinear;

namespace
{
/// Largest image side accepted; beyond it the image alone would not fit in memory.
constexpr int MaximumImageSide = 16384;

/// Ray-caster state that survives between frames, with the keys that invalidate it.
struct PreparedGrid
{
  // Key
  vtkStructuredGrid* Grid = nullptr;
  vtkMTimeType GridTime = 0;
  std::string ArrayName;
  int AssociationKey = -1;
  int ComponentKey = 0;
  // Contents
  GridIndexSpace Index;
  Vec3 Origin;
  const void* Points = nullptr;
  bool DoublePoints = false;
  std::vector<double> PointCopy; // only for point types other than float/double
  const void* Scalars = nullptr;
  bool DoubleScalars = false;
  int ScalarStride = 1;
  int ScalarComponent = 0;
  Association ScalarAssociation = Association::Points;
  std::vector<double> ScalarCopy; // only for scalar types other than float/double
  std::vector<std::uint64_t> HiddenCells;
  BoundarySurface Boundary;
  Bricks BrickSet;
  double AutomaticStep = 1.0;
  double SmallestEdge = 1.0; // 5th percentile of cells' shortest edges
  double Diagonal = 1.0;
  double ValueRange[2] = { 0.0, 0.0 };
  unsigned long long Generation = 0;
};

/// Calls f with the typed GridView of the prepared grid.
template <typename Function>
void WithGridView(const PreparedGrid& prepared, Function&& f)
{
  auto withScalars = [&](auto pointTag) {
    using PointT = decltype(pointTag);
    auto make = [&](auto scalarTag) {
      using ScalarT = decltype(scalarTag);
      GridView<PointT, ScalarT> view;
      static_cast<GridIndexSpace&>(view) = prepared.Index;
      view.Points = static_cast<const PointT*>(prepared.Points);
      view.Scalars = static_cast<const ScalarT*>(prepared.Scalars);
      view.ScalarStride = prepared.ScalarStride;
      view.ScalarComponent = prepared.ScalarComponent;
      view.ScalarAssociation = prepared.ScalarAssociation;
      view.Origin = prepared.Origin;
      view.HiddenCells = prepared.HiddenCells.empty() ? nullptr : &prepared.HiddenCells;
      f(view);
    };
    if (prepared.DoubleScalars)
    {
      make(double());
    }
    else
    {
      make(float());
    }
  };
  if (prepared.DoublePoints)
  {
    withScalars(double());
  }
  else
  {
    withScalars(float());
  }
}

std::string ArrayList(vtkDataSetAttributes* attributes)
{
  std::string names;
  for (int a = 0; a < attributes->GetNumberOfArrays(); ++a)
  {
    const char* name = attributes->GetArrayName(a);
    names += (a ? ", '" : "'") + std::string(name ? name : "(unnamed)") + "'";
  }
  return names.empty() ? "none" : names;
}

/// Geometry statistics used for the automatic step: cell size, shortest edge.
template <typename GridT>
void MeasureCells(const GridT& grid, PreparedGrid& prepared)
{
  std::vector<double> sizes, edges;
  const long long cells = grid.NumberOfCells();
  const long long stride = std::max(1LL, cells / 20000);
  for (long long id = 0; id < cells; id += stride)
  {
    int ijk[3];
    grid.CellIndex(id, ijk);
    TrilinearGeometry cell;
    grid.LoadGeometry(ijk[0], ijk[1], ijk[2], cell);
    const double volume = std::fabs(cell.Jacobian(Vec3(0.5, 0.5, 0.5)).Determinant());
    if (volume > 0.0)
    {
      sizes.push_back(std::cbrt(volume));
    }
    double shortest = HUGE_VAL;
    for (int a = 0; a < 3; ++a)
    {
      const double edge = Norm(cell.Jacobian(Vec3(0.5, 0.5, 0.5)).Col[a]);
      if (edge > 0.0)
      {
        shortest = std::min(shortest, edge);
      }
    }
    if (shortest < HUGE_VAL)
    {
      edges.push_back(shortest);
    }
  }
  auto quantile = [](std::vector<double>& values, double q) {
    if (values.empty())
    {
      return 0.0;
    }
    const auto nth = values.begin() + static_cast<long long>(q * (values.size() - 1));
    std::nth_element(values.begin(), nth, values.end());
    return *nth;
  };
  const double medianSize = quantile(sizes, 0.5);
  const double smallEdge = quantile(edges, 0.05);
  prepared.AutomaticStep = medianSize > 0.0 ? 0.5 * medianSize : 0.01 * prepared.Diagonal;
  prepared.SmallestEdge = smallEdge > 0.0 ? smallEdge : prepared.AutomaticStep;
}
} // namespace

//------------------------------------------------------------------------------
struct vtkCurvilinearRayCaster::Internals
{
  vtkSmartPointer<vtkStructuredGrid> Input;
  vtkSmartPointer<vtkVolumeProperty> Property;
  vtkSmartPointer<vtkCamera> Camera;
  vtkSmartPointer<vtkLightCollection> Lights;
  vtkSmartPointer<vtkFloatArray> RayEnd;
  vtkNew<vtkFloatArray> Image;

  PreparedGrid Grid;
  unsigned long long Generations = 0;

  TransferFunction Transfer;
  vtkVolumeProperty* TransferProperty = nullptr;
  vtkMTimeType TransferTime = 0;

  std::vector<long long> VisibleBricks;
  unsigned long long VisibilityGridGeneration = 0;
  vtkMTimeType VisibilityTransferTime = 0;

  /// Everything the last image depends on; equal keys mean the image can be reused.
  std::vector<unsigned long long> FrameKey;
};

vtkStandardNewMacro(vtkCurvilinearRayCaster);

//------------------------------------------------------------------------------
vtkCurvilinearRayCaster::vtkCurvilinearRayCaster()
  : ArrayAssociation(vtkDataObject::FIELD_ASSOCIATION_POINTS)
  , Internal(new Internals)
{
  this->Internal->Image->SetNumberOfComponents(4);
  this->Internal->Image->SetName("RGBA");
}

//------------------------------------------------------------------------------
vtkCurvilinearRayCaster::~vtkCurvilinearRayCaster() = default;

//------------------------------------------------------------------------------
void vtkCurvilinearRayCaster::SetInputData(vtkStructuredGrid* grid)
{
  if (this->Internal->Input != grid)
  {
    this->Internal->Input = grid;
    this->Modified();
  }
}
vtkStructuredGrid* vtkCurvilinearRayCaster::GetInput()
{
  return this->Internal->Input;
}
void vtkCurvilinearRayCaster::SetVolumeProperty(vtkVolumeProperty* property)
{
  if (this->Internal->Property != property)
  {
    this->Internal->Property = property;
    this->Modified();
  }
}
vtkVolumeProperty* vtkCurvilinearRayCaster::GetVolumeProperty()
{
  return this->Internal->Property;
}
void vtkCurvilinearRayCaster::SetCamera(vtkCamera* camera)
{
  if (this->Internal->Camera != camera)
  {
    this->Internal->Camera = camera;
    this->Modified();
  }
}
vtkCamera* vtkCurvilinearRayCaster::GetCamera()
{
  return this->Internal->Camera;
}
void vtkCurvilinearRayCaster::SetLights(vtkLightCollection* lights)
{
  if (this->Internal->Lights != lights)
  {
    this->Internal->Lights = lights;
    this->Modified();
  }
}
vtkLightCollection* vtkCurvilinearRayCaster::GetLights()
{
  return this->Internal->Lights;
}
void vtkCurvilinearRayCaster::SetRayEndDistances(vtkFloatArray* distances)
{
  if (this->Internal->RayEnd != distances)
  {
    this->Internal->RayEnd = distances;
    this->Modified();
  }
}
vtkFloatArray* vtkCurvilinearRayCaster::GetRayEndDistances()
{
  return this->Internal->RayEnd;
}
vtkFloatArray* vtkCurvilinearRayCaster::GetImage()
{
  return this->Internal->Image;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearRayCaster::Fail(const std::string& message)
{
  // Report a problem once, not on every frame that meets it again.
  if (message != this->ReportedError)
  {
    vtkErrorMacro(<< message);
    this->ReportedError = message;
  }
  this->ErrorMessage = message;
  return false;
}

//------------------------------------------------------------------------------
double vtkCurvilinearRayCaster::GetEffectiveSampleDistance() const
{
  double step = this->SampleDistance > 0.0 ? this->SampleDistance : this->Internal->Grid.AutomaticStep;
  if (this->LocatorStrategy == NEAREST_POINT_FIXED_STEP)
  {
    // Range 1 finds the nearest point only if it moves by at most one index per step.
    step = std::min(step, 0.5 * this->Internal->Grid.SmallestEdge);
  }
  return step;
}

//------------------------------------------------------------------------------
std::string vtkCurvilinearRayCaster::UseThreadedBackend()
{
  const std::string current = vtkSMPTools::GetBackend() ? vtkSMPTools::GetBackend() : "";
  if (current == "Sequential" && !std::getenv("VTK_SMP_BACKEND_IN_USE"))
  {
    for (const char* backend : { "STDThread", "TBB", "OpenMP" })
    {
      if (vtkSMPTools::SetBackend(backend))
      {
        break;
      }
    }
  }
  return vtkSMPTools::GetBackend() ? vtkSMPTools::GetBackend() : "";
}

//------------------------------------------------------------------------------
namespace
{
/// Fills prepared's array fields; returns an error message or an empty string.
std::string SelectScalars(vtkStructuredGrid* grid, const std::string& name, int association,
  int component, PreparedGrid& prepared)
{
  const bool cells = association == vtkDataObject::FIELD_ASSOCIATION_CELLS;
  if (!cells && association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    return "array association must be points or cells (got " + std::to_string(association) + ")";
  }
  vtkDataSetAttributes* attributes =
    cells ? static_cast<vtkDataSetAttributes*>(grid->GetCellData()) : grid->GetPointData();
  const char* where = cells ? "cell" : "point";
  vtkDataArray* array = name.empty() ? attributes->GetScalars() : attributes->GetArray(name.c_str());
  if (!array)
  {
    vtkDataSetAttributes* other =
      cells ? static_cast<vtkDataSetAttributes*>(grid->GetPointData()) : grid->GetCellData();
    std::ostringstream message;
    if (name.empty())
    {
      message << "the grid has no active " << where << " scalars";
    }
    else
    {
      message << "the grid has no " << where << " array named '" << name << "'";
      if (other->GetArray(name.c_str()))
      {
        message << " (there is a " << (cells ? "point" : "cell")
                << " array of that name: check the association)";
      }
    }
    message << "; " << where << " arrays: " << ArrayList(attributes);
    return message.str();
  }
  const char* label = array->GetName() ? array->GetName() : "(active scalars)";
  const long long expected = cells ? prepared.Index.NumberOfCells() : prepared.Index.NumberOfPoints();
  if (array->GetNumberOfTuples() != expected)
  {
    return std::string("array '") + label + "' has " + std::to_string(array->GetNumberOfTuples()) +
      " tuples but the grid has " + std::to_string(expected) + " " + where + "s";
  }
  const int components = array->GetNumberOfComponents();
  if (component >= components)
  {
    return std::string("array '") + label + "' has " + std::to_string(components) +
      " component(s); component " + std::to_string(component) + " does not exist";
  }
  prepared.ScalarAssociation = cells ? Association::Cells : Association::Points;
  prepared.ScalarCopy.clear();
  if (auto* f = vtkFloatArray::FastDownCast(array))
  {
    prepared.Scalars = f->GetPointer(0);
    prepared.DoubleScalars = false;
  }
  else if (auto* d = vtkDoubleArray::FastDownCast(array))
  {
    prepared.Scalars = d->GetPointer(0);
    prepared.DoubleScalars = true;
  }
  else
  {
    // Integer and other value types: one converted copy of the selected values.
    prepared.ScalarCopy.resize(static_cast<std::size_t>(expected));
    for (long long n = 0; n < expected; ++n)
    {
      prepared.ScalarCopy[n] = component >= 0 ? array->GetComponent(n, component) : array->GetTuple1(n);
      if (component < 0)
      {
        double sum = 0.0;
        for (int c = 0; c < components; ++c)
        {
          const double v = array->GetComponent(n, c);
          sum += v * v;
        }
        prepared.ScalarCopy[n] = std::sqrt(sum);
      }
    }
    prepared.Scalars = prepared.ScalarCopy.data();
    prepared.DoubleScalars = true;
    prepared.ScalarStride = 1;
    prepared.ScalarComponent = 0;
    return std::string();
  }
  prepared.ScalarStride = components;
  prepared.ScalarComponent = components == 1 ? 0 : component;
  return std::string();
}

/// Marks cells blanked by vtkGhostType (HIDDENCELL, HIDDENPOINT on a corner, or
/// DUPLICATECELL: owned and rendered by another piece).
void FindHiddenCells(vtkStructuredGrid* grid, PreparedGrid& prepared)
{
  prepared.HiddenCells.clear();
  vtkUnsignedCharArray* cellGhosts = grid->GetCellGhostArray();
  vtkUnsignedCharArray* pointGhosts = grid->GetPointGhostArray();
  const unsigned char cellMask =
    vtkDataSetAttributes::HIDDENCELL | vtkDataSetAttributes::DUPLICATECELL;
  const unsigned char pointMask = vtkDataSetAttributes::HIDDENPOINT;
  if (!cellGhosts && !pointGhosts)
  {
    return;
  }
  const GridIndexSpace& index = prepared.Index;
  const long long cells = index.NumberOfCells();
  std::vector<std::uint64_t> bits(static_cast<std::size_t>((cells + 63) / 64), 0);
  bool any = false;
  for (long long id = 0; id < cells; ++id)
  {
    bool hidden = cellGhosts && (cellGhosts->GetValue(id) & cellMask);
    if (!hidden && pointGhosts)
    {
      int ijk[3];
      index.CellIndex(id, ijk);
      for (int c = 0; c < 8 && !hidden; ++c)
      {
        const long long point = index.PointId(ijk[0] + (c & 1), ijk[1] + ((c >> 1) & 1),
          ijk[2] + ((c >> 2) & 1));
        hidden = pointGhosts->GetValue(point) & pointMask;
      }
    }
    if (hidden)
    {
      bits[static_cast<std::size_t>(id >> 6)] |= std::uint64_t(1) << (id & 63);
      any = true;
    }
  }
  if (any)
  {
    prepared.HiddenCells.swap(bits);
  }
}
} // namespace

//------------------------------------------------------------------------------
bool vtkCurvilinearRayCaster::Render()
{
  this->ErrorMessage.clear();
  Internals& in = *this->Internal;
  Statistics stats;
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();

  vtkStructuredGrid* grid = in.Input;
  if (!grid)
  {
    return this->Fail("no input grid");
  }
  if (!in.Property)
  {
    return this->Fail("no volume property (transfer functions)");
  }
  if (!in.Camera)
  {
    return this->Fail("no camera");
  }
  const int width = this->ImageSize[0], height = this->ImageSize[1];
  if (width < 1 || height < 1 || width > MaximumImageSide || height > MaximumImageSide)
  {
    return this->Fail("image size " + std::to_string(width) + " x " + std::to_string(height) +
      " is out of range (1 to " + std::to_string(MaximumImageSide) + " pixels per side)");
  }
  if (in.RayEnd &&
    in.RayEnd->GetNumberOfValues() != static_cast<vtkIdType>(width) * height)
  {
    return this->Fail("ray end distances have " + std::to_string(in.RayEnd->GetNumberOfValues()) +
      " values for an image of " + std::to_string(static_cast<long long>(width) * height) + " pixels");
  }

  // Grid and array: rebuilt only when they changed.
  PreparedGrid& prepared = in.Grid;
  const bool gridChanged = prepared.Grid != grid || prepared.GridTime != grid->GetMTime() ||
    prepared.ArrayName != this->ArrayName || prepared.AssociationKey != this->ArrayAssociation ||
    prepared.ComponentKey != this->ArrayComponent || prepared.Generation == 0;
  if (gridChanged)
  {
    prepared.Grid = nullptr; // invalid until complete
    int dims[3];
    grid->GetDimensions(dims);
    if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
    {
      return this->Fail("the grid has " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
        " x " + std::to_string(dims[2]) +
        " points; volume rendering needs at least 2 points along each index axis");
    }
    prepared.Index.SetPointDimensions(dims);
    vtkPoints* points = grid->GetPoints();
    if (!points || points->GetNumberOfPoints() != prepared.Index.NumberOfPoints())
    {
      return this->Fail("the grid's dimensions say " +
        std::to_string(prepared.Index.NumberOfPoints()) + " points but it has " +
        std::to_string(points ? points->GetNumberOfPoints() : 0));
    }
    vtkDataArray* coordinates = points->GetData();
    prepared.PointCopy.clear();
    if (auto* f = vtkFloatArray::FastDownCast(coordinates))
    {
      prepared.Points = f->GetPointer(0);
      prepared.DoublePoints = false;
    }
    else if (auto* d = vtkDoubleArray::FastDownCast(coordinates))
    {
      prepared.Points = d->GetPointer(0);
      prepared.DoublePoints = true;
    }
    else
    {
      prepared.PointCopy.resize(static_cast<std::size_t>(3 * prepared.Index.NumberOfPoints()));
      for (long long n = 0; n < prepared.Index.NumberOfPoints(); ++n)
      {
        coordinates->GetTuple(n, &prepared.PointCopy[3 * n]);
      }
      prepared.Points = prepared.PointCopy.data();
      prepared.DoublePoints = true;
    }
    // Non-finite coordinates would poison every structure below: refuse them by name.
    double lo[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL }, hi[3] = { -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
    for (long long n = 0; n < prepared.Index.NumberOfPoints(); ++n)
    {
      double x[3];
      coordinates->GetTuple(n, x);
      for (int a = 0; a < 3; ++a)
      {
        if (!std::isfinite(x[a]))
        {
          const long long i = n % dims[0], j = (n / dims[0]) % dims[1], k = n / (static_cast<long long>(dims[0]) * dims[1]);
          return this->Fail("grid point " + std::to_string(n) + " (i=" + std::to_string(i) +
            ", j=" + std::to_string(j) + ", k=" + std::to_string(k) +
            ") has a non-finite coordinate");
        }
        lo[a] = std::min(lo[a], x[a]);
        hi[a] = std::max(hi[a], x[a]);
      }
    }
    prepared.Origin = Vec3(0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2]));
    prepared.Diagonal = std::max(1e-300,
      std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
        (hi[2] - lo[2]) * (hi[2] - lo[2])));
    const std::string scalarError =
      SelectScalars(grid, this->ArrayName, this->ArrayAssociation, this->ArrayComponent, prepared);
    if (!scalarError.empty())
    {
      return this->Fail(scalarError);
    }
    FindHiddenCells(grid, prepared);
    WithGridView(prepared, [&prepared](const auto& view) {
      prepared.Boundary.Build(view);
      prepared.BrickSet.BuildGeometry(view);
      prepared.BrickSet.BuildRanges(view);
      MeasureCells(view, prepared);
    });
    prepared.ValueRange[0] = HUGE_VAL;
    prepared.ValueRange[1] = -HUGE_VAL;
    for (long long b = 0; b < prepared.BrickSet.NumberOfBricks(); ++b)
    {
      prepared.ValueRange[0] = std::min<double>(prepared.ValueRange[0], prepared.BrickSet.RangeMin(b));
      prepared.ValueRange[1] = std::max<double>(prepared.ValueRange[1], prepared.BrickSet.RangeMax(b));
    }
    prepared.Grid = grid;
    prepared.GridTime = grid->GetMTime();
    prepared.ArrayName = this->ArrayName;
    prepared.AssociationKey = this->ArrayAssociation;
    prepared.ComponentKey = this->ArrayComponent;
    prepared.Generation = ++in.Generations;
  }

  // Transfer functions: copied only when the property changed.
  vtkVolumeProperty* property = in.Property;
  if (in.TransferProperty != property || in.TransferTime != property->GetMTime())
  {
    if (property->GetColorChannels(0) == 1)
    {
      in.Transfer.SetGray(property->GetGrayTransferFunction(0));
    }
    else
    {
      in.Transfer.SetColor(property->GetRGBTransferFunction(0));
    }
    in.Transfer.SetOpacity(property->GetScalarOpacity(0));
    in.TransferProperty = property;
    in.TransferTime = property->GetMTime();
  }
  const double unitDistance = property->GetScalarOpacityUnitDistance(0);
  if (!(unitDistance > 0.0) || !std::isfinite(unitDistance))
  {
    return this->Fail("the scalar opacity unit distance must be positive (got " +
      std::to_string(unitDistance) + ")");
  }

  // Bricks that the opacity function can make visible.
  const bool skipping = this->EmptySpaceSkipping && this->BlendMode == COMPOSITE_BLEND;
  if (in.VisibilityGridGeneration != prepared.Generation || in.VisibilityTransferTime != in.TransferTime)
  {
    in.VisibleBricks.clear();
    for (long long b = 0; b < prepared.BrickSet.NumberOfBricks(); ++b)
    {
      const float lo = prepared.BrickSet.RangeMin(b), hi = prepared.BrickSet.RangeMax(b);
      if (lo <= hi && in.Transfer.Opacity.Maximum(lo, hi) > 0.0)
      {
        in.VisibleBricks.push_back(b);
      }
    }
    in.VisibilityGridGeneration = prepared.Generation;
    in.VisibilityTransferTime = in.TransferTime;
  }
  timer->StopTimer();
  stats.PrepareSeconds = timer->GetElapsedTime();
  stats.AccelerationBytes = static_cast<long long>(prepared.Boundary.MemorySize() +
    prepared.BrickSet.MemorySize() + prepared.HiddenCells.size() * sizeof(std::uint64_t) +
    in.VisibleBricks.size() * sizeof(long long) + prepared.PointCopy.size() * sizeof(double) +
    prepared.ScalarCopy.size() * sizeof(double));

  // An unchanged frame returns the previous image.
  std::vector<unsigned long long> key = { prepared.Generation, in.TransferTime,
    in.Camera->GetMTime(), this->GetMTime(), static_cast<unsigned long long>(width),
    static_cast<unsigned long long>(height), in.RayEnd ? in.RayEnd->GetMTime() : 0 };
  if (in.Lights)
  {
    key.push_back(in.Lights->GetMTime());
    in.Lights->InitTraversal();
    while (vtkLight* light = in.Lights->GetNextItem())
    {
      key.push_back(light->GetMTime());
    }
  }
  if (key == in.FrameKey)
  {
    stats.Cached = true;
    stats.AccelerationBytes = this->LastStatistics.AccelerationBytes;
    this->LastStatistics = stats;
    return true;
  }
  in.FrameKey.clear();

  // Camera, relative to the grid's local origin.
  vtkCamera* camera = in.Camera;
  FrameInputs frame;
  const Vec3 origin = prepared.Origin;
  auto local = [&origin](const double* x) { return Vec3(x[0], x[1], x[2]) - origin; };
  frame.Camera.SetFrame(local(camera->GetPosition()), local(camera->GetFocalPoint()),
    Vec3(camera->GetViewUp()[0], camera->GetViewUp()[1], camera->GetViewUp()[2]));
  if (!(Norm(frame.Camera.Up) > 0.5) || !(Norm(frame.Camera.Direction) > 0.5))
  {
    return this->Fail("the camera's position, focal point and view up do not define a view "
                      "(coincident points or view up parallel to the view direction)");
  }
  frame.Camera.Parallel = camera->GetParallelProjection() != 0;
  frame.Camera.ParallelScale = camera->GetParallelScale();
  frame.Camera.Width = width;
  frame.Camera.Height = height;
  frame.Camera.Aspect = this->ViewportAspect > 0.0 ? this->ViewportAspect
                                                    : static_cast<double>(width) / height;
  const double angle = camera->GetViewAngle() * vtkMath::Pi() / 360.0;
  frame.Camera.TanHalfAngle = std::tan(angle);
  if (camera->GetUseHorizontalViewAngle())
  {
    frame.Camera.TanHalfAngle /= frame.Camera.Aspect;
  }
  frame.Camera.WindowCenter[0] = camera->GetWindowCenter()[0];
  frame.Camera.WindowCenter[1] = camera->GetWindowCenter()[1];
  if (frame.Camera.Parallel ? !(frame.Camera.ParallelScale > 0.0)
                            : !(angle > 0.0 && angle < 0.5 * vtkMath::Pi()))
  {
    return this->Fail(frame.Camera.Parallel ? "parallel scale must be positive"
                                            : "view angle must be between 0 and 180 degrees");
  }
  frame.NearPlaneDistance = this->NearPlaneDistance;
  frame.RayEnd = in.RayEnd ? in.RayEnd->GetPointer(0) : nullptr;
  frame.DepthTolerance = 1e-9 * prepared.Diagonal;

  // Shading: property coefficients and the lights (a headlight if there are none).
  Shading shading;
  shading.Enabled = property->GetShade(0) && this->BlendMode == COMPOSITE_BLEND;
  shading.Ambient = property->GetAmbient(0);
  shading.Diffuse = property->GetDiffuse(0);
  shading.Specular = property->GetSpecular(0);
  shading.SpecularPower = property->GetSpecularPower(0);
  shading.ToViewer = -1.0 * frame.Camera.Direction;
  if (in.Lights)
  {
    in.Lights->InitTraversal();
    while (vtkLight* light = in.Lights->GetNextItem())
    {
      if (!light->GetSwitch())
      {
        continue;
      }
      ShadingLight l;
      const double intensity = light->GetIntensity();
      const double* diffuse = light->GetDiffuseColor();
      const double* specular = light->GetSpecularColor();
      l.Diffuse = intensity * Vec3(diffuse[0], diffuse[1], diffuse[2]);
      l.Specular = intensity * Vec3(specular[0], specular[1], specular[2]);
      Vec3 position, focal;
      if (light->LightTypeIsHeadlight())
      {
        position = frame.Camera.Position;
        focal = local(camera->GetFocalPoint());
      }
      else
      {
        position = local(light->GetTransformedPosition());
        focal = local(light->GetTransformedFocalPoint());
      }
      l.Positional = light->GetPositional() != 0;
      l.Position = position;
      l.ToLight = Normalized(position - focal);
      shading.Lights.push_back(l);
    }
  }
  if (shading.Lights.empty())
  {
    ShadingLight headlight;
    headlight.ToLight = shading.ToViewer;
    headlight.Diffuse = headlight.Specular = Vec3(1.0, 1.0, 1.0);
    shading.Lights.push_back(headlight);
  }

  frame.Boundary = &prepared.Boundary;
  frame.BrickSet = &prepared.BrickSet;
  frame.VisibleBricks = skipping ? &in.VisibleBricks : nullptr;
  frame.Transfer = &in.Transfer;
  frame.Strategy = static_cast<vtkCurvilinear::LocatorStrategy>(this->LocatorStrategy);
  frame.Settings.Step = this->GetEffectiveSampleDistance();
  frame.Settings.UnitDistance = unitDistance;
  frame.Settings.TerminationThreshold = this->EarlyTerminationThreshold;
  frame.Settings.Blend = static_cast<vtkCurvilinear::BlendMode>(this->BlendMode);
  const double valueScale = std::max(prepared.ValueRange[1] - prepared.ValueRange[0],
    1e-12 * std::max(std::fabs(prepared.ValueRange[0]), std::fabs(prepared.ValueRange[1])));
  frame.Settings.GradientScale = 1e-9 * std::max(valueScale, 1e-300) / prepared.Diagonal;
  frame.Settings.Shader = shading.Enabled ? &shading : nullptr;

  in.Image->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  timer->StartTimer();
  FrameCounters counters;
  WithGridView(prepared, [&](const auto& view) {
    using GridT = std::decay_t<decltype(view)>;
    FrameRenderer<GridT> renderer(view, frame, in.Image->GetPointer(0));
    counters = renderer.Render();
  });
  in.Image->Modified();
  timer->StopTimer();
  stats.RenderSeconds = timer->GetElapsedTime();
  stats.Rays = counters.Rays;
  stats.Samples = counters.March.Samples;
  stats.RaysTerminatedEarly = counters.March.RaysTerminatedEarly;
  stats.CellsVisited = counters.March.Locator.CellsVisited;
  stats.WalkSteps = counters.March.Locator.WalkSteps;
  stats.GlobalSearches = counters.March.Locator.GlobalSearches;
  stats.PointsCompared = counters.March.Locator.PointsCompared;
  stats.BoundaryTests = counters.BoundaryTests;
  this->LastStatistics = stats;
  in.FrameKey = key;
  this->ReportedError.clear();
  return true;
}

//------------------------------------------------------------------------------
void vtkCurvilinearRayCaster::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Input: " << this->Internal->Input.Get() << "\n";
  os << indent << "ArrayName: " << (this->ArrayName.empty() ? "(active scalars)" : this->ArrayName) << "\n";
  os << indent << "ArrayAssociation: " << this->ArrayAssociation << "\n";
  os << indent << "ArrayComponent: " << this->ArrayComponent << "\n";
  os << indent << "VolumeProperty: " << this->Internal->Property.Get() << "\n";
  os << indent << "Camera: " << this->Internal->Camera.Get() << "\n";
  os << indent << "Lights: " << this->Internal->Lights.Get() << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "ViewportAspect: " << this->ViewportAspect << "\n";
  os << indent << "NearPlaneDistance: " << this->NearPlaneDistance << "\n";
  os << indent << "RayEndDistances: " << this->Internal->RayEnd.Get() << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "LocatorStrategy: " << this->LocatorStrategy << "\n";
  os << indent << "EarlyTerminationThreshold: " << this->EarlyTerminationThreshold << "\n";
  os << indent << "BlendMode: " << this->BlendMode << "\n";
  os << indent << "EmptySpaceSkipping: " << this->EmptySpaceSkipping << "\n";
}
