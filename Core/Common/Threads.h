// SPDX-License-Identifier: BSD-3-Clause
// Thread set-up shared by every stage and program.
#ifndef crystalmesh_Threads_h
#define crystalmesh_Threads_h

#include "CrystalMeshCoreModule.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <functional>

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

/**
 * std::sort on every thread: vtkSMPTools::Sort is std::sort, on one thread,
 * for the STDThread backend. Chunks are sorted in parallel, then merged
 * pairwise. The result is the one sorted order whenever `less` is a total
 * order whose ties are equal values (keys, edges, faces with their tet),
 * as every caller's is.
 */
template <typename Iterator, typename Less = std::less<>>
void ParallelSort(Iterator begin, Iterator end, Less less = Less())
{
  const vtkIdType n = static_cast<vtkIdType>(end - begin);
  vtkIdType chunks = 1;
  while (chunks < vtkSMPTools::GetEstimatedNumberOfThreads() && n / (2 * chunks) >= 65536)
  {
    chunks *= 2;
  }
  auto bound = [&](vtkIdType c) { return begin + n * c / chunks; };
  vtkSMPTools::For(0, chunks, 1, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType c = b; c < e; ++c)
    {
      std::sort(bound(c), bound(c + 1), less);
    }
  });
  for (vtkIdType width = 1; width < chunks; width *= 2)
  {
    vtkSMPTools::For(0, chunks / (2 * width), 1, [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType m = b; m < e; ++m)
      {
        const vtkIdType c = 2 * width * m;
        std::inplace_merge(bound(c), bound(c + width), bound(c + 2 * width), less);
      }
    });
  }
}
}

#endif
