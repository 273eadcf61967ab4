// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearScene
 * @brief   A render description in the project's scene JSON (version 1), checked.
 *
 * Reads the scene format of `Docs/scene-format.md`: which grid file and array to render, image
 * size and background, camera (VTK conventions), colour and opacity transfer functions
 * with their unit distance, Phong shading coefficients and the sample distance. The same
 * scene is rendered by the command-line renderer, the tests and the reference renderer,
 * so that images can be compared pixel by pixel. A program hands the parsed scene to its
 * renderer through the getters below (the scene knows no renderer).
 *
 * Checking is strict because a typo must not silently change a render: unknown keys,
 * wrong types, values out of range, transfer function rows out of order, zero or absurd
 * image sizes each give one error naming the key (and row) at fault. Paths are relative
 * to the scene file. Keys that the format marks as optional take the defaults documented
 * in README.md.
 */
#ifndef vtkCurvilinearScene_h
#define vtkCurvilinearScene_h

#include "vtkCurvilinearVolumeIOModule.h" // for export macro
#include "vtkNew.h"                       // for members
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for members

#include <string> // for std::string

class vtkCamera;
class vtkStructuredGrid;
class vtkVolumeProperty;

class VTKCURVILINEARVOLUMEIO_EXPORT vtkCurvilinearScene : public vtkObject
{
public:
  static vtkCurvilinearScene* New();
  vtkTypeMacro(vtkCurvilinearScene, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Parses and checks a scene; false with GetErrorMessage() on any problem.
  bool ReadFile(const std::string& path);
  bool ReadString(const std::string& json, const std::string& baseDirectory);
  ///@}

  /// Reads the grid the scene names and checks that the array exists there.
  bool LoadGrid();
  vtkStructuredGrid* GetGrid();

  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

  ///@{
  /// Parsed contents.
  const std::string& GetDataFile() const { return this->DataFile; }
  const std::string& GetPlot3DGeometry() const { return this->Plot3DGeometry; }
  const std::string& GetPlot3DSolution() const { return this->Plot3DSolution; }
  int GetPlot3DFunction() const { return this->Plot3DFunction; }
  const std::string& GetArrayName() const { return this->ArrayName; }
  /// vtkDataObject::FIELD_ASSOCIATION_POINTS or FIELD_ASSOCIATION_CELLS.
  int GetArrayAssociation() const { return this->ArrayAssociation; }
  const int* GetImageSize() const VTK_SIZEHINT(2) { return this->ImageSize; }
  const double* GetBackground() const VTK_SIZEHINT(3) { return this->Background; }
  /// 0 when the scene leaves the sample distance to the renderer.
  double GetSampleDistance() const { return this->SampleDistance; }
  /// render.tolerance: the error accepted, in 1/255 of premultiplied RGBA (0 when the
  /// scene leaves it to the renderer's default).
  double GetTolerance() const { return this->Tolerance; }
  vtkCamera* GetCamera() { return this->Camera; }
  vtkVolumeProperty* GetVolumeProperty() { return this->Property; }
  ///@}

protected:
  vtkCurvilinearScene();
  ~vtkCurvilinearScene() override;

private:
  vtkCurvilinearScene(const vtkCurvilinearScene&) = delete;
  void operator=(const vtkCurvilinearScene&) = delete;

  std::string DataFile;
  std::string Plot3DGeometry;
  std::string Plot3DSolution;
  int Plot3DFunction = 100;
  std::string ArrayName;
  int ArrayAssociation;
  int ImageSize[2] = { 512, 512 };
  double Background[3] = { 0.0, 0.0, 0.0 };
  double SampleDistance = 0.0;
  double Tolerance = 0.0;
  vtkNew<vtkCamera> Camera;
  vtkNew<vtkVolumeProperty> Property;
  vtkSmartPointer<vtkStructuredGrid> Grid;
  std::string ErrorMessage;
};

#endif
