// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkCurvilinearVolumeMapper: the VTK volume mapper over the curvilinear ray caster.
//
// This file only translates between VTK's rendering (renderer, camera, lights, vtkVolume,
// depth buffer, display helper) and vtkCurvilinearRayCaster. It must make no OpenGL calls
// (drawing is vtkRayCastImageDisplayHelper's job) and cast no rays (the caster's job):
// anything about sampling, shading or compositing belongs in Filters/RayCast.
#include "vtkCurvilinearVolumeMapper.h"

#include "vtkCurvilinearRayCaster.h"
#include "vtkCurvilinearSystem.h"
#include "vtkCurvilinearVolumeMapperSupport.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkCommunicator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkRayCastImageDisplayHelper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace
{
using namespace vtkCurvilinearVolumeMapperSupport;

/// Depth (0 = near plane, 1 = far plane) at which the image quad is drawn. The rays
/// already end at the opaque geometry, so the quad must pass the depth test everywhere:
/// it goes just behind the near plane.
constexpr float QuadDepth = 1.0e-6f;

/// What process 0 tells the others at the start of a parallel frame.
enum FrameHeader
{
  HeaderImageWidth = 0,
  HeaderImageHeight,
  HeaderImageSampleDistance,
  HeaderSize
};

/// The length of the diagonal of bounds (xmin, xmax, ymin, ...).
double Diagonal(const double bounds[6])
{
  const double dx = bounds[1] - bounds[0], dy = bounds[3] - bounds[2], dz = bounds[5] - bounds[4];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}
} // namespace

//------------------------------------------------------------------------------
struct vtkCurvilinearVolumeMapper::Internals
{
  vtkNew<vtkCurvilinearRayCaster> Caster;
  vtkSmartPointer<vtkRayCastImageDisplayHelper> Helper;
  vtkNew<vtkTimerLog> Timer;
  // Observes the caster's ErrorEvent so that the caster prints nothing: the mapper, the
  // object the application configured, reports each problem itself, once.
  vtkNew<vtkCallbackCommand> ErrorSink;

  // The window of the frame being rendered (for its abort check), and whether this frame
  // was aborted on request, which is not an error.
  vtkRenderWindow* Window = nullptr;
  bool AbortRequested = false;

  // The renderer's camera and lights in the coordinates of the grid the caster renders.
  vtkNew<vtkCamera> Camera;
  vtkNew<vtkLightCollection> Lights;
  std::vector<vtkSmartPointer<vtkLight>> LightCopies;

  // The volume property with its unit distance in grid units (when the volume is scaled).
  vtkNew<vtkVolumeProperty> ScaledProperty;
  vtkVolumeProperty* ScaledSource = nullptr;
  vtkMTimeType ScaledSourceTime = 0;
  double ScaledFactor = 0.0;

  // World-space copy of the input, for volume matrices that are not similarities.
  vtkSmartPointer<vtkDataObject> WorldGrid;
  vtkDataObject* WorldGridSource = nullptr;
  vtkMTimeType WorldGridSourceTime = 0;
  double WorldGridMatrix[16] = { 0.0 };

  // Per-ray end distances and the buffers they are made from.
  vtkNew<vtkFloatArray> RayEnd;
  std::vector<float> RayEndScratch;
  std::vector<float> RayEndLocal;
  std::vector<float> Depth;

  // Parallel frames: this process's (empty) fragments when it renders nothing, and on
  // process 0 the fragments gathered from every process.
  vtkNew<vtkIdTypeArray> NoOffsets;
  vtkNew<vtkDoubleArray> NoFragments;
  std::vector<vtkIdType> GatheredOffsets;
  std::vector<double> GatheredFragments;

  // The image handed to the display helper: 16-bit premultiplied RGBA, power-of-two rows.
  std::vector<unsigned short> Texture;
  int TextureSize[2] = { 0, 0 };

  // Time of the last frame rendered for each (renderer, volume) pair, with the image
  // sample distance it used. The pointers are keys only and are never dereferenced.
  struct FrameRecord
  {
    vtkRenderer* Renderer;
    vtkVolume* Volume;
    double Seconds;
    float ImageSampleDistance;
  };
  std::vector<FrameRecord> Frames;

