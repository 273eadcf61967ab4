// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkCurvilinearPreparedGrid.h
 * @brief  One structured grid made ready for ray casting, and kept between frames.
 *
 * Internal header of CurvilinearVolume::RayCast. Preparing a grid checks it (dimensions,
 * point count, finite coordinates, the array to render: name, association, tuple count,
 * component), finds typed pointers to its points and scalars (float or double are read in
 * place; other types are converted once), marks blanked cells, and builds the boundary
 * surface, the bricks and the automatic step. It is redone only when the grid or the
 * array selection changes; the bricks' visibility only when the transfer function does.
 */
#ifndef vtkCurvilinearPreparedGrid_h
#define vtkCurvilinearPreparedGrid_h

#include "vtkCurvilinearBlockTracer.h"

#include "vtkType.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

class vtkStructuredGrid;

namespace vtkCurvilinear
{

/// Which array of a grid is rendered.
struct ArraySelection
{
  std::string Name;         // empty: the active scalars
  int FieldAssociation = 0; // vtkDataObject::FIELD_ASSOCIATION_POINTS or _CELLS
  int Component = 0;        // -1: magnitude

  bool operator==(const ArraySelection& other) const
  {
    return this->Name == other.Name && this->FieldAssociation == other.FieldAssociation &&
      this->Component == other.Component;
  }
};

class PreparedGrid
{
public:
  /// Whether the prepared state is that of grid (at its current time) and selection.
  bool Matches(vtkStructuredGrid* grid, const ArraySelection& selection) const;

  /// Checks and prepares grid; returns an error message, or an empty string on success.
  std::string Prepare(
    vtkStructuredGrid* grid, const ArraySelection& selection, unsigned long long generation);

  /// Recomputes which bricks the opacity function can make visible, if it changed.
  void UpdateVisibility(const TransferFunction& transfer, unsigned long long transferGeneration);

  /// A tracer of this grid for one frame (frame's pointers are filled in here).
  std::unique_ptr<BlockTracer> NewTracer(BlockFrame frame, bool skipEmptySpace) const;

  unsigned long long Generation() const { return this->PreparedGeneration; }
  const Vec3& Origin() const { return this->LocalOrigin; }
  double Diagonal() const { return this->BoundsDiagonal; }
  /// The bounds of the grid's points (xmin, xmax, ymin, ...), in world coordinates.
  const double* Bounds() const { return this->PointBounds; }
  double AutomaticStep() const { return this->HalfMedianCellSize; }
  /// 5th percentile of the cells' shortest edges, for the report's small fixed step.
  double SmallestEdge() const { return this->ShortEdge; }
  const double* ValueRange() const { return this->Values; }
  /// Memory kept between frames: structures and any converted copies.
  std::size_t MemorySize() const;

  // Typed access (read by the grid view factory).
  GridIndexSpace Index;
  const void* Points = nullptr;
  bool DoublePoints = false;
  const void* Scalars = nullptr;
  bool DoubleScalars = false;
  int ScalarStride = 1;
  int ScalarComponent = 0;
  Association ScalarAssociation = Association::Points;
  std::vector<std::uint64_t> HiddenCells;

private:
  std::string SelectScalars(vtkStructuredGrid* grid, const ArraySelection& selection);
  std::string FindHiddenCells(vtkStructuredGrid* grid);

  vtkStructuredGrid* Grid = nullptr;
  vtkMTimeType GridTime = 0;
  ArraySelection Selection;
  unsigned long long PreparedGeneration = 0;
  Vec3 LocalOrigin;
  double BoundsDiagonal = 1.0;
  double PointBounds[6] = { 0, 0, 0, 0, 0, 0 };
  double HalfMedianCellSize = 1.0;
  double ShortEdge = 1.0;
  double Values[2] = { 0.0, 0.0 };
  Box InvertedCells;              // empty unless cells fold (see BlockFrame::InvertedCells)
  std::vector<double> PointCopy;  // only for point types other than float/double
  std::vector<double> ScalarCopy; // only for scalar types other than float/double
  BoundarySurface Boundary;
  Bricks BrickSet;
  std::vector<long long> VisibleBricks;
  std::vector<std::uint64_t> VisibleBrickBits;           // one bit per brick, of VisibleBricks
  unsigned long long VisibilityGeneration[2] = { 0, 0 }; // grid, transfer function
};

} // namespace vtkCurvilinear

#endif
