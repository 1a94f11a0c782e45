# SPDX-License-Identifier: BSD-3-Clause
# The ParaView plugin: the three VTK modules, and their Server Manager XML,
# one file per stage (the filters of Filters/, the readers and writers of
# IO/, the simulation of Simulation/), and in the GUI the categorical
# colouring of a mesh's materials (pqMaterialColoring).
set(_crystalmesh_ui_interfaces)
set(_crystalmesh_ui_sources)
if (PARAVIEW_USE_QT)
  set(CMAKE_AUTOMOC ON)
  paraview_plugin_add_auto_start(
    CLASS_NAME pqMaterialColoring
    STARTUP startup
    SHUTDOWN shutdown
    INTERFACES _crystalmesh_ui_interfaces
    SOURCES _crystalmesh_ui_sources)
  list(APPEND _crystalmesh_ui_sources pqMaterialColoring.cxx pqMaterialColoring.h)
endif ()
paraview_add_plugin(CrystalMesh
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES ${crystalmesh_vtk_modules}
  SERVER_MANAGER_XML
    LevelSets.xml
    Lattice.xml
    Refinement.xml
    Selection.xml
    Compression.xml
    Mesher.xml
    Simulation.xml
    Readers.xml
    Writers.xml
  UI_INTERFACES ${_crystalmesh_ui_interfaces}
  SOURCES ${_crystalmesh_ui_sources})
if (PARAVIEW_USE_QT)
  target_link_libraries(CrystalMesh PRIVATE ParaView::pqApplicationComponents ParaView::RemotingViews)
endif ()
