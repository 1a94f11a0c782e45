// SPDX-License-Identifier: BSD-3-Clause
#include "LevelSet/MaterialLevelSets.h"

#include <limits>

namespace crystalmesh
{
int MaterialLevelSets::Winner(const double x[3]) const
{
  int best = 0;
  double lowest = std::numeric_limits<double>::infinity();
  for (size_t m = 0; m < this->Phi.size(); ++m)
  {
    const double phi = this->Phi[m]->EvaluatePhi(x);
    if (phi < lowest)
    {
      lowest = phi;
      best = static_cast<int>(m);
    }
  }
  return best;
}
}
