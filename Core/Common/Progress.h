// SPDX-License-Identifier: BSD-3-Clause
// How long work reports progress and learns of an abort.
#ifndef crystalmesh_Progress_h
#define crystalmesh_Progress_h

#include <functional>

namespace crystalmesh
{
/**
 * Called now and then with the fraction done (0 to 1; negative: still busy,
 * no new fraction); returns true when the user asked to abort. May be empty.
 */
using Progress = std::function<bool(double fraction)>;

/** `progress` mapped onto [from, to] of a larger task (empty stays empty). */
inline Progress SubProgress(const Progress& progress, double from, double to)
{
  if (!progress)
  {
    return Progress();
  }
  return [progress, from, to](double f) { return progress(f < 0 ? f : from + (to - from) * f); };
}
}

#endif
