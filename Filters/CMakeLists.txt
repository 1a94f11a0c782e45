# SPDX-License-Identifier: BSD-3-Clause
# CrystalMesh::Filters: one thin vtkAlgorithm per stage (each reads its
# arrays, calls Core, writes its arrays) and the mesher that runs them all.
set(classes
  # level sets
  vtkLabelsToSignedDistance
  vtkLevelSetSampler
  vtkSurfaceToSignedDistance
  # the stages, in pipeline order, and the base the last three share
  vtkBCCLatticeSource
  vtkMeshStageAlgorithm
  vtkRedGreenRefiner
  vtkEnvelopedNodeSelector
  vtkBoundaryCompressor
  vtkCrystallineMesher
  # the quality arrays every stage outputs
  vtkTetQuality)

# Helpers between VTK data and Core, not wrapped; IO and Simulation use them too.
set(nowrap_classes
  vtkCrystalMeshDataSupport
  vtkCrystalMeshLevelSetSupport)
set(nowrap_headers
  vtkCrystalMeshSettingMacros.h)
# The stages' data contract in VTK terms, private to the stages.
set(private_classes
  vtkCrystalMeshLatticeGrid)

vtk_module_add_module(CrystalMesh::Filters
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes}
  NOWRAP_HEADERS ${nowrap_headers}
  PRIVATE_CLASSES ${private_classes})
crystalmesh_warnings(CrystalMesh::Filters)
