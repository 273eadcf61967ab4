set(classes
  vtkCurvilinearGridFileReader
  vtkCurvilinearImageWriter
  vtkCurvilinearScene
  vtkCurvilinearXMLStructuredGridReader)

vtk_module_add_module(CurvilinearVolume::IO
  CLASSES ${classes})
vtk_module_link(CurvilinearVolume::IO PRIVATE ${CMAKE_DL_LIBS})
