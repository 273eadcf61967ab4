// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// The rendering core's public face: inputs, caching between frames, camera and lights,
// and the frame's orchestration. No OpenGL here: this must build and run without a display.
#include "vtkCurvilinearRayCaster.h"

#include "vtkCurvilinearFrame.h"
#include "vtkCurvilinearPreintegration.h"
#include "vtkCurvilinearPreparedGrid.h"
#include "vtkCurvilinearSystem.h"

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
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"
#include "vtkTimerLog.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <new>
#include <string>
#include <utility>
#include <vector>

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
bool MakeCamera(
  vtkCamera* camera, const Vec3& origin, int width, int height, double aspect, RayCamera& out)
{
  auto local = [&origin](const double* x) { return Vec3(x[0], x[1], x[2]) - origin; };
  const double* up = camera->GetViewUp();
  out.SetFrame(
    local(camera->GetPosition()), local(camera->GetFocalPoint()), Vec3(up[0], up[1], up[2]));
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
      const Vec3 focal =
        head ? toLocal(camera->GetFocalPoint()) : toLocal(light->GetTransformedFocalPoint());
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
/// The frame's counts and its error estimate (over `values` channel values) in stats.
void CountInto(
  const FrameCounters& counters, double values, vtkCurvilinearRayCaster::Statistics& stats)
{
  stats.Rays = counters.Rays;
  stats.Samples = counters.March.Samples;
  stats.RaysTerminatedEarly = counters.RaysTerminatedEarly;
  stats.CellsVisited = counters.March.Locator.CellsVisited + counters.March.Walk.Cells;
  stats.WalkSteps = counters.March.Locator.WalkSteps;
  stats.GlobalSearches = counters.March.Locator.GlobalSearches;
  stats.PointsCompared = counters.March.Locator.PointsCompared;
  stats.BoundaryTests = counters.BoundaryTests;
  stats.Jumps = counters.March.Jumps;
  stats.FaceTests = counters.March.Walk.FaceTests;
  stats.AllFaceTests = counters.March.Walk.AllFaceTests;
  stats.SubPieces = counters.March.Integration.SubPieces;
  stats.Evaluations = counters.March.Integration.Evaluations;
  stats.ShadedSamples = counters.March.Integration.Shaded;
  stats.UnlocatedPositions = counters.March.Integration.Unlocated;
  const StageClock& stages = counters.March.Stages;
  static_assert(
    StageCount == vtkCurvilinearRayCaster::Statistics::NumberOfStages, "one time per stage");
  const double scale =
    stages.TimedRays > 0 ? static_cast<double>(counters.Rays) / stages.TimedRays : 0.0;
  for (int k = 0; k < StageCount; ++k)
  {
    stats.StageSeconds[k] = std::max(0.0, scale * stages.Seconds[k]);
  }
  stats.EstimatedRMSE = 255.0 * std::sqrt(counters.EstimateSquares / values);
  stats.EstimatedMaximum = 255.0 * counters.EstimateMaximum;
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
  vtkNew<vtkFloatArray> ErrorEstimate;
  vtkNew<vtkIdTypeArray> FragmentOffsets;
  vtkNew<vtkDoubleArray> Fragments;

  std::vector<std::unique_ptr<PreparedGrid>> Blocks;
  unsigned long long Generations = 0;
  double EffectiveStep = 0.0;
  double EffectiveThreshold = 0.0;

  TransferFunction Transfer;
  Preintegration Table; // of Transfer, for the property's unit distance
  vtkVolumeProperty* TransferProperty = nullptr;
  vtkMTimeType TransferTime = 0;

  /// Everything the last frame depends on; equal keys mean the frame can be reused.
  std::vector<unsigned long long> FrameKey;

  /// The frame's inputs and sizes, and the input's grids; an error message, or empty.
  std::string CheckInputs(
    const vtkCurvilinearRayCaster& caster, std::vector<vtkStructuredGrid*>& grids) const;
  /// Blocks for grids, reusing those prepared for the same grid and array.
  std::string PrepareBlocks(
    const std::vector<vtkStructuredGrid*>& grids, const ArraySelection& selection);
  /// Brick visibility for the current transfer functions; the blocks' value range.
  void UpdateVisibility(double valueRange[2], long long& accelerationBytes);
  std::vector<unsigned long long> MakeFrameKey(vtkCurvilinearRayCaster& caster) const;
  /// The frame's camera and settings, and one tracer per block.
  std::string MakeTracers(const vtkCurvilinearRayCaster& caster, const double valueRange[2],
    FrameSettings& settings, std::vector<std::unique_ptr<BlockTracer>>& tracers);
  /// The diagonal of all blocks' bounds: the length the tolerance is shared out over.
  double DatasetDiagonal() const;
  /// The fixed step of a block's sampled stretches, or why the sample distance is refused.
  static std::string BlockStep(
    const vtkCurvilinearRayCaster& caster, const PreparedGrid& block, double& step);
  /// Bins, allocates the image and renders it; completed is false when it was aborted.
  std::string CastRays(vtkCurvilinearRayCaster& caster, const FrameSettings& settings,
    const std::vector<std::unique_ptr<BlockTracer>>& tracers, FrameCounters& counters,
    bool& completed);
};

vtkStandardNewMacro(vtkCurvilinearRayCaster);

//------------------------------------------------------------------------------
const char* vtkCurvilinearRayCaster::GetStageName(int stage)
{
  static const char* const names[Statistics::NumberOfStages] = { "rays", "first_sample", "walk",
    "colour", "shading", "fixed_steps" };
  return stage >= 0 && stage < Statistics::NumberOfStages ? names[stage] : nullptr;
}

//------------------------------------------------------------------------------
vtkCurvilinearRayCaster::vtkCurvilinearRayCaster()
  : ArrayAssociation(vtkDataObject::FIELD_ASSOCIATION_POINTS)
  , Internal(new Internals)
{
  this->Internal->Image->SetNumberOfComponents(4);
  this->Internal->Image->SetName("RGBA");
  this->Internal->ErrorEstimate->SetNumberOfComponents(4);
  this->Internal->ErrorEstimate->SetName("ErrorEstimate");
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
vtkFloatArray* vtkCurvilinearRayCaster::GetErrorEstimate()
{
  return this->Internal->ErrorEstimate;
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
double vtkCurvilinearRayCaster::GetEffectiveTerminationThreshold() const
{
  return this->Internal->EffectiveThreshold;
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
      vtkCurvilinearSystem::FormatBytes(vtkCurvilinearSystem::GetMemoryLimit()) + ")");
  }
}

//------------------------------------------------------------------------------
std::string vtkCurvilinearRayCaster::Internals::CheckInputs(
  const vtkCurvilinearRayCaster& caster, std::vector<vtkStructuredGrid*>& grids) const
{
  if (!this->Input)
  {
    return "no input grid";
  }
  if (!this->Property)
  {
    return "no volume property (transfer functions)";
  }
  if (!this->Camera)
  {
    return "no camera";
  }
  const int width = caster.ImageSize[0], height = caster.ImageSize[1];
  if (width < 1 || height < 1 || width > MaximumImageSide || height > MaximumImageSide)
  {
    return "image size " + std::to_string(width) + " x " + std::to_string(height) +
      " is out of range (1 to " + std::to_string(MaximumImageSide) + " pixels per side)";
  }
  const long long pixels = static_cast<long long>(width) * height;
  // The RGBA float image (and, for fragment output, its per-pixel offsets).
  const long long imageBytes = pixels * (16 + (caster.FragmentOutput ? 8 : 0));
  const long long limit = vtkCurvilinearSystem::GetMemoryLimit();
  if (imageBytes > limit)
  {
    return "an image of " + std::to_string(width) + " x " + std::to_string(height) +
      " pixels needs " + vtkCurvilinearSystem::FormatBytes(imageBytes) + ", more than the " +
      vtkCurvilinearSystem::FormatBytes(limit) +
      " this process may still allocate (physical memory, or its address-space limit)";
  }
  if (this->RayEnd && this->RayEnd->GetNumberOfValues() != pixels)
  {
    return "ray end distances have " + std::to_string(this->RayEnd->GetNumberOfValues()) +
      " values for an image of " + std::to_string(pixels) + " pixels";
  }
  const double unitDistance = this->Property->GetScalarOpacityUnitDistance(0);
  if (!(unitDistance > 0.0) || !std::isfinite(unitDistance))
  {
    return "the scalar opacity unit distance must be positive (got " +
      std::to_string(unitDistance) + ")";
  }
  return CollectGrids(this->Input, grids);
}

//------------------------------------------------------------------------------
std::string vtkCurvilinearRayCaster::Internals::PrepareBlocks(
  const std::vector<vtkStructuredGrid*>& grids, const ArraySelection& selection)
{
  std::vector<std::unique_ptr<PreparedGrid>> blocks(grids.size());
  for (std::size_t b = 0; b < grids.size(); ++b)
  {
    for (auto& old : this->Blocks)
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
      const std::string error = blocks[b]->Prepare(grids[b], selection, ++this->Generations);
      if (!error.empty())
      {
        this->Blocks.clear();
        return grids.size() > 1 ? "block " + std::to_string(b) + ": " + error : error;
      }
    }
  }
  this->Blocks = std::move(blocks);
  return std::string();
}

