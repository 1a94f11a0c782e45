// SPDX-License-Identifier: BSD-3-Clause
// How much memory a run may take: every stage that allocates in proportion to
// a resolution refuses, before allocating, a run above this limit.
#ifndef crystalmesh_Memory_h
#define crystalmesh_Memory_h

#include "CrystalMeshCoreModule.h"

namespace crystalmesh
{
/** Physical memory of the machine in bytes. */
CRYSTALMESHCORE_EXPORT double PhysicalMemoryBytes();

/** `limit` if positive, else 80% of physical memory. */
CRYSTALMESHCORE_EXPORT double EffectiveMemoryLimit(double limit);

/**
 * Make the allocator return large freed blocks to the system at once, so the
 * process's peak is what its stages hold at one time (on the bunny at a
 * million tets, 395 MiB instead of 418 MiB). Process-wide: the command-line
 * programs call it first.
 */
CRYSTALMESHCORE_EXPORT void ReturnFreedMemory();

/**
 * Give the memory the allocator holds free back to the system, before a
 * stage, so its peak does not sit on top of what the last one freed.
 */
CRYSTALMESHCORE_EXPORT void ReleaseFreedMemory();

/** The process's resident memory now, in bytes (0 where it cannot be read). */
CRYSTALMESHCORE_EXPORT double ResidentBytes();

/**
 * What selection and compression hold at their peak per tet they are given,
 * beyond what the process holds when they start: measured on the bunny at
 * about 1,000,000 tets (Documentation/benchmarks.md), rounded up. Since
 * stop 27 the whole run peaks at about 340 bytes per tet above the process's
 * start on the same mesh, so this errs towards refusing a run that might fit.
 */
constexpr double MeshingPeakBytesPerTet = 500;
}

#endif
