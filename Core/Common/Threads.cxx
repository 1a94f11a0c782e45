// SPDX-License-Identifier: BSD-3-Clause
#include "Common/Threads.h"

#include "vtkSMPTools.h"

#include <tbb/global_control.h>

#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>

namespace crystalmesh
{
void UseAllCores()
{
  static std::once_flag once;
  std::call_once(once, [] {
    if (!std::getenv("VTK_SMP_BACKEND_IN_USE") &&
      std::strcmp(vtkSMPTools::GetBackend(), "Sequential") == 0)
    {
      vtkSMPTools::SetBackend("STDThread");
    }
  });
}

void SetThreadCount(int threads)
{
  UseAllCores();
  vtkSMPTools::Initialize(threads > 0 ? threads : 0);
  static std::unique_ptr<tbb::global_control> control;
  control.reset();
  if (threads > 0)
  {
    control = std::make_unique<tbb::global_control>(
      tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads));
  }
}

namespace
{
ProcessDivision& Current()
{
  static ProcessDivision division;
  return division;
}
}

const ProcessDivision& Division()
{
  return Current();
}

ScopedDivision::ScopedDivision(const ProcessDivision& division)
{
  Current() = division;
}

ScopedDivision::~ScopedDivision()
{
  Current() = ProcessDivision();
}
}
