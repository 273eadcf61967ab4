// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkCurvilinearLegacyCheck.h
 * @brief  A strict scan of a legacy .vtk structured grid file before VTK reads it.
 *
 * Private to CurvilinearVolume::IO (vtkCurvilinearGridFileReader), run before VTK 9.2's
 * vtkStructuredGridReader reads a file. That reader trusts what it reads: it takes every word
 * beginning with "field" (an array named field_x, "0.5FIELD" where a number runs into it,
 * binary bytes) for field data and crashes when no readable field data follows; it
 * crashes on arrays it cannot read, and allocates whatever counts a file claims. This
 * scan accepts only what the format describes, with every count consistent with the
 * grid and with the file's size, and every ASCII value a number: a file it accepts is
 * one VTK reads as written. Anything else gives an error naming the file and the place.
 */
#ifndef vtkCurvilinearLegacyCheck_h
#define vtkCurvilinearLegacyCheck_h

#include <string>

namespace vtkCurvilinearLegacyCheck
{
/// An error message naming the file and the byte offset at fault, or empty when VTK may
/// read the file.
std::string CheckFile(const std::string& path);
} // namespace vtkCurvilinearLegacyCheck

#endif
// VTK-HeaderTest-Exclude: vtkCurvilinearLegacyCheck.h
