// SPDX-License-Identifier: BSD-3-Clause
// Minimal checking for the C++ unit tests: CHECK records a failure with its
// line and keeps going, so one run reports every broken property.
#ifndef CrystalMeshTestHarness_h
#define CrystalMeshTestHarness_h

#include <iostream>

namespace crystalmesh_test
{
inline int& Failures()
{
  static int failures = 0;
  return failures;
}
}

#define CHECK(cond, what)                                                                          \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": FAILED: " << what << std::endl;               \
      ++crystalmesh_test::Failures();                                                              \
    }                                                                                              \
  } while (0)

#define TEST_RESULT()                                                                              \
  (crystalmesh_test::Failures() == 0                                                               \
      ? (std::cout << "all checks passed" << std::endl, 0)                                          \
      : (std::cerr << crystalmesh_test::Failures() << " checks failed" << std::endl, 1))

#endif
