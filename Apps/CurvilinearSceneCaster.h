// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Hands a scene (CurvilinearVolume::IO) to a ray caster (CurvilinearVolume::RayCast), for
// the programs that use both: cvrender and the scene fuzz target. It lives here, not in
// either module, so that the IO module (which the independent reference renderer uses)
// does not depend on the ray-casting core.
#ifndef CurvilinearSceneCaster_h
#define CurvilinearSceneCaster_h

#include "vtkCurvilinearRayCaster.h"
#include "vtkCurvilinearScene.h"
#include "vtkStructuredGrid.h" // a vtkDataObject for SetInputData

namespace curvilinear
{
/// Grid, array, volume property, camera, image size, sample distance and tolerance of a
/// loaded scene.
inline void ConfigureCaster(vtkCurvilinearScene* scene, vtkCurvilinearRayCaster* caster)
{
  caster->SetInputData(scene->GetGrid());
  caster->SetArrayName(scene->GetArrayName().c_str());
  caster->SetArrayAssociation(scene->GetArrayAssociation());
  caster->SetArrayComponent(0);
  caster->SetVolumeProperty(scene->GetVolumeProperty());
  caster->SetCamera(scene->GetCamera());
  caster->SetImageSize(scene->GetImageSize()[0], scene->GetImageSize()[1]);
  caster->SetSampleDistance(scene->GetSampleDistance());
  if (scene->GetTolerance() > 0.0)
  {
    caster->SetTolerance(scene->GetTolerance());
  }
}
} // namespace curvilinear

#endif
