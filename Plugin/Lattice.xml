<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- Stage 1: the coarse BCC lattice (Filters/vtkBCCLatticeSource). -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="BCCLattice" class="vtkBCCLatticeSource" label="BCC Lattice">
      <Documentation short_help="Tile a level set's box with body-centred cubic tetrahedra."
                     long_help="Stage 1 of the crystalline mesher: the coarse BCC lattice over the shape, after the conservative discard.">
        Tiles the bounds of the shape (phi &lt;= 0) grown by one cube with the
        body-centred cubic lattice: every tet is congruent (dihedral angles 60
        and 90 degrees, aspect ratio sqrt 2). Tets whose four nodes all lie
        farther outside than the longest edge are discarded. Carries
        LatticeCoordinates, RefinementLevel, RedGreen and quality arrays.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"/>
        <Documentation>A level set image: signed distance, negative inside.</Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars" label="Signed Distance" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2" animateable="0"
                           >
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>The signed distance point array.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="NumberOfCells" command="SetNumberOfCells" number_of_elements="1" default_values="16">
        <IntRangeDomain name="range" min="1" max="256"/>
        <Documentation>Coarse cubes along the longest side of the shape (used when Cell Size is 0).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CellSize" command="SetCellSize" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>0 = automatic (the default): the size comes from Number Of Cells. Otherwise the coarse cube size H in world units.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Discard" command="SetDiscard" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Remove tets that certainly lie outside the shape (all four phi above the longest edge).</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Lattice">
        <Property name="SelectInputScalars"/>
        <Property name="NumberOfCells"/>
        <Property name="CellSize"/>
        <Property name="Discard"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="CrystalMesh"/>
        <RepresentationType view="RenderView" type="Surface With Edges"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
