// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSMCurvilinearVolumeRepresentationProxy
 * @brief   Client-side proxy of the "Curvilinear Volume" subproxy: picks a colour array.
 *
 * ParaView's vtkSMPVRepresentationProxy::SetRepresentationType() picks an array to colour
 * by only for its own types "Volume", "Slice" and "NVIDIA IndeX"; a volume without one
 * shows nothing. This proxy class (XML element CurvilinearVolumeRepresentationProxy) is
 * the "Curvilinear Volume" subproxy of StructuredGridRepresentation. It watches its
 * parent's "Representation" property and, when it becomes "Curvilinear Volume" on a
 * representation that colours with a solid colour, picks an array the way "Volume" does
 * (the first point array of the ColorArrayName domain, else the first array), colours by
 * it and rescales the transfer functions to its range. Loading a state file never
 * triggers it (the state has its own colouring). Server-manager code only: it runs on
 * the client and holds no VTK rendering object.
 *
 * @sa vtkCurvilinearVolumeRepresentation vtkSMPVRepresentationProxy
 */
#ifndef vtkSMCurvilinearVolumeRepresentationProxy_h
#define vtkSMCurvilinearVolumeRepresentationProxy_h

#include "vtkCurvilinearVolumeRepresentationModule.h" // for export macro
#include "vtkSMRepresentationProxy.h"

class VTKCURVILINEARVOLUMEREPRESENTATION_EXPORT vtkSMCurvilinearVolumeRepresentationProxy
  : public vtkSMRepresentationProxy
{
public:
  static vtkSMCurvilinearVolumeRepresentationProxy* New();
  vtkTypeMacro(vtkSMCurvilinearVolumeRepresentationProxy, vtkSMRepresentationProxy);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The representation type this proxy implements, "Curvilinear Volume".
  static const char* GetRepresentationTypeName() { return "Curvilinear Volume"; }

protected:
  vtkSMCurvilinearVolumeRepresentationProxy();
  ~vtkSMCurvilinearVolumeRepresentationProxy() override;

  /// Starts watching the parent's "Representation" property.
  void CreateVTKObjects() override;

  /// Colours the parent by an array when it switches to this type without one.
  void OnRepresentationModified();

  unsigned long RepresentationObserver = 0;
  bool ParentWasThisType = false;

private:
  vtkSMCurvilinearVolumeRepresentationProxy(
    const vtkSMCurvilinearVolumeRepresentationProxy&) = delete;
  void operator=(const vtkSMCurvilinearVolumeRepresentationProxy&) = delete;
};

#endif
