// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkCurvilinearVolumeRepresentation: ParaView's view passes on one side, the mapper on the
// other. Nothing here casts rays or composites images: that is the mapper's (and the
// caster's) job. What this file decides is where data lives, which bounds each rank
// reports, and which processes render together.
#include "vtkCurvilinearVolumeRepresentation.h"

#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkCommunicator.h"
#include "vtkCompositeDataSet.h"
#include "vtkCurvilinearVolumeMapper.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPVLODVolume.h"
#include "vtkPVRenderView.h"
#include "vtkRenderer.h"
#include "vtkScalarsToColors.h"
#include "vtkStructuredGrid.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <limits>

namespace
{
/// The global controller when it has more than one process (a parallel server), else null.
vtkMultiProcessController* ParallelController()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller && controller->GetNumberOfProcesses() > 1 ? controller : nullptr;
}
} // namespace

vtkStandardNewMacro(vtkCurvilinearVolumeRepresentation);

//------------------------------------------------------------------------------
vtkCurvilinearVolumeRepresentation::vtkCurvilinearVolumeRepresentation()
{
  this->VolumeMapper = vtkSmartPointer<vtkCurvilinearVolumeMapper>::New();
  this->VolumeMapper->SetInteractiveUpdateRate(30.0);
  this->Actor->SetMapper(this->VolumeMapper);
  this->Actor->SetEnableLOD(0);
  this->VolumeMapper->AddObserver(
    vtkCommand::ProgressEvent, this, &vtkCurvilinearVolumeRepresentation::OnMapperProgress);
  vtkMath::UninitializeBounds(this->WholeBounds);
}

//------------------------------------------------------------------------------
vtkCurvilinearVolumeRepresentation::~vtkCurvilinearVolumeRepresentation() = default;

