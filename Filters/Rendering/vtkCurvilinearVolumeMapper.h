// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearVolumeMapper
 * @brief   Volume mapper for vtkStructuredGrid: direct CPU ray casting, no resampling.
 *
 * vtkCurvilinearVolumeMapper renders a curvilinear (boundary-fitted) vtkStructuredGrid,
 * or a composite dataset of them (multi-block, partitioned: PLOT3D zones, CGNS zones),
 * in a vtkRenderer as a volume, without tetrahedralizing it or resampling it to an image.
 * It is a thin layer over vtkCurvilinearRayCaster, the OpenGL-free core of the project:
 * each frame it hands the caster the renderer's camera, lights and the vtkVolume's
 * property, lets it cast one ray per image pixel on the CPU, and gives the image to
 * vtkRayCastImageDisplayHelper, which draws it into the render window as
 * vtkUnstructuredGridVolumeRayCastMapper does. The mapper itself makes no OpenGL calls;
 * the helper comes from the object factory of VTK::RenderingVolumeOpenGL2, so that
 * module must be initialised (vtk_module_autoinit) in the application.
 *
 * What the mapper adds to the caster:
 * - Array selection as VTK volume mappers do it (ScalarMode, SelectScalarArray by name or
 *   id, point or cell data) plus ArrayComponent for multi-component arrays.
 * - The vtkVolume's matrix (position, orientation, scale, user matrix): the camera and the
 *   lights are taken into the grid's own coordinates, so moving the volume costs nothing.
 *   A matrix with non-uniform scaling or shear cannot be expressed that way; the grid is
 *   then copied once, transformed into world coordinates (and again only when the matrix
 *   or the grid changes).
 * - Intermixing with opaque geometry: the depth buffer left by the geometry rendered
 *   before the volume is read back and turned into a per-ray end distance, so samples
 *   behind an opaque surface are not composited, while the volume in front of it still
 *   blends over it. The far clipping plane ends the rays as well.
 * - Reduced resolution while interacting, like VTK's CPU ray casters: one ray per
 *   ImageSampleDistance x ImageSampleDistance pixels, adjusted from the time of the last
 *   frame against the vtkVolume's allocated render time when AutoAdjustSampleDistances is
 *   on, full resolution (ImageSampleDistance) for still renders.
 * - Errors of the caster (bad array, degenerate grid, ...) reported once per distinct
 *   message with vtkErrorMacro; a frame that cannot be rendered draws nothing.
 * - Parallel rendering (SetController): each process holds some blocks of the dataset and
 *   renders them as per-ray fragments; the fragments of all processes are gathered on
 *   process 0, composited there by depth into the image one process holding every block
 *   would render, and drawn there only. The ray ends are the nearest opaque depth of all
 *   processes' depth buffers. Blocks may overlap and interleave along rays in any way.
 *
 * Optical distances (SampleDistance, the property's scalar opacity unit distance) are in
 * world units: a vtkVolume scaled by 2 is twice as deep optically, as an equally large
 * grid would be. (The automatic sample distance follows the grid's cells either way.)
 *
 * Not handled: camera shear, off-axis and stereo projections and the camera's model
 * transform beyond a similarity (the caster's camera model has none of them); translucent
 * geometry is not sorted with the volume (as with VTK's other CPU ray casters).
 *
 * At full resolution the window shows the caster's image unchanged: the display helper
 * stretches its texture so that the first and last texel centres fall on the viewport
 * edges, so the mapper puts ray i of n in texel 2i+1 of a 2n+1 texel texture, whose
 * centre then lies exactly on pixel i's centre (the even texels hold the means of their
 * neighbours). At reduced resolution each pixel shows the bilinear interpolation of the
 * nearest rays, each at its true position, so the image lines up with the geometry.
 *
 * Threads: the constructor calls vtkCurvilinearSystem::UseThreadedBackend(), so that
 * renders use all cores even where the vtkSMPTools default is the Sequential backend.
 *
 * @sa vtkCurvilinearRayCaster vtkUnstructuredGridVolumeRayCastMapper
 * vtkFixedPointVolumeRayCastMapper vtkRayCastImageDisplayHelper
 */
#ifndef vtkCurvilinearVolumeMapper_h
#define vtkCurvilinearVolumeMapper_h

#include "vtkAbstractVolumeMapper.h"
#include "vtkCurvilinearVolumeRenderingModule.h" // for export macro
#include "vtkRenderingVolumeModule.h" // for autoinit of the display helper's implementation

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkCurvilinearRayCaster;
class vtkDataObject;
class vtkMultiProcessController;
class vtkVolumeProperty;

class VTKCURVILINEARVOLUMERENDERING_EXPORT vtkCurvilinearVolumeMapper
  : public vtkAbstractVolumeMapper
{
public:
  static vtkCurvilinearVolumeMapper* New();
  vtkTypeMacro(vtkCurvilinearVolumeMapper, vtkAbstractVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Same values as vtkVolumeMapper's blend modes.
  enum BlendModes
  {
    COMPOSITE_BLEND = 0,
    MAXIMUM_INTENSITY_BLEND = 1,
    MINIMUM_INTENSITY_BLEND = 2
  };

  /// How the cell of each sample is found; same values as vtkCurvilinearRayCaster's.
  enum LocatorStrategies
  {
    CELL_WALK = 0,
    NEAREST_POINT_HEURISTIC = 1,
    NEAREST_POINT_FIXED_STEP = 2,
    EXHAUSTIVE = 3
  };

  ///@{
  /**
   * The data to render: a vtkStructuredGrid, or a composite dataset (vtkMultiBlockDataSet,
   * vtkPartitionedDataSet, ...) whose non-empty leaves are vtkStructuredGrid. Blocks are
   * rendered together: where they interleave along a ray they are composited in depth
   * order, and blocks sharing a face are each sampled up to it. The input port accepts
   * these types only, so a pipeline connection from another kind of data is refused when
   * the pipeline runs.
   */
  void SetInputData(vtkDataObject* input);
  vtkDataObject* GetInput();
  ///@}

  ///@{
  /**
   * The processes that render one dataset together, each holding some of its blocks
   * (default none: this process renders all of its input). With a controller of more than
   * one process, Render() communicates with the other processes and must be called on
   * every one of them for every frame (as in an IceT-composited render, where every
   * process renders its view of the scene): each renders its blocks as fragments, process
   * 0 composites all fragments by depth and draws the image, the others draw nothing.
   * Process 0 also chooses the image sample distance for all. Every process must use the
   * same camera, window size, volume property and settings.
   */
  virtual void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  ///@{
  /**
   * Bounds to report instead of the input's (default uninitialized, i.e. the input's).
   * In a parallel render, set them on every process to the bounds of the whole dataset:
   * the volume is then culled alike on every process, and process 0, which draws the
   * whole composited image, reports where it draws.
   */
  vtkSetVector6Macro(WholeBounds, double);
  vtkGetVector6Macro(WholeBounds, double);
  ///@}

  ///@{
  /**
   * Component of a multi-component array to render: 0 (the default) and up, or -1 for
   * the magnitude. A single-component array ignores it. The array itself is selected
   * with the vtkAbstractVolumeMapper API (ScalarMode, SelectScalarArray).
   */
  vtkSetClampMacro(ArrayComponent, int, -1, VTK_INT_MAX);
  vtkGetMacro(ArrayComponent, int);
  ///@}

  ///@{
  /**
   * Image sample distance in pixels: rays are cast one per ImageSampleDistance x
   * ImageSampleDistance pixels (default 1, one ray per pixel; 0.5 casts four rays per
   * pixel). With AutoAdjustSampleDistances on this is the value used for still renders;
   * interactive renders pick their own between the minimum and the maximum below.
   */
  vtkSetClampMacro(ImageSampleDistance, float, 0.1f, 100.0f);
  vtkGetMacro(ImageSampleDistance, float);
  ///@}

  ///@{
  /// Smallest image sample distance an interactive render may choose (default 1).
  vtkSetClampMacro(MinimumImageSampleDistance, float, 0.1f, 100.0f);
  vtkGetMacro(MinimumImageSampleDistance, float);
  ///@}

  ///@{
  /// Largest image sample distance an interactive render may choose (default 10).
  vtkSetClampMacro(MaximumImageSampleDistance, float, 0.1f, 100.0f);
  vtkGetMacro(MaximumImageSampleDistance, float);
  ///@}

  ///@{
  /**
   * Trade resolution for speed while interacting (default on). A render is interactive
   * when the vtkVolume has less than one second allocated to it (the render window's
   * desired update rate is above one frame per second, as while an interactor drags the
   * camera); its image sample distance is then chosen from the time the last frame took
   * at its sample distance so that this frame fits the allocated time (the time grows
   * with the number of rays, 1 / distance^2). Still renders use ImageSampleDistance.
   */
  vtkSetClampMacro(AutoAdjustSampleDistances, vtkTypeBool, 0, 1);
  vtkGetMacro(AutoAdjustSampleDistances, vtkTypeBool);
  vtkBooleanMacro(AutoAdjustSampleDistances, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Frame rate an interactive render aims for with AutoAdjustSampleDistances on, in frames
   * per second: the frame is given 1 / InteractiveUpdateRate seconds instead of the
   * vtkVolume's allocated render time (default 0: the allocated time). Whether a render
   * is interactive is still decided by the allocated time (less than one second).
   */
  vtkSetClampMacro(InteractiveUpdateRate, double, 0.0, 1000.0);
  vtkGetMacro(InteractiveUpdateRate, double);
  ///@}

  ///@{
  /**
   * The error the image may have, in 1/255 of premultiplied RGBA per pixel (default 0.25):
   * the cell walk integrates each piece of ray in a cell to its share of it
   * (vtkCurvilinearRayCaster::SetTolerance).
   */
  vtkSetClampMacro(Tolerance, double, 1e-6, 255.0);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /**
   * With the cell walk, the longest step between samples inside a cell, in world units;
   * with the report's locators, the distance between samples. 0 (the default): no bound
   * beyond the tolerance for the cell walk, half the median cell size for the others.
   */
  vtkSetClampMacro(SampleDistance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SampleDistance, double);
  ///@}

  ///@{
  /// How the cell containing each sample is found (default CELL_WALK).
  vtkSetClampMacro(LocatorStrategy, int, CELL_WALK, EXHAUSTIVE);
  vtkGetMacro(LocatorStrategy, int);
  ///@}

  ///@{
  /**
   * Opacity at which a ray stops; -1 (the default) derives it from the tolerance, so what
   * a ray leaves out stays within it (vtkCurvilinearRayCaster::SetEarlyTerminationThreshold).
   */
  vtkSetClampMacro(EarlyTerminationThreshold, double, -1.0, 1.0);
  vtkGetMacro(EarlyTerminationThreshold, double);
  ///@}

  ///@{
  /// Composite (the default), maximum or minimum intensity projection.
  vtkSetClampMacro(BlendMode, int, COMPOSITE_BLEND, MINIMUM_INTENSITY_BLEND);
  vtkGetMacro(BlendMode, int);
  void SetBlendModeToComposite() { this->SetBlendMode(COMPOSITE_BLEND); }
  void SetBlendModeToMaximumIntensity() { this->SetBlendMode(MAXIMUM_INTENSITY_BLEND); }
  void SetBlendModeToMinimumIntensity() { this->SetBlendMode(MINIMUM_INTENSITY_BLEND); }
  ///@}

  ///@{
  /**
   * Skip the stretches of rays that see only bricks of cells the opacity function makes
   * transparent (default on). It changes the time, never the image.
   */
  vtkSetMacro(EmptySpaceSkipping, bool);
  vtkGetMacro(EmptySpaceSkipping, bool);
  vtkBooleanMacro(EmptySpaceSkipping, bool);
  ///@}

  ///@{
  /**
   * What the last frame did: the image sample distance it used, the size of the image it
   * cast (rays per row and column), and its time in seconds (ray casting, depth read-back
   * and display), for applications that show frame rates and for tests.
   */
  float GetLastImageSampleDistance() const { return this->LastImageSampleDistance; }
  const int* GetLastImageSize() const VTK_SIZEHINT(2) { return this->LastImageSize; }
  double GetTimeToDraw() const { return this->TimeToDraw; }
  ///@}

  /**
   * The ray caster behind the mapper, for its statistics (GetStatistics()) and its last
   * image. Settings made on it directly are overwritten by the next Render().
   */
  vtkCurvilinearRayCaster* GetRayCaster();

  /// Bounds of the input (the points' bounding box), or WholeBounds when they are set.
  double* GetBounds() VTK_SIZEHINT(6) override;
  void GetBounds(double bounds[6]) override { this->Superclass::GetBounds(bounds); }

  /**
   * WARNING: INTERNAL METHOD - NOT INTENDED FOR GENERAL USE
   * Renders the volume into the renderer's viewport.
   */
  void Render(vtkRenderer* ren, vtkVolume* vol) override;

  /**
   * WARNING: INTERNAL METHOD - NOT INTENDED FOR GENERAL USE
   * Releases the display helper's texture and shader.
   */
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkCurvilinearVolumeMapper();
  ~vtkCurvilinearVolumeMapper() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  /// Reports an error unless it is the one reported last (cleared by a good frame).
  void ReportError(const std::string& message);

  /**
   * Parallel frames: gathers the fragments of every process (none from one that casts no
   * rays) on process 0 and composites them there into the caster's image; `cached`
   * becomes whether every process returned its previous frame. Returns whether this
   * process draws the image: true on process 0 unless compositing failed (reported).
   */
  bool CompositeProcesses(
    vtkMultiProcessController* controller, int nx, int ny, bool castRays, bool& cached);

  /**
   * The caster's ProgressEvent: passed on as this mapper's progress (UpdateProgress, which
   * ParaView shows as its progress bar), and the caster told to stop when the application
   * asks this mapper (AbortExecute) or the render window (CheckAbortStatus) to abort.
   */
  void OnCasterProgress(vtkObject* caster, unsigned long event, void* fraction);

  int ArrayComponent = 0;
  float ImageSampleDistance = 1.0f;
  float MinimumImageSampleDistance = 1.0f;
  float MaximumImageSampleDistance = 10.0f;
  vtkTypeBool AutoAdjustSampleDistances = 1;
  double InteractiveUpdateRate = 0.0;
  vtkMultiProcessController* Controller = nullptr;
  double WholeBounds[6];
  double SampleDistance = 0.0;
  int LocatorStrategy = CELL_WALK;
  double EarlyTerminationThreshold = -1.0;
  double Tolerance = 0.25;
  int BlendMode = COMPOSITE_BLEND;
  bool EmptySpaceSkipping = true;

  float LastImageSampleDistance = 1.0f;
  int LastImageSize[2] = { 0, 0 };
  double TimeToDraw = 0.0;

private:
  vtkCurvilinearVolumeMapper(const vtkCurvilinearVolumeMapper&) = delete;
  void operator=(const vtkCurvilinearVolumeMapper&) = delete;

  ///@{
  /**
   * The steps of Render(), in order, on one frame's decisions (Frame, in the .cxx). A step
   * that returns false has ended the frame (after reporting why, if it is an error).
   */
  struct Frame;
  /// The input brought up to date, the display helper, the array to render.
  bool SelectInput(Frame& frame);
  /// The viewport (read once) and the image of rays: process 0 decides for all.
  bool ChooseImageSize(Frame& frame);
  /// Full resolution for still renders; for interactive ones, from the last frame's time.
  float ChooseImageSampleDistance(vtkRenderer* ren, vtkVolume* vol);
  /// The grid the caster renders, and the camera and lights in its coordinates.
  bool SetUpGridSpace(Frame& frame);
  vtkDataObject* WorldSpaceGrid(vtkDataObject* input, const double volumeMatrix[16]);
  void SetGridCamera(Frame& frame, const double eyeToGrid[16]);
  /// The volume property with its unit distance in grid units (itself when unscaled).
  vtkVolumeProperty* ScaledProperty(vtkVolumeProperty* property, double scale);
  /// Where each ray ends: the depth buffer (in a parallel frame, the nearest of all).
  void SetRayEnds(Frame& frame);
  void ConfigureCaster(const Frame& frame, vtkVolumeProperty* property);
  /// Casts the rays (or, on a process with none, takes part without them).
  bool CastFrame(Frame& frame);
  /// Draws the caster's image into the viewport through the display helper.
  void Display(const Frame& frame);
  /// The frame's time and image, for the next interactive frame and the Get methods.
  void RecordFrame(const Frame& frame, double seconds);
  ///@}

  struct Internals;
  std::unique_ptr<Internals> Internal;
  std::string LastReportedError;
};

#endif
