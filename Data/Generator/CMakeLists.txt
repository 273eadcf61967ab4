set(classes
  vtkTerrainPlumeSource)

vtk_module_add_module(CurvilinearVolume::ExampleData
  CLASSES ${classes})
