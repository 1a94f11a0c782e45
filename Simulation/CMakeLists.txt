# SPDX-License-Identifier: BSD-3-Clause
# CrystalMesh::Simulation: a tet mesh under large deformation, frame by frame.
vtk_module_add_module(CrystalMesh::Simulation
  CLASSES vtkDeformationSimulation)
crystalmesh_warnings(CrystalMesh::Simulation)
