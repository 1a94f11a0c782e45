add_executable(crystalmesh crystalmesh.cxx)
target_link_libraries(crystalmesh PRIVATE
  CrystalMesh::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonSystem
  VTK::IOGeometry VTK::IOPLY VTK::IOXML VTK::IOImage VTK::IOLegacy)
vtk_module_autoinit(TARGETS crystalmesh MODULES
  CrystalMesh::Filters VTK::IOGeometry VTK::IOPLY VTK::IOXML VTK::IOImage VTK::IOLegacy)
install(TARGETS crystalmesh RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

# The deformation test (issue 8): frames as .vtu + .pvd, the quality table as CSV.
add_executable(crystalmesh-deform crystalmesh-deform.cxx)
target_link_libraries(crystalmesh-deform PRIVATE
  CrystalMesh::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOXML VTK::IOLegacy)
vtk_module_autoinit(TARGETS crystalmesh-deform MODULES CrystalMesh::Filters VTK::IOXML VTK::IOLegacy)
install(TARGETS crystalmesh-deform RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