//------------------------------------------------------------------------------
void vtkCurvilinearRayCaster::Internals::UpdateVisibility(
  double valueRange[2], long long& accelerationBytes)
{
  valueRange[0] = HUGE_VAL;
  valueRange[1] = -HUGE_VAL;
  accelerationBytes = 0;
  for (const auto& block : this->Blocks)
  {
    block->UpdateVisibility(this->Transfer, this->TransferTime);
    valueRange[0] = std::min(valueRange[0], block->ValueRange()[0]);
    valueRange[1] = std::max(valueRange[1], block->ValueRange()[1]);
    accelerationBytes += static_cast<long long>(block->MemorySize());
  }
}

//------------------------------------------------------------------------------
std::vector<unsigned long long> vtkCurvilinearRayCaster::Internals::MakeFrameKey(
  vtkCurvilinearRayCaster& caster) const
{
  std::vector<unsigned long long> key = { this->TransferTime, this->Camera->GetMTime(),
    caster.GetMTime(), this->RayEnd ? this->RayEnd->GetMTime() : 0 };
  for (const auto& block : this->Blocks)
  {
    key.push_back(block->Generation());
  }
  if (this->Lights)
  {
    key.push_back(this->Lights->GetMTime());
    this->Lights->InitTraversal();
    while (vtkLight* light = this->Lights->GetNextItem())
    {
      key.push_back(light->GetMTime());
    }
  }
  return key;
}

