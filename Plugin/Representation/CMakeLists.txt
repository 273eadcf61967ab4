# SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
# SPDX-License-Identifier: BSD-3-Clause
# CurvilinearVolume::Representation: the ParaView adapter over vtkCurvilinearVolumeMapper.
# No rendering code here: casting rays is Filters/RayCast's job, drawing the mapper's.
set(classes
  vtkCurvilinearVolumeRepresentation
  vtkSMCurvilinearVolumeRepresentationProxy)

vtk_module_add_module(CurvilinearVolume::Representation
  CLASSES ${classes})

paraview_add_server_manager_xmls(
  XMLS CurvilinearVolumeRepresentation.xml)