  FrameRecord* FindFrame(vtkRenderer* ren, vtkVolume* vol)
  {
    for (FrameRecord& record : this->Frames)
    {
      if (record.Renderer == ren && record.Volume == vol)
      {
        return &record;
      }
    }
    return nullptr;
  }
};

vtkStandardNewMacro(vtkCurvilinearVolumeMapper);

//------------------------------------------------------------------------------
vtkCurvilinearVolumeMapper::vtkCurvilinearVolumeMapper()
  : Internal(new Internals)
{
  vtkCurvilinearSystem::UseThreadedBackend();
  this->Internal->Caster->AddObserver(vtkCommand::ErrorEvent, this->Internal->ErrorSink);
  this->Internal->Caster->AddObserver(
    vtkCommand::ProgressEvent, this, &vtkCurvilinearVolumeMapper::OnCasterProgress);
  // Made once; null when no OpenGL implementation is registered (Render() says so).
  this->Internal->Helper =
    vtkSmartPointer<vtkRayCastImageDisplayHelper>::Take(vtkRayCastImageDisplayHelper::New());
  this->Internal->RayEnd->SetName("RayEndDistances");
  this->Internal->NoFragments->SetNumberOfComponents(6);
  vtkMath::UninitializeBounds(this->WholeBounds);
}

