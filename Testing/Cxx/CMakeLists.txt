# C++ unit tests: each is a small program that returns non-zero on failure.
set(crystalmesh_cxx_tests
  TestTetQuality
  TestLevelSetSampler
  TestOpenVDBReader
  TestPhysicsCompression)
foreach (test IN LISTS crystalmesh_cxx_tests)
  add_executable(${test} ${test}.cxx)
  target_link_libraries(${test} PRIVATE CrystalMesh::Filters VTK::CommonCore
    VTK::CommonDataModel VTK::CommonExecutionModel)
  add_test(NAME Cxx.${test} COMMAND ${test} WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(Cxx.${test} PROPERTIES TIMEOUT 300)
endforeach ()
# Writing the .vdb fixture needs OpenVDB itself.
target_link_libraries(TestOpenVDBReader PRIVATE OpenVDB::openvdb)
# The physics test reaches the private compression code (exported for it).
target_include_directories(TestPhysicsCompression PRIVATE "${CMAKE_SOURCE_DIR}/Filters")
target_link_libraries(TestPhysicsCompression PRIVATE Eigen3::Eigen)

# The surface projector's closest points, private code too.
add_executable(TestSurfaceProjector TestSurfaceProjector.cxx)
target_link_libraries(TestSurfaceProjector PRIVATE CrystalMesh::Filters VTK::CommonCore
  VTK::CommonDataModel Eigen3::Eigen)
target_include_directories(TestSurfaceProjector PRIVATE "${CMAKE_SOURCE_DIR}/Filters")
add_test(NAME Cxx.TestSurfaceProjector COMMAND TestSurfaceProjector WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(Cxx.TestSurfaceProjector PROPERTIES TIMEOUT 300)

# The mend's collapses and flips, private code too.
add_executable(TestMend TestMend.cxx)
target_link_libraries(TestMend PRIVATE CrystalMesh::Filters VTK::CommonCore Eigen3::Eigen)
target_include_directories(TestMend PRIVATE "${CMAKE_SOURCE_DIR}/Filters")
add_test(NAME Cxx.TestMend COMMAND TestMend WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(Cxx.TestMend PROPERTIES TIMEOUT 300)

# The deformation test's muscle and scenarios (issue 8), private code too.
add_executable(TestDeformation TestDeformation.cxx)
target_link_libraries(TestDeformation PRIVATE CrystalMesh::Filters VTK::CommonCore Eigen3::Eigen)
target_include_directories(TestDeformation PRIVATE "${CMAKE_SOURCE_DIR}/Filters")
add_test(NAME Cxx.TestDeformation COMMAND TestDeformation WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(Cxx.TestDeformation PROPERTIES TIMEOUT 300 LABELS deform ENVIRONMENT "VTK_SMP_MAX_THREADS=2")
