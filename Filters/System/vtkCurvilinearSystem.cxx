// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Threads and memory of this process (see the header).
#include "vtkCurvilinearSystem.h"

#include "vtkObjectFactory.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <utility>

#include <sys/resource.h>
#include <unistd.h>

vtkStandardNewMacro(vtkCurvilinearSystem);

//------------------------------------------------------------------------------
void vtkCurvilinearSystem::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
std::string vtkCurvilinearSystem::UseThreadedBackend()
{
  const std::string current = vtkSMPTools::GetBackend() ? vtkSMPTools::GetBackend() : "";
  if (current == "Sequential" && !std::getenv("VTK_SMP_BACKEND_IN_USE"))
  {
    for (const char* backend : { "STDThread", "TBB", "OpenMP" })
    {
      if (vtkSMPTools::SetBackend(backend))
      {
        break;
      }
    }
  }
  return vtkSMPTools::GetBackend() ? vtkSMPTools::GetBackend() : "";
}

//------------------------------------------------------------------------------
long long vtkCurvilinearSystem::GetMemoryLimit()
{
  long long limit = -1;
  const long long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGESIZE);
  if (pages > 0 && pageSize > 0)
  {
    limit = pages * pageSize;
  }
  // Under a limit, what the process already uses is not available any more.
  for (const auto& resource :
    { std::make_pair(RLIMIT_AS, "VmSize:"), std::make_pair(RLIMIT_DATA, "VmData:") })
  {
    rlimit current;
    if (getrlimit(resource.first, &current) == 0 && current.rlim_cur != RLIM_INFINITY)
    {
      long long used = 0;
      std::ifstream status("/proc/self/status");
      std::string key;
      long long kib = 0;
      while (status >> key)
      {
        if (key == resource.second && status >> kib)
        {
          used = 1024 * kib;
          break;
        }
      }
      const long long bytes = std::max(0LL, static_cast<long long>(current.rlim_cur) - used);
      limit = limit < 0 ? bytes : std::min(limit, bytes);
    }
  }
  return limit < 0 ? (1LL << 62) : limit;
}

//------------------------------------------------------------------------------
std::string vtkCurvilinearSystem::FormatBytes(long long bytes)
{
  char text[64];
  const double mib = bytes / 1048576.0;
  if (mib >= 10240.0)
  {
    std::snprintf(text, sizeof(text), "%.1f GiB", mib / 1024.0);
  }
  else
  {
    std::snprintf(text, sizeof(text), "%.1f MiB", mib);
  }
  return text;
}
