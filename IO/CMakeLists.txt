# SPDX-License-Identifier: BSD-3-Clause
# CrystalMesh::IO: the readers and the solver-format writers, and the
# factory that picks a writer by file extension.
set(classes
  # readers
  vtkOFFSurfaceReader
  vtkVDBLevelSetReader
  # writers: the base, one subclass per format, the factory and the writer ParaView runs
  vtkTetMeshWriter
  vtkAbaqusMeshWriter
  vtkGmshMeshWriter
  vtkMeditMeshWriter
  vtkTetGenMeshWriter
  vtkTetMeshWriterFactory
  vtkTetMeshFileWriter)

# What vtkTetMeshWriter hands its formats, and exact text output.
set(private_classes
  vtkCrystalMeshWriterSupport)

vtk_module_add_module(CrystalMesh::IO
  CLASSES ${classes}
  PRIVATE_CLASSES ${private_classes})
crystalmesh_warnings(CrystalMesh::IO)
