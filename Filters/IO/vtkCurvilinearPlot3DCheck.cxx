// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// The size and record checks of PLOT3D files (see the header).
#include "vtkCurvilinearPlot3DCheck.h"

#include <array>
#include <cstdint>
#include <fstream>
#include <vector>

namespace
{
/// One of the binary PLOT3D layouts vtkMultiBlockPLOT3DReader can auto-detect.
struct Plot3DLayout
{
  bool BigEndian, Records, MultiGrid, TwoD, Double, Blanking;
  std::vector<std::array<long long, 3>> Dimensions; // per block, from the geometry file
};

/// Reads the 32-bit integers at `offset`; false past the end of the file.
bool ReadInts(std::ifstream& file, long long offset, bool bigEndian, int count, long long* values)
{
  file.clear();
  file.seekg(offset);
  for (int n = 0; n < count; ++n)
  {
    unsigned char b[4];
    if (!file.read(reinterpret_cast<char*>(b), 4))
    {
      return false;
    }
    const std::uint32_t u = bigEndian
      ? (std::uint32_t(b[0]) << 24 | std::uint32_t(b[1]) << 16 | std::uint32_t(b[2]) << 8 | b[3])
      : (std::uint32_t(b[3]) << 24 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[1]) << 8 | b[0]);
    values[n] = static_cast<std::int32_t>(u);
  }
  return true;
}

/// Parses the header of a PLOT3D file in `layout` (blocks and their dimensions; the
/// solution file's header has the same shape as the geometry's). Returns the offset of
/// the first block's data, or -1 if the header does not fit the file or gives dimensions
/// that are not positive or whose data alone would exceed the file size.
long long ParsePlot3DHeader(std::ifstream& file, long long fileSize, const Plot3DLayout& layout,
  std::vector<std::array<long long, 3>>& dimensions)
{
  const long long record = layout.Records ? 8 : 0;
  long long offset = layout.Records ? 4 : 0;
  long long blocks = 1;
  if (layout.MultiGrid)
  {
    if (!ReadInts(file, offset, layout.BigEndian, 1, &blocks) || blocks < 1 ||
      blocks > fileSize / 8)
    {
      return -1;
    }
    offset += 4 + record;
  }
  const int axes = layout.TwoD ? 2 : 3;
  dimensions.assign(static_cast<std::size_t>(blocks), { 1, 1, 1 });
  for (auto& dims : dimensions)
  {
    long long values[3] = { 1, 1, 1 };
    if (!ReadInts(file, offset, layout.BigEndian, axes, values))
    {
      return -1;
    }
    long long points = 1;
    for (int a = 0; a < axes; ++a)
    {
      if (values[a] < 1 || values[a] > fileSize)
      {
        return -1;
      }
      dims[a] = values[a];
      points *= values[a];
      if (points > fileSize)
      {
        return -1;
      }
    }
    offset += 4 * axes;
  }
  return offset + (layout.Records ? 4 : 0);
}

/// The lengths of the records of one block of the geometry (one record) or solution
/// (the 4 reals, then the values) file, for dims and layout.
std::vector<long long> Plot3DRecords(
  const Plot3DLayout& layout, const std::array<long long, 3>& dims, bool solution)
{
  const long long precision = layout.Double ? 8 : 4, points = dims[0] * dims[1] * dims[2];
  if (solution)
  {
    return { 4 * precision, (layout.TwoD ? 4 : 5) * precision * points };
  }
  return { (layout.TwoD ? 2 : 3) * precision * points + (layout.Blanking ? 4 * points : 0) };
}

/**
 * With Fortran records, whether every record of the file is framed by its length: the
 * header's (block count, dimensions), then each block's records (Plot3DRecords).
 * vtkMultiBlockPLOT3DReader asserts on a record whose markers disagree.
 */
