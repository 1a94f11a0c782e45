// SPDX-License-Identifier: BSD-3-Clause
// Thread set-up shared by every stage and program.
#ifndef crystalmesh_Threads_h
#define crystalmesh_Threads_h

#include "CrystalMeshCoreModule.h"

namespace crystalmesh
{
/**
 * ParaView's VTK starts on the Sequential SMP backend; switch to STDThread
 * once (unless VTK_SMP_BACKEND_IN_USE names a backend) so both cores work in
 * the GUI, pvpython and the command line alike.
 */
CRYSTALMESHCORE_EXPORT void UseAllCores();

/** Limit both vtkSMPTools and OpenVDB's TBB to `threads` (0 = all cores). */
CRYSTALMESHCORE_EXPORT void SetThreadCount(int threads);
}

#endif
