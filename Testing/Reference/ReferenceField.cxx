// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Scalar field sampling for the reference renderer (see the header).
#include "ReferenceField.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <cmath>

//------------------------------------------------------------------------------
bool ReferenceField::Initialize(
  vtkStructuredGrid* grid, const std::string& arrayName, int association, std::string& error)
{
  int dimensions[3];
  grid->GetDimensions(dimensions);
  vtkPoints* points = grid->GetPoints();
  if (!points || points->GetNumberOfPoints() == 0)
  {
    error = "the grid has no points";
    return false;
  }
  std::vector<double> coordinates(3 * points->GetNumberOfPoints());
  for (vtkIdType n = 0; n < points->GetNumberOfPoints(); ++n)
  {
    points->GetPoint(n, &coordinates[3 * n]);
  }
  this->Locator.Build(coordinates, dimensions);

  this->CellData = association == vtkDataObject::FIELD_ASSOCIATION_CELLS;
  vtkDataSetAttributes* attributes = this->CellData
    ? static_cast<vtkDataSetAttributes*>(grid->GetCellData())
    : static_cast<vtkDataSetAttributes*>(grid->GetPointData());
  vtkDataArray* array =
    arrayName.empty() ? attributes->GetScalars() : attributes->GetArray(arrayName.c_str());
  const vtkIdType expected =
    this->CellData ? this->Locator.GetNumberOfCells() : points->GetNumberOfPoints();
  if (!array || array->GetNumberOfComponents() != 1 || array->GetNumberOfTuples() != expected)
  {
    error = "the grid has no one-component " + std::string(this->CellData ? "cell" : "point") +
      " array '" + arrayName + "' with one value per " + (this->CellData ? "cell" : "point");
    return false;
  }
  this->Scalars.resize(expected);
  bool anyFinite = false;
  for (vtkIdType n = 0; n < expected; ++n)
  {
    const double value = array->GetTuple1(n);
    this->Scalars[n] = value;
    if (std::isfinite(value))
    {
      this->ScalarRange[0] = anyFinite ? std::min(this->ScalarRange[0], value) : value;
      this->ScalarRange[1] = anyFinite ? std::max(this->ScalarRange[1], value) : value;
      anyFinite = true;
    }
  }

  // Blanking: hidden or duplicate cells, and cells with a hidden corner.
  const long long numberOfCells = this->Locator.GetNumberOfCells();
  this->Blanked.assign(numberOfCells, 0);
  const char* ghostName = vtkDataSetAttributes::GhostArrayName();
  if (vtkDataArray* cellGhosts = grid->GetCellData()->GetArray(ghostName))
  {
    const int hidden = vtkDataSetAttributes::HIDDENCELL | vtkDataSetAttributes::DUPLICATECELL;
    for (long long c = 0; c < numberOfCells && c < cellGhosts->GetNumberOfTuples(); ++c)
    {
      if (static_cast<int>(cellGhosts->GetTuple1(c)) & hidden)
      {
        this->Blanked[c] = 1;
      }
    }
  }
  if (vtkDataArray* pointGhosts = grid->GetPointData()->GetArray(ghostName))
  {
    for (long long c = 0; c < numberOfCells; ++c)
    {
      long long corners[8];
      this->Locator.GetCellPointIds(c, corners);
      for (long long corner : corners)
      {
        if (corner < pointGhosts->GetNumberOfTuples() &&
          (static_cast<int>(pointGhosts->GetTuple1(corner)) & vtkDataSetAttributes::HIDDENPOINT))
        {
          this->Blanked[c] = 1;
        }
      }
    }
  }
  return true;
}

//------------------------------------------------------------------------------
ReferenceSample ReferenceField::Sample(const double p[3], bool withGradient) const
{
  ReferenceSample sample;
  double r[3];
  const long long cellId = this->Locator.FindCell(p, r);
  if (cellId < 0 || this->Blanked[cellId])
  {
    return sample;
  }
  if (this->CellData)
  {
    sample.Value = this->Scalars[cellId];
    sample.Valid = !std::isnan(sample.Value);
    return sample;
  }

  // Point data: trilinear in the cell, at r clamped onto the cell.
  for (double& coordinate : r)
  {
    coordinate = std::min(1.0, std::max(0.0, coordinate));
  }
  long long corners[8];
  this->Locator.GetCellPointIds(cellId, corners);
  double values[8], weights[8];
  ReferenceTrilinearCell::Weights(r, weights);
  for (int n = 0; n < 8; ++n)
  {
    values[n] = this->Scalars[corners[n]];
    sample.Value += weights[n] * values[n];
  }
  sample.Valid = !std::isnan(sample.Value);
  if (!sample.Valid || !withGradient)
  {
    return sample;
  }

  // World gradient g solves J^T g = grad_r s, since grad_r s = J^T grad_x s. The weight
  // derivatives sum to zero, so values are taken relative to corner 0: a constant field
  // then has exactly zero gradient.
  double derivatives[8][3], parametric[3] = { 0.0, 0.0, 0.0 };
  ReferenceTrilinearCell::WeightDerivatives(r, derivatives);
  for (int n = 1; n < 8; ++n)
  {
    for (int k = 0; k < 3; ++k)
    {
      parametric[k] += derivatives[n][k] * (values[n] - values[0]);
    }
  }
  ReferenceTrilinearCell cell;
  this->Locator.GetCell(cellId, cell);
  double jacobian[3][3], transposed[3][3];
  cell.Jacobian(r, jacobian);
  for (int i = 0; i < 3; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      transposed[i][k] = jacobian[k][i];
    }
  }
  sample.HasGradient = ReferenceTrilinearCell::Solve(transposed, parametric, sample.Gradient);
  return sample;
}
