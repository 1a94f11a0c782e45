paraview_add_plugin(CrystalMesh
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES CrystalMesh::Filters
  SERVER_MANAGER_XML CrystalMesh.xml)
