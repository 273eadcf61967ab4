// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkTerrainPlumeSource
 * @brief   A terrain-following curvilinear grid with a pollutant plume carried west to east.
 *
 * The example scene of the Curvilinear Volume project, after the acid-rain case of the
 * report it starts from: a boundary-fitted grid over hilly terrain (67 x 47 x 37 points by
 * default), its layers following the ground and stretched towards it, with the
 * concentration of a pollutant emitted from a stack upwind and carried east by the wind,
 * spreading as a Gaussian plume that rides over the hills.
 *
 * Point arrays: "conc" (concentration normalised to a peak of 1, float) and "wind"
 * (a terrain-following wind vector in m/s, float). Coordinates are in metres with x
 * pointing east, y north and z up; the domain is Length x Width with its top at Top.
 * Everything is analytic, so any size can be generated (tests, benchmarks, scaling).
 */
#ifndef vtkTerrainPlumeSource_h
#define vtkTerrainPlumeSource_h

#include "vtkCurvilinearVolumeExampleDataModule.h" // for export macro
#include "vtkStructuredGridAlgorithm.h"

class VTKCURVILINEARVOLUMEEXAMPLEDATA_EXPORT vtkTerrainPlumeSource
  : public vtkStructuredGridAlgorithm
{
public:
  static vtkTerrainPlumeSource* New();
  vtkTypeMacro(vtkTerrainPlumeSource, vtkStructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Grid points along x (east), y (north) and z (up). Default 67 x 47 x 37.
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  ///@}

  ///@{
  /// Domain extent in metres: east-west length, north-south width, height of the top.
  /// Defaults 6600, 4600 and 2000.
  vtkSetClampMacro(Length, double, 1.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Length, double);
  vtkSetClampMacro(Width, double, 1.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Width, double);
  vtkSetClampMacro(Top, double, 1.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Top, double);
  ///@}

  ///@{
  /// Offset added to every coordinate (default 0), to test grids far from the origin.
  vtkSetVector3Macro(Offset, double);
  vtkGetVector3Macro(Offset, double);
  ///@}

  ///@{
  /// Vertical stretching towards the ground (0 for uniform layers; default 2.5).
  vtkSetClampMacro(Stretching, double, 0.0, 20.0);
  vtkGetMacro(Stretching, double);
  ///@}

  ///@{
  /// Precision of the points: vtkAlgorithm::SINGLE_PRECISION (default) or DOUBLE_PRECISION.
  vtkSetMacro(OutputPointsPrecision, int);
  vtkGetMacro(OutputPointsPrecision, int);
  ///@}

  /// Ground height (m) at (x, y), before Offset.
  double TerrainHeight(double x, double y) const;

protected:
  vtkTerrainPlumeSource();
  ~vtkTerrainPlumeSource() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Dimensions[3] = { 67, 47, 37 };
  double Length = 6600.0;
  double Width = 4600.0;
  double Top = 2000.0;
  double Offset[3] = { 0.0, 0.0, 0.0 };
  double Stretching = 2.5;
  int OutputPointsPrecision;

private:
  vtkTerrainPlumeSource(const vtkTerrainPlumeSource&) = delete;
  void operator=(const vtkTerrainPlumeSource&) = delete;
};

#endif
