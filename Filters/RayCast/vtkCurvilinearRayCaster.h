// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearRayCaster
 * @brief   CPU ray caster that renders a vtkStructuredGrid directly, without resampling.
 *
 * vtkCurvilinearRayCaster is the rendering core of the Curvilinear Volume project. It
 * casts one ray per pixel through a curvilinear (boundary-fitted) structured grid and
 * integrates the emission-absorption model of the grid's own trilinear field: no
 * tetrahedralization, no resampling to an image. It needs neither OpenGL nor ParaView,
 * so the command-line renderer, the tests and in-situ code use it directly;
 * vtkCurvilinearVolumeMapper is the thin layer that shows its image in a vtkRenderer.
 *
 * Per frame it finds, for every pixel, where the ray is inside the grid by intersecting
 * it with the grid's boundary faces (watertight, so no ray slips between faces, and
 * correct for non-convex grids that a ray leaves and re-enters); which parts of the ray
 * can see non-transparent bricks of cells; then it samples those parts, locating each
 * sample's cell from the previous sample's (see LocatorStrategy), interpolating the field
 * trilinearly (point data) or taking the cell value (cell data), mapping it through the
 * volume property's transfer functions with opacity corrected for the step, shading it
 * with Phong's model and the scalar gradient as normal, and compositing front to back
 * until the ray is opaque.
 *
 * Work is split over image tiles with vtkSMPTools; every pixel is computed independently,
 * so the image does not depend on the number of threads. Nothing is recomputed between
 * frames that did not change it: the grid's acceleration structures are rebuilt only when
 * the grid or the array changes, the brick visibility only when the transfer functions
 * change, and an unchanged frame returns the previous image.
 *
 * The image is premultiplied RGBA in float, row 0 at the bottom (VTK image order).
 *
 * @sa vtkCurvilinearVolumeMapper
 */
#ifndef vtkCurvilinearRayCaster_h
#define vtkCurvilinearRayCaster_h

#include "vtkCurvilinearVolumeRayCastModule.h" // for export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for members

#include <atomic> // for std::atomic
#include <memory> // for std::unique_ptr
#include <string> // for std::string
#include <vector> // for std::vector

class vtkCamera;
class vtkDataObject;
class vtkDoubleArray;
class vtkFloatArray;
class vtkIdTypeArray;
class vtkLightCollection;
class vtkStructuredGrid;
class vtkVolumeProperty;

