// SPDX-License-Identifier: BSD-3-Clause
#include "Common/Memory.h"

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
}
