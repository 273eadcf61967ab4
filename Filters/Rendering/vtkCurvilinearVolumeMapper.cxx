// vtkCurvilinearVolumeMapper: the VTK volume mapper over the curvilinear ray caster.
//
// This file only translates between VTK's rendering (renderer, camera, lights, vtkVolume,
// depth buffer, display helper) and vtkCurvilinearRayCaster. It must make no OpenGL calls
// (drawing is vtkRayCastImageDisplayHelper's job) and cast no rays (the caster's job):
// anything about sampling, shading or compositing belongs in Filters/RayCast.
#include "vtkCurvilinearVolumeMapper.h"

#include "vtkCurvilinearRayCaster.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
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
/// Depth (0 = near plane, 1 = far plane) at which the image quad is drawn. The rays
/// already end at the opaque geometry, so the quad must pass the depth test everywhere:
/// it goes just behind the near plane.
constexpr float QuadDepth = 1.0e-6f;

/// Row-major 4x4 product c = a b.
void Multiply(const double a[16], const double b[16], double c[16])
{
  vtkMatrix4x4::Multiply4x4(a, b, c);
}

/// Applies a row-major 4x4 matrix to (x, y, z, w).
void Apply(const double m[16], const double in[4], double out[4])
{
  for (int r = 0; r < 4; ++r)
  {
    out[r] = m[4 * r] * in[0] + m[4 * r + 1] * in[1] + m[4 * r + 2] * in[2] + m[4 * r + 3] * in[3];
  }
}

/**
 * If the affine matrix m is a similarity (rotation, uniform scale, translation; no
 * reflection, no projective row), returns true with its scale factor.
 */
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

  // The renderer's camera and lights in the coordinates of the grid the caster renders.
  vtkNew<vtkCamera> Camera;
  vtkNew<vtkLightCollection> Lights;
  std::vector<vtkSmartPointer<vtkLight>> LightCopies;

  // The volume property with its unit distance in grid units (when the volume is scaled).
  vtkNew<vtkVolumeProperty> ScaledProperty;
  vtkVolumeProperty* ScaledSource = nullptr;
  vtkMTimeType ScaledSourceTime = 0;
  double ScaledFactor = 0.0;

  // World-space copy of the grid, for volume matrices that are not similarities.
  vtkSmartPointer<vtkStructuredGrid> WorldGrid;
  vtkStructuredGrid* WorldGridSource = nullptr;
  vtkMTimeType WorldGridSourceTime = 0;
  double WorldGridMatrix[16] = { 0.0 };

  // Per-ray end distances and the buffers they are made from.
  vtkNew<vtkFloatArray> RayEnd;
  std::vector<float> RayEndScratch;
  std::vector<float> Depth;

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
  vtkCurvilinearRayCaster::UseThreadedBackend();
  this->Internal->Caster->AddObserver(vtkCommand::ErrorEvent, this->Internal->ErrorSink);
  this->Internal->Helper =
    vtkSmartPointer<vtkRayCastImageDisplayHelper>::Take(vtkRayCastImageDisplayHelper::New());
  this->Internal->RayEnd->SetName("RayEndDistances");
}

//------------------------------------------------------------------------------
vtkCurvilinearVolumeMapper::~vtkCurvilinearVolumeMapper() = default;

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeMapper::SetInputData(vtkStructuredGrid* grid)
{
  this->SetInputDataInternal(0, grid);
}

