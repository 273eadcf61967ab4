// The rendering core's public face: inputs, caching between frames, camera and lights,
// and the frame's orchestration. No OpenGL here: this must build and run without a display.
#include "vtkCurvilinearRayCaster.h"

#include "vtkCurvilinearFrame.h"
#include "vtkCurvilinearPreparedGrid.h"

#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"
#include "vtkTimerLog.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include <sys/resource.h>
#include <unistd.h>

using namespace vtkCurvilinear;

namespace
{
/// Largest image side accepted; beyond it the image alone would not fit in memory.
constexpr int MaximumImageSide = 16384;

/// The structured grids of the input, in a fixed order; an error message if it has others.
std::string CollectGrids(vtkDataObject* input, std::vector<vtkStructuredGrid*>& grids)
{
  grids.clear();
  if (auto* grid = vtkStructuredGrid::SafeDownCast(input))
  {
    grids.push_back(grid);
    return std::string();
  }
  auto* composite = vtkCompositeDataSet::SafeDownCast(input);
  if (!composite)
  {
    return std::string("the input is a ") + input->GetClassName() +
      "; expected a vtkStructuredGrid or a composite dataset of them";
  }
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(composite->NewIterator());
  it->SkipEmptyNodesOn();
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    auto* grid = vtkStructuredGrid::SafeDownCast(it->GetCurrentDataObject());
    if (!grid)
    {
      return "block " + std::to_string(it->GetCurrentFlatIndex()) + " is a " +
        it->GetCurrentDataObject()->GetClassName() + "; only structured grids can be rendered";
    }
    if (grid->GetNumberOfPoints() > 0)
    {
      grids.push_back(grid);
    }
  }
  return std::string();
}

/// The camera in a block's local coordinates; false if it does not define a view.
bool MakeCamera(vtkCamera* camera, const Vec3& origin, int width, int height, double aspect,
  RayCamera& out)
{
  auto local = [&origin](const double* x) { return Vec3(x[0], x[1], x[2]) - origin; };
  const double* up = camera->GetViewUp();
  out.SetFrame(local(camera->GetPosition()), local(camera->GetFocalPoint()), Vec3(up[0], up[1], up[2]));
  out.Parallel = camera->GetParallelProjection() != 0;
  out.ParallelScale = camera->GetParallelScale();
  out.Width = width;
  out.Height = height;
  out.Aspect = aspect;
  const double angle = camera->GetViewAngle() * vtkMath::Pi() / 360.0;
  out.TanHalfAngle = std::tan(angle);
  if (camera->GetUseHorizontalViewAngle())
  {
    out.TanHalfAngle /= aspect;
  }
  out.WindowCenter[0] = camera->GetWindowCenter()[0];
  out.WindowCenter[1] = camera->GetWindowCenter()[1];
  return Norm(out.Up) > 0.5 && Norm(out.Direction) > 0.5 &&
    (out.Parallel ? out.ParallelScale > 0.0 : (angle > 0.0 && angle < 0.5 * vtkMath::Pi()));
}

