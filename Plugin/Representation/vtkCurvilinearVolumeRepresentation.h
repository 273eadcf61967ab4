// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearVolumeRepresentation
 * @brief   ParaView representation "Curvilinear Volume": structured grids ray cast directly.
 *
 * vtkCurvilinearVolumeRepresentation volume renders a vtkStructuredGrid, or a composite
 * dataset whose leaves are structured grids (PLOT3D zones, CGNS zones, the pieces of a
 * partitioned grid), with vtkCurvilinearVolumeMapper: CPU ray casting of the grid's own
 * trilinear field, no tetrahedralization and no resampling. It is the representation
 * type "Curvilinear Volume" of ParaView's StructuredGridRepresentation (see
 * CurvilinearVolumeRepresentation.xml), and a thin adapter: colour and opacity come from
 * ParaView's transfer functions (LookupTable, ScalarOpacityFunction), the rest is
 * forwarded to the volume property or the mapper.
 *
 * Data movement follows vtkImageVolumeRepresentation: the volume stays where it was
 * produced and is never delivered to the client; the representation asks for
 * distributed (remote) rendering.
 *
 * Parallel rendering (pvbatch or pvserver with several ranks): every rank renders its
 * own blocks as per-ray fragments and rank 0 composites the fragments of all ranks by
 * depth (vtkCurvilinearVolumeMapper with the global controller), so blocks may overlap
 * and interleave along rays in any way. To make ParaView's ordered (IceT) compositing
 * leave that image alone, the representation reports the whole dataset's bounds as rank
 * 0's region for ordered compositing and none for the other ranks: geometry that ParaView
 * redistributes for ordered compositing (surfaces, outlines, slices) is then moved to
 * rank 0, where it is depth-intermixed with the volume, and the other ranks contribute
 * empty images. Plugin/README.md explains the design and its limits.
 *
 * While it is visible, the representation turns off the view's depth peeling of volumes
 * (which only VTK's GPU ray caster supports): translucent geometry is peeled first and
 * the volume drawn over it, as with VTK's other CPU ray casters.
 *
 * @sa vtkCurvilinearVolumeMapper vtkImageVolumeRepresentation vtkVolumeRepresentation
 */
#ifndef vtkCurvilinearVolumeRepresentation_h
#define vtkCurvilinearVolumeRepresentation_h

#include "vtkCurvilinearVolumeRepresentationModule.h" // for export macro
#include "vtkSmartPointer.h"                          // for members
#include "vtkVolumeRepresentation.h"

class vtkCurvilinearVolumeMapper;
class vtkDataObject;

class VTKCURVILINEARVOLUMEREPRESENTATION_EXPORT vtkCurvilinearVolumeRepresentation
  : public vtkVolumeRepresentation
{
public:
  static vtkCurvilinearVolumeRepresentation* New();
  vtkTypeMacro(vtkCurvilinearVolumeRepresentation, vtkVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Declares the data and how it is rendered (REQUEST_UPDATE), asks for distributed
   * rendering of the full and the reduced-resolution frames, and hands the data and the
   * settings to the mapper (REQUEST_RENDER).
   */
  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

  /// Also gives the view back the settings the representation changed (see below).
  void SetVisibility(bool visible) override;

  ///@{
  /// Shading, forwarded to the vtkVolumeProperty (component 0). Default off.
  void SetShade(bool shade);
  void SetAmbient(double ambient);
  void SetDiffuse(double diffuse);
  void SetSpecular(double specular);
  void SetSpecularPower(double power);
  ///@}

  ///@{
  /**
   * Forwarded to vtkCurvilinearVolumeMapper: blend mode (composite 0, maximum 1, minimum
   * 2), sample distance in world units (0: automatic), locator strategy and the opacity
   * at which rays stop.
   */
  void SetBlendMode(int mode);
  void SetSampleDistance(double distance);
  void SetLocatorStrategy(int strategy);
  void SetEarlyTerminationThreshold(double threshold);
  void SetTolerance(double tolerance);
  ///@}

  ///@{
  /**
   * Frame rate the volume aims for while the user interacts (default 30 frames per
   * second, leaving time for the rest of the view's frame): the mapper lowers the image
   * resolution to reach it; still renders are full resolution.
   */
  void SetInteractiveUpdateRate(double rate);
  ///@}

  /// The mapper, for its statistics and last frame (tests, benchmarks).
  vtkCurvilinearVolumeMapper* GetVolumeMapper();

protected:
  vtkCurvilinearVolumeRepresentation();
  ~vtkCurvilinearVolumeRepresentation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;

  /// Array, component and visibility from the representation's properties.
  void UpdateMapperParameters();

  /// Turns the view's depth peeling of volumes back on if this representation turned it off.
  void RestoreViewSettings();

  /// The mapper's progress as this representation's, which ParaView's progress bar shows.
  void OnMapperProgress(vtkObject* mapper, unsigned long event, void* fraction);

  vtkSmartPointer<vtkDataObject> Cache;
  vtkSmartPointer<vtkCurvilinearVolumeMapper> VolumeMapper;
  // Bounds of the whole dataset, over all ranks (this->DataBounds holds what this rank
  // reports to the view: the whole bounds on rank 0, none on the others).
  double WholeBounds[6];
  // True while this representation keeps the view from depth-peeling volumes.
  bool RestoreDepthPeelingForVolumes = false;

private:
  vtkCurvilinearVolumeRepresentation(const vtkCurvilinearVolumeRepresentation&) = delete;
  void operator=(const vtkCurvilinearVolumeRepresentation&) = delete;
};

#endif
