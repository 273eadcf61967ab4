# CurvilinearVolume::Representation: the ParaView adapter over vtkCurvilinearVolumeMapper.
# No rendering code here: casting rays is Filters/RayCast's job, drawing the mapper's.
set(classes
  vtkCurvilinearVolumeRepresentation
  vtkSMCurvilinearVolumeRepresentationProxy)

vtk_module_add_module(CurvilinearVolume::Representation
  CLASSES ${classes})

paraview_add_server_manager_xmls(
  XMLS CurvilinearVolumeRepresentation.xml)
