// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkCurvilinearPlot3DCheck.h
 * @brief  Checks a PLOT3D geometry and solution pair before VTK reads it.
 *
 * Private to CurvilinearVolume::IO (vtkCurvilinearGridFileReader). VTK 9.2's
 * vtkMultiBlockPLOT3DReader trusts the dimensions in a file's header and crashes on files
 * shorter than they say, and asserts on Fortran record markers that disagree with the
 * record lengths. This check tries every binary layout the reader can auto-detect (byte
 * order, Fortran records, one or several blocks, 2D or 3D, single or double precision,
 * blanking) and accepts the files only if one layout accounts for the geometry file's
 * size exactly, frames every record, and fits the solution file.
 */
#ifndef vtkCurvilinearPlot3DCheck_h
#define vtkCurvilinearPlot3DCheck_h

#include <string>

namespace vtkCurvilinearPlot3DCheck
{
/// An error message naming the file at fault, or empty when the pair may be read. `q`
/// may be empty (geometry only).
std::string CheckFiles(const std::string& xyz, const std::string& q);
} // namespace vtkCurvilinearPlot3DCheck

#endif
// VTK-HeaderTest-Exclude: vtkCurvilinearPlot3DCheck.h
