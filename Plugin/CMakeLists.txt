# SPDX-License-Identifier: BSD-3-Clause
# The ParaView plugin: the three VTK modules, and their Server Manager XML,
# one file per stage (the filters of Filters/, the readers and writers of
# IO/, the simulation of Simulation/).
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
    Writers.xml)
