set(classes
  vtkBCCLatticeSource
  vtkBoundaryCompressor
  vtkCrystallineMesher
  vtkEnvelopedNodeSelector
  vtkLabelsToSignedDistance
  vtkLevelSetSampler
  vtkOFFReader
  vtkOpenVDBReader
  vtkRedGreenRefiner
  vtkSurfaceToSignedDistance
  vtkTetQuality)

# Plain C++ shared by the classes above, not wrapped.
set(private_sources
  vtkCrystalMeshMend.cxx
  vtkCrystalMeshCompression.cxx
  vtkCrystalMeshLatticeGrid.cxx
  vtkCrystalMeshOpenVDB.cxx
  vtkCrystalMeshPhysics.cxx
  vtkCrystalMeshRedGreen.cxx
  vtkCrystalMeshSMP.cxx)
set(private_headers
  vtkCrystalMeshMend.h
  vtkCrystalMeshCompression.h
  vtkCrystalMeshLatticeGrid.h
  vtkCrystalMeshOpenVDB.h
  vtkCrystalMeshPhysics.h
  vtkCrystalMeshRedGreen.h
  vtkCrystalMeshSMP.h)

# Solver-format writers (vtkTetMeshWriter and one subclass per format) and
# their private helpers: the boundary faces, exact text output.
list(APPEND classes
  vtkAbaqusMeshWriter
  vtkGmshMeshWriter
  vtkMeditMeshWriter
  vtkTetGenMeshWriter
  vtkTetMeshWriter)
list(APPEND private_sources
  vtkCrystalMeshBoundaryFaces.cxx
  vtkCrystalMeshWriterSupport.cxx)
list(APPEND private_headers
  vtkCrystalMeshBoundaryFaces.h
  vtkCrystalMeshWriterSupport.h)

# The deformation test (paper section 10) and its muscle material, an
# extension of the physics compression's finite elements.
list(APPEND classes
  vtkDeformationTest)
list(APPEND private_sources
  vtkCrystalMeshMuscle.cxx)
list(APPEND private_headers
  vtkCrystalMeshMuscle.h)

vtk_module_add_module(CrystalMesh::Filters
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(CrystalMesh::Filters
  PRIVATE OpenVDB::openvdb Eigen3::Eigen TBB::tbb)
