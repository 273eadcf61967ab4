// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// ReferenceField: the scalar field of a structured grid as the reference renderer
// cvreference sees it: where a world point lies (lowest-id cell containing it), whether
// that cell is blanked, the scalar there (trilinear for point data, constant for cell
// data) and its world-space gradient J^-T grad_r s.
//
// Copies everything it needs out of the grid so that sampling is read-only and safe from
// any thread. Must not use anything from Filters/RayCast (see README.md).
#ifndef ReferenceField_h
#define ReferenceField_h

#include "ReferenceCellLocator.h"

#include <string> // for std::string
#include <vector> // for std::vector

class vtkStructuredGrid;

/// What the field is at one point.
struct ReferenceSample
{
  /// False when the point is in no cell, in a blanked cell, or the scalar is NaN.
  bool Valid = false;
  double Value = 0.0;
  /// False for cell data and where the cell's Jacobian is singular.
  bool HasGradient = false;
  double Gradient[3] = { 0.0, 0.0, 0.0 };
};

class ReferenceField
{
public:
  /**
   * Reads points, the scalar array (by name, or the active scalars when the name is empty;
   * vtkDataObject::FIELD_ASSOCIATION_POINTS or _CELLS) and blanking out of the grid.
   * Blanked cells are those with HIDDENCELL or DUPLICATECELL in the vtkGhostType cell array
   * or with HIDDENPOINT in the vtkGhostType point array at any corner.
   * False with a message when the grid or the array is unusable.
   */
  bool Initialize(
    vtkStructuredGrid* grid, const std::string& arrayName, int association, std::string& error);

  /// The field at p; the gradient only when asked for.
  ReferenceSample Sample(const double p[3], bool withGradient) const;

  const ReferenceCellLocator& GetLocator() const { return this->Locator; }

  /// Smallest and largest finite value of the scalar array.
  const double* GetScalarRange() const { return this->ScalarRange; }

private:
  ReferenceCellLocator Locator;
  bool CellData = false;
  std::vector<double> Scalars;
  std::vector<char> Blanked;
  double ScalarRange[2] = { 0.0, 0.0 };
};

#endif
