// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearSystem
 * @brief   What this process may use: a threaded vtkSMPTools backend, and memory.
 *
 * The ray caster, the mapper, the file readers and the command-line tools ask the same two
 * questions of the machine: may rendering use threads (Debian's VTK starts on the
 * Sequential vtkSMPTools backend), and how much memory may still be allocated before an
 * image, a grid or its acceleration structures is refused with a message instead of a
 * crash. They live here, apart from the rendering core, so that readers need not link it.
 * All members are static.
 */
#ifndef vtkCurvilinearSystem_h
#define vtkCurvilinearSystem_h

#include "vtkCurvilinearVolumeSystemModule.h" // for export macro
#include "vtkObject.h"

#include <string> // for std::string

class VTKCURVILINEARVOLUMESYSTEM_EXPORT vtkCurvilinearSystem : public vtkObject
{
public:
  static vtkCurvilinearSystem* New();
  vtkTypeMacro(vtkCurvilinearSystem, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Selects a threaded vtkSMPTools backend when the process still uses the Sequential one
   * (Debian's VTK default) and VTK_SMP_BACKEND_IN_USE does not say otherwise.
   * Returns the backend in use.
   */
  static std::string UseThreadedBackend();

  /**
   * Bytes this process may still allocate: the smaller of the machine's physical memory
   * (sysconf) and what its address-space and data-segment limits (setrlimit) leave beside
   * what it already uses (/proc/self/status). Images, grids and acceleration structures
   * that would need more are refused before allocation.
   */
  static long long GetMemoryLimit();

  /// "N MiB" (or GiB) for messages about memory.
  static std::string FormatBytes(long long bytes);

protected:
  vtkCurvilinearSystem() = default;
  ~vtkCurvilinearSystem() override = default;

private:
  vtkCurvilinearSystem(const vtkCurvilinearSystem&) = delete;
  void operator=(const vtkCurvilinearSystem&) = delete;
};

#endif
