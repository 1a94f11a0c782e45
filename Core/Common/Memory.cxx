// SPDX-License-Identifier: BSD-3-Clause
#include "Common/Memory.h"

#include <cstdio>
#include <unistd.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace crystalmesh
{
double PhysicalMemoryBytes()
{
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && pageSize > 0 ? static_cast<double>(pages) * pageSize : 8.0e9;
}

double EffectiveMemoryLimit(double limit)
{
  return limit > 0 ? limit : 0.8 * PhysicalMemoryBytes();
}

double ResidentBytes()
{
  long pages = 0, resident = 0;
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (f)
  {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2)
    {
      resident = 0;
    }
    std::fclose(f);
  }
  return static_cast<double>(resident) * sysconf(_SC_PAGE_SIZE);
}

void ReturnFreedMemory()
{
#if defined(__GLIBC__)
  // glibc raises its mmap threshold to the size of each mapped block freed,
  // up to 32 MiB, and serves the next ones from a heap it rarely gives
  // back: a stage's freed arrays then stay resident under the next stage's.
  // A fixed threshold maps every large array and unmaps it when freed.
  mallopt(M_MMAP_THRESHOLD, 256 * 1024);
#endif
}

void ReleaseFreedMemory()
{
#if defined(__GLIBC__)
  // Small blocks freed by a stage (OpenVDB's leaves, the level set's and
  // the selection's many small vectors, in every thread's arena) stay
  // resident until trimmed: about 50 MiB after the bunny's level set.
  malloc_trim(0);
#endif
}
}