//------------------------------------------------------------------------------
std::string vtkCurvilinearRayCaster::Internals::MakeTracers(const vtkCurvilinearRayCaster& caster,
  const double valueRange[2], FrameSettings& settings,
  std::vector<std::unique_ptr<BlockTracer>>& tracers)
{
  // Each block sees the camera and the lights in its own local coordinates.
  const int width = caster.ImageSize[0], height = caster.ImageSize[1];
  const double aspect =
    caster.ViewportAspect > 0.0 ? caster.ViewportAspect : static_cast<double>(width) / height;
  if (!MakeCamera(this->Camera, Vec3(), width, height, aspect, settings.Camera))
  {
    return "the camera does not define a view (position and focal point coincide, view up "
           "parallel to the view direction, or a view angle or parallel scale out of range)";
  }
  settings.NearPlaneDistance = caster.NearPlaneDistance;
  settings.RayEnd = this->RayEnd ? this->RayEnd->GetPointer(0) : nullptr;
  settings.Transfer = &this->Transfer;
  settings.Blend = static_cast<vtkCurvilinear::BlendMode>(caster.BlendMode);
  settings.Abort = &caster.AbortRender;
  const bool composite = caster.BlendMode == COMPOSITE_BLEND;
  const double valueScale = std::max(valueRange[1] - valueRange[0],
    1e-12 * std::max(std::fabs(valueRange[0]), std::fabs(valueRange[1])));
  vtkVolumeProperty* property = this->Property;
  const bool shade = property->GetShade(0) && composite;
  const bool walk = caster.LocatorStrategy == CELL_WALK;
  // The cell walk's frame: relative to the camera, the same for every block.
  const double* eye = this->Camera->GetPosition();
  const Vec3 frameOrigin(eye[0], eye[1], eye[2]);
  RayCamera frameCamera;
  MakeCamera(this->Camera, frameOrigin, width, height, aspect, frameCamera);
  const Shading frameLighting =
    MakeShading(property, this->Lights, this->Camera, frameCamera, frameOrigin, shade);
  const double tolerance = caster.Tolerance / 255.0;
  const double referenceLength =
    caster.ReferenceLength > 0.0 ? caster.ReferenceLength : this->DatasetDiagonal();
  this->EffectiveThreshold = caster.EarlyTerminationThreshold >= 0.0
    ? caster.EarlyTerminationThreshold
    : 1.0 - 0.25 * tolerance;
  this->EffectiveStep = HUGE_VAL;
  for (const auto& block : this->Blocks)
  {
    BlockFrame frame;
    MakeCamera(this->Camera, block->Origin(), width, height, aspect, frame.Camera);
    frame.Lighting =
      MakeShading(property, this->Lights, this->Camera, frame.Camera, block->Origin(), shade);
    frame.FrameOrigin = frameOrigin;
    frame.FrameCamera = frameCamera;
    frame.FrameLighting = frameLighting;
    frame.Integration.Table = &this->Table;
    frame.Integration.Tolerance = tolerance;
    frame.Integration.ReferenceLength = std::max(referenceLength, 1e-300);
    frame.Integration.MaximumStep = caster.SampleDistance > 0.0 ? caster.SampleDistance : HUGE_VAL;
    frame.Integration.StopTransmittance = 1.0 - this->EffectiveThreshold;
    double step;
    const std::string refused = BlockStep(caster, *block, step);
    if (!refused.empty())
    {
      return refused;
    }
    this->EffectiveStep =
      std::min(this->EffectiveStep, walk ? frame.Integration.MaximumStep : step);
    frame.Settings.Step = step;
    frame.Settings.UnitDistance = property->GetScalarOpacityUnitDistance(0);
    frame.Settings.TerminationThreshold = this->EffectiveThreshold;
    frame.Settings.Abort = &caster.AbortRender;
    frame.Settings.Blend = settings.Blend;
    frame.Settings.GradientScale = 1e-9 * std::max(valueScale, 1e-300) / block->Diagonal();
    frame.Integration.GradientScale = frame.Settings.GradientScale;
    frame.Integration.NormalCosine =
      std::cos(std::min(0.3, 0.5 / std::sqrt(property->GetSpecularPower(0) + 1.0)));
    frame.Strategy = static_cast<vtkCurvilinear::LocatorStrategy>(caster.LocatorStrategy);
    tracers.push_back(block->NewTracer(frame, caster.EmptySpaceSkipping && composite));
  }
  return std::string();
}