//------------------------------------------------------------------------------
vtkCurvilinearVolumeMapper::~vtkCurvilinearVolumeMapper()
{
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
vtkCxxSetObjectMacro(vtkCurvilinearVolumeMapper, Controller, vtkMultiProcessController);

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeMapper::SetInputData(vtkDataObject* input)
{
  this->SetInputDataInternal(0, input);
}

//------------------------------------------------------------------------------
vtkDataObject* vtkCurvilinearVolumeMapper::GetInput()
{
  return this->GetDataObjectInput();
}

//------------------------------------------------------------------------------
vtkCurvilinearRayCaster* vtkCurvilinearVolumeMapper::GetRayCaster()
{
  return this->Internal->Caster;
}

//------------------------------------------------------------------------------
int vtkCurvilinearVolumeMapper::FillInputPortInformation(int vtkNotUsed(port), vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkStructuredGrid");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  // Optional, so that a volume without input gets one "no input" message from Render()
  // instead of a pipeline error every frame.
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
double* vtkCurvilinearVolumeMapper::GetBounds()
{
  if (vtkMath::AreBoundsInitialized(this->WholeBounds))
  {
    std::copy(this->WholeBounds, this->WholeBounds + 6, this->Bounds);
    return this->Bounds;
  }
  vtkMath::UninitializeBounds(this->Bounds);
  if (!this->GetInput())
  {
    return this->Bounds;
  }
  if (this->GetNumberOfInputConnections(0) > 0)
  {
    this->Update();
  }
  vtkDataObject* input = this->GetInput();
  if (auto* grid = vtkStructuredGrid::SafeDownCast(input))
  {
    grid->GetBounds(this->Bounds);
  }
  else if (auto* composite = vtkCompositeDataSet::SafeDownCast(input))
  {
    composite->GetBounds(this->Bounds);
  }
  return this->Bounds;
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeMapper::ReportError(const std::string& message)
{
  if (message == this->LastReportedError)
  {
    return;
  }
  this->LastReportedError = message;
  vtkErrorMacro(<< message);
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Internal->Helper)
  {
    this->Internal->Helper->ReleaseGraphicsResources(window);
  }
}

//------------------------------------------------------------------------------
/// One frame's decisions, made once at its start or by the step that owns them, and read
/// by the later steps.
struct vtkCurvilinearVolumeMapper::Frame
{
  vtkRenderer* Renderer = nullptr;
  vtkVolume* Volume = nullptr;
  vtkCamera* Camera = nullptr; // the renderer's active camera
  /// The controller of a parallel frame (more than one process), null in a serial one. In
  /// a parallel frame every process goes through every communication step, whatever it
  /// holds; one that cannot render contributes no fragments.
  vtkMultiProcessController* Controller = nullptr;
  bool Displays = true; // this process draws the image: the only one, or process 0
  bool CastRays = true; // false: this process takes part in a parallel frame without rays

  vtkDataObject* Input = nullptr;
  std::string ArrayName; // empty: the active scalars
  bool CellData = false;

  int ViewportSize[2] = { 0, 0 }; // the renderer's tiled viewport, in pixels
  int ViewportOrigin[2] = { 0, 0 };
  double Aspect = 1.0;         // its aspect ratio
  int ImageSize[2] = { 0, 0 }; // rays per row and column
  float ImageSampleDistance = 1.0f;

  /// What the caster renders (the input, or its world-space copy) and the scale of the
  /// similarity from its coordinates to eye coordinates.
  vtkDataObject* Grid = nullptr;
  double Scale = 1.0;
  bool Cached = false; // the caster returned its previous image

  /// After an error: a serial frame ends (true); in a parallel one this process goes on
  /// without rays (false), since the other processes wait for it at each step.
  bool EndsWithoutRays()
  {
    this->CastRays = false;
    return !this->Controller;
  }
};

namespace
{
/// Starts a timer and stops it when the frame ends, whichever way it ends.
class FrameTimer
{
public:
  explicit FrameTimer(vtkTimerLog* timer)
    : Timer(timer)
  {
    this->Timer->StartTimer();
  }
  ~FrameTimer()
  {
    if (this->Running)
    {
      this->Timer->StopTimer();
    }
  }
  FrameTimer(const FrameTimer&) = delete;
  FrameTimer& operator=(const FrameTimer&) = delete;

  /// Stops the timer; returns the seconds since it started.
  double Stop()
  {
    this->Timer->StopTimer();
    this->Running = false;
    return this->Timer->GetElapsedTime();
  }

private:
  vtkTimerLog* Timer;
  bool Running = true;
};
} // namespace

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  if (!ren || !vol || !ren->GetRenderWindow() || !ren->GetActiveCamera())
  {
    return;
  }
  Frame frame;
  frame.Renderer = ren;
  frame.Volume = vol;
  frame.Camera = ren->GetActiveCamera();
  if (this->Controller && this->Controller->GetNumberOfProcesses() > 1)
  {
    frame.Controller = this->Controller;
    frame.Displays = this->Controller->GetLocalProcessId() == 0;
  }
  if (!this->SelectInput(frame))
  {
    return;
  }
  FrameTimer timer(this->Internal->Timer);
  if (!this->ChooseImageSize(frame) || !this->SetUpGridSpace(frame))
  {
    return;
  }
  this->SetRayEnds(frame);
  this->ConfigureCaster(frame, this->ScaledProperty(vol->GetProperty(), frame.Scale));
  if (!this->CastFrame(frame))
  {
    return;
  }
  // Parallel: every process's fragments composited on process 0, which alone draws.
  if (frame.Controller &&
    !this->CompositeProcesses(
      frame.Controller, frame.ImageSize[0], frame.ImageSize[1], frame.CastRays, frame.Cached))
  {
    return;
  }
  if (ren->GetRenderWindow()->GetAbortRender() || !this->Internal->Helper)
  {
    return;
  }
  this->Display(frame);
  this->RecordFrame(frame, timer.Stop());
}

//------------------------------------------------------------------------------
bool vtkCurvilinearVolumeMapper::SelectInput(Frame& frame)
{
  // Bring the input up to date (the whole extent: the caster needs the whole grid).
  if (this->GetNumberOfInputConnections(0) > 0)
  {
    this->GetInputAlgorithm()->UpdateWholeExtent();
  }
  frame.Input = this->GetInput();
  if (!frame.Input && !frame.Controller)
  {
    this->ReportError("no input: set a vtkStructuredGrid or a composite dataset of them with "
                      "SetInputData or SetInputConnection");
    return false;
  }
  if (!this->Internal->Helper && frame.Displays)
  {
    this->ReportError("no vtkRayCastImageDisplayHelper implementation: the application must "
                      "initialise VTK::RenderingVolumeOpenGL2 (vtk_module_autoinit)");
    if (!frame.Controller)
    {
      return false;
    }
  }

  // The array, selected as VTK's volume mappers do (on the first grid with points),
  // handed to the caster by name. A process holding no grid renders nothing.
  vtkStructuredGrid* probe = FirstGrid(frame.Input);
  if (!probe)
  {
    if (!frame.Controller)
    {
      this->ReportError("the input holds no structured grid with points");
      return false;
    }
    frame.CastRays = false;
    return true;
  }
  const std::string message =
    SelectArray(probe, { this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName },
      frame.ArrayName, frame.CellData);
  if (!message.empty())
  {
    this->ReportError(message);
    return !frame.EndsWithoutRays();
  }
  return true;
}

//------------------------------------------------------------------------------
float vtkCurvilinearVolumeMapper::ChooseImageSampleDistance(vtkRenderer* ren, vtkVolume* vol)
{
  const double allocated = vol->GetAllocatedRenderTime();
  if (!this->AutoAdjustSampleDistances || allocated >= 1.0)
  {
    return this->ImageSampleDistance;
  }
  const double budget =
    this->InteractiveUpdateRate > 0.0 ? 1.0 / this->InteractiveUpdateRate : allocated;
  const Internals::FrameRecord* record = this->Internal->FindFrame(ren, vol);
  float distance;
  if (record && record->Seconds > 0.0)
  {
    distance = static_cast<float>(
      record->ImageSampleDistance * std::sqrt(record->Seconds / std::max(budget, 1e-6)));
  }
  else
  {
    // No timing yet: start halfway, as vtkFixedPointVolumeRayCastMapper does.
    distance = 0.5f * this->MaximumImageSampleDistance;
  }
  return std::min(
    this->MaximumImageSampleDistance, std::max(this->MinimumImageSampleDistance, distance));
}

//------------------------------------------------------------------------------
bool vtkCurvilinearVolumeMapper::ChooseImageSize(Frame& frame)
{
  int* size = frame.ViewportSize;
  int* origin = frame.ViewportOrigin;
  frame.Renderer->GetTiledSizeAndOrigin(&size[0], &size[1], &origin[0], &origin[1]);
  frame.Aspect = frame.Renderer->GetTiledAspectRatio();
  // Process 0 decides for all.
  double header[HeaderSize] = { 0.0, 0.0, 1.0 };
  if (frame.Displays)
  {
    const float imageSampleDistance = this->ChooseImageSampleDistance(frame.Renderer, frame.Volume);
    if (size[0] >= 1 && size[1] >= 1)
    {
      header[HeaderImageWidth] = std::max(1, static_cast<int>(size[0] / imageSampleDistance));
      header[HeaderImageHeight] = std::max(1, static_cast<int>(size[1] / imageSampleDistance));
    }
    header[HeaderImageSampleDistance] = imageSampleDistance;
  }
  if (frame.Controller)
  {
    frame.Controller->Broadcast(header, HeaderSize, 0);
  }
  frame.ImageSize[0] = static_cast<int>(header[HeaderImageWidth]);
  frame.ImageSize[1] = static_cast<int>(header[HeaderImageHeight]);
  frame.ImageSampleDistance = static_cast<float>(header[HeaderImageSampleDistance]);
  return frame.ImageSize[0] >= 1 && frame.ImageSize[1] >= 1 && size[0] >= 1 && size[1] >= 1;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearVolumeMapper::SetUpGridSpace(Frame& frame)
{
  // The caster renders data G; C maps G's coordinates to eye coordinates and must be a
  // similarity (scale Scale), so that a VTK-style camera in G's coordinates casts the same
  // rays. Normally G is the input and C = ModelView * VolumeMatrix; if that is not a
  // similarity, G is a world-space copy of the input and C = ModelView.
  Internals& in = *this->Internal;
  double modelView[16], volumeMatrix[16], gridToEye[16];
  vtkMatrix4x4::DeepCopy(modelView, frame.Camera->GetModelViewTransformMatrix());
  vtkMatrix4x4::DeepCopy(volumeMatrix, frame.Volume->GetMatrix());
  Multiply(modelView, volumeMatrix, gridToEye);
  frame.Scale = 1.0;
  frame.Grid = frame.Input;
  if (!IsSimilarity(gridToEye, frame.Scale))
  {
    if (!IsSimilarity(modelView, frame.Scale))
    {
      this->ReportError("the camera's model-view matrix has non-uniform scaling or shear, which "
                        "this mapper cannot render");
      if (frame.EndsWithoutRays())
      {
        return false;
      }
      frame.Scale = 1.0;
    }
    else if (frame.CastRays)
    {
      frame.Grid = this->WorldSpaceGrid(frame.Input, volumeMatrix);
    }
    std::copy(modelView, modelView + 16, gridToEye);
  }
  else
  {
    in.WorldGrid = nullptr;
    in.WorldGridSource = nullptr;
  }
  double eyeToGrid[16], worldToGrid[16];
  vtkMatrix4x4::Invert(gridToEye, eyeToGrid);
  Multiply(eyeToGrid, modelView, worldToGrid);
  this->SetGridCamera(frame, eyeToGrid);
  // Lights in grid coordinates (headlights follow the camera in the caster).
  CopyLights(frame.Renderer->GetLights(), worldToGrid, in.Camera, in.Lights, in.LightCopies);
  return true;
}

//------------------------------------------------------------------------------
vtkDataObject* vtkCurvilinearVolumeMapper::WorldSpaceGrid(
  vtkDataObject* input, const double volumeMatrix[16])
{
  Internals& in = *this->Internal;
  const std::size_t matrixBytes = 16 * sizeof(double);
  if (in.WorldGridSource != input || in.WorldGridSourceTime != input->GetMTime() ||
    std::memcmp(in.WorldGridMatrix, volumeMatrix, matrixBytes) != 0 || !in.WorldGrid)
  {
    in.WorldGrid = TransformedCopy(input, volumeMatrix);
    in.WorldGridSource = input;
    in.WorldGridSourceTime = input->GetMTime();
    std::memcpy(in.WorldGridMatrix, volumeMatrix, matrixBytes);
  }
  return in.WorldGrid;
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeMapper::SetGridCamera(Frame& frame, const double eyeToGrid[16])
{
  // The camera in grid coordinates, casting the renderer's rays through the centres of
  // an nx x ny grid of pixels over the viewport.
  vtkCamera* camera = frame.Camera;
  const double origin[4] = { 0.0, 0.0, 0.0, 1.0 }, forward[4] = { 0.0, 0.0, -1.0, 0.0 },
               up[4] = { 0.0, 1.0, 0.0, 0.0 };
  double position[4], direction[4], viewUp[4];
  Apply(eyeToGrid, origin, position);
  Apply(eyeToGrid, forward, direction);
  Apply(eyeToGrid, up, viewUp);
  Normalize3(direction);
  Normalize3(viewUp);
  const double distance = camera->GetDistance() / frame.Scale;
  vtkCamera* gridCamera = this->Internal->Camera;
  gridCamera->SetPosition(position[0], position[1], position[2]);
  gridCamera->SetFocalPoint(position[0] + distance * direction[0],
    position[1] + distance * direction[1], position[2] + distance * direction[2]);
  gridCamera->SetViewUp(viewUp[0], viewUp[1], viewUp[2]);
  gridCamera->SetParallelProjection(camera->GetParallelProjection());
  gridCamera->SetUseHorizontalViewAngle(camera->GetUseHorizontalViewAngle());
  gridCamera->SetViewAngle(camera->GetViewAngle());
  gridCamera->SetParallelScale(camera->GetParallelScale() / frame.Scale);
  gridCamera->SetWindowCenter(camera->GetWindowCenter()[0], camera->GetWindowCenter()[1]);
  vtkCurvilinearRayCaster* caster = this->Internal->Caster;
  caster->SetViewportAspect(frame.Aspect);
  caster->SetNearPlaneDistance(camera->GetClippingRange()[0] / frame.Scale);
}

//------------------------------------------------------------------------------
vtkVolumeProperty* vtkCurvilinearVolumeMapper::ScaledProperty(
  vtkVolumeProperty* property, double scale)
{
  // Optical distances are in world units, so a scaled volume needs its unit distance in
  // grid units.
  if (std::fabs(scale - 1.0) <= 1e-12)
  {
    return property;
  }
  Internals& in = *this->Internal;
  if (in.ScaledSource != property || in.ScaledSourceTime != property->GetMTime() ||
    in.ScaledFactor != scale)
  {
    in.ScaledProperty->DeepCopy(property);
    for (int c = 0; c < VTK_MAX_VRCOMP; ++c)
    {
      in.ScaledProperty->SetScalarOpacityUnitDistance(
        c, property->GetScalarOpacityUnitDistance(c) / scale);
    }
    in.ScaledSource = property;
    in.ScaledSourceTime = property->GetMTime();
    in.ScaledFactor = scale;
  }
  return in.ScaledProperty;
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeMapper::SetRayEnds(Frame& frame)
{
  // Ray ends from the depth buffer of what was rendered before (the far plane if nothing
  // was). In a parallel frame every ray ends at the nearest opaque surface of any process.
  Internals& in = *this->Internal;
  const int width = frame.ViewportSize[0], height = frame.ViewportSize[1];
  const int x = frame.ViewportOrigin[0], y = frame.ViewportOrigin[1];
  bool haveDepth = false;
  if (frame.Renderer->GetNumberOfPropsRendered() > 0)
  {
    in.Depth.resize(static_cast<std::size_t>(width) * height);
    haveDepth = frame.Renderer->GetRenderWindow()->GetZbufferData(
                  x, y, x + width - 1, y + height - 1, in.Depth.data()) == VTK_OK;
  }
  std::vector<float>& ends = frame.Controller ? in.RayEndLocal : in.RayEndScratch;
  RayEndsFromDepth(haveDepth ? in.Depth.data() : nullptr, width, height, frame.ImageSize[0],
    frame.ImageSize[1], frame.Camera, frame.Aspect, frame.Scale, ends);
  if (frame.Controller)
  {
    in.RayEndScratch.resize(ends.size());
    frame.Controller->AllReduce(ends.data(), in.RayEndScratch.data(),
      static_cast<vtkIdType>(ends.size()), vtkCommunicator::MIN_OP);
  }
  // Modified only when the ends change, so that an unchanged frame stays cached.
  vtkFloatArray* rayEnd = in.RayEnd;
  if (rayEnd->GetNumberOfValues() != static_cast<vtkIdType>(in.RayEndScratch.size()) ||
    std::memcmp(
      rayEnd->GetPointer(0), in.RayEndScratch.data(), in.RayEndScratch.size() * sizeof(float)) != 0)
  {
    rayEnd->SetNumberOfComponents(1);
    rayEnd->SetNumberOfValues(static_cast<vtkIdType>(in.RayEndScratch.size()));
    std::copy(in.RayEndScratch.begin(), in.RayEndScratch.end(), rayEnd->GetPointer(0));
    rayEnd->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeMapper::ConfigureCaster(const Frame& frame, vtkVolumeProperty* property)
{
  Internals& in = *this->Internal;
  vtkCurvilinearRayCaster* caster = in.Caster;
  caster->SetInputData(frame.Grid);
  caster->SetArrayName(frame.ArrayName.c_str());
  caster->SetArrayAssociation(frame.CellData ? vtkDataObject::FIELD_ASSOCIATION_CELLS
                                             : vtkDataObject::FIELD_ASSOCIATION_POINTS);
  caster->SetArrayComponent(this->ArrayComponent);
  caster->SetVolumeProperty(property);
  caster->SetCamera(in.Camera);
  caster->SetLights(in.Lights);
  caster->SetImageSize(frame.ImageSize[0], frame.ImageSize[1]);
  caster->SetRayEndDistances(in.RayEnd);
  caster->SetSampleDistance(this->SampleDistance / frame.Scale);
  caster->SetLocatorStrategy(this->LocatorStrategy);
  caster->SetEarlyTerminationThreshold(this->EarlyTerminationThreshold);
  caster->SetTolerance(this->Tolerance);
  // The whole dataset's diagonal, when the application says what the whole is (a parallel
  // run): every process then shares the tolerance out alike.
  caster->SetReferenceLength(
    vtkMath::AreBoundsInitialized(this->WholeBounds) ? Diagonal(this->WholeBounds) : 0.0);
  caster->SetBlendMode(this->BlendMode);
  caster->SetEmptySpaceSkipping(this->EmptySpaceSkipping);
  caster->SetFragmentOutput(frame.Controller != nullptr);
}

//------------------------------------------------------------------------------
bool vtkCurvilinearVolumeMapper::CastFrame(Frame& frame)
{
  Internals& in = *this->Internal;
  vtkCurvilinearRayCaster* caster = in.Caster;
  in.Window = frame.Renderer->GetRenderWindow();
  in.AbortRequested = false;
  this->SetAbortExecute(0);
  this->UpdateProgress(0.0);
  const bool rendered = frame.CastRays && caster->Render();
  in.Window = nullptr;
  if (frame.CastRays && !rendered)
  {
    // A render stopped on request is not an error.
    if (!in.AbortRequested)
    {
      this->ReportError(caster->GetErrorMessage());
    }
    if (frame.EndsWithoutRays())
    {
      return false;
    }
  }
  frame.Cached = frame.CastRays && caster->GetStatistics().Cached;
  if (frame.CastRays && !frame.Controller)
  {
    this->LastReportedError.clear();
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeMapper::Display(const Frame& frame)
{
  // Hand the image over (FillTexture says how rays become texels).
  Internals& in = *this->Internal;
  const int nx = frame.ImageSize[0], ny = frame.ImageSize[1];
  FillTexture(in.Caster->GetImage()->GetPointer(0), nx, ny, in.Texture, in.TextureSize);
  const int texture[2] = { 2 * nx + 1, 2 * ny + 1 };
  int viewportSize[2] = { texture[0], texture[1] }, inUseSize[2] = { texture[0], texture[1] },
      imageOrigin[2] = { 0, 0 };
  in.Helper->SetPreMultipliedColors(1);
  in.Helper->SetPixelScale(1.0f);
  in.Helper->RenderTexture(frame.Volume, frame.Renderer, in.TextureSize, viewportSize, inUseSize,
    imageOrigin, QuadDepth, in.Texture.data());
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeMapper::RecordFrame(const Frame& frame, double seconds)
{
  this->TimeToDraw = seconds;
  this->LastImageSampleDistance = frame.ImageSampleDistance;
  this->LastImageSize[0] = frame.ImageSize[0];
  this->LastImageSize[1] = frame.ImageSize[1];
  // A frame the caster returned from its cache says nothing about the cost of a frame.
  if (frame.Cached)
  {
    return;
  }
  Internals::FrameRecord* record = this->Internal->FindFrame(frame.Renderer, frame.Volume);
  if (!record)
  {
    this->Internal->Frames.push_back({ frame.Renderer, frame.Volume, 0.0, 1.0f });
    record = &this->Internal->Frames.back();
  }
  record->Seconds = seconds;
  record->ImageSampleDistance = frame.ImageSampleDistance;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearVolumeMapper::CompositeProcesses(
  vtkMultiProcessController* controller, int nx, int ny, bool castRays, bool& cached)
{
  Internals& in = *this->Internal;
  vtkCurvilinearRayCaster* caster = in.Caster;
  const bool displays = controller->GetLocalProcessId() == 0;
  const int processes = controller->GetNumberOfProcesses();
  const vtkIdType pixels = static_cast<vtkIdType>(nx) * ny;
  vtkIdTypeArray* offsets = caster->GetFragmentOffsets();
  vtkDoubleArray* fragments = caster->GetFragments();
  if (!castRays)
  {
    in.NoOffsets->SetNumberOfValues(pixels + 1);
    in.NoOffsets->FillValue(0);
    offsets = in.NoOffsets;
    fragments = in.NoFragments;
  }
  const vtkIdType count[2] = { 6 * fragments->GetNumberOfTuples(), cached ? 1 : 0 };
  std::vector<vtkIdType> counts(displays ? 2 * processes : 0);
  controller->Gather(count, counts.data(), 2, 0);
  in.GatheredOffsets.resize(displays ? processes * (pixels + 1) : 0);
  controller->Gather(offsets->GetPointer(0), in.GatheredOffsets.data(), pixels + 1, 0);
  std::vector<vtkIdType> lengths(processes, 0), starts(processes, 0);
  if (displays)
  {
    for (int p = 0; p < processes; ++p)
    {
      lengths[p] = counts[2 * p];
      starts[p] = p > 0 ? starts[p - 1] + lengths[p - 1] : 0;
      cached = cached && counts[2 * p + 1] != 0;
    }
    in.GatheredFragments.resize(static_cast<std::size_t>(starts.back() + lengths.back()));
  }
  controller->GatherV(fragments->GetPointer(0), in.GatheredFragments.data(), count[0],
    lengths.data(), starts.data(), 0);
  if (!displays)
  {
    return false;
  }
  std::vector<vtkSmartPointer<vtkIdTypeArray>> partOffsets;
  std::vector<vtkSmartPointer<vtkDoubleArray>> partFragments;
  std::vector<vtkIdTypeArray*> offsetPointers;
  std::vector<vtkDoubleArray*> fragmentPointers;
  for (int p = 0; p < processes; ++p)
  {
    partOffsets.push_back(vtkSmartPointer<vtkIdTypeArray>::New());
    partOffsets.back()->SetArray(in.GatheredOffsets.data() + p * (pixels + 1), pixels + 1, 1);
    partFragments.push_back(vtkSmartPointer<vtkDoubleArray>::New());
    partFragments.back()->SetNumberOfComponents(6);
    partFragments.back()->SetArray(in.GatheredFragments.data() + starts[p], lengths[p], 1);
    offsetPointers.push_back(partOffsets.back());
    fragmentPointers.push_back(partFragments.back());
  }
  if (!caster->CompositeFragments(offsetPointers, fragmentPointers))
  {
    this->ReportError(caster->GetErrorMessage());
    return false;
  }
  if (castRays)
  {
    this->LastReportedError.clear();
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeMapper::OnCasterProgress(vtkObject*, unsigned long, void* fraction)
{
  this->UpdateProgress(*static_cast<double*>(fraction));
  Internals& in = *this->Internal;
  if (this->GetAbortExecute() || (in.Window && in.Window->CheckAbortStatus()))
  {
    in.AbortRequested = true;
    in.Caster->AbortRenderOn();
  }
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ArrayComponent: " << this->ArrayComponent << "\n";
  os << indent << "ImageSampleDistance: " << this->ImageSampleDistance << "\n";
  os << indent << "MinimumImageSampleDistance: " << this->MinimumImageSampleDistance << "\n";
  os << indent << "MaximumImageSampleDistance: " << this->MaximumImageSampleDistance << "\n";
  os << indent << "AutoAdjustSampleDistances: " << (this->AutoAdjustSampleDistances ? "On" : "Off")
     << "\n";
  os << indent << "InteractiveUpdateRate: " << this->InteractiveUpdateRate
     << (this->InteractiveUpdateRate > 0.0 ? "" : " (the volume's allocated time)") << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "WholeBounds: " << this->WholeBounds[0] << " " << this->WholeBounds[1] << " "
     << this->WholeBounds[2] << " " << this->WholeBounds[3] << " " << this->WholeBounds[4] << " "
     << this->WholeBounds[5] << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance
     << (this->SampleDistance > 0.0 ? "" : " (automatic)") << "\n";
  os << indent << "LocatorStrategy: " << this->LocatorStrategy << "\n";
  os << indent << "EarlyTerminationThreshold: " << this->EarlyTerminationThreshold << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "BlendMode: " << this->BlendMode << "\n";
  os << indent << "EmptySpaceSkipping: " << (this->EmptySpaceSkipping ? "On" : "Off") << "\n";
  os << indent << "LastImageSampleDistance: " << this->LastImageSampleDistance << "\n";
  os << indent << "LastImageSize: " << this->LastImageSize[0] << " x " << this->LastImageSize[1]
     << "\n";
  os << indent << "TimeToDraw: " << this->TimeToDraw << "\n";
  os << indent << "LastReportedError: "
     << (this->LastReportedError.empty() ? "(none)" : this->LastReportedError) << "\n";
  os << indent << "DisplayHelper: " << this->Internal->Helper.Get() << "\n";
  os << indent << "RayCaster:\n";
  this->Internal->Caster->PrintSelf(os, indent.GetNextIndent());
}
