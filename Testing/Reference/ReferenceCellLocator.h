// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// ReferenceCellLocator: exhaustive-safe point location in a structured grid for the
// reference renderer cvreference: every cell whose bounding box contains the point is
// tested, in order of cell id, and the first (lowest id) that contains it is returned.
//
// A uniform grid of bins only narrows down which bounding boxes are tested; it never
// decides the answer. Must not use anything from Filters/RayCast (see README.md).
#ifndef ReferenceCellLocator_h
#define ReferenceCellLocator_h

#include "ReferenceTrilinearCell.h"

#include <vector> // for std::vector

class ReferenceCellLocator
{
public:
  /**
   * Takes the grid points (x, y, z per point, i fastest) and point dimensions, computes
   * the bounding box of every cell (padded by 1e-9 of the grid diagonal) and files each
   * cell in every bin its box overlaps, about one bin per four cells.
   */
  void Build(const std::vector<double>& points, const int dimensions[3]);

  /**
   * The lowest id of a cell containing p, with p's parametric coordinates r in that cell,
   * or -1 when no cell contains p.
   */
  long long FindCell(const double p[3], double r[3]) const;

  /// The corners of a cell (VTK structured cell ids, i fastest).
  void GetCell(long long cellId, ReferenceTrilinearCell& cell) const;

  /// Grid point ids of the corners of a cell, in ReferenceTrilinearCell's corner order.
  void GetCellPointIds(long long cellId, long long pointIds[8]) const;

  long long GetNumberOfCells() const { return this->NumberOfCells; }

  /// Bounds of the grid points (xmin, xmax, ymin, ymax, zmin, zmax) and their diagonal.
  const double* GetBounds() const { return this->Bounds; }
  double GetDiagonal() const { return this->Diagonal; }

private:
  /// The bin index along one axis of a coordinate, clamped to the bin grid.
  int BinCoordinate(int axis, double value) const;

  std::vector<double> Points;
  int Dimensions[3] = { 0, 0, 0 };
  long long NumberOfCells = 0;
  double Bounds[6] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
  double Diagonal = 0.0;

  /// Padded bounds per cell, 6 values each.
  std::vector<double> CellBounds;

  int Bins[3] = { 1, 1, 1 };
  double BinSize[3] = { 1.0, 1.0, 1.0 };
  /// Cells of bin b are BinCells[BinStart[b]] to BinCells[BinStart[b + 1] - 1], ascending.
  std::vector<long long> BinStart;
  std::vector<long long> BinCells;
};

#endif
