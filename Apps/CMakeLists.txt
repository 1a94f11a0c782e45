add_executable(crystalmesh crystalmesh.cxx)
target_link_libraries(crystalmesh PRIVATE
  CrystalMesh::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonSystem
  VTK::IOGeometry VTK::IOPLY VTK::IOXML VTK::IOImage VTK::IOLegacy)
vtk_module_autoinit(TARGETS crystalmesh MODULES
  CrystalMesh::Filters VTK::IOGeometry VTK::IOPLY VTK::IOXML VTK::IOImage VTK::IOLegacy)
install(TARGETS crystalmesh RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
