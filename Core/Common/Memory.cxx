// SPDX-License-Identifier: BSD-3-Clause
#include "Common/Memory.h"

#include <cstdio>
#include <unistd.h>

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
}
