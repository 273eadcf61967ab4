/**
 * @class   vtkCurvilinearGridFileReader
 * @brief   Reads a curvilinear grid from .vts, legacy .vtk or a PLOT3D pair, checking it.
 *
 * One entry point for the grid files the scene format allows: VTK XML structured grids
 * (.vts, read with vtkCurvilinearXMLStructuredGridReader so that Debian's libexpat does
 * not break files with appended data), legacy VTK structured grids (.vtk) and PLOT3D
 * geometry plus solution files (vtkMultiBlockPLOT3DReader with format auto-detection,
 * first block). A file that is missing, of another kind, truncated or inconsistent gives
 * one message naming the file and the problem, never a crash or an empty grid.
 */
#ifndef vtkCurvilinearGridFileReader_h
#define vtkCurvilinearGridFileReader_h

#include "vtkCurvilinearVolumeIOModule.h" // for export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for the output

#include <string> // for std::string

class vtkStructuredGrid;

class VTKCURVILINEARVOLUMEIO_EXPORT vtkCurvilinearGridFileReader : public vtkObject
{
public:
  static vtkCurvilinearGridFileReader* New();
  vtkTypeMacro(vtkCurvilinearGridFileReader, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// A .vts or .vtk file. Clears the PLOT3D files.
  void SetFileName(const std::string& fileName);
  const std::string& GetFileName() const { return this->FileName; }
  ///@}

  ///@{
  /// PLOT3D geometry (xyz) and solution (q) files and the function to compute (default
  /// 100, density; numbers as in vtkMultiBlockPLOT3DReader). Clears FileName.
  void SetPlot3DFiles(const std::string& xyz, const std::string& q, int function = 100);
  ///@}

  /// Reads the grid; false with GetErrorMessage() on failure.
  bool Read();

  vtkStructuredGrid* GetOutput();
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

protected:
  vtkCurvilinearGridFileReader();
  ~vtkCurvilinearGridFileReader() override;

private:
  vtkCurvilinearGridFileReader(const vtkCurvilinearGridFileReader&) = delete;
  void operator=(const vtkCurvilinearGridFileReader&) = delete;

  bool ReadXML();
  bool ReadLegacy();
  bool ReadPlot3D();
  bool Fail(const std::string& message);

  std::string FileName;
  std::string Plot3DGeometry;
  std::string Plot3DSolution;
  int Plot3DFunction = 100;
  vtkSmartPointer<vtkStructuredGrid> Output;
  std::string ErrorMessage;
};

#endif
