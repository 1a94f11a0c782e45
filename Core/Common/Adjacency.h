// SPDX-License-Identifier: BSD-3-Clause
// Compressed sparse rows: which tets, faces or nodes each node of a mesh
// touches (the compression mesh's and the material partition's tables).
#ifndef crystalmesh_Adjacency_h
#define crystalmesh_Adjacency_h

#include "vtkType.h"

#include <numeric>
#include <vector>

namespace crystalmesh
{
/** Compressed sparse rows: the items of row i are Items[Start[i] .. Start[i+1]). */
struct Adjacency
{
  std::vector<vtkIdType> Start;
  std::vector<vtkIdType> Items;
  vtkIdType Size(vtkIdType i) const { return this->Start[i + 1] - this->Start[i]; }
  const vtkIdType* Begin(vtkIdType i) const { return this->Items.data() + this->Start[i]; }
  const vtkIdType* End(vtkIdType i) const { return this->Items.data() + this->Start[i + 1]; }
};

/**
 * Fill `adj` with `rows` rows from forEachPair(emit), which calls
 * emit(row, item) for every pair; it is called twice (count, then fill) and
 * must emit the same pairs in the same order. Each row keeps its items in
 * the order they were emitted.
 */
template <typename ForEachPair>
void FillAdjacency(Adjacency& adj, vtkIdType rows, ForEachPair forEachPair)
{
  adj.Start.assign(rows + 1, 0);
  forEachPair([&](vtkIdType row, vtkIdType) { ++adj.Start[row + 1]; });
  std::partial_sum(adj.Start.begin(), adj.Start.end(), adj.Start.begin());
  adj.Items.resize(adj.Start[rows]);
  std::vector<vtkIdType> cursor(adj.Start.begin(), adj.Start.end() - 1);
  forEachPair([&](vtkIdType row, vtkIdType item) { adj.Items[cursor[row]++] = item; });
}
}

#endif
