// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Checks a structured grid and builds what the ray caster keeps of it (see the header).
// No OpenGL here.
#include "vtkCurvilinearPreparedGrid.h"

#include "vtkCurvilinearSystem.h"

#include "vtkCellData.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStructuredGrid.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <type_traits>

namespace vtkCurvilinear
{
namespace
{
/// Calls f with the typed GridView of a prepared grid.
template <typename Function>
void WithGridView(const PreparedGrid& prepared, const Vec3& origin, Function&& f)
{
  auto withScalars = [&](auto pointTag)
  {
    using PointT = decltype(pointTag);
    auto make = [&](auto scalarTag)
    {
      using ScalarT = decltype(scalarTag);
      GridView<PointT, ScalarT> view;
      static_cast<GridIndexSpace&>(view) = prepared.Index;
      view.Points = static_cast<const PointT*>(prepared.Points);
      view.Scalars = static_cast<const ScalarT*>(prepared.Scalars);
      view.ScalarStride = prepared.ScalarStride;
      view.ScalarComponent = prepared.ScalarComponent;
      view.ScalarAssociation = prepared.ScalarAssociation;
      view.Origin = origin;
      view.HiddenCells = prepared.HiddenCells.empty() ? nullptr : &prepared.HiddenCells;
      f(view);
    };
    if (prepared.DoubleScalars)
    {
      make(double());
    }
    else
    {
      make(float());
    }
  };
  if (prepared.DoublePoints)
  {
    withScalars(double());
  }
  else
  {
    withScalars(float());
  }
}

std::string ArrayList(vtkDataSetAttributes* attributes)
{
  std::string names;
  for (int a = 0; a < attributes->GetNumberOfArrays(); ++a)
  {
    const char* name = attributes->GetArrayName(a);
    names += (a ? ", '" : "'") + std::string(name ? name : "(unnamed)") + "'";
  }
  return names.empty() ? "none" : names;
}

/**
 * The box of the cells that are turned inside out, empty when none is. A cell's corner
 * Jacobian is the triple product of its three edges at that corner (the trilinear map's
 * Jacobian there). When corner Jacobians of both signs occur beyond rounding, cells fold
 * over one another, and the cells with a corner of the less frequent sign can reach out
 * through the boundary faces: there the faces do not bound the grid. A grid mirrored
 * throughout does not fold, and a collapsed corner (poles, wedges) is zero, not a sign.
 */
template <typename GridT>
Box InvertedCellBounds(const GridT& grid)
{
  // The corners x[8] of cell (i, j, k) and their Jacobians.
  auto cornerJacobians = [&grid](int i, int j, int k, Vec3 x[8], double jacobians[8])
  {
    long long ids[8];
    grid.CornerIds(i, j, k, ids);
    for (int c = 0; c < 8; ++c)
    {
      x[c] = grid.Point(ids[c]);
    }
    for (int c = 0; c < 8; ++c)
    {
      // The edges at corner c along +i, +j and +k (corner bits 1, 2, 4).
      jacobians[c] = Dot(x[c | 1] - x[c & ~1], Cross(x[c | 2] - x[c & ~2], x[c | 4] - x[c & ~4]));
    }
  };
  // Per sign: the largest corner Jacobian, and (second pass) how many cells have a corner
  // of that sign beyond the tolerance and the box around them.
  struct Signs
  {
    double Largest[2] = { 0.0, 0.0 };
    long long Cells[2] = { 0, 0 };
    Box Bounds[2];
  };
  auto overCells = [&grid](vtkSMPThreadLocal<Signs>& signs, auto&& visit)
  {
    vtkSMPTools::For(0, grid.CellDims[2],
      [&](vtkIdType first, vtkIdType last)
      {
        Signs& local = signs.Local();
        for (int k = static_cast<int>(first); k < static_cast<int>(last); ++k)
        {
          for (int j = 0; j < grid.CellDims[1]; ++j)
          {
            for (int i = 0; i < grid.CellDims[0]; ++i)
            {
              visit(i, j, k, local);
            }
          }
        }
      });
  };
  vtkSMPThreadLocal<Signs> extremes;
  overCells(extremes,
    [&](int i, int j, int k, Signs& local)
    {
      Vec3 x[8];
      double jacobians[8];
      cornerJacobians(i, j, k, x, jacobians);
      for (double jacobian : jacobians)
      {
        local.Largest[0] = std::max(local.Largest[0], jacobian);
        local.Largest[1] = std::max(local.Largest[1], -jacobian);
      }
    });
  Signs all;
  for (const Signs& local : extremes)
  {
    all.Largest[0] = std::max(all.Largest[0], local.Largest[0]);
    all.Largest[1] = std::max(all.Largest[1], local.Largest[1]);
  }
  const double tolerance = 1e-12 * std::max(all.Largest[0], all.Largest[1]);
  if (std::min(all.Largest[0], all.Largest[1]) <= tolerance)
  {
    return Box();
  }
  vtkSMPThreadLocal<Signs> inverted;
  overCells(inverted,
    [&](int i, int j, int k, Signs& local)
    {
      Vec3 x[8];
      double jacobians[8];
      cornerJacobians(i, j, k, x, jacobians);
      Vec3 lo = x[0], hi = x[0];
      for (int c = 1; c < 8; ++c)
      {
        for (int a = 0; a < 3; ++a)
        {
          lo[a] = std::min(lo[a], x[c][a]);
          hi[a] = std::max(hi[a], x[c][a]);
        }
      }
      Box bounds;
      bounds.Set(lo, hi);
      for (int sign = 0; sign < 2; ++sign)
      {
        const double factor = sign ? -1.0 : 1.0;
        if (std::any_of(jacobians, jacobians + 8,
              [&](double jacobian) { return factor * jacobian > tolerance; }))
        {
          ++local.Cells[sign];
          local.Bounds[sign].Add(bounds);
        }
      }
    });
  for (const Signs& local : inverted)
  {
    for (int sign = 0; sign < 2; ++sign)
    {
      all.Cells[sign] += local.Cells[sign];
      all.Bounds[sign].Add(local.Bounds[sign]);
    }
  }
  // Cells with corners of both signs are in both boxes; the rarer sign is the inverted one.
  return all.Bounds[all.Cells[1] <= all.Cells[0] ? 1 : 0];
}

/// Median cell size (cube root of the volume) and 5th percentile of the shortest edges.
template <typename GridT>
void MeasureCells(const GridT& grid, double diagonal, double& halfMedianSize, double& shortEdge)
{
  std::vector<double> sizes, edges;
  const long long cells = grid.NumberOfCells();
  const long long stride = std::max(1LL, cells / 20000);
  for (long long id = 0; id < cells; id += stride)
  {
    int ijk[3];
    grid.CellIndex(id, ijk);
    TrilinearGeometry cell;
    grid.LoadGeometry(ijk[0], ijk[1], ijk[2], cell);
    const Mat3 jacobian = cell.Jacobian(Vec3(0.5, 0.5, 0.5));
    const double volume = std::fabs(jacobian.Determinant());
    if (volume > 0.0)
    {
      sizes.push_back(std::cbrt(volume));
    }
    double shortest = HUGE_VAL;
    for (int a = 0; a < 3; ++a)
    {
      const double edge = Norm(jacobian.Col[a]);
      if (edge > 0.0)
      {
        shortest = std::min(shortest, edge);
      }
    }
    if (shortest < HUGE_VAL)
    {
      edges.push_back(shortest);
    }
  }
  auto quantile = [](std::vector<double>& values, double q)
  {
    if (values.empty())
    {
      return 0.0;
    }
    const auto nth = values.begin() + static_cast<long long>(q * (values.size() - 1));
    std::nth_element(values.begin(), nth, values.end());
    return *nth;
  };
  const double medianSize = quantile(sizes, 0.5);
  const double smallEdge = quantile(edges, 0.05);
  halfMedianSize = medianSize > 0.0 ? 0.5 * medianSize : 0.01 * diagonal;
  shortEdge = smallEdge > 0.0 ? smallEdge : halfMedianSize;
}
} // namespace

//------------------------------------------------------------------------------
bool PreparedGrid::Matches(vtkStructuredGrid* grid, const ArraySelection& selection) const
{
  return this->PreparedGeneration != 0 && this->Grid == grid &&
    this->GridTime == grid->GetMTime() && this->Selection == selection;
}

//------------------------------------------------------------------------------
std::string PreparedGrid::Prepare(
  vtkStructuredGrid* grid, const ArraySelection& selection, unsigned long long generation)
{
  this->PreparedGeneration = 0; // invalid until complete
  int dims[3];
  grid->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    return "the grid has " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
      std::to_string(dims[2]) +
      " points; volume rendering needs at least 2 points along each index axis";
  }
  this->Index.SetPointDimensions(dims);
  vtkPoints* points = grid->GetPoints();
  if (!points || points->GetNumberOfPoints() != this->Index.NumberOfPoints())
  {
    return "the grid's dimensions say " + std::to_string(this->Index.NumberOfPoints()) +
      " points but it has " + std::to_string(points ? points->GetNumberOfPoints() : 0);
  }
  vtkDataArray* coordinates = points->GetData();
  // What the structures below will take (README's memory formula: 104 B per brick, a bit
  // per boundary quad and per cell, converted copies of points and values that are
  // neither float nor double), checked before anything is allocated.
  const long long bricks =
    static_cast<long long>((dims[0] + 2) / 4) * ((dims[1] + 2) / 4) * ((dims[2] + 2) / 4);
  long long bytes =
    104 * bricks + this->Index.NumberOfCells() / 8 + this->Index.NumberOfPoints() / 4;
  const bool floatingPoints =
    vtkFloatArray::FastDownCast(coordinates) || vtkDoubleArray::FastDownCast(coordinates);
  if (!floatingPoints)
  {
    bytes += 24 * this->Index.NumberOfPoints();
  }
  const long long limit = vtkCurvilinearSystem::GetMemoryLimit();
  if (bytes > limit)
  {
    return "the grid of " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
      std::to_string(dims[2]) + " points needs " + vtkCurvilinearSystem::FormatBytes(bytes) +
      " for the ray caster's structures" +
      (floatingPoints ? "" : " (and a double copy of its points)") + ", more than the " +
      vtkCurvilinearSystem::FormatBytes(limit) +
      " this process may still allocate (physical memory, or its address-space limit)";
  }
  this->PointCopy.clear();
  if (auto* f = vtkFloatArray::FastDownCast(coordinates))
  {
    this->Points = f->GetPointer(0);
    this->DoublePoints = false;
  }
  else if (auto* d = vtkDoubleArray::FastDownCast(coordinates))
  {
    this->Points = d->GetPointer(0);
    this->DoublePoints = true;
  }
  else
  {
    this->PointCopy.resize(static_cast<std::size_t>(3 * this->Index.NumberOfPoints()));
    for (long long n = 0; n < this->Index.NumberOfPoints(); ++n)
    {
      coordinates->GetTuple(n, &this->PointCopy[3 * n]);
    }
    this->Points = this->PointCopy.data();
    this->DoublePoints = true;
  }
  // Non-finite coordinates would poison every structure below: refuse them by name.
  double lo[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL }, hi[3] = { -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
  for (long long n = 0; n < this->Index.NumberOfPoints(); ++n)
  {
    double x[3];
    coordinates->GetTuple(n, x);
    for (int a = 0; a < 3; ++a)
    {
      if (!std::isfinite(x[a]))
      {
        const long long i = n % dims[0], j = (n / dims[0]) % dims[1],
                        k = n / (static_cast<long long>(dims[0]) * dims[1]);
        return "grid point " + std::to_string(n) + " (i=" + std::to_string(i) +
          ", j=" + std::to_string(j) + ", k=" + std::to_string(k) + ") has a non-finite coordinate";
      }
      lo[a] = std::min(lo[a], x[a]);
      hi[a] = std::max(hi[a], x[a]);
    }
  }
  this->LocalOrigin = Vec3(0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2]));
  for (int a = 0; a < 3; ++a)
  {
    this->PointBounds[2 * a] = lo[a];
    this->PointBounds[2 * a + 1] = hi[a];
  }
  this->BoundsDiagonal = std::max(1e-300,
    std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
      (hi[2] - lo[2]) * (hi[2] - lo[2])));
  const std::string scalarError = this->SelectScalars(grid, selection);
  if (!scalarError.empty())
  {
    return scalarError;
  }
  const std::string ghostError = this->FindHiddenCells(grid);
  if (!ghostError.empty())
  {
    return ghostError;
  }
  WithGridView(*this, this->LocalOrigin,
    [this](const auto& view)
    {
      this->Boundary.Build(view);
      this->BrickSet.BuildGeometry(view);
      this->BrickSet.BuildRanges(view);
      MeasureCells(view, this->BoundsDiagonal, this->HalfMedianCellSize, this->ShortEdge);
      this->InvertedCells = InvertedCellBounds(view);
    });
  this->Values[0] = HUGE_VAL;
  this->Values[1] = -HUGE_VAL;
  for (long long b = 0; b < this->BrickSet.NumberOfBricks(); ++b)
  {
    this->Values[0] = std::min<double>(this->Values[0], this->BrickSet.RangeMin(b));
    this->Values[1] = std::max<double>(this->Values[1], this->BrickSet.RangeMax(b));
  }
  this->Grid = grid;
  this->GridTime = grid->GetMTime();
  this->Selection = selection;
  this->PreparedGeneration = generation;
  return std::string();
}

