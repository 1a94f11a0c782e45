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

# The meshing program, shared by crystalmesh and crystalmesh-mpi (its pieces
# are written by the parallel .pvtu writer, on whichever controller runs it).
add_library(CrystalMeshProgram STATIC MeshProgram.cxx)
target_link_libraries(CrystalMeshProgram PUBLIC CrystalMeshCommandLine
  VTK::ParallelCore VTK::IOParallelXML)
target_compile_options(CrystalMeshProgram PRIVATE ${crystalmesh_warning_flags})

set(crystalmesh_program_libraries_crystalmesh CrystalMeshProgram)
set(crystalmesh_program_libraries_crystalmesh-mpi CrystalMeshProgram VTK::ParallelMPI)
set(crystalmesh_program_libraries_crystalmesh-deform CrystalMeshCommandLine)
foreach (program IN ITEMS crystalmesh crystalmesh-mpi crystalmesh-deform)
  add_executable(${program} ${program}.cxx)
  target_link_libraries(${program} PRIVATE ${crystalmesh_program_libraries_${program}})
  target_compile_options(${program} PRIVATE ${crystalmesh_warning_flags})
  vtk_module_autoinit(TARGETS ${program} MODULES ${crystalmesh_app_modules})
  install(TARGETS ${program} RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endforeach ()
