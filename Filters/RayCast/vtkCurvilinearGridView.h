// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkCurvilinearGridView.h
 * @brief  Typed, copy-free read access to a structured grid's points, scalars and blanking.
 *
 * Internal header of CurvilinearVolume::RayCast. The ray caster never copies the grid: it
 * reads the caller's point and scalar arrays in place (float or double; other scalar types
 * are converted once by vtkCurvilinearRayCaster). A GridView knows the index space, loads
 * the eight corners of a cell relative to a local origin, and answers whether a cell is
 * blanked. Nothing here allocates per sample.
 */
#ifndef vtkCurvilinearGridView_h
#define vtkCurvilinearGridView_h

#include "vtkCurvilinearTrilinearCell.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace vtkCurvilinear
{

/// Index space of a structured grid: points, cells, strides.
struct GridIndexSpace
{
  int PointDims[3] = { 0, 0, 0 };
  int CellDims[3] = { 0, 0, 0 };
  long long PointSliceStride = 0; // points per k-slice
  long long CellSliceStride = 0;  // cells per k-slice

  void SetPointDimensions(const int dims[3])
  {
    for (int a = 0; a < 3; ++a)
    {
      this->PointDims[a] = dims[a];
      this->CellDims[a] = dims[a] - 1;
    }
    this->PointSliceStride = static_cast<long long>(dims[0]) * dims[1];
    this->CellSliceStride = static_cast<long long>(this->CellDims[0]) * this->CellDims[1];
  }
  long long PointId(int i, int j, int k) const
  {
    return i + static_cast<long long>(this->PointDims[0]) * j + this->PointSliceStride * k;
  }
  long long CellId(int i, int j, int k) const
  {
    return i + static_cast<long long>(this->CellDims[0]) * j + this->CellSliceStride * k;
  }
  void CellIndex(long long id, int ijk[3]) const
  {
    ijk[2] = static_cast<int>(id / this->CellSliceStride);
    const long long rest = id - ijk[2] * this->CellSliceStride;
    ijk[1] = static_cast<int>(rest / this->CellDims[0]);
    ijk[0] = static_cast<int>(rest - static_cast<long long>(ijk[1]) * this->CellDims[0]);
  }
  long long NumberOfCells() const { return this->CellSliceStride * this->CellDims[2]; }
  long long NumberOfPoints() const { return this->PointSliceStride * this->PointDims[2]; }
};

/// Where the rendered scalar comes from and how to read one value of it.
enum class Association
{
  Points,
  Cells
};

/**
 * Read access to one grid with point coordinates of type PointT and scalars of type
 * ScalarT (each float or double). Scalars may be one component of a multi-component
 * array (Stride components per tuple, Component selected), or its magnitude (Component
 * -1).
 */
template <typename PointT, typename ScalarT>
struct GridView : GridIndexSpace
{
  const PointT* Points = nullptr;
  const ScalarT* Scalars = nullptr;
  int ScalarStride = 1;
  int ScalarComponent = 0;
  Association ScalarAssociation = Association::Points;
  Vec3 Origin;
  /// One bit per cell, set for blanked cells; empty when the grid has no blanking.
  const std::vector<std::uint64_t>* HiddenCells = nullptr;

  Vec3 Point(long long id) const
  {
    const PointT* x = this->Points + 3 * id;
    return { static_cast<double>(x[0]) - this->Origin[0],
      static_cast<double>(x[1]) - this->Origin[1], static_cast<double>(x[2]) - this->Origin[2] };
  }

  double Scalar(long long id) const
  {
    const ScalarT* s = this->Scalars + id * this->ScalarStride;
    if (this->ScalarComponent >= 0)
    {
      return static_cast<double>(s[this->ScalarComponent]);
    }
    double sum = 0.0;
    for (int c = 0; c < this->ScalarStride; ++c)
    {
      sum += static_cast<double>(s[c]) * static_cast<double>(s[c]);
    }
    return std::sqrt(sum);
  }

  /// Point ids of the corners of cell (i,j,k) in binary corner order.
  void CornerIds(int i, int j, int k, long long ids[8]) const
  {
    const long long base = this->PointId(i, j, k);
    const long long di = 1, dj = this->PointDims[0], dk = this->PointSliceStride;
    ids[0] = base;
    ids[1] = base + di;
    ids[2] = base + dj;
    ids[3] = base + di + dj;
    ids[4] = base + dk;
    ids[5] = base + di + dk;
    ids[6] = base + dj + dk;
    ids[7] = base + di + dj + dk;
  }

  void LoadGeometry(int i, int j, int k, TrilinearGeometry& geometry) const
  {
    long long ids[8];
    this->CornerIds(i, j, k, ids);
    Vec3 x[8];
    for (int c = 0; c < 8; ++c)
    {
      x[c] = this->Point(ids[c]);
    }
    geometry.SetCorners(x);
  }

  /// Trilinear coefficients of the point scalar, or the constant cell value in C[0].
  void LoadScalar(int i, int j, int k, TrilinearScalar& scalar) const
  {
    if (this->ScalarAssociation == Association::Cells)
    {
      scalar.C[0] = this->Scalar(this->CellId(i, j, k));
      for (int c = 1; c < 8; ++c)
      {
        scalar.C[c] = 0.0;
      }
      return;
    }
    long long ids[8];
    this->CornerIds(i, j, k, ids);
    double v[8];
    for (int c = 0; c < 8; ++c)
    {
      v[c] = this->Scalar(ids[c]);
    }
    scalar.SetCorners(v);
  }

  bool IsHidden(long long cellId) const
  {
    return this->HiddenCells &&
      ((*this->HiddenCells)[static_cast<std::size_t>(cellId >> 6)] >> (cellId & 63)) & 1u;
  }
};

} // namespace vtkCurvilinear

#endif