//------------------------------------------------------------------------------
int vtkCurvilinearVolumeRepresentation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkStructuredGrid");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkCurvilinearVolumeRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMath::UninitializeBounds(this->DataBounds);
  vtkMath::UninitializeBounds(this->WholeBounds);
  this->DataSize = 0;
  this->Cache = nullptr;

  // This rank's blocks, kept as they are (a structured grid, or the composite dataset
  // with this rank's leaves); the client and render-only processes have no input.
  double local[6];
  vtkMath::UninitializeBounds(local);
  if (inputVector[0]->GetNumberOfInformationObjects() == 1)
  {
    vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
    if (auto* grid = vtkStructuredGrid::SafeDownCast(input))
    {
      auto cache = vtkSmartPointer<vtkStructuredGrid>::New();
      cache->ShallowCopy(grid);
      if (cache->GetNumberOfPoints() > 0)
      {
        cache->GetBounds(local);
      }
      this->Cache = cache;
    }
    else if (auto* composite = vtkCompositeDataSet::SafeDownCast(input))
    {
      vtkSmartPointer<vtkCompositeDataSet> cache;
      cache.TakeReference(composite->NewInstance());
      cache->ShallowCopy(composite);
      cache->GetBounds(local);
      this->Cache = cache;
    }
    if (this->Cache)
    {
      this->DataSize = this->Cache->GetActualMemorySize();
    }
  }
  if (!vtkMath::AreBoundsInitialized(local))
  {
    vtkMath::UninitializeBounds(local);
  }

  // The whole dataset's bounds. Every rank of a parallel server updates its
  // representations together, so the reduction is safe here.
  double lower[3], upper[3];
  for (int a = 0; a < 3; ++a)
  {
    const bool valid = vtkMath::AreBoundsInitialized(local);
    lower[a] = valid ? local[2 * a] : std::numeric_limits<double>::max();
    upper[a] = valid ? local[2 * a + 1] : -std::numeric_limits<double>::max();
  }
  vtkMultiProcessController* controller = ParallelController();
  if (controller)
  {
    double wholeLower[3], wholeUpper[3];
    controller->AllReduce(lower, wholeLower, 3, vtkCommunicator::MIN_OP);
    controller->AllReduce(upper, wholeUpper, 3, vtkCommunicator::MAX_OP);
    std::copy(wholeLower, wholeLower + 3, lower);
    std::copy(wholeUpper, wholeUpper + 3, upper);
  }
  if (lower[0] <= upper[0] && lower[1] <= upper[1] && lower[2] <= upper[2])
  {
    for (int a = 0; a < 3; ++a)
    {
      this->WholeBounds[2 * a] = lower[a];
      this->WholeBounds[2 * a + 1] = upper[a];
    }
  }

  // What this rank reports to the view: rank 0 holds the whole region for ordered
  // compositing, the other ranks none (see the class documentation).
  if (!controller || controller->GetLocalProcessId() == 0)
  {
    std::copy(this->WholeBounds, this->WholeBounds + 6, this->DataBounds);
  }
  return this->Superclass::RequestData(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
int vtkCurvilinearVolumeRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo))
  {
    return 0;
  }
  if (request_type == vtkPVView::REQUEST_UPDATE())
  {
    // The volume itself, never delivered to the client (nor gathered for it).
    vtkPVRenderView::SetPiece(inInfo, this, this->Cache, this->DataSize);
    vtkPVRenderView::SetDeliverToClientAndRenderingProcesses(inInfo, this, false, false);

    // A translucent volume needs ordered (blending) compositing; the mapper communicates
    // while rendering, so every rank must render even when it sees nothing.
    outInfo->Set(vtkPVRenderView::NEED_ORDERED_COMPOSITING(), 1);
    outInfo->Set(vtkPVRenderView::RENDER_EMPTY_IMAGES(), 1);

    vtkPVRenderView::SetGeometryBounds(inInfo, this, this->DataBounds);
    vtkPVRenderView::SetOrderedCompositingConfiguration(
      inInfo, this, vtkPVRenderView::USE_BOUNDS_FOR_REDISTRIBUTION);
    vtkPVRenderView::SetRequiresDistributedRendering(inInfo, this, true);
  }
  else if (request_type == vtkPVView::REQUEST_UPDATE_LOD())
  {
    vtkPVRenderView::SetRequiresDistributedRenderingLOD(inInfo, this, true);
  }
  else if (request_type == vtkPVView::REQUEST_RENDER())
  {
    this->VolumeMapper->SetInputData(vtkPVView::GetDeliveredPiece(inInfo, this));

    // Render together with the other ranks when the view composites their images.
    auto* view = vtkPVRenderView::SafeDownCast(inInfo->Get(vtkPVView::VIEW()));
    const bool lod = inInfo->Has(vtkPVRenderView::USE_LOD()) != 0;
    const bool distributed = view &&
      (lod ? view->GetUseDistributedRenderingForLODRender()
           : view->GetUseDistributedRenderingForRender());
    this->VolumeMapper->SetController(distributed ? ParallelController() : nullptr);
    this->VolumeMapper->SetWholeBounds(this->WholeBounds);
    this->UpdateMapperParameters();

    // VTK depth-peels volumes with translucent geometry only for its GPU ray caster; any
    // other mapper called inside the peeling pass draws garbage. Volumes are then drawn
    // after the (peeled) translucent geometry, as VTK's CPU ray casters need.
    if (view && view->GetRenderer()->GetUseDepthPeelingForVolumes())
    {
      view->SetUseDepthPeelingForVolumes(false);
      this->RestoreDepthPeelingForVolumes = true;
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeRepresentation::RestoreViewSettings()
{
  auto* view = vtkPVRenderView::SafeDownCast(this->GetView());
  if (view && this->RestoreDepthPeelingForVolumes)
  {
    view->SetUseDepthPeelingForVolumes(true);
  }
  this->RestoreDepthPeelingForVolumes = false;
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeRepresentation::OnMapperProgress(vtkObject*, unsigned long, void* fraction)
{
  this->UpdateProgress(*static_cast<double*>(fraction));
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeRepresentation::SetVisibility(bool visible)
{
  if (!visible)
  {
    this->RestoreViewSettings();
  }
  this->Superclass::SetVisibility(visible);
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeRepresentation::UpdateMapperParameters()
{
  const char* arrayName = nullptr;
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkInformation* info = this->GetInputArrayInformation(0);
  if (info && info->Has(vtkDataObject::FIELD_ASSOCIATION()) &&
    info->Has(vtkDataObject::FIELD_NAME()))
  {
    arrayName = info->Get(vtkDataObject::FIELD_NAME());
    association = info->Get(vtkDataObject::FIELD_ASSOCIATION());
  }
  this->VolumeMapper->SelectScalarArray(arrayName);
  this->VolumeMapper->SetScalarMode(association == vtkDataObject::FIELD_ASSOCIATION_CELLS
      ? VTK_SCALAR_MODE_USE_CELL_FIELD_DATA
      : VTK_SCALAR_MODE_USE_POINT_FIELD_DATA);

  // Component or magnitude, as chosen in ParaView's colour map (the lookup table's vector
  // mode); single-component arrays ignore it.
  int component = 0;
  if (vtkColorTransferFunction* colors = this->Property->GetRGBTransferFunction(0))
  {
    component =
      colors->GetVectorMode() == vtkScalarsToColors::MAGNITUDE ? -1 : colors->GetVectorComponent();
  }
  this->VolumeMapper->SetArrayComponent(component);

  this->Actor->SetMapper(this->VolumeMapper);
  // Nothing to show without an array to colour by (the same on every rank).
  this->Actor->SetVisibility(arrayName != nullptr && arrayName[0] != 0);
}

//------------------------------------------------------------------------------
bool vtkCurvilinearVolumeRepresentation::AddToView(vtkView* view)
{
  vtkPVRenderView* rview = vtkPVRenderView::SafeDownCast(view);
  if (rview)
  {
    rview->GetRenderer()->AddActor(this->Actor);
    return this->Superclass::AddToView(view);
  }
  return false;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearVolumeRepresentation::RemoveFromView(vtkView* view)
{
  vtkPVRenderView* rview = vtkPVRenderView::SafeDownCast(view);
  if (rview)
  {
    this->RestoreViewSettings();
    rview->GetRenderer()->RemoveActor(this->Actor);
    return this->Superclass::RemoveFromView(view);
  }
  return false;
}

//------------------------------------------------------------------------------
vtkCurvilinearVolumeMapper* vtkCurvilinearVolumeRepresentation::GetVolumeMapper()
{
  return this->VolumeMapper;
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeRepresentation::SetShade(bool shade)
{
  this->Property->SetShade(shade ? 1 : 0);
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeRepresentation::SetAmbient(double ambient)
{
  this->Property->SetAmbient(ambient);
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeRepresentation::SetDiffuse(double diffuse)
{
  this->Property->SetDiffuse(diffuse);
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeRepresentation::SetSpecular(double specular)
{
  this->Property->SetSpecular(specular);
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeRepresentation::SetSpecularPower(double power)
{
  this->Property->SetSpecularPower(power);
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeRepresentation::SetBlendMode(int mode)
{
  this->VolumeMapper->SetBlendMode(mode);
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeRepresentation::SetSampleDistance(double distance)
{
  this->VolumeMapper->SetSampleDistance(distance);
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeRepresentation::SetLocatorStrategy(int strategy)
{
  this->VolumeMapper->SetLocatorStrategy(strategy);
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeRepresentation::SetEarlyTerminationThreshold(double threshold)
{
  this->VolumeMapper->SetEarlyTerminationThreshold(threshold);
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeRepresentation::SetTolerance(double tolerance)
{
  this->VolumeMapper->SetTolerance(tolerance);
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeRepresentation::SetInteractiveUpdateRate(double rate)
{
  this->VolumeMapper->SetInteractiveUpdateRate(rate);
}

//------------------------------------------------------------------------------
void vtkCurvilinearVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Cache: " << this->Cache.Get() << "\n";
  os << indent << "WholeBounds: " << this->WholeBounds[0] << " " << this->WholeBounds[1] << " "
     << this->WholeBounds[2] << " " << this->WholeBounds[3] << " " << this->WholeBounds[4] << " "
     << this->WholeBounds[5] << "\n";
  os << indent << "RestoreDepthPeelingForVolumes: " << this->RestoreDepthPeelingForVolumes << "\n";
  os << indent << "VolumeMapper:\n";
  this->VolumeMapper->PrintSelf(os, indent.GetNextIndent());
}