//------------------------------------------------------------------------------
double vtkCurvilinearRayCaster::Internals::DatasetDiagonal() const
{
  double bounds[6] = { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL };
  for (const auto& block : this->Blocks)
  {
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] = std::min(bounds[2 * a], block->Bounds()[2 * a]);
      bounds[2 * a + 1] = std::max(bounds[2 * a + 1], block->Bounds()[2 * a + 1]);
    }
  }
  return std::sqrt(vtkMath::Distance2BetweenPoints(
    Vec3(bounds[0], bounds[2], bounds[4]).Data, Vec3(bounds[1], bounds[3], bounds[5]).Data));
}

//------------------------------------------------------------------------------
std::string vtkCurvilinearRayCaster::Internals::BlockStep(
  const vtkCurvilinearRayCaster& caster, const PreparedGrid& block, double& step)
{
  step = caster.SampleDistance > 0.0 ? caster.SampleDistance : block.AutomaticStep();
  if (caster.LocatorStrategy == NEAREST_POINT_FIXED_STEP)
  {
    // Range 1 finds the nearest point only if it moves by at most one index per step.
    step = std::min(step, 0.5 * block.SmallestEdge());
  }
  // A step absurdly small for the grid would never finish: refuse it by name.
  constexpr double MostSamplesAcross = 1e6;
  if (!(step * MostSamplesAcross >= block.Diagonal()))
  {
    return "sample distance " + std::to_string(step) +
      " is too small for this grid: more than a million samples across its diagonal of " +
      std::to_string(block.Diagonal()) + " (the smallest accepted is " +
      std::to_string(block.Diagonal() / MostSamplesAcross) + ")";
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string vtkCurvilinearRayCaster::Internals::CastRays(vtkCurvilinearRayCaster& caster,
  const FrameSettings& settings, const std::vector<std::unique_ptr<BlockTracer>>& tracers,
  FrameCounters& counters, bool& completed)
{
  completed = false;
  std::vector<const BlockTracer*> active;
  for (const auto& tracer : tracers)
  {
    tracer->Bin();
    active.push_back(tracer.get());
  }
  const long long pixels = static_cast<long long>(caster.ImageSize[0]) * caster.ImageSize[1];
  this->Image->SetNumberOfTuples(pixels);
  if (this->Image->GetNumberOfTuples() != pixels)
  {
    return "cannot allocate the image of " + std::to_string(caster.ImageSize[0]) + " x " +
      std::to_string(caster.ImageSize[1]) + " pixels (" +
      vtkCurvilinearSystem::FormatBytes(16 * pixels) + ")";
  }
  FrameSettings frameSettings = settings;
  if (caster.ErrorEstimateOutput && !caster.FragmentOutput)
  {
    this->ErrorEstimate->SetNumberOfTuples(pixels);
    frameSettings.ErrorImage = this->ErrorEstimate->GetPointer(0);
  }
  FragmentImage fragments;
  auto progress = [&caster](double fraction)
  {
    caster.InvokeEvent(vtkCommand::ProgressEvent, &fraction);
    return !caster.AbortRender;
  };
  counters = RenderFrame(active, frameSettings, this->Image->GetPointer(0),
    caster.FragmentOutput ? &fragments : nullptr, progress, completed);
  if (!completed)
  {
    return std::string();
  }
  if (caster.FragmentOutput)
  {
    CopyFragments(fragments, this->FragmentOffsets, this->Fragments);
    this->FragmentOffsets->Modified();
    this->Fragments->Modified();
  }
  this->Image->Modified();
  if (frameSettings.ErrorImage)
  {
    this->ErrorEstimate->Modified();
  }
  return std::string();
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

  // Grids and arrays are prepared again only when they changed.
  std::vector<vtkStructuredGrid*> grids;
  std::string error = in.CheckInputs(*this, grids);
  if (error.empty())
  {
    error = in.PrepareBlocks(
      grids, ArraySelection{ this->ArrayName, this->ArrayAssociation, this->ArrayComponent });
  }
  if (!error.empty())
  {
    return this->Fail(error);
  }
  if (!this->UpdateTransferFunctions())
  {
    return false;
  }
  double valueRange[2];
  in.UpdateVisibility(valueRange, stats.AccelerationBytes);
  stats.Blocks = static_cast<int>(in.Blocks.size());
  timer->StopTimer();
  stats.PrepareSeconds = timer->GetElapsedTime();

  // An unchanged frame keeps the previous image (or fragments).
  std::vector<unsigned long long> key = in.MakeFrameKey(*this);
  if (key == in.FrameKey)
  {
    stats.Cached = true;
    this->LastStatistics = stats;
    return true;
  }
  in.FrameKey.clear();

  FrameSettings settings;
  std::vector<std::unique_ptr<BlockTracer>> tracers;
  error = in.MakeTracers(*this, valueRange, settings, tracers);
  if (!error.empty())
  {
    return this->Fail(error);
  }
  timer->StartTimer();
  FrameCounters counters;
  bool completed;
  error = in.CastRays(*this, settings, tracers, counters, completed);
  if (!error.empty())
  {
    return this->Fail(error);
  }
  if (!completed)
  {
    // Asked for, so not reported as an error.
    this->AbortRender = false;
    this->ErrorMessage = "the render was aborted";
    return false;
  }
  timer->StopTimer();
  stats.RenderSeconds = timer->GetElapsedTime();
  CountInto(counters, 4.0 * this->ImageSize[0] * this->ImageSize[1], stats);
  stats.TableError = in.Table.TableError();
  this->LastStatistics = stats;
  in.FrameKey = std::move(key);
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
  const double unitDistance = property->GetScalarOpacityUnitDistance(0);
  if (unitDistance > 0.0 && std::isfinite(unitDistance))
  {
    in.Table.Build(in.Transfer, unitDistance);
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
  os << indent << "ArrayName: " << (this->ArrayName.empty() ? "(active scalars)" : this->ArrayName)
     << "\n";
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
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "ReferenceLength: " << this->ReferenceLength << "\n";
  os << indent << "ErrorEstimateOutput: " << this->ErrorEstimateOutput << "\n";
  os << indent << "BlendMode: " << this->BlendMode << "\n";
  os << indent << "EmptySpaceSkipping: " << this->EmptySpaceSkipping << "\n";
  os << indent << "FragmentOutput: " << this->FragmentOutput << "\n";
  os << indent << "AbortRender: " << this->AbortRender.load() << "\n";
}