class VTKCURVILINEARVOLUMERAYCAST_EXPORT vtkCurvilinearRayCaster : public vtkObject
{
public:
  static vtkCurvilinearRayCaster* New();
  vtkTypeMacro(vtkCurvilinearRayCaster, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// How the cell containing each sample is found.
  enum LocatorStrategies
  {
    /// Newton from the previous sample's cell, stepping to neighbours (default).
    CELL_WALK = 0,
    /// The report's nearest-grid-point search with a heuristically widened range.
    NEAREST_POINT_HEURISTIC = 1,
    /// The report's nearest-grid-point search, range 1, with a small fixed step.
    NEAREST_POINT_FIXED_STEP = 2,
    /// Nearest grid point over the whole grid for every sample (for measurements only).
    EXHAUSTIVE = 3
  };

  /// Same values as vtkVolumeMapper's blend modes.
  enum BlendModes
  {
    COMPOSITE_BLEND = 0,
    MAXIMUM_INTENSITY_BLEND = 1,
    MINIMUM_INTENSITY_BLEND = 2
  };

  ///@{
  /**
   * What to render: a vtkStructuredGrid, or a composite dataset (multi-block, partitioned)
   * whose leaves are vtkStructuredGrid. Blocks are rendered together: where they
   * interleave along a ray, their stretches are composited in depth order, and blocks
   * that share a face are each sampled up to it. Arrays are read in place, never copied
   * when they hold float or double values.
   */
  void SetInputData(vtkDataObject* input);
  vtkDataObject* GetInput();
  ///@}

  ///@{
  /**
   * The array to render: its name (empty for the active scalars of ArrayAssociation), its
   * association (vtkDataObject::FIELD_ASSOCIATION_POINTS, the default, interpolated
   * trilinearly; or FIELD_ASSOCIATION_CELLS, constant in each cell) and the component
   * (default 0; -1 renders the magnitude).
   */
  vtkSetStdStringFromCharMacro(ArrayName);
  vtkGetCharFromStdStringMacro(ArrayName);
  vtkSetMacro(ArrayAssociation, int);
  vtkGetMacro(ArrayAssociation, int);
  vtkSetClampMacro(ArrayComponent, int, -1, VTK_INT_MAX);
  vtkGetMacro(ArrayComponent, int);
  ///@}

  ///@{
  /// Transfer functions, unit distance and shading coefficients (component 0 is used).
  void SetVolumeProperty(vtkVolumeProperty* property);
  vtkVolumeProperty* GetVolumeProperty();
  ///@}

  ///@{
  /// The camera (VTK conventions) and the lights; without lights a headlight is used.
  void SetCamera(vtkCamera* camera);
  vtkCamera* GetCamera();
  void SetLights(vtkLightCollection* lights);
  vtkLightCollection* GetLights();
  ///@}

  ///@{
  /// Image size in pixels (default 256 x 256).
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  ///@{
  /**
   * Width over height of the viewport the camera projects onto. 0 (the default) means
   * ImageSize[0] / ImageSize[1]; a mapper rendering at reduced resolution sets the
   * viewport's own aspect so that the reduced image lines up with the geometry.
   */
  vtkSetClampMacro(ViewportAspect, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ViewportAspect, double);
  ///@}

  ///@{
  /**
   * Distance from the camera, along the view direction, of the plane where rays start
   * (default 0: at the camera). A mapper sets the near clipping plane here.
   */
  vtkSetClampMacro(NearPlaneDistance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(NearPlaneDistance, double);
  ///@}

  ///@{
  /**
   * Optional per-pixel end of each ray, e.g. from the depth buffer of opaque geometry: the
   * distance along the ray from its origin (the camera position, or for a parallel
   * projection the ray's point in the plane through the camera position), one value per
   * pixel in image order. Null for no limit.
   */
  void SetRayEndDistances(vtkFloatArray* distances);
  vtkFloatArray* GetRayEndDistances();
  ///@}

  ///@{
  /**
   * The error the image may have, in 1/255 of premultiplied RGBA per pixel (default 0.25).
   * With the cell walk (CELL_WALK) the caster integrates each piece of ray in a cell to its
   * share of it, and the frame's statistics report the estimated error; early termination
   * leaves out at most a quarter of it. The other locator strategies sample at fixed
   * steps and ignore it.
   */
  vtkSetClampMacro(Tolerance, double, 1e-6, 255.0);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /**
   * With the cell walk: the longest step between samples inside a cell, in world units; 0
   * (the default) for no bound beyond what the tolerance asks for. With the other locator
   * strategies: the distance between samples; 0 chooses half the median cell size (cube
   * root of the cell volume).
   */
  vtkSetClampMacro(SampleDistance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SampleDistance, double);
  ///@}

  ///@{
  /// Point location strategy (default CELL_WALK).
  vtkSetClampMacro(LocatorStrategy, int, CELL_WALK, EXHAUSTIVE);
  vtkGetMacro(LocatorStrategy, int);
  ///@}

  ///@{
  /**
   * The length over which the cell walk shares the tolerance out along a ray (default 0:
   * the diagonal of the bounds of all the input's blocks). A process that renders some
   * blocks of a dataset distributed over several sets the whole dataset's diagonal, so
   * that every process integrates each piece of a ray alike.
   */
  vtkSetClampMacro(ReferenceLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ReferenceLength, double);
  ///@}

  ///@{
  /**
   * Opacity at which a ray stops. The default, -1, derives it from the tolerance: a ray
   * stops when the light left is a quarter of the tolerance (at 0.25/255, an opacity of
   * 0.99975), so what it leaves out stays within the error accepted.
   */
  vtkSetClampMacro(EarlyTerminationThreshold, double, -1.0, 1.0);
  vtkGetMacro(EarlyTerminationThreshold, double);
  ///@}

  ///@{
  /**
   * Also keep, per pixel, the estimated error of each of its RGBA values (default off;
   * GetErrorEstimate()). The frame's statistics report its root mean square and maximum
   * either way.
   */
  vtkSetMacro(ErrorEstimateOutput, bool);
  vtkGetMacro(ErrorEstimateOutput, bool);
  vtkBooleanMacro(ErrorEstimateOutput, bool);
  ///@}

  ///@{
  /// Composite (default), maximum or minimum intensity.
  vtkSetClampMacro(BlendMode, int, COMPOSITE_BLEND, MINIMUM_INTENSITY_BLEND);
  vtkGetMacro(BlendMode, int);
  ///@}

  ///@{
  /**
   * Skip stretches of rays that see only bricks of cells which the opacity function makes
   * transparent (default on). It never changes the image, only the time.
   */
  vtkSetMacro(EmptySpaceSkipping, bool);
  vtkGetMacro(EmptySpaceSkipping, bool);
  vtkBooleanMacro(EmptySpaceSkipping, bool);
  ///@}

  ///@{
  /**
   * Instead of the composited image, keep one fragment per stretch of ray in a block:
   * its depth range along the ray and its own composited colour (default off). A process
   * that holds only some blocks of a dataset renders its fragments; CompositeFragments()
   * then composites the fragments of all processes by depth, per pixel, into the image
   * one process holding every block would render. For maximum and minimum intensity a
   * fragment holds the extreme value instead of a colour.
   */
  vtkSetMacro(FragmentOutput, bool);
  vtkGetMacro(FragmentOutput, bool);
  vtkBooleanMacro(FragmentOutput, bool);
  ///@}

  /**
   * The last frame's fragments (FragmentOutput on): pixel p's fragments are tuples
   * Offsets[p] .. Offsets[p+1]-1 (ImageSize[0] * ImageSize[1] + 1 offsets) of Fragments,
   * 6 components each: t0, t1 (distances along the ray) and premultiplied r, g, b, a (or
   * extreme value, 0, 0, 1).
   */
  vtkIdTypeArray* GetFragmentOffsets();
  vtkDoubleArray* GetFragments();

  /**
   * Composites fragments from several sources (e.g. the ranks of a parallel run, each
   * rendered with this caster's settings and image size) into GetImage(). Returns false
   * with an error if their sizes do not match the image.
   */
  bool CompositeFragments(
    const std::vector<vtkIdTypeArray*>& offsets, const std::vector<vtkDoubleArray*>& fragments);

  ///@{
  /**
   * Set during a render to stop it: from a vtkCommand::ProgressEvent observer (the caster
   * reports the fraction done, as a double*, about twenty times per frame), or from any
   * other thread, e.g. a watchdog or a user interface; the render threads read it at every
   * pixel and every few hundred samples of a ray, so even a frame of a few very slow rays
   * stops promptly. A frame that stopped before its last pixel makes Render() return
   * false with the message "the render was aborted", and clears the flag; set after the
   * last pixel read it, the flag leaves the frame complete and stays set until the next
   * render, which clears it when it starts. Setting it does not modify the caster.
   */
  void SetAbortRender(bool abort) { this->AbortRender.store(abort); }
  bool GetAbortRender() const { return this->AbortRender.load(); }
  void AbortRenderOn() { this->SetAbortRender(true); }
  void AbortRenderOff() { this->SetAbortRender(false); }
  ///@}

  /**
   * Renders a frame. Returns false, with an error naming the problem (see
   * GetErrorMessage()), when the grid, the array or the settings cannot be rendered. The
   * error is also reported with vtkErrorMacro, once until a frame succeeds again.
   */
  bool Render();

  /// The last image: ImageSize[0] * ImageSize[1] tuples of premultiplied RGBA.
  vtkFloatArray* GetImage();

  /// The last frame's estimated error per pixel (ErrorEstimateOutput on), like the image.
  vtkFloatArray* GetErrorEstimate();

  /// Why the last Render() failed (empty after a successful one).
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

  /**
   * Sample distance used by the last frame (the automatic one if SampleDistance is 0; with
   * several blocks, each uses its own automatic step and this is the smallest); with the
   * cell walk the longest step allowed (infinite without a bound).
   */
  double GetEffectiveSampleDistance() const;

  /// The opacity at which the last frame's rays stopped (see EarlyTerminationThreshold).
  double GetEffectiveTerminationThreshold() const;

  /// Timings and counts of the last frame.
  struct Statistics
  {
    double PrepareSeconds = 0.0; // acceleration structures built for this frame
    double RenderSeconds = 0.0;  // casting the rays
    bool Cached = false;         // nothing changed: the previous image was returned
    int Blocks = 0;              // structured grids rendered
    long long Rays = 0;
    long long Samples = 0;
    long long RaysTerminatedEarly = 0;
    long long CellsVisited = 0;
    long long WalkSteps = 0;
    long long GlobalSearches = 0;
    long long PointsCompared = 0;
    long long BoundaryTests = 0;
    long long AccelerationBytes = 0; // memory of the structures kept between frames
    // The cell walk (CELL_WALK)
    long long Jumps = 0;         // walks resumed in a located cell (after skipping)
    long long FaceTests = 0;     // ray/face crossing tests
    long long AllFaceTests = 0;  // exits for which every face of the cell was tested
    long long SubPieces = 0;     // linear sub-pieces composited
    long long Evaluations = 0;   // scalar evaluations inside cells
    long long ShadedSamples = 0; // shading evaluations
    /// Positions inside pieces the walk could not place on the ray (cells too distorted),
    /// where the scalar was taken linear between the piece's ends, outside the estimate.
    long long UnlocatedPositions = 0;
    double EstimatedRMSE = 0.0; // the error estimate over the image, in 1/255
    double EstimatedMaximum = 0.0;
    double TableError = 0.0; // relative error of the pre-integration tables
    /// Thread seconds spent in each stage of the rays (GetStageName), measured on every
    /// 16th ray and scaled to all: how a frame's work divides, so that a regression shows
    /// where it is. Their sum is the rays' share of RenderSeconds times the threads.
    static constexpr int NumberOfStages = 6;
    double StageSeconds[NumberOfStages] = {};
  };
  /// The name of stage k of Statistics::StageSeconds ("rays", "first_sample", "walk",
  /// "colour", "shading", "fixed_steps"); null outside 0 .. NumberOfStages - 1.
  static const char* GetStageName(int stage);
  const Statistics& GetStatistics() const { return this->LastStatistics; }

protected:
  vtkCurvilinearRayCaster();
  ~vtkCurvilinearRayCaster() override;

  std::string ArrayName;
  int ArrayAssociation;
  int ArrayComponent = 0;
  int ImageSize[2] = { 256, 256 };
  double ViewportAspect = 0.0;
  double NearPlaneDistance = 0.0;
  double SampleDistance = 0.0;
  int LocatorStrategy = CELL_WALK;
  double EarlyTerminationThreshold = -1.0;
  double Tolerance = 0.25;
  double ReferenceLength = 0.0;
  bool ErrorEstimateOutput = false;
  int BlendMode = COMPOSITE_BLEND;
  bool EmptySpaceSkipping = true;
  bool FragmentOutput = false;
  std::atomic<bool> AbortRender{ false };

private:
  vtkCurvilinearRayCaster(const vtkCurvilinearRayCaster&) = delete;
  void operator=(const vtkCurvilinearRayCaster&) = delete;

  bool Fail(const std::string& message);
  bool RenderChecked();
  /// Copies the property's transfer functions when it changed since the last copy.
  bool UpdateTransferFunctions();

  struct Internals;
  std::unique_ptr<Internals> Internal;
  std::string ErrorMessage;
  std::string ReportedError; // last error passed to vtkErrorMacro, until a frame succeeds
  Statistics LastStatistics;
};

#endif
