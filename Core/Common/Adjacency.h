// SPDX-License-Identifier: BSD-3-Clause
// Compressed sparse rows: which tets, faces or nodes each node of a mesh
// touches (the compression mesh's and the material partition's tables).
#ifndef crystalmesh_Adjacency_h
#define crystalmesh_Adjacency_h

#include "vtkType.h"

#include <algorithm>
#include <numeric>
#include <utility>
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

/**
 * Rewrite `adj` in place, with no second copy of its items: new row w holds
 * the items of old row from[w] (none when from[w] < 0) that map(item) keeps
 * (a result >= 0, which replaces the item), then the items [b, e) that
 * more(w) gives as a pair of pointers. The rows from[] names must be in
 * increasing order (a renumbering that keeps the order of what it keeps).
 */
template <typename Map, typename More>
void RewriteRows(Adjacency& adj, const std::vector<vtkIdType>& from, Map map, More more)
{
  const vtkIdType rows = static_cast<vtkIdType>(from.size());
  // Left to right: each row's kept items, packed; a row only ever moves left
  // (it keeps at most its items, and the rows before it too).
  std::vector<vtkIdType> packed(rows + 1, 0);
  vtkIdType at = 0;
  for (vtkIdType w = 0; w < rows; ++w)
  {
    packed[w] = at;
    const vtkIdType i = from[w];
    for (vtkIdType k = i >= 0 ? adj.Start[i] : 0; i >= 0 && k < adj.Start[i + 1]; ++k)
    {
      const vtkIdType mapped = map(adj.Items[k]);
      if (mapped >= 0)
      {
        adj.Items[at++] = mapped;
      }
    }
  }
  packed[rows] = at;
  // Right to left: each row to its place (only ever to the right), then its
  // added items.
  std::vector<vtkIdType> start(rows + 1, 0);
  for (vtkIdType w = 0; w < rows; ++w)
  {
    const auto extra = more(w);
    start[w + 1] = start[w] + (packed[w + 1] - packed[w]) + (extra.second - extra.first);
  }
  if (start[rows] > static_cast<vtkIdType>(adj.Items.size()))
  {
    adj.Items.resize(start[rows]);
  }
  for (vtkIdType w = rows - 1; w >= 0; --w)
  {
    const auto extra = more(w);
    std::copy_backward(adj.Items.begin() + packed[w], adj.Items.begin() + packed[w + 1],
      adj.Items.begin() + start[w] + (packed[w + 1] - packed[w]));
    std::copy(extra.first, extra.second, adj.Items.begin() + start[w] + (packed[w + 1] - packed[w]));
  }
  adj.Items.resize(start[rows]);
  adj.Start = std::move(start);
}
}

#endif
