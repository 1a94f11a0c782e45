# SPDX-License-Identifier: BSD-3-Clause
# The command-line programs: thin mains over the VTK modules, one shared
# argument parser and progress line (CommandLine.h).
set(crystalmesh_app_modules
  CrystalMesh::Filters CrystalMesh::IO CrystalMesh::Simulation
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonSystem
  VTK::IOGeometry VTK::IOPLY VTK::IOXML VTK::IOImage VTK::IOLegacy)

add_library(CrystalMeshCommandLine STATIC CommandLine.cxx)
target_link_libraries(CrystalMeshCommandLine PUBLIC ${crystalmesh_app_modules})
target_include_directories(CrystalMeshCommandLine PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_options(CrystalMeshCommandLine PRIVATE ${crystalmesh_warning_flags})

foreach (program IN ITEMS crystalmesh crystalmesh-deform)
  add_executable(${program} ${program}.cxx)
  target_link_libraries(${program} PRIVATE CrystalMeshCommandLine)
  target_compile_options(${program} PRIVATE ${crystalmesh_warning_flags})
  vtk_module_autoinit(TARGETS ${program} MODULES ${crystalmesh_app_modules})
  install(TARGETS ${program} RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endforeach ()
