<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- Solver-format writers (File > Save Data): each writes the tets and the boundary faces with their nodes as a set or a tagged surface, through vtkTetMeshFileWriter, which picks the format by the file's extension (IO/vtkTetMeshWriterFactory). -->
<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <WriterProxy name="GmshMeshWriter" class="vtkTetMeshFileWriter" label="Gmsh Mesh Writer">
      <Documentation short_help="Write a tet mesh as Gmsh 4.1 ASCII (.msh) with physical groups volume and boundary."
                     long_help="Tets in physical group volume, the boundary triangles (outward) in physical group boundary on a surface entity; boundary nodes classified on it.">
        Writes the tets and the boundary triangles (the faces of exactly one
        tet, wound outward) as a Gmsh 4.1 ASCII mesh: physical group "volume"
        (dimension 3) holds the tets, physical group "boundary" (dimension 2)
        the triangles, and the boundary nodes are classified on the boundary
        surface. VTK_TETRA cells only.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>The tet mesh to write.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The file to write.</Documentation>
      </StringVectorProperty>
      <Hints>
        <Property name="Input" show="0"/>
        <Property name="FileName" show="0"/>
        <WriterFactory extensions="msh" file_description="Gmsh mesh 4.1"/>
      </Hints>
    </WriterProxy>

    <WriterProxy name="MeditMeshWriter" class="vtkTetMeshFileWriter" label="Medit Mesh Writer">
      <Documentation short_help="Write a tet mesh as a Medit (.mesh) file with the boundary triangles tagged."
                     long_help="Vertices, Triangles and Tetrahedra in Medit ASCII; the boundary triangles (outward) and boundary vertices carry reference 1.">
        Writes Vertices, Triangles and Tetrahedra in Medit ASCII
        (MeshVersionFormatted 2): tetrahedra with reference 1, the boundary
        triangles (wound outward) with reference 1, vertices with reference 1
        on the boundary and 0 inside. VTK_TETRA cells only.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>The tet mesh to write.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The file to write.</Documentation>
      </StringVectorProperty>
      <Hints>
        <Property name="Input" show="0"/>
        <Property name="FileName" show="0"/>
        <WriterFactory extensions="mesh" file_description="Medit mesh"/>
      </Hints>
    </WriterProxy>

    <WriterProxy name="TetGenMeshWriter" class="vtkTetMeshFileWriter" label="TetGen Mesh Writer">
      <Documentation short_help="Write a tet mesh as TetGen .node, .ele and .face files with boundary markers."
                     long_help="Points with boundary markers in .node, the tets in .ele, the boundary triangles (outward) with marker 1 in .face.">
        Writes NAME.node (points with boundary marker 1 on the boundary, 0
        inside), NAME.ele (the tets) and NAME.face (the boundary triangles,
        wound outward, marker 1) beside each other. VTK_TETRA cells only.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>The tet mesh to write.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The file to write.</Documentation>
      </StringVectorProperty>
      <Hints>
        <Property name="Input" show="0"/>
        <Property name="FileName" show="0"/>
        <WriterFactory extensions="node" file_description="TetGen mesh (.node/.ele/.face)"/>
      </Hints>
    </WriterProxy>

    <WriterProxy name="AbaqusMeshWriter" class="vtkTetMeshFileWriter" label="Abaqus Mesh Writer">
      <Documentation short_help="Write a tet mesh as an Abaqus input file (.inp) with a boundary surface."
                     long_help="C3D4 elements in element set Volume, node set BoundaryNodes, and the element-based surface Boundary made of the boundary faces (S1 to S4).">
        Writes *NODE, *ELEMENT TYPE=C3D4 (element set Volume), node set
        BoundaryNodes and the element-based surface Boundary (element sets
        Boundary_S1..Boundary_S4 with the C3D4 face numbers of the boundary
        faces), ready for *INCLUDE in a model. VTK_TETRA cells only.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>The tet mesh to write.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The file to write.</Documentation>
      </StringVectorProperty>
      <Hints>
        <Property name="Input" show="0"/>
        <Property name="FileName" show="0"/>
        <WriterFactory extensions="inp" file_description="Abaqus input (C3D4 mesh)"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
