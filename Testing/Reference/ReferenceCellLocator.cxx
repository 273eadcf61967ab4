// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Exhaustive-safe point location by cell bounding boxes and bins (see the header).
#include "ReferenceCellLocator.h"

#include <algorithm>
#include <cmath>

namespace
{
/// Bounding boxes are padded by this fraction of the grid diagonal.
constexpr double BoundsPadding = 1e-9;
constexpr long long CellsPerBin = 4;
constexpr int MaximumBinsPerAxis = 1024;
} // namespace

//------------------------------------------------------------------------------
void ReferenceCellLocator::Build(const std::vector<double>& points, const int dimensions[3])
{
  this->Points = points;
  std::copy(dimensions, dimensions + 3, this->Dimensions);
  this->NumberOfCells = 1;
  for (int a = 0; a < 3; ++a)
  {
    this->NumberOfCells *= std::max(dimensions[a] - 1, 0);
  }

  const long long numberOfPoints = static_cast<long long>(points.size() / 3);
  for (int a = 0; a < 3; ++a)
  {
    this->Bounds[2 * a] = this->Bounds[2 * a + 1] = numberOfPoints ? points[a] : 0.0;
  }
  for (long long n = 0; n < numberOfPoints; ++n)
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Bounds[2 * a] = std::min(this->Bounds[2 * a], points[3 * n + a]);
      this->Bounds[2 * a + 1] = std::max(this->Bounds[2 * a + 1], points[3 * n + a]);
    }
  }
  double extent[3], diagonal2 = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    extent[a] = this->Bounds[2 * a + 1] - this->Bounds[2 * a];
    diagonal2 += extent[a] * extent[a];
  }
  this->Diagonal = std::sqrt(diagonal2);
  const double padding = BoundsPadding * this->Diagonal;

  this->CellBounds.assign(6 * this->NumberOfCells, 0.0);
  ReferenceTrilinearCell cell;
  for (long long c = 0; c < this->NumberOfCells; ++c)
  {
    this->GetCell(c, cell);
    double* box = &this->CellBounds[6 * c];
    for (int a = 0; a < 3; ++a)
    {
      double low = cell.Corners[0][a], high = low;
      for (int n = 1; n < 8; ++n)
      {
        low = std::min(low, cell.Corners[n][a]);
        high = std::max(high, cell.Corners[n][a]);
      }
      box[2 * a] = low - padding;
      box[2 * a + 1] = high + padding;
    }
  }

  // Bins of about equal sides over the axes the grid extends along.
  int activeAxes = 0;
  double activeVolume = 1.0;
  for (int a = 0; a < 3; ++a)
  {
    if (extent[a] > 1e-12 * this->Diagonal)
    {
      ++activeAxes;
      activeVolume *= extent[a];
    }
  }
  const double wantedBins = std::max(1.0, static_cast<double>(this->NumberOfCells / CellsPerBin));
  const double side = activeAxes ? std::pow(activeVolume / wantedBins, 1.0 / activeAxes) : 1.0;
  for (int a = 0; a < 3; ++a)
  {
    const bool active = extent[a] > 1e-12 * this->Diagonal;
    const double bins = std::min<double>(MaximumBinsPerAxis, std::ceil(extent[a] / side));
    this->Bins[a] = active ? static_cast<int>(std::max(1.0, bins)) : 1;
    this->BinSize[a] = active ? extent[a] / this->Bins[a] : 1.0;
  }

  // Two passes: count the cells of each bin, then file them in ascending cell id.
  const long long numberOfBins =
    static_cast<long long>(this->Bins[0]) * this->Bins[1] * this->Bins[2];
  this->BinStart.assign(numberOfBins + 1, 0);
  for (int pass = 0; pass < 2; ++pass)
  {
    std::vector<long long> filled(this->BinStart.begin(), this->BinStart.end() - 1);
    for (long long c = 0; c < this->NumberOfCells; ++c)
    {
      const double* box = &this->CellBounds[6 * c];
      int low[3], high[3];
      for (int a = 0; a < 3; ++a)
      {
        low[a] = this->BinCoordinate(a, box[2 * a]);
        high[a] = this->BinCoordinate(a, box[2 * a + 1]);
      }
      for (int k = low[2]; k <= high[2]; ++k)
      {
        for (int j = low[1]; j <= high[1]; ++j)
        {
          for (int i = low[0]; i <= high[0]; ++i)
          {
            const long long bin =
              i + this->Bins[0] * (j + static_cast<long long>(this->Bins[1]) * k);
            if (pass == 0)
            {
              ++this->BinStart[bin + 1];
            }
            else
            {
              this->BinCells[filled[bin]++] = c;
            }
          }
        }
      }
    }
    if (pass == 0)
    {
      for (long long b = 0; b < numberOfBins; ++b)
      {
        this->BinStart[b + 1] += this->BinStart[b];
      }
      this->BinCells.assign(this->BinStart[numberOfBins], 0);
    }
  }
}

//------------------------------------------------------------------------------
int ReferenceCellLocator::BinCoordinate(int axis, double value) const
{
  const double bin = std::floor((value - this->Bounds[2 * axis]) / this->BinSize[axis]);
  if (!(bin >= 0.0))
  {
    return 0;
  }
  return static_cast<int>(std::min<double>(bin, this->Bins[axis] - 1));
}

//------------------------------------------------------------------------------
long long ReferenceCellLocator::FindCell(const double p[3], double r[3]) const
{
  // Floating-point subtraction and division are monotonic, so a point inside a cell's box
  // always falls in one of the bins that cell was filed in.
  long long bin = 0;
  for (int a = 2; a >= 0; --a)
  {
    bin = bin * this->Bins[a] + this->BinCoordinate(a, p[a]);
  }
  ReferenceTrilinearCell cell;
  for (long long n = this->BinStart[bin]; n < this->BinStart[bin + 1]; ++n)
  {
    const long long c = this->BinCells[n];
    const double* box = &this->CellBounds[6 * c];
    if (p[0] >= box[0] && p[0] <= box[1] && p[1] >= box[2] && p[1] <= box[3] && p[2] >= box[4] &&
      p[2] <= box[5])
    {
      this->GetCell(c, cell);
      if (cell.Invert(p, r))
      {
        return c;
      }
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
void ReferenceCellLocator::GetCellPointIds(long long cellId, long long pointIds[8]) const
{
  const long long ni = this->Dimensions[0] - 1, nj = this->Dimensions[1] - 1;
  const long long i = cellId % ni, j = (cellId / ni) % nj, k = cellId / (ni * nj);
  for (int n = 0; n < 8; ++n)
  {
    const long long pi = i + (n & 1), pj = j + ((n >> 1) & 1), pk = k + ((n >> 2) & 1);
    pointIds[n] = pi + this->Dimensions[0] * (pj + this->Dimensions[1] * pk);
  }
}

//------------------------------------------------------------------------------
void ReferenceCellLocator::GetCell(long long cellId, ReferenceTrilinearCell& cell) const
{
  long long pointIds[8];
  this->GetCellPointIds(cellId, pointIds);
  for (int n = 0; n < 8; ++n)
  {
    std::copy_n(&this->Points[3 * pointIds[n]], 3, cell.Corners[n]);
  }
}