//------------------------------------------------------------------------------
std::string PreparedGrid::SelectScalars(vtkStructuredGrid* grid, const ArraySelection& selection)
{
  const int association = selection.FieldAssociation;
  const bool cells = association == vtkDataObject::FIELD_ASSOCIATION_CELLS;
  if (!cells && association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    return "array association must be points or cells (got " + std::to_string(association) + ")";
  }
  vtkDataSetAttributes* attributes =
    cells ? static_cast<vtkDataSetAttributes*>(grid->GetCellData()) : grid->GetPointData();
  const char* where = cells ? "cell" : "point";
  const std::string& name = selection.Name;
  vtkDataArray* array =
    name.empty() ? attributes->GetScalars() : attributes->GetArray(name.c_str());
  if (!array)
  {
    vtkDataSetAttributes* other =
      cells ? static_cast<vtkDataSetAttributes*>(grid->GetPointData()) : grid->GetCellData();
    std::ostringstream message;
    if (name.empty())
    {
      message << "the grid has no active " << where << " scalars";
    }
    else
    {
      message << "the grid has no " << where << " array named '" << name << "'";
      if (other->GetArray(name.c_str()))
      {
        message << " (there is a " << (cells ? "point" : "cell")
                << " array of that name: check the association)";
      }
    }
    message << "; " << where << " arrays: " << ArrayList(attributes);
    return message.str();
  }
  const char* label = array->GetName() ? array->GetName() : "(active scalars)";
  const long long expected = cells ? this->Index.NumberOfCells() : this->Index.NumberOfPoints();
  if (array->GetNumberOfTuples() != expected)
  {
    return std::string("array '") + label + "' has " + std::to_string(array->GetNumberOfTuples()) +
      " tuples but the grid has " + std::to_string(expected) + " " + where + "s";
  }
  const int components = array->GetNumberOfComponents();
  const int component = selection.Component;
  if (component >= components)
  {
    return std::string("array '") + label + "' has " + std::to_string(components) +
      " component(s); component " + std::to_string(component) + " does not exist";
  }
  this->ScalarAssociation = cells ? Association::Cells : Association::Points;
  this->ScalarCopy.clear();
  this->ScalarStride = components;
  this->ScalarComponent = components == 1 ? 0 : component;
  if (auto* f = vtkFloatArray::FastDownCast(array))
  {
    this->Scalars = f->GetPointer(0);
    this->DoubleScalars = false;
  }
  else if (auto* d = vtkDoubleArray::FastDownCast(array))
  {
    this->Scalars = d->GetPointer(0);
    this->DoubleScalars = true;
  }
  else
  {
    // Integer and other value types: one converted copy of the selected values.
    const long long bytes = 8 * expected;
    if (bytes > vtkCurvilinearSystem::GetMemoryLimit())
    {
      return std::string("the ") + where + " array '" + (array->GetName() ? array->GetName() : "") +
        "' is " + array->GetDataTypeAsString() + ", whose double copy needs " +
        vtkCurvilinearSystem::FormatBytes(bytes) + ", more than the " +
        vtkCurvilinearSystem::FormatBytes(vtkCurvilinearSystem::GetMemoryLimit()) +
        " this process may still allocate";
    }
    this->ScalarCopy.resize(static_cast<std::size_t>(expected));
    for (long long n = 0; n < expected; ++n)
    {
      double sum = 0.0;
      for (int c = 0; c < components; ++c)
      {
        const double v = array->GetComponent(n, c);
        sum += v * v;
      }
      this->ScalarCopy[n] = component >= 0 ? array->GetComponent(n, component) : std::sqrt(sum);
    }
    this->Scalars = this->ScalarCopy.data();
    this->DoubleScalars = true;
    this->ScalarStride = 1;
    this->ScalarComponent = 0;
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string PreparedGrid::FindHiddenCells(vtkStructuredGrid* grid)
{
  // Blanked: HIDDENCELL, HIDDENPOINT on a corner, or DUPLICATECELL (owned and rendered by
  // another piece).
  this->HiddenCells.clear();
  vtkUnsignedCharArray* cellGhosts = grid->GetCellGhostArray();
  vtkUnsignedCharArray* pointGhosts = grid->GetPointGhostArray();
  const unsigned char cellMask =
    vtkDataSetAttributes::HIDDENCELL | vtkDataSetAttributes::DUPLICATECELL;
  const unsigned char pointMask = vtkDataSetAttributes::HIDDENPOINT;
  const long long cells = this->Index.NumberOfCells();
  for (auto ghosts : { std::make_pair(cellGhosts, cells),
         std::make_pair(pointGhosts, this->Index.NumberOfPoints()) })
  {
    if (ghosts.first &&
      (ghosts.first->GetNumberOfTuples() != ghosts.second ||
        ghosts.first->GetNumberOfComponents() != 1))
    {
      return std::string("the ") + (ghosts.first == cellGhosts ? "cell" : "point") + " array '" +
        vtkDataSetAttributes::GhostArrayName() + "' has " +
        std::to_string(ghosts.first->GetNumberOfValues()) + " values but the grid has " +
        std::to_string(ghosts.second) + " " + (ghosts.first == cellGhosts ? "cells" : "points");
    }
  }
  if (!cellGhosts && !pointGhosts)
  {
    return std::string();
  }
  std::vector<std::uint64_t> bits(static_cast<std::size_t>((cells + 63) / 64), 0);
  bool any = false;
  for (long long id = 0; id < cells; ++id)
  {
    bool hidden = cellGhosts && (cellGhosts->GetValue(id) & cellMask);
    if (!hidden && pointGhosts)
    {
      int ijk[3];
      this->Index.CellIndex(id, ijk);
      for (int c = 0; c < 8 && !hidden; ++c)
      {
        const long long point =
          this->Index.PointId(ijk[0] + (c & 1), ijk[1] + ((c >> 1) & 1), ijk[2] + ((c >> 2) & 1));
        hidden = pointGhosts->GetValue(point) & pointMask;
      }
    }
    if (hidden)
    {
      bits[static_cast<std::size_t>(id >> 6)] |= std::uint64_t(1) << (id & 63);
      any = true;
    }
  }
  if (any)
  {
    this->HiddenCells.swap(bits);
  }
  return std::string();
}

//------------------------------------------------------------------------------
void PreparedGrid::UpdateVisibility(
  const TransferFunction& transfer, unsigned long long transferGeneration)
{
  if (this->VisibilityGeneration[0] == this->PreparedGeneration &&
    this->VisibilityGeneration[1] == transferGeneration)
  {
    return;
  }
  this->VisibleBricks.clear();
  const long long bricks = this->BrickSet.NumberOfBricks();
  this->VisibleBrickBits.assign(static_cast<std::size_t>((bricks + 63) / 64), 0);
  for (long long b = 0; b < bricks; ++b)
  {
    const float lo = this->BrickSet.RangeMin(b), hi = this->BrickSet.RangeMax(b);
    if (lo <= hi && transfer.Opacity.Maximum(lo, hi) > 0.0)
    {
      this->VisibleBricks.push_back(b);
      this->VisibleBrickBits[static_cast<std::size_t>(b >> 6)] |= std::uint64_t(1) << (b & 63);
    }
  }
  this->VisibilityGeneration[0] = this->PreparedGeneration;
  this->VisibilityGeneration[1] = transferGeneration;
}

//------------------------------------------------------------------------------
std::unique_ptr<BlockTracer> PreparedGrid::NewTracer(BlockFrame frame, bool skipEmptySpace) const
{
  frame.Boundary = &this->Boundary;
  frame.BrickSet = &this->BrickSet;
  frame.VisibleBricks = skipEmptySpace ? &this->VisibleBricks : nullptr;
  frame.VisibleBrickBits = skipEmptySpace ? &this->VisibleBrickBits : nullptr;
  frame.DepthTolerance = 1e-9 * this->BoundsDiagonal;
  frame.InvertedCells = this->InvertedCells;
  std::unique_ptr<BlockTracer> tracer;
  WithGridView(*this, this->LocalOrigin,
    [&](const auto& view)
    {
      using GridT = std::decay_t<decltype(view)>;
      tracer.reset(new TypedBlockTracer<GridT>(view, frame));
    });
  return tracer;
}

//------------------------------------------------------------------------------
std::size_t PreparedGrid::MemorySize() const
{
  return this->Boundary.MemorySize() + this->BrickSet.MemorySize() +
    this->HiddenCells.size() * sizeof(std::uint64_t) +
    this->VisibleBricks.size() * sizeof(long long) +
    this->VisibleBrickBits.size() * sizeof(std::uint64_t) +
    this->PointCopy.size() * sizeof(double) + this->ScalarCopy.size() * sizeof(double);
}

} // namespace vtkCurvilinear
