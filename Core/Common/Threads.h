// SPDX-License-Identifier: BSD-3-Clause
// Thread set-up shared by every stage and program, and the division of a
// loop among processes.
#ifndef crystalmesh_Threads_h
#define crystalmesh_Threads_h

#include "CrystalMeshCoreModule.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <functional>
#include <vector>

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
 * Processes that each hold the same whole mesh and share the work of a loop
 * (the compression's sweeps): process Rank of Size takes the share
 * [Begin(n), End(n)) of n items, and AllGather hands every process all
 * processes' results, concatenated in rank order (counts[r] values from
 * process r); Any tells every process whether any passed true. One process,
 * the default, takes everything. Core knows no MPI: vtkCrystallineMesher
 * sets a division from VTK's controller for one run (ScopedDivision).
 */
struct ProcessDivision
{
  int Rank = 0, Size = 1;
  std::function<void(const std::vector<double>& mine, std::vector<double>& all,
    const std::vector<vtkIdType>& counts)>
    AllGather;
  std::function<bool(bool)> Any;

  size_t Begin(size_t n, int rank) const { return n * rank / this->Size; }
  size_t Begin(size_t n) const { return this->Begin(n, this->Rank); }
  size_t End(size_t n) const { return this->Begin(n, this->Rank + 1); }
};

/** The division in force (one process when none was set). */
CRYSTALMESHCORE_EXPORT const ProcessDivision& Division();

/** Sets a division for its lifetime, and restores one process after. */
struct CRYSTALMESHCORE_EXPORT ScopedDivision
{
  explicit ScopedDivision(const ProcessDivision& division);
  ~ScopedDivision();
  ScopedDivision(const ScopedDivision&) = delete;
  void operator=(const ScopedDivision&) = delete;
};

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
