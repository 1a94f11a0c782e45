# SPDX-License-Identifier: BSD-3-Clause
# Unit tests of Core: each links CrystalMesh::Core directly (the algorithm,
# without VTK's pipeline) and returns non-zero on failure.
foreach (test IN ITEMS TestTetQuality TestSurfaceProjector TestMend TestPhysicsCompression TestDeformation
    TestWindingNumber TestDistanceField)
  add_executable(${test} ${test}.cxx)
  target_link_libraries(${test} PRIVATE CrystalMesh::Core)
  target_compile_options(${test} PRIVATE ${crystalmesh_warning_flags})
  add_test(NAME Core.${test} COMMAND ${test} WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(Core.${test} PROPERTIES TIMEOUT 300 ENVIRONMENT "VTK_SMP_MAX_THREADS=2")
endforeach ()
# The projector is checked against VTK's own cell locator.
target_link_libraries(TestSurfaceProjector PRIVATE VTK::CommonDataModel)
