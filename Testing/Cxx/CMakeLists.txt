# SPDX-License-Identifier: BSD-3-Clause
# C++ tests of the VTK layer: each a small program that returns non-zero on failure.
foreach (test IN ITEMS TestLevelSetSampler TestTetQualityArrays TestVDBLevelSetReader)
  add_executable(${test} ${test}.cxx)
  # TestHarness.h, the check macros the Core tests use too.
  target_include_directories(${test} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Core")
  target_link_libraries(${test} PRIVATE CrystalMesh::Filters CrystalMesh::IO VTK::CommonCore
    VTK::CommonDataModel VTK::CommonExecutionModel)
  target_compile_options(${test} PRIVATE ${crystalmesh_warning_flags})
  add_test(NAME Cxx.${test} COMMAND ${test} WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(Cxx.${test} PROPERTIES TIMEOUT 300)
endforeach ()
# Writing the .vdb fixture needs OpenVDB itself.
target_link_libraries(TestVDBLevelSetReader PRIVATE OpenVDB::openvdb)
# It writes sphere.vdb, which GUI.messages opens.
set_tests_properties(Cxx.TestVDBLevelSetReader PROPERTIES FIXTURES_SETUP vdb_sphere)