//------------------------------------------------------------------------------
vtkStructuredGrid* vtkCurvilinearVolumeMapper::GetInput()
{
  return vtkStructuredGrid::SafeDownCast(this->GetDataObjectInput());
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
  // Optional, so that a volume without input gets one "no input" message from Render()
  // instead of a pipeline error every frame.
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
double* vtkCurvilinearVolumeMapper::GetBounds()
{
  vtkStructuredGrid* grid = this->GetInput();
  if (!grid)
  {
    vtkMath::UninitializeBounds(this->Bounds);
    return this->Bounds;
  }
  if (this->GetNumberOfInputConnections(0) > 0)
  {
    this->Update();
    grid = this->GetInput();
  }
  grid->GetBounds(this->Bounds);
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
void vtkCurvilinearVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  Internals& in = *this->Internal;
  vtkCurvilinearRayCaster* caster = in.Caster;
  if (!ren || !vol || !ren->GetRenderWindow() || !ren->GetActiveCamera())
  {
    return;
  }

  // Bring the input up to date (the whole extent: the caster needs the whole grid).
  if (this->GetNumberOfInputConnections(0) > 0)
  {
    this->GetInputAlgorithm()->UpdateWholeExtent();
  }
  vtkStructuredGrid* input = this->GetInput();
  if (!input)
  {
    this->ReportError("no input: set a vtkStructuredGrid with SetInputData or SetInputConnection");
    return;
  }
  if (!in.Helper)
  {
    in.Helper =
      vtkSmartPointer<vtkRayCastImageDisplayHelper>::Take(vtkRayCastImageDisplayHelper::New());
    if (!in.Helper)
    {
      this->ReportError("no vtkRayCastImageDisplayHelper implementation: the application must "
                        "initialise VTK::RenderingVolumeOpenGL2 (vtk_module_autoinit)");
      return;
    }
  }

  // The array, selected as VTK's volume mappers do, handed to the caster by name.
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(
    input, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
  if (!scalars || cellFlag == 2)
  {
    std::string message;
    if (cellFlag == 2)
    {
      message = "the selected array is field data, which has no place in space to render";
    }
    else if (this->ScalarMode == VTK_SCALAR_MODE_USE_POINT_FIELD_DATA ||
      this->ScalarMode == VTK_SCALAR_MODE_USE_CELL_FIELD_DATA)
    {
      const bool byName = this->ArrayAccessMode == VTK_GET_ARRAY_BY_NAME;
      message = std::string("the grid has no ") +
        (this->ScalarMode == VTK_SCALAR_MODE_USE_CELL_FIELD_DATA ? "cell" : "point") +
        " array " +
        (byName ? std::string("named '") + (this->ArrayName ? this->ArrayName : "") + "'"
                : "number " + std::to_string(this->ArrayId));
    }
    else
    {
      message = std::string("the grid has no active ") +
        (this->ScalarMode == VTK_SCALAR_MODE_USE_CELL_DATA
            ? "cell"
            : (this->ScalarMode == VTK_SCALAR_MODE_USE_POINT_DATA ? "point" : "point or cell")) +
        " scalars; select an array with SelectScalarArray and ScalarModeToUsePointFieldData "
        "or ScalarModeToUseCellFieldData";
    }
    this->ReportError(message);
    return;
  }
  vtkDataSetAttributes* attributes = cellFlag
    ? static_cast<vtkDataSetAttributes*>(input->GetCellData())
    : static_cast<vtkDataSetAttributes*>(input->GetPointData());
  std::string arrayName = scalars->GetName() ? scalars->GetName() : "";
  if (arrayName.empty() || attributes->GetArray(arrayName.c_str()) != scalars)
  {
    if (attributes->GetScalars() != scalars)
    {
      this->ReportError("the selected array cannot be found by name (it is unnamed, or another "
                        "array has the same name); name it uniquely or make it the active "
                        "scalars");
      return;
    }
    arrayName.clear(); // the caster takes the active scalars
  }

  in.Timer->StartTimer();

  // Image sample distance: full resolution for still renders, from the last frame's time
  // against the allocated time for interactive ones.
  float imageSampleDistance = this->ImageSampleDistance;
  const double allocated = vol->GetAllocatedRenderTime();
  if (this->AutoAdjustSampleDistances && allocated < 1.0)
  {
    const Internals::FrameRecord* record = in.FindFrame(ren, vol);
    if (record && record->Seconds > 0.0)
    {
      imageSampleDistance = static_cast<float>(record->ImageSampleDistance *
        std::sqrt(record->Seconds / std::max(allocated, 1e-6)));
    }
    else
    {
      // No timing yet: start halfway, as vtkFixedPointVolumeRayCastMapper does.
      imageSampleDistance = 0.5f * this->MaximumImageSampleDistance;
    }
    imageSampleDistance = std::min(this->MaximumImageSampleDistance,
      std::max(this->MinimumImageSampleDistance, imageSampleDistance));
  }

  int width, height, originX, originY;
  ren->GetTiledSizeAndOrigin(&width, &height, &originX, &originY);
  if (width < 1 || height < 1)
  {
    in.Timer->StopTimer();
    return;
  }
  const int nx = std::max(1, static_cast<int>(width / imageSampleDistance));
  const int ny = std::max(1, static_cast<int>(height / imageSampleDistance));

  // Coordinates. The caster renders grid G; C maps G's coordinates to eye coordinates and
  // must be a similarity (scale Scale), so that a VTK-style camera in G's coordinates casts
  // the same rays. Normally G is the input and C = ModelView * VolumeMatrix; if that is not
  // a similarity, G is a world-space copy of the input and C = ModelView.
  vtkCamera* camera = ren->GetActiveCamera();
  double modelView[16], volumeMatrix[16], gridToEye[16];
  vtkMatrix4x4::DeepCopy(modelView, camera->GetModelViewTransformMatrix());
  vtkMatrix4x4::DeepCopy(volumeMatrix, vol->GetMatrix());
  Multiply(modelView, volumeMatrix, gridToEye);
  double scale = 1.0;
  vtkStructuredGrid* grid = input;
  if (!IsSimilarity(gridToEye, scale))
  {
    if (!IsSimilarity(modelView, scale))
    {
      in.Timer->StopTimer();
      this->ReportError("the camera's model-view matrix has non-uniform scaling or shear, which "
                        "this mapper cannot render");
      return;
    }
    if (in.WorldGridSource != input || in.WorldGridSourceTime != input->GetMTime() ||
      std::memcmp(in.WorldGridMatrix, volumeMatrix, sizeof(volumeMatrix)) != 0 || !in.WorldGrid)
    {
      in.WorldGrid = vtkSmartPointer<vtkStructuredGrid>::New();
      in.WorldGrid->ShallowCopy(input);
      vtkNew<vtkPoints> points;
      points->SetDataTypeToDouble();
      const vtkIdType n = input->GetNumberOfPoints();
      points->SetNumberOfPoints(n);
      for (vtkIdType p = 0; p < n; ++p)
      {
        double x[4] = { 0.0, 0.0, 0.0, 1.0 }, y[4];
        input->GetPoint(p, x);
        Apply(volumeMatrix, x, y);
        points->SetPoint(p, y[0] / y[3], y[1] / y[3], y[2] / y[3]);
      }
      in.WorldGrid->SetPoints(points);
      in.WorldGridSource = input;
      in.WorldGridSourceTime = input->GetMTime();
      std::memcpy(in.WorldGridMatrix, volumeMatrix, sizeof(volumeMatrix));
    }
    grid = in.WorldGrid;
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

  // The camera in grid coordinates, casting the renderer's rays through the centres of
  // an nx x ny grid of pixels over the viewport.
  const double aspect = ren->GetTiledAspectRatio();
  {
    const double origin[4] = { 0.0, 0.0, 0.0, 1.0 }, forward[4] = { 0.0, 0.0, -1.0, 0.0 },
                 up[4] = { 0.0, 1.0, 0.0, 0.0 };
    double position[4], direction[4], viewUp[4];
    Apply(eyeToGrid, origin, position);
    Apply(eyeToGrid, forward, direction);
    Apply(eyeToGrid, up, viewUp);
    Normalize3(direction);
    Normalize3(viewUp);
    const double distance = camera->GetDistance() / scale;
    vtkCamera* gridCamera = in.Camera;
    gridCamera->SetPosition(position[0], position[1], position[2]);
    gridCamera->SetFocalPoint(position[0] + distance * direction[0],
      position[1] + distance * direction[1], position[2] + distance * direction[2]);
    gridCamera->SetViewUp(viewUp[0], viewUp[1], viewUp[2]);
    gridCamera->SetParallelProjection(camera->GetParallelProjection());
    gridCamera->SetUseHorizontalViewAngle(camera->GetUseHorizontalViewAngle());
    gridCamera->SetViewAngle(camera->GetViewAngle());
    gridCamera->SetParallelScale(camera->GetParallelScale() / scale);
    gridCamera->SetWindowCenter(camera->GetWindowCenter()[0], camera->GetWindowCenter()[1]);
    caster->SetViewportAspect(aspect);
    caster->SetNearPlaneDistance(camera->GetClippingRange()[0] / scale);
  }

  // Lights in grid coordinates (headlights follow the camera in the caster).
  {
    vtkLightCollection* lights = ren->GetLights();
    std::vector<vtkLight*> sources;
    lights->InitTraversal();
    while (vtkLight* light = lights->GetNextItem())
    {
      sources.push_back(light);
    }
    if (sources.size() != in.LightCopies.size())
    {
      in.Lights->RemoveAllItems();
      in.LightCopies.clear();
      for (std::size_t l = 0; l < sources.size(); ++l)
      {
        in.LightCopies.push_back(vtkSmartPointer<vtkLight>::New());
        in.Lights->AddItem(in.LightCopies.back());
      }
    }
    for (std::size_t l = 0; l < sources.size(); ++l)
    {
      vtkLight* source = sources[l];
      vtkLight* copy = in.LightCopies[l];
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
        copy->SetPosition(in.Camera->GetPosition());
        copy->SetFocalPoint(in.Camera->GetFocalPoint());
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

  // Volume property; optical distances are in world units, so a scaled volume needs its
  // unit distance in grid units.
  vtkVolumeProperty* property = vol->GetProperty();
  if (std::fabs(scale - 1.0) > 1e-12)
  {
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
    property = in.ScaledProperty;
  }

  // Ray ends from the depth buffer of what was rendered before (the far plane if nothing
  // was): ray (i, j) passes through normalised (X, Y); unprojecting (X, Y, depth)
  // gives the surface point in eye coordinates, whose distance from the eye (perspective)
  // or from the image plane (parallel) is where the ray must stop.
  {
    const std::size_t pixels = static_cast<std::size_t>(width) * height;
    bool haveDepth = false;
    if (ren->GetNumberOfPropsRendered() > 0)
    {
      in.Depth.resize(pixels);
      haveDepth = ren->GetRenderWindow()->GetZbufferData(originX, originY,
                    originX + width - 1, originY + height - 1, in.Depth.data()) == VTK_OK;
    }
    double projection[16], inverseProjection[16];
    vtkMatrix4x4::DeepCopy(projection, camera->GetProjectionTransformMatrix(aspect, -1.0, 1.0));
    vtkMatrix4x4::Invert(projection, inverseProjection);
    const bool parallel = camera->GetParallelProjection() != 0;
    in.RayEndScratch.resize(static_cast<std::size_t>(nx) * ny);
    for (int j = 0; j < ny; ++j)
    {
      const double y = -1.0 + (2.0 * j + 1.0) / ny;
      const int py = std::min(height - 1, static_cast<int>(0.5 * (y + 1.0) * height));
      for (int i = 0; i < nx; ++i)
      {
        const double x = -1.0 + (2.0 * i + 1.0) / nx;
        const int px = std::min(width - 1, static_cast<int>(0.5 * (x + 1.0) * width));
        const double z = haveDepth ? in.Depth[static_cast<std::size_t>(py) * width + px] : 1.0;
        const double ndc[4] = { x, y, 2.0 * z - 1.0, 1.0 };
        double eye[4];
        Apply(inverseProjection, ndc, eye);
        const double ex = eye[0] / eye[3], ey = eye[1] / eye[3], ez = eye[2] / eye[3];
        const double t = parallel ? -ez : std::sqrt(ex * ex + ey * ey + ez * ez);
        in.RayEndScratch[static_cast<std::size_t>(j) * nx + i] = static_cast<float>(t / scale);
      }
    }
    vtkFloatArray* rayEnd = in.RayEnd;
    if (rayEnd->GetNumberOfValues() != static_cast<vtkIdType>(in.RayEndScratch.size()) ||
      std::memcmp(rayEnd->GetPointer(0), in.RayEndScratch.data(),
        in.RayEndScratch.size() * sizeof(float)) != 0)
    {
      rayEnd->SetNumberOfComponents(1);
      rayEnd->SetNumberOfValues(static_cast<vtkIdType>(in.RayEndScratch.size()));
      std::copy(in.RayEndScratch.begin(), in.RayEndScratch.end(), rayEnd->GetPointer(0));
      rayEnd->Modified();
    }
  }

  // Everything else, as set on the mapper.
  caster->SetInputData(grid);
  caster->SetArrayName(arrayName.c_str());
  caster->SetArrayAssociation(
    cellFlag ? vtkDataObject::FIELD_ASSOCIATION_CELLS : vtkDataObject::FIELD_ASSOCIATION_POINTS);
  caster->SetArrayComponent(this->ArrayComponent);
  caster->SetVolumeProperty(property);
  caster->SetCamera(in.Camera);
  caster->SetLights(in.Lights);
  caster->SetImageSize(nx, ny);
  caster->SetRayEndDistances(in.RayEnd);
  caster->SetSampleDistance(this->SampleDistance / scale);
  caster->SetLocatorStrategy(this->LocatorStrategy);
  caster->SetEarlyTerminationThreshold(this->EarlyTerminationThreshold);
  caster->SetBlendMode(this->BlendMode);
  caster->SetEmptySpaceSkipping(this->EmptySpaceSkipping);

  if (!caster->Render())
  {
    in.Timer->StopTimer();
    this->ReportError(caster->GetErrorMessage());
    return;
  }
  this->LastReportedError.clear();
  if (ren->GetRenderWindow()->GetAbortRender())
  {
    in.Timer->StopTimer();
    return;
  }

  // Hand the image over. The display helper stretches its texture so that the centres of
  // the first and last texels fall on the viewport edges, texel n of N at normalised
  // position -1 + 2n/(N-1), and filters it linearly. With N = 2n+1 texels for n rays, odd
  // texel 2i+1 lies exactly at ray i's position -1 + (2i+1)/n: the rays go in the odd
  // texels, the even ones between them get the mean of their neighbours. At full
  // resolution every screen pixel centre then falls on a texel centre and shows its own
  // ray unchanged (a texture of n texels could not be placed that way); at reduced
  // resolution the screen shows the bilinear interpolation of the rays.
  const int texture[2] = { 2 * nx + 1, 2 * ny + 1 };
  int memorySize[2] = { 32, 32 };
  while (memorySize[0] < texture[0])
  {
    memorySize[0] *= 2;
  }
  while (memorySize[1] < texture[1])
  {
    memorySize[1] *= 2;
  }
  if (in.TextureSize[0] != memorySize[0] || in.TextureSize[1] != memorySize[1])
  {
    in.Texture.assign(4 * static_cast<std::size_t>(memorySize[0]) * memorySize[1], 0);
    in.TextureSize[0] = memorySize[0];
    in.TextureSize[1] = memorySize[1];
  }
  const float* rgba = caster->GetImage()->GetPointer(0);
  const std::size_t rowLength = 4 * static_cast<std::size_t>(memorySize[0]);
  for (int j = 0; j < ny; ++j)
  {
    const float* source = rgba + 4 * static_cast<std::size_t>(j) * nx;
    unsigned short* row = in.Texture.data() + (2 * static_cast<std::size_t>(j) + 1) * rowLength;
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
  const std::size_t usedLength = 4 * static_cast<std::size_t>(texture[0]);
  unsigned short* base = in.Texture.data();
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
  int viewportSize[2] = { texture[0], texture[1] }, inUseSize[2] = { texture[0], texture[1] },
      imageOrigin[2] = { 0, 0 };
  in.Helper->SetPreMultipliedColors(1);
  in.Helper->SetPixelScale(1.0f);
  in.Helper->RenderTexture(
    vol, ren, memorySize, viewportSize, inUseSize, imageOrigin, QuadDepth, in.Texture.data());

  in.Timer->StopTimer();
  this->TimeToDraw = in.Timer->GetElapsedTime();
  this->LastImageSampleDistance = imageSampleDistance;
  this->LastImageSize[0] = nx;
  this->LastImageSize[1] = ny;
  // A frame the caster returned from its cache says nothing about the cost of a frame.
  if (!caster->GetStatistics().Cached)
  {
    Internals::FrameRecord* record = in.FindFrame(ren, vol);
    if (!record)
    {
      in.Frames.push_back({ ren, vol, 0.0, 1.0f });
      record = &in.Frames.back();
    }
    record->Seconds = this->TimeToDraw;
    record->ImageSampleDistance = imageSampleDistance;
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
  os << indent << "SampleDistance: " << this->SampleDistance
     << (this->SampleDistance > 0.0 ? "" : " (automatic)") << "\n";
  os << indent << "LocatorStrategy: " << this->LocatorStrategy << "\n";
  os << indent << "EarlyTerminationThreshold: " << this->EarlyTerminationThreshold << "\n";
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
