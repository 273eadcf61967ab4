// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkSMCurvilinearVolumeRepresentationProxy: the colour array chosen on switching to
// "Curvilinear Volume", with the rule ParaView's "Volume" uses. Client-side proxy logic only.
#include "vtkSMCurvilinearVolumeRepresentationProxy.h"

#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkObjectFactory.h"
#include "vtkSMArrayListDomain.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSessionProxyManager.h"

#include <cstring>

vtkStandardNewMacro(vtkSMCurvilinearVolumeRepresentationProxy);

//------------------------------------------------------------------------------
vtkSMCurvilinearVolumeRepresentationProxy::vtkSMCurvilinearVolumeRepresentationProxy() = default;

//------------------------------------------------------------------------------
vtkSMCurvilinearVolumeRepresentationProxy::~vtkSMCurvilinearVolumeRepresentationProxy()
{
  vtkSMProxy* parent = this->GetParentProxy();
  vtkSMProperty* representation = parent ? parent->GetProperty("Representation") : nullptr;
  if (representation && this->RepresentationObserver)
  {
    representation->RemoveObserver(this->RepresentationObserver);
  }
}

//------------------------------------------------------------------------------
void vtkSMCurvilinearVolumeRepresentationProxy::CreateVTKObjects()
{
  if (this->ObjectsCreated)
  {
    return;
  }
  this->Superclass::CreateVTKObjects();
  vtkSMProxy* parent = this->GetParentProxy();
  vtkSMProperty* representation = parent ? parent->GetProperty("Representation") : nullptr;
  if (this->ObjectsCreated && representation && !this->RepresentationObserver)
  {
    this->RepresentationObserver = representation->AddObserver(vtkCommand::ModifiedEvent, this,
      &vtkSMCurvilinearVolumeRepresentationProxy::OnRepresentationModified);
  }
}

//------------------------------------------------------------------------------
void vtkSMCurvilinearVolumeRepresentationProxy::OnRepresentationModified()
{
  auto* parent = vtkSMPVRepresentationProxy::SafeDownCast(this->GetParentProxy());
  if (!parent)
  {
    return;
  }
  const char* type = vtkSMPropertyHelper(parent, "Representation").GetAsString();
  const bool isThisType = type && std::strcmp(type, GetRepresentationTypeName()) == 0;
  const bool switched = isThisType && !this->ParentWasThisType;
  this->ParentWasThisType = isThisType;
  vtkSMSessionProxyManager* pxm = this->GetSessionProxyManager();
  if (!switched || (pxm && pxm->GetInLoadXMLState()) || parent->GetUsingScalarColoring())
  {
    return;
  }
  vtkSMProperty* colorArrayName = parent->GetProperty("ColorArrayName");
  auto* arrays = colorArrayName ? colorArrayName->FindDomain<vtkSMArrayListDomain>() : nullptr;
  if (!arrays || arrays->GetNumberOfStrings() == 0)
  {
    return;
  }
  unsigned int index = 0;
  for (unsigned int cc = 0; cc < arrays->GetNumberOfStrings(); ++cc)
  {
    if (arrays->GetFieldAssociation(cc) == vtkDataObject::POINT)
    {
      index = cc;
      break;
    }
  }
  if (parent->SetScalarColoring(arrays->GetString(index), arrays->GetFieldAssociation(index)))
  {
    parent->RescaleTransferFunctionToDataRange(true);
  }
}

//------------------------------------------------------------------------------
void vtkSMCurvilinearVolumeRepresentationProxy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ParentWasThisType: " << this->ParentWasThisType << "\n";
}