/// The property's Phong coefficients and the lights in a block's local coordinates (a
/// headlight if none is on).
Shading MakeShading(vtkVolumeProperty* property, vtkLightCollection* lights, vtkCamera* camera,
  const RayCamera& local, const Vec3& origin, bool enabled)
{
  Shading shading;
  shading.Enabled = enabled;
  shading.Ambient = property->GetAmbient(0);
  shading.Diffuse = property->GetDiffuse(0);
  shading.Specular = property->GetSpecular(0);
  shading.SpecularPower = property->GetSpecularPower(0);
  shading.ToViewer = -1.0 * local.Direction;
  auto toLocal = [&origin](const double* x) { return Vec3(x[0], x[1], x[2]) - origin; };
  if (lights)
  {
    lights->InitTraversal();
    while (vtkLight* light = lights->GetNextItem())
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
      // A headlight follows the camera whether or not a renderer has updated it.
      const bool head = light->LightTypeIsHeadlight();
      const Vec3 position = head ? local.Position : toLocal(light->GetTransformedPosition());
      const Vec3 focal = head ? toLocal(camera->GetFocalPoint()) : toLocal(light->GetTransformedFocalPoint());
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
  return shading;
}

void CopyFragments(const FragmentImage& fragments, vtkIdTypeArray* offsets, vtkDoubleArray* values)
{
  offsets->SetNumberOfValues(static_cast<vtkIdType>(fragments.Offsets.size()));
  for (std::size_t p = 0; p < fragments.Offsets.size(); ++p)
  {
    offsets->SetValue(static_cast<vtkIdType>(p), fragments.Offsets[p]);
  }
  values->SetNumberOfComponents(6);
  values->SetNumberOfTuples(static_cast<vtkIdType>(fragments.Fragments.size()));
  double* out = values->GetPointer(0);
  for (const Fragment& f : fragments.Fragments)
  {
    *out++ = f.T0;
    *out++ = f.T1;
    for (double v : f.Value)
    {
      *out++ = v;
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
struct vtkCurvilinearRayCaster::Internals
{
  vtkSmartPointer<vtkDataObject> Input;
  vtkSmartPointer<vtkVolumeProperty> Property;
  vtkSmartPointer<vtkCamera> Camera;
  vtkSmartPointer<vtkLightCollection> Lights;
  vtkSmartPointer<vtkFloatArray> RayEnd;
  vtkNew<vtkFloatArray> Image;
  vtkNew<vtkIdTypeArray> FragmentOffsets;
  vtkNew<vtkDoubleArray> Fragments;

  std::vector<std::unique_ptr<PreparedGrid>> Blocks;
  unsigned long long Generations = 0;
  double EffectiveStep = 0.0;

  TransferFunction Transfer;
  vtkVolumeProperty* TransferProperty = nullptr;
  vtkMTimeType TransferTime = 0;

  /// Everything the last frame depends on; equal keys mean the frame can be reused.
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
void vtkCurvilinearRayCaster::SetInputData(vtkDataObject* input)
{
  if (this->Internal->Input != input)
  {
    this->Internal->Input = input;
    this->Modified();
  }
}
vtkDataObject* vtkCurvilinearRayCaster::GetInput()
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
vtkIdTypeArray* vtkCurvilinearRayCaster::GetFragmentOffsets()
{
  return this->Internal->FragmentOffsets;
}
vtkDoubleArray* vtkCurvilinearRayCaster::GetFragments()
{
  return this->Internal->Fragments;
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
  return this->Internal->EffectiveStep;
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
long long vtkCurvilinearRayCaster::GetMemoryLimit()
{
  long long limit = -1;
  const long long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGESIZE);
  if (pages > 0 && pageSize > 0)
  {
    limit = pages * pageSize;
  }
  // Under a limit, what the process already uses is not available any more.
  for (const auto& resource :
    { std::make_pair(RLIMIT_AS, "VmSize:"), std::make_pair(RLIMIT_DATA, "VmData:") })
  {
    rlimit current;
    if (getrlimit(resource.first, &current) == 0 && current.rlim_cur != RLIM_INFINITY)
    {
      long long used = 0;
      std::ifstream status("/proc/self/status");
      std::string key;
      long long kib = 0;
      while (status >> key)
      {
        if (key == resource.second && status >> kib)
        {
          used = 1024 * kib;
          break;
        }
      }
      const long long bytes = std::max(0LL, static_cast<long long>(current.rlim_cur) - used);
      limit = limit < 0 ? bytes : std::min(limit, bytes);
    }
  }
  return limit < 0 ? (1LL << 62) : limit;
}

//------------------------------------------------------------------------------
std::string vtkCurvilinearRayCaster::FormatBytes(long long bytes)
{
  char text[64];
  const double mib = bytes / 1048576.0;
  if (mib >= 10240.0)
  {
    std::snprintf(text, sizeof(text), "%.1f GiB", mib / 1024.0);
  }
  else
  {
    std::snprintf(text, sizeof(text), "%.1f MiB", mib);
  }
  return text;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearRayCaster::Render()
{
  // The sizes are checked before allocating (GetMemoryLimit); this is the last resort for
  // what no estimate foresaw (the per-frame tile bins, memory taken by others).
  try
  {
    return this->RenderChecked();
  }
  catch (const std::bad_alloc&)
  {
    this->Internal->FrameKey.clear();
    this->Internal->Blocks.clear();
    return this->Fail("out of memory while preparing the grid or rendering the image of " +
      std::to_string(this->ImageSize[0]) + " x " + std::to_string(this->ImageSize[1]) +
      " pixels (an allocation failed; this process may still allocate " +
      FormatBytes(GetMemoryLimit()) + ")");
  }
}

//------------------------------------------------------------------------------
bool vtkCurvilinearRayCaster::RenderChecked()
{
  this->ErrorMessage.clear();
  this->AbortRender = false;
  Internals& in = *this->Internal;
  Statistics stats;
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();

  if (!in.Input)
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
  const long long pixels = static_cast<long long>(width) * height;
  // The RGBA float image (and, for fragment output, its per-pixel offsets).
  const long long imageBytes = pixels * (16 + (this->FragmentOutput ? 8 : 0));
  if (imageBytes > GetMemoryLimit())
  {
    return this->Fail("an image of " + std::to_string(width) + " x " + std::to_string(height) +
      " pixels needs " + FormatBytes(imageBytes) + ", more than the " +
      FormatBytes(GetMemoryLimit()) +
      " this process may still allocate (physical memory, or its address-space limit)");
  }
  if (in.RayEnd && in.RayEnd->GetNumberOfValues() != pixels)
  {
    return this->Fail("ray end distances have " + std::to_string(in.RayEnd->GetNumberOfValues()) +
      " values for an image of " + std::to_string(pixels) + " pixels");
  }
  std::vector<vtkStructuredGrid*> grids;
  const std::string inputError = CollectGrids(in.Input, grids);
  if (!inputError.empty())
  {
    return this->Fail(inputError);
  }

  // Grids and arrays: prepared again only when they changed.
  const ArraySelection selection{ this->ArrayName, this->ArrayAssociation, this->ArrayComponent };
  std::vector<std::unique_ptr<PreparedGrid>> blocks(grids.size());
  for (std::size_t b = 0; b < grids.size(); ++b)
  {
    for (auto& old : in.Blocks)
    {
      if (old && old->Matches(grids[b], selection))
      {
        blocks[b] = std::move(old);
        break;
      }
    }
    if (!blocks[b])
    {
      blocks[b].reset(new PreparedGrid);
      const std::string error = blocks[b]->Prepare(grids[b], selection, ++in.Generations);
      if (!error.empty())
      {
        in.Blocks.clear();
        return this->Fail(grids.size() > 1 ? "block " + std::to_string(b) + ": " + error : error);
      }
    }
  }
  in.Blocks = std::move(blocks);

  if (!this->UpdateTransferFunctions())
  {
    return false;
  }
  vtkVolumeProperty* property = in.Property;
  const double unitDistance = property->GetScalarOpacityUnitDistance(0);
  if (!(unitDistance > 0.0) || !std::isfinite(unitDistance))
  {
    return this->Fail("the scalar opacity unit distance must be positive (got " +
      std::to_string(unitDistance) + ")");
  }
  double valueRange[2] = { HUGE_VAL, -HUGE_VAL };
  for (const auto& block : in.Blocks)
  {
    block->UpdateVisibility(in.Transfer, in.TransferTime);
    valueRange[0] = std::min(valueRange[0], block->ValueRange()[0]);
    valueRange[1] = std::max(valueRange[1], block->ValueRange()[1]);
    stats.AccelerationBytes += static_cast<long long>(block->MemorySize());
  }
  stats.Blocks = static_cast<int>(in.Blocks.size());
  timer->StopTimer();
  stats.PrepareSeconds = timer->GetElapsedTime();

  // An unchanged frame keeps the previous image (or fragments).
  std::vector<unsigned long long> key = { in.TransferTime, in.Camera->GetMTime(), this->GetMTime(),
    in.RayEnd ? in.RayEnd->GetMTime() : 0 };
  for (const auto& block : in.Blocks)
  {
    key.push_back(block->Generation());
  }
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
    this->LastStatistics = stats;
    return true;
  }
  in.FrameKey.clear();

  // Each block sees the camera and the lights in its own local coordinates.
  vtkCamera* camera = in.Camera;
  const double aspect = this->ViewportAspect > 0.0 ? this->ViewportAspect : static_cast<double>(width) / height;
  FrameSettings settings;
  if (!MakeCamera(camera, Vec3(), width, height, aspect, settings.Camera))
  {
    return this->Fail("the camera does not define a view (position and focal point coincide, "
                      "view up parallel to the view direction, or a view angle or parallel "
                      "scale out of range)");
  }
  settings.NearPlaneDistance = this->NearPlaneDistance;
  settings.RayEnd = in.RayEnd ? in.RayEnd->GetPointer(0) : nullptr;
  settings.Transfer = &in.Transfer;
  settings.Blend = static_cast<vtkCurvilinear::BlendMode>(this->BlendMode);
  settings.Abort = &this->AbortRender;
  const bool composite = this->BlendMode == COMPOSITE_BLEND;
  const double valueScale = std::max(valueRange[1] - valueRange[0],
    1e-12 * std::max(std::fabs(valueRange[0]), std::fabs(valueRange[1])));
  std::vector<std::unique_ptr<BlockTracer>> tracers;
  std::vector<const BlockTracer*> active;
  in.EffectiveStep = HUGE_VAL;
  for (const auto& block : in.Blocks)
  {
    BlockFrame frame;
    MakeCamera(camera, block->Origin(), width, height, aspect, frame.Camera);
    frame.Lighting = MakeShading(property, in.Lights, camera, frame.Camera, block->Origin(),
      property->GetShade(0) && composite);
    double step = this->SampleDistance > 0.0 ? this->SampleDistance : block->AutomaticStep();
    if (this->LocatorStrategy == NEAREST_POINT_FIXED_STEP)
    {
      // Range 1 finds the nearest point only if it moves by at most one index per step.
      step = std::min(step, 0.5 * block->SmallestEdge());
    }
    // A step absurdly small for the grid would never finish: refuse it by name.
    constexpr double MostSamplesAcross = 1e6;
    if (!(step * MostSamplesAcross >= block->Diagonal()))
    {
      return this->Fail("sample distance " + std::to_string(step) +
        " is too small for this grid: more than a million samples across its diagonal of " +
        std::to_string(block->Diagonal()) + " (the smallest accepted is " +
        std::to_string(block->Diagonal() / MostSamplesAcross) + ")");
    }
    in.EffectiveStep = std::min(in.EffectiveStep, step);
    frame.Settings.Step = step;
    frame.Settings.UnitDistance = unitDistance;
    frame.Settings.TerminationThreshold = this->EarlyTerminationThreshold;
    frame.Settings.Abort = &this->AbortRender;
    frame.Settings.Blend = settings.Blend;
    frame.Settings.GradientScale = 1e-9 * std::max(valueScale, 1e-300) / block->Diagonal();
    frame.Strategy = static_cast<vtkCurvilinear::LocatorStrategy>(this->LocatorStrategy);
    tracers.push_back(block->NewTracer(frame, this->EmptySpaceSkipping && composite));
    active.push_back(tracers.back().get());
  }

  timer->StartTimer();
  for (const auto& tracer : tracers)
  {
    tracer->Bin();
  }
  in.Image->SetNumberOfTuples(pixels);
  if (in.Image->GetNumberOfTuples() != pixels)
  {
    return this->Fail("cannot allocate the image of " + std::to_string(width) + " x " +
      std::to_string(height) + " pixels (" + FormatBytes(16 * pixels) + ")");
  }
  FragmentImage fragments;
  bool completed;
  auto progress = [this](double fraction) {
    this->InvokeEvent(vtkCommand::ProgressEvent, &fraction);
    return !this->AbortRender;
  };
  const FrameCounters counters = RenderFrame(active, settings, in.Image->GetPointer(0),
    this->FragmentOutput ? &fragments : nullptr, progress, completed);
  if (!completed)
  {
    // Asked for, so not reported as an error.
    this->AbortRender = false;
    this->ErrorMessage = "the render was aborted";
    return false;
  }
  if (this->FragmentOutput)
  {
    CopyFragments(fragments, in.FragmentOffsets, in.Fragments);
    in.FragmentOffsets->Modified();
    in.Fragments->Modified();
  }
  in.Image->Modified();
  timer->StopTimer();
  stats.RenderSeconds = timer->GetElapsedTime();
  stats.Rays = counters.Rays;
  stats.Samples = counters.March.Samples;
  stats.RaysTerminatedEarly = counters.RaysTerminatedEarly;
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
bool vtkCurvilinearRayCaster::CompositeFragments(
  const std::vector<vtkIdTypeArray*>& offsets, const std::vector<vtkDoubleArray*>& fragments)
{
  Internals& in = *this->Internal;
  const long long pixels = static_cast<long long>(this->ImageSize[0]) * this->ImageSize[1];
  if (offsets.size() != fragments.size())
  {
    return this->Fail("fragments: " + std::to_string(offsets.size()) + " offset arrays for " +
      std::to_string(fragments.size()) + " fragment arrays");
  }
  std::vector<FragmentImage> parts(offsets.size());
  for (std::size_t n = 0; n < parts.size(); ++n)
  {
    if (!offsets[n] || !fragments[n] || offsets[n]->GetNumberOfValues() != pixels + 1 ||
      fragments[n]->GetNumberOfComponents() != 6 ||
      offsets[n]->GetValue(pixels) != fragments[n]->GetNumberOfTuples())
    {
      return this->Fail("fragments of part " + std::to_string(n) + " do not fit an image of " +
        std::to_string(pixels) + " pixels");
    }
    parts[n].Offsets.assign(offsets[n]->GetPointer(0), offsets[n]->GetPointer(0) + pixels + 1);
    parts[n].Fragments.resize(static_cast<std::size_t>(fragments[n]->GetNumberOfTuples()));
    const double* values = fragments[n]->GetPointer(0);
    for (Fragment& f : parts[n].Fragments)
    {
      f = { values[0], values[1], { values[2], values[3], values[4], values[5] } };
      values += 6;
    }
  }
  if (!in.Property)
  {
    return this->Fail("no volume property (transfer functions)");
  }
  if (!this->UpdateTransferFunctions())
  {
    return false;
  }
  std::vector<const FragmentImage*> pointers;
  for (const FragmentImage& part : parts)
  {
    pointers.push_back(&part);
  }
  in.Image->SetNumberOfTuples(pixels);
  vtkCurvilinear::CompositeFragments(pointers, static_cast<int>(pixels), in.Transfer,
    static_cast<vtkCurvilinear::BlendMode>(this->BlendMode), in.Image->GetPointer(0));
  in.Image->Modified();
  return true;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearRayCaster::UpdateTransferFunctions()
{
  Internals& in = *this->Internal;
  vtkVolumeProperty* property = in.Property;
  if (in.TransferProperty == property && in.TransferTime == property->GetMTime())
  {
    return true;
  }
  const std::string error = in.Transfer.Set(property);
  if (!error.empty())
  {
    in.TransferProperty = nullptr; // checked again next frame
    return this->Fail(error);
  }
  in.TransferProperty = property;
  in.TransferTime = property->GetMTime();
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
  os << indent << "FragmentOutput: " << this->FragmentOutput << "\n";
  os << indent << "AbortRender: " << this->AbortRender.load() << "\n";
}
