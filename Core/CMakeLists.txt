# SPDX-License-Identifier: BSD-3-Clause
# CrystalMesh::Core: the algorithm in plain C++, one folder per stage. It uses
# VTK only for vtkIdType and vtkSMPTools; Eigen for small dense algebra and
# conjugate gradients, OpenVDB for distance fields. Not wrapped: the VTK
# modules (Filters, IO, Simulation) are its users.
set(sources
  Common/Memory.cxx
  Common/MeshFaces.cxx
  Common/TetQuality.cxx
  Common/Threads.cxx
  LevelSet/DistanceField.cxx
  LevelSet/LevelSetGrid.cxx
  LevelSet/SurfaceAnalysis.cxx
  LevelSet/VDBFile.cxx
  LevelSet/WindingNumber.cxx
  Lattice/Lattice.cxx
  Lattice/LatticeMesh.cxx
  Lattice/RedGreen.cxx
  Lattice/Refinement.cxx
  Selection/Selection.cxx
  Selection/Materials.cxx
  Selection/Topology.cxx
  Compression/Compress.cxx
  Compression/CompressionMesh.cxx
  Compression/Mend.cxx
  Compression/NodeSearch.cxx
  Compression/Optimizer.cxx
  Compression/QualityMetric.cxx
  Compression/SurfaceProjector.cxx
  Compression/TargetShape.cxx
  Physics/DeformableModel.cxx
  Physics/DeformationSimulation.cxx
  Physics/FiniteElementModel.cxx
  Physics/Integrator.cxx
  Physics/MassSpringModel.cxx
  Physics/Muscle.cxx
  Physics/PhysicsCompression.cxx)
set(headers
  Settings.h
  Common/Adjacency.h
  Common/Geometry.h
  Common/Memory.h
  Common/MeshFaces.h
  Common/Progress.h
  Common/TetQuality.h
  Common/Threads.h
  LevelSet/DistanceField.h
  LevelSet/LevelSetGrid.h
  LevelSet/MaterialLevelSets.h
  LevelSet/SurfaceAnalysis.h
  LevelSet/VDBFile.h
  LevelSet/WindingNumber.h
  Lattice/Lattice.h
  Lattice/LatticeMesh.h
  Lattice/RedGreen.h
  Lattice/Refinement.h
  Selection/Selection.h
  Selection/Materials.h
  Selection/Topology.h
  Compression/Compress.h
  Compression/CompressionMesh.h
  Compression/CompressionReport.h
  Compression/Mend.h
  Compression/NodeSearch.h
  Compression/Optimizer.h
  Compression/QualityMetric.h
  Compression/SurfaceProjector.h
  Compression/TargetShape.h
  Physics/DeformableModel.h
  Physics/DeformationSimulation.h
  Physics/Integrator.h
  Physics/Muscle.h
  Physics/PhysicsCompression.h)

vtk_module_add_module(CrystalMesh::Core
  HEADER_DIRECTORIES
  SOURCES ${sources}
  HEADERS ${headers})
vtk_module_link(CrystalMesh::Core
  PUBLIC Eigen3::Eigen
  PRIVATE OpenVDB::openvdb TBB::tbb)
crystalmesh_warnings(CrystalMesh::Core)
# No errno from the math functions: sqrt then compiles to one instruction
# that the quality metric's hot loops can inline, with the same results
# (nothing here reads errno).
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  vtk_module_compile_options(CrystalMesh::Core PRIVATE -fno-math-errno)
endif ()
