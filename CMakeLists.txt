cmake_minimum_required(VERSION 3.13)
project(CrystalMesh VERSION 0.1.0 LANGUAGES C CXX)

# CrystalMesh: a VTK module (Filters/), its Python package `crystalmesh`, a
# ParaView plugin (Plugin/) and a command-line program (Apps/), all built
# against the VTK that ships inside ParaView.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # VTK's test driver enables floating-point exceptions without NDEBUG, and
  # Mesa's software renderer then dies with SIGFPE: default to Release.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

find_package(ParaView 5.11 REQUIRED)
list(APPEND CMAKE_MODULE_PATH "/usr/lib/x86_64-linux-gnu/cmake/OpenVDB")
find_package(OpenVDB REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(BUILD_SHARED_LIBS ON)

option(BUILD_TESTING "Build the tests" ON)

# --- The VTK module -------------------------------------------------------
vtk_module_scan(
  MODULE_FILES     "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES  CrystalMesh::Filters
  PROVIDES_MODULES crystalmesh_modules
  ENABLE_TESTS     OFF)
vtk_module_build(
  MODULES            ${crystalmesh_modules}
  INSTALL_EXPORT     CrystalMesh
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/crystalmesh"
  CMAKE_DESTINATION  "${CMAKE_INSTALL_LIBDIR}/cmake/crystalmesh"
  VERSION            "${PROJECT_VERSION}")

# --- Python package: `from crystalmesh import vtkBCCLatticeSource` ----------
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
set(CRYSTALMESH_PYTHON_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")
vtk_module_wrap_python(
  MODULES         ${crystalmesh_modules}
  TARGET          CrystalMesh::Python
  PYTHON_PACKAGE  "crystalmesh"
  MODULE_DESTINATION "${CRYSTALMESH_PYTHON_DIR}"
  BUILD_STATIC    OFF
  INSTALL_HEADERS OFF
  INSTALL_EXPORT  CrystalMeshPython)
file(WRITE "${CMAKE_BINARY_DIR}/${CRYSTALMESH_PYTHON_DIR}/crystalmesh/__init__.py"
  "\"\"\"CrystalMesh: crystalline red-green tetrahedral meshing (Molino et al. 2003).\"\"\"\n"
  "from vtkmodules import vtkCommonCore as _core, vtkCommonDataModel as _dm  # noqa: F401 (load VTK first)\n"
  "from .CrystalMeshFilters import *  # noqa: F401,F403\n")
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

# --- Command-line program ----------------------------------------------------
add_subdirectory(Apps)

if (BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()
