// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearGridFileReader
 * @brief   Reads a curvilinear grid from .vts, legacy .vtk or a PLOT3D pair, checking it.
 *
 * A source (file name in, vtkStructuredGrid out) for the grid files the scene format
 * allows: VTK XML structured grids (.vts, read with vtkCurvilinearXMLStructuredGridReader
 * so that Debian's libexpat does not break files with appended data), legacy VTK
 * structured grids (.vtk, scanned strictly first: vtkCurvilinearLegacyCheck.h) and PLOT3D
 * geometry plus solution files (vtkMultiBlockPLOT3DReader with format auto-detection,
 * first block, checked against their sizes first: vtkCurvilinearPlot3DCheck.h). A file
 * that is missing, of another kind, truncated or inconsistent gives one message naming
 * the file and the problem, never a crash: the output is then an empty grid.
 *
 * In a pipeline, like any VTK reader:
 * @code
 * vtkNew<vtkCurvilinearGridFileReader> reader;
 * reader->SetFileName("grid.vts");
 * mapper->SetInputConnection(reader->GetOutputPort());
 * @endcode
 * The message is reported as an error (vtkErrorMacro: the output window, or this
 * reader's ErrorEvent observers) and kept in GetErrorMessage(). Read() is the quiet way
 * for programs that report errors themselves (the scene, the command-line tools): it
 * updates the reader and returns whether the grid was read, printing nothing.
 */
#ifndef vtkCurvilinearGridFileReader_h
#define vtkCurvilinearGridFileReader_h

#include "vtkCurvilinearVolumeIOModule.h" // for export macro
#include "vtkSmartPointer.h"              // for the grid read
#include "vtkStructuredGridAlgorithm.h"

#include <string> // for std::string

class vtkStructuredGrid;

class VTKCURVILINEARVOLUMEIO_EXPORT vtkCurvilinearGridFileReader : public vtkStructuredGridAlgorithm
{
public:
  static vtkCurvilinearGridFileReader* New();
  vtkTypeMacro(vtkCurvilinearGridFileReader, vtkStructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// A .vts or .vtk file (by its extension, in any case). Clears the PLOT3D files.
  void SetFileName(const std::string& fileName);
  const std::string& GetFileName() const { return this->FileName; }
  ///@}

  ///@{
  /// PLOT3D geometry (xyz) and solution (q, may be empty) files and the function to
  /// compute (default 100, density; numbers as in vtkMultiBlockPLOT3DReader). Clears
  /// FileName.
  void SetPlot3DFiles(const std::string& xyz, const std::string& q, int function = 100);
  const std::string& GetPlot3DGeometry() const { return this->Plot3DGeometry; }
  const std::string& GetPlot3DSolution() const { return this->Plot3DSolution; }
  int GetPlot3DFunction() const { return this->Plot3DFunction; }
  ///@}

  /**
   * Updates the reader without printing its error; true if the grid was read (then
   * GetOutput() is it), false with GetErrorMessage() saying why.
   */
  bool Read();

  /// Why the last read failed; empty after a good one.
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

protected:
  vtkCurvilinearGridFileReader();
  ~vtkCurvilinearGridFileReader() override;

  /// Checks and reads the files (once per change of them) and gives their whole extent.
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  /// Hands the grid read to the output (an empty grid after a failure).
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkCurvilinearGridFileReader(const vtkCurvilinearGridFileReader&) = delete;
  void operator=(const vtkCurvilinearGridFileReader&) = delete;

  /// Checks and reads into Grid; false with ErrorMessage on any problem.
  bool ReadGrid();
  bool ReadXML();
  bool ReadLegacy();
  bool ReadPlot3D();
  bool Fail(const std::string& message);

  std::string FileName;
  std::string Plot3DGeometry;
  std::string Plot3DSolution;
  int Plot3DFunction = 100;
  vtkSmartPointer<vtkStructuredGrid> Grid;
  std::string ErrorMessage;
};

#endif
