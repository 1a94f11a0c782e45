# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.13)
project(CrystalMesh VERSION 0.1.0 LANGUAGES C CXX)

# CrystalMesh, in layers (Documentation/architecture.md):
#   Core/        the algorithm in plain C++        CrystalMesh::Core
#   Filters/     one VTK filter per stage          CrystalMesh::Filters
#   IO/          readers and solver writers        CrystalMesh::IO
#   Simulation/  the deformation simulation        CrystalMesh::Simulation
#   Plugin/      the ParaView plugin over the three VTK modules
#   Apps/        the command-line programs
# all built against the VTK that ships inside ParaView, and the Python
# package `crystalmesh` that wraps the VTK modules.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # VTK's test driver enables floating-point exceptions without NDEBUG, and
  # Mesa's software renderer then dies with SIGFPE: default to Release.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

find_package(ParaView 5.11 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
# OpenVDB installs a find module, not a config file: look for it where the
# system's packages put it (lib/<multiarch>/cmake/OpenVDB on Debian), or
# give its folder as OpenVDB_MODULE_DIR.
find_path(OpenVDB_MODULE_DIR FindOpenVDB.cmake
  PATH_SUFFIXES
    "lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB"
    lib/cmake/OpenVDB
    lib64/cmake/OpenVDB
  DOC "The folder holding OpenVDB's FindOpenVDB.cmake")
if (NOT OpenVDB_MODULE_DIR)
  message(FATAL_ERROR "FindOpenVDB.cmake not found: install libopenvdb-dev (scripts/install-deps.sh), "
    "or set OpenVDB_MODULE_DIR to the folder that holds it")
endif ()
list(APPEND CMAKE_MODULE_PATH "${OpenVDB_MODULE_DIR}")
find_package(OpenVDB REQUIRED)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(BUILD_SHARED_LIBS ON)

option(BUILD_TESTING "Build the tests" ON)
option(CRYSTALMESH_WARNINGS "Compile the project's own code with -Wall -Wextra" ON)

# -Wall -Wextra on a module of the project (not on generated wrapping code,
# nor on the headers of VTK, Eigen and OpenVDB, which are system includes).
set(crystalmesh_warning_flags "")
if (CRYSTALMESH_WARNINGS AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(crystalmesh_warning_flags -Wall -Wextra)
endif ()
function (crystalmesh_warnings module)
  if (crystalmesh_warning_flags)
    vtk_module_compile_options("${module}" PRIVATE ${crystalmesh_warning_flags})
  endif ()
endfunction ()

# --- The VTK modules ----------------------------------------------------------
set(crystalmesh_module_files
  "${CMAKE_CURRENT_SOURCE_DIR}/Core/vtk.module"
  "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  "${CMAKE_CURRENT_SOURCE_DIR}/IO/vtk.module"
  "${CMAKE_CURRENT_SOURCE_DIR}/Simulation/vtk.module")
vtk_module_scan(
  MODULE_FILES     ${crystalmesh_module_files}
  REQUEST_MODULES  CrystalMesh::Core CrystalMesh::Filters CrystalMesh::IO CrystalMesh::Simulation
  PROVIDES_MODULES crystalmesh_modules
  ENABLE_TESTS     OFF)
vtk_module_build(
  MODULES            ${crystalmesh_modules}
  INSTALL_EXPORT     CrystalMesh
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/crystalmesh"
  CMAKE_DESTINATION  "${CMAKE_INSTALL_LIBDIR}/cmake/crystalmesh"
  VERSION            "${PROJECT_VERSION}")
# The three VTK modules the plugin and the Python package wrap (Core is plain C++).
set(crystalmesh_vtk_modules CrystalMesh::Filters CrystalMesh::IO CrystalMesh::Simulation)

# --- Python package: `from crystalmesh import vtkCrystallineMesher` -----------
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
set(CRYSTALMESH_PYTHON_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")
vtk_module_wrap_python(
  MODULES         ${crystalmesh_vtk_modules}
  TARGET          CrystalMesh::Python
  PYTHON_PACKAGE  "crystalmesh"
  MODULE_DESTINATION "${CRYSTALMESH_PYTHON_DIR}"
  BUILD_STATIC    OFF
  INSTALL_HEADERS OFF
  INSTALL_EXPORT  CrystalMeshPython)
file(WRITE "${CMAKE_BINARY_DIR}/${CRYSTALMESH_PYTHON_DIR}/crystalmesh/__init__.py"
  "\"\"\"CrystalMesh: crystalline red-green tetrahedral meshing (Molino et al. 2003).\"\"\"\n"
  "from vtkmodules import vtkCommonCore as _core, vtkCommonDataModel as _dm  # noqa: F401 (load VTK first)\n"
  "from vtkmodules import vtkIOCore as _io, vtkIOXML as _xml  # noqa: F401 (the writers' bases)\n"
  "from .CrystalMeshFilters import *  # noqa: F401,F403\n"
  "from .CrystalMeshIO import *  # noqa: F401,F403\n"
  "from .CrystalMeshSimulation import *  # noqa: F401,F403\n")
install(FILES "${CMAKE_BINARY_DIR}/${CRYSTALMESH_PYTHON_DIR}/crystalmesh/__init__.py"
  DESTINATION "${CRYSTALMESH_PYTHON_DIR}/crystalmesh")

# --- ParaView plugin ---------------------------------------------------------
paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  crystalmesh_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  PLUGINS ${crystalmesh_plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-plugins")

# --- Command-line programs ---------------------------------------------------
add_subdirectory(Apps)

if (BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()
