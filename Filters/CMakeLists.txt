set(classes
  vtkBCCLatticeSource
  vtkLabelsToSignedDistance
  vtkLevelSetSampler
  vtkOFFReader
  vtkOpenVDBReader
  vtkSurfaceToSignedDistance
  vtkTetQuality)

# Plain C++ shared by the classes above, not wrapped.
set(private_sources
  vtkCrystalMeshOpenVDB.cxx
  vtkCrystalMeshSMP.cxx)
set(private_headers
  vtkCrystalMeshOpenVDB.h
  vtkCrystalMeshSMP.h)

vtk_module_add_module(CrystalMesh::Filters
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(CrystalMesh::Filters
  PRIVATE OpenVDB::openvdb Eigen3::Eigen TBB::tbb)
