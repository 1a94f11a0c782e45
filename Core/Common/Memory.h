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
}

#endif
