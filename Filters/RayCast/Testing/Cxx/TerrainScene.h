// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// The example terrain-plume scene (Data/terrain_plume.json) built in C++ for the core's
// tests: grid from vtkTerrainPlumeSource, the scene's camera and transfer functions.
#ifndef TerrainScene_h
#define TerrainScene_h

#include "CurvilinearTestUtilities.h"
#include "vtkTerrainPlumeSource.h"

namespace curvilinear_test
{
struct TerrainScene
{
  vtkSmartPointer<vtkStructuredGrid> Grid;
  vtkSmartPointer<vtkVolumeProperty> Property;
  vtkSmartPointer<vtkCamera> Camera;

  explicit TerrainScene(const Point& offset = { 0.0, 0.0, 0.0 }, bool doublePoints = false)
  {
    vtkNew<vtkTerrainPlumeSource> source;
    source->SetOffset(offset[0], offset[1], offset[2]);
    source->SetOutputPointsPrecision(
      doublePoints ? vtkAlgorithm::DOUBLE_PRECISION : vtkAlgorithm::SINGLE_PRECISION);
    source->Update();
    this->Grid = source->GetOutput();
    this->Property =
      MakeProperty({ { 0.0, 0.1, 0.2, 0.7 }, { 0.1, 0.0, 0.6, 0.9 }, { 0.35, 0.3, 0.9, 0.3 },
                     { 0.6, 1.0, 0.85, 0.1 }, { 1.0, 0.9, 0.15, 0.05 } },
        { { 0.0, 0.0 }, { 0.02, 0.0 }, { 0.15, 0.15 }, { 0.5, 0.4 }, { 1.0, 0.8 } }, 100.0);
    this->Property->SetAmbient(0.2);
    this->Property->SetDiffuse(0.7);
    this->Property->SetSpecular(0.1);
    this->Property->SetSpecularPower(10.0);
    this->Camera = MakeCamera({ -2600.0 + offset[0], -5200.0 + offset[1], 4600.0 + offset[2] },
      { 3300.0 + offset[0], 2300.0 + offset[1], 350.0 + offset[2] }, { 0.0, 0.0, 1.0 }, 30.0);
  }

  void Configure(vtkCurvilinearRayCaster* caster, int size) const
  {
    caster->SetInputData(this->Grid);
    caster->SetArrayName("conc");
    caster->SetVolumeProperty(this->Property);
    caster->SetCamera(this->Camera);
    caster->SetImageSize(size, size);
  }
};
} // namespace curvilinear_test

#endif
