// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Analytic terrain-following grid and Gaussian plume (see the header).
#include "vtkTerrainPlumeSource.h"

#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkTerrainPlumeSource);

namespace
{
constexpr double Pi = 3.14159265358979323846;

/// Stack position (fractions of the domain) and height above ground (m).
constexpr double StackX = 0.12, StackY = 0.5, StackHeight = 180.0;
/// Wind speed (m/s) at the top of the boundary layer.
constexpr double WindSpeed = 8.0;
}

//------------------------------------------------------------------------------
vtkTerrainPlumeSource::vtkTerrainPlumeSource()
  : OutputPointsPrecision(vtkAlgorithm::SINGLE_PRECISION)
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
double vtkTerrainPlumeSource::TerrainHeight(double x, double y) const
{
  // Two hills in the plume's path, a ridge to the south and gentle undulation.
  const double u = x / this->Length, v = y / this->Width;
  auto hill = [](double du, double dv, double radius)
  { return std::exp(-(du * du + dv * dv) / (radius * radius)); };
  const double hills =
    420.0 * hill(u - 0.42, 0.9 * (v - 0.55), 0.13) + 300.0 * hill(u - 0.70, v - 0.40, 0.10);
  const double ridge = 260.0 * std::exp(-std::pow((v - 0.12) / 0.12, 2.0)) *
    (0.6 + 0.4 * std::sin(2.0 * Pi * 1.5 * u));
  const double undulation = 30.0 * std::sin(2.0 * Pi * 3.0 * u) * std::cos(2.0 * Pi * 2.0 * v);
  return 40.0 + hills + ridge + undulation;
}

//------------------------------------------------------------------------------
int vtkTerrainPlumeSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  int extent[6] = { 0, this->Dimensions[0] - 1, 0, this->Dimensions[1] - 1, 0,
    this->Dimensions[2] - 1 };
  outputVector->GetInformationObject(0)->Set(
    vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  return 1;
}

//------------------------------------------------------------------------------
int vtkTerrainPlumeSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkStructuredGrid* output = vtkStructuredGrid::GetData(outputVector, 0);
  const int* dims = this->Dimensions;
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    vtkErrorMacro("Dimensions must be at least 2 along each axis, got "
      << dims[0] << " x " << dims[1] << " x " << dims[2]);
    return 0;
  }
  const vtkIdType count = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  vtkNew<vtkPoints> points;
  points->SetDataType(
    this->OutputPointsPrecision == vtkAlgorithm::DOUBLE_PRECISION ? VTK_DOUBLE : VTK_FLOAT);
  points->SetNumberOfPoints(count);
  vtkNew<vtkFloatArray> concentration;
  concentration->SetName("conc");
  concentration->SetNumberOfTuples(count);
  vtkNew<vtkFloatArray> wind;
  wind->SetName("wind");
  wind->SetNumberOfComponents(3);
  wind->SetNumberOfTuples(count);

  const double stackX = StackX * this->Length, stackY = StackY * this->Width;
  const double beta = this->Stretching;
  std::vector<double> plume(static_cast<std::size_t>(count));
  double peak = 0.0;
  vtkIdType id = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    const double sigma = static_cast<double>(k) / (dims[2] - 1);
    const double layer = beta > 0.0 ? std::expm1(beta * sigma) / std::expm1(beta) : sigma;
    for (int j = 0; j < dims[1]; ++j)
    {
      const double y = this->Width * j / (dims[1] - 1);
      for (int i = 0; i < dims[0]; ++i, ++id)
      {
        const double x = this->Length * i / (dims[0] - 1);
        const double ground = this->TerrainHeight(x, y);
        const double z = ground + (this->Top - ground) * layer;
        points->SetPoint(id, x + this->Offset[0], y + this->Offset[1], z + this->Offset[2]);

        // Gaussian plume (Briggs-like spreading) following the terrain, with ground
        // reflection, meandering slightly north as it goes east.
        const double downwind = x - stackX;
        const double above = z - ground;
        double c = 0.0;
        if (downwind > 0.0)
        {
          const double sy = 0.12 * downwind / std::sqrt(1.0 + 0.0001 * downwind) + 140.0;
          const double sz = 0.07 * downwind / std::sqrt(1.0 + 0.0005 * downwind) + 70.0;
          const double rise = StackHeight + 120.0 * (1.0 - std::exp(-downwind / 1500.0));
          const double centre = stackY + 350.0 * std::sin(downwind / this->Length * Pi);
          const double dy = y - centre;
          c = std::exp(-dy * dy / (2.0 * sy * sy)) / (sy * sz) *
            (std::exp(-std::pow(above - rise, 2.0) / (2.0 * sz * sz)) +
              std::exp(-std::pow(above + rise, 2.0) / (2.0 * sz * sz)));
        }
        plume[static_cast<std::size_t>(id)] = c;
        peak = std::max(peak, c);

        // Log-profile wind along x, tilted to follow the ground's slope.
        const double h = 1.0;
        const double slope =
          (this->TerrainHeight(x + h, y) - this->TerrainHeight(x - h, y)) / (2 * h);
        const double speed = WindSpeed * std::log1p(above / 2.0) / std::log1p(this->Top / 2.0);
        wind->SetTuple3(id, speed, 0.0, speed * slope * (1.0 - layer));
      }
    }
  }
  for (vtkIdType n = 0; n < count; ++n)
  {
    concentration->SetValue(n, static_cast<float>(peak > 0.0 ? plume[n] / peak : 0.0));
  }
  output->SetDimensions(dims[0], dims[1], dims[2]);
  output->SetPoints(points);
  output->GetPointData()->SetScalars(concentration);
  output->GetPointData()->AddArray(wind);
  return 1;
}

//------------------------------------------------------------------------------
void vtkTerrainPlumeSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Dimensions: " << this->Dimensions[0] << " x " << this->Dimensions[1] << " x "
     << this->Dimensions[2] << "\n";
  os << indent << "Length: " << this->Length << "\n";
  os << indent << "Width: " << this->Width << "\n";
  os << indent << "Top: " << this->Top << "\n";
  os << indent << "Offset: " << this->Offset[0] << ", " << this->Offset[1] << ", "
     << this->Offset[2] << "\n";
  os << indent << "Stretching: " << this->Stretching << "\n";
  os << indent << "OutputPointsPrecision: " << this->OutputPointsPrecision << "\n";
}