bool RecordsFramed(std::ifstream& file, const Plot3DLayout& layout,
  const std::vector<std::array<long long, 3>>& dimensions, bool solution)
{
  auto framed = [&file, &layout](long long start, long long length)
  {
    long long head = -1, tail = -1;
    return ReadInts(file, start, layout.BigEndian, 1, &head) &&
      ReadInts(file, start + 4 + length, layout.BigEndian, 1, &tail) && head == length &&
      tail == length;
  };
  long long start = 0;
  if (layout.MultiGrid)
  {
    if (!framed(0, 4))
    {
      return false;
    }
    start = 12;
  }
  const long long header = 4LL * (layout.TwoD ? 2 : 3) * static_cast<long long>(dimensions.size());
  if (!framed(start, header))
  {
    return false;
  }
  start += header + 8;
  for (const auto& dims : dimensions)
  {
    for (const long long length : Plot3DRecords(layout, dims, solution))
    {
      if (!framed(start, length))
      {
        return false;
      }
      start += length + 8;
    }
  }
  return true;
}

} // namespace

//------------------------------------------------------------------------------
std::string vtkCurvilinearPlot3DCheck::CheckFiles(const std::string& xyz, const std::string& q)
{
  std::ifstream geometry(xyz, std::ios::binary | std::ios::ate);
  const long long geometrySize = static_cast<long long>(geometry.tellg());
  std::vector<Plot3DLayout> matches;
  for (int bits = 0; bits < 64; ++bits)
  {
    Plot3DLayout layout{ (bits & 1) != 0, (bits & 2) != 0, (bits & 4) != 0, (bits & 8) != 0,
      (bits & 16) != 0, (bits & 32) != 0, {} };
    long long offset = ParsePlot3DHeader(geometry, geometrySize, layout, layout.Dimensions);
    if (offset < 0)
    {
      continue;
    }
    for (const auto& dims : layout.Dimensions)
    {
      offset += Plot3DRecords(layout, dims, false)[0] + (layout.Records ? 8 : 0);
    }
    if (offset == geometrySize &&
      (!layout.Records || RecordsFramed(geometry, layout, layout.Dimensions, false)))
    {
      matches.push_back(layout);
    }
  }
  if (matches.empty())
  {
    return "PLOT3D geometry file '" + xyz + "' (" + std::to_string(geometrySize) +
      " bytes) is truncated or not PLOT3D: no binary PLOT3D layout (byte order, Fortran "
      "records, blocks, 2D/3D, precision, blanking) gives dimensions that match its size";
  }
  if (q.empty())
  {
    return std::string();
  }
  // The solution file: blocks and dimensions as in the geometry, then per block 4
  // reals (Mach, angle of attack, Reynolds number, time) and 5 (4 in 2D) values per point.
  std::ifstream solution(q, std::ios::binary | std::ios::ate);
  const long long solutionSize = static_cast<long long>(solution.tellg());
  for (const Plot3DLayout& layout : matches)
  {
    std::vector<std::array<long long, 3>> dimensions;
    long long offset = ParsePlot3DHeader(solution, solutionSize, layout, dimensions);
    if (offset < 0 || dimensions != layout.Dimensions)
    {
      continue;
    }
    for (const auto& dims : dimensions)
    {
      const std::vector<long long> records = Plot3DRecords(layout, dims, true);
      offset += records[0] + records[1] + (layout.Records ? 16 : 0);
    }
    if (offset <= solutionSize &&
      (!layout.Records || RecordsFramed(solution, layout, dimensions, true)))
    {
      return std::string();
    }
  }
  const auto& dims = matches.front().Dimensions.front();
  return "PLOT3D solution file '" + q + "' (" + std::to_string(solutionSize) +
    " bytes) does not fit the geometry file '" + xyz + "' (" +
    std::to_string(matches.front().Dimensions.size()) + " block(s), the first " +
    std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " + std::to_string(dims[2]) +
    "): other dimensions, or shorter than their values need";
}
