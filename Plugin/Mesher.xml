<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- The whole pipeline in one filter (Filters/vtkCrystallineMesher). -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="CrystallineMesher" class="vtkCrystallineMesher" label="Crystalline Mesher">
      <Documentation short_help="Mesh a surface or a level set with well-shaped tetrahedra for large deformation."
                     long_help="The whole CrystalMesh pipeline (Molino, Bridson, Teran, Fedkiw 2003) in one filter: BCC lattice, red-green refinement near the surface, topology selection, and compression onto the surface by optimization.">
        Meshes the inside of a surface (closed, or open, holed, overlapping:
        the winding number says what is inside) or a level set image: a BCC
        lattice of Number Of Cells cubes along the longest side, refined Levels
        times red-green near the surface, the tets around enveloped nodes
        selected for a robust topology, and the boundary compressed onto the
        shape by optimization. Apply it straight to a loaded surface such as
        Data/bunny.ply, or to a label image such as Data/liver.mha (an image
        with no negative values): every label but 0 is then a material of one
        conforming mesh, coloured by the cell array Material (Labels To Signed
        Distance gives the choice of labels). The mesh shows as Surface With Edges coloured by
        AspectRatio. Its second output, Quality Summary, is a table of the
        mesh-wide figures (tets, points, inverted tets, dihedral angles,
        aspect ratios, boundary fit, seconds) that opens in a spreadsheet
        view; the mesh's field data keep the same figures (MeshTets,
        MeshMinDihedralAngle, ...) and the record of every stage (Stage*).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
          <DataType value="vtkImageData"/>
          <DataType value="vtkCompositeDataSet"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1" optional="1"/>
        <Documentation>A triangle surface (closed or not), a multiblock of surfaces (Group Datasets: one material each, the later winning where they overlap), a level set image (signed distance, negative inside), or a label image (its labels besides 0 are the materials).</Documentation>
      </InputProperty>
      <InputProperty name="Surface" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Hints><Optional/></Hints>
        <Documentation>Optional, for a level set input: the surface it was made from, fitted exactly.</Documentation>
      </InputProperty>
      <OutputPort name="Mesh" index="0"/>
      <OutputPort name="Quality Summary" index="1"/>
      <StringVectorProperty name="SelectInputScalars" label="Signed Distance" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2" animateable="0" panel_visibility="advanced">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>For an image input: the signed distance point array (or the labels of a label image).</Documentation>
        <!-- A surface input has no arrays to pick: show this for images only. -->
        <Hints><PropertyWidgetDecorator type="InputDataTypeDecorator" name="vtkImageData" mode="visibility"/></Hints>
      </StringVectorProperty>
      <IntVectorProperty name="NumberOfCells" command="SetNumberOfCells" number_of_elements="1" default_values="16">
        <IntRangeDomain name="range" min="1" max="256"/>
        <Documentation>Coarse lattice cubes along the longest side of the shape.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Levels" command="SetLevels" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0" max="8"/>
        <Documentation>Red-green refinement levels near the surface (each halves the edge there).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RefinementCriterion" command="SetRefinementCriterion" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Interface"/>
          <Entry value="1" text="Curvature"/>
        </EnumerationDomain>
        <Documentation>Interface: refine every tet the surface crosses, to Levels. Curvature: only where the longest edge exceeds Curvature Factor / (|k1| + |k2|).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CurvatureFactor" command="SetCurvatureFactor" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0.01" max="10"/>
        <Documentation>Longest edge allowed, in units of the radius of curvature.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RefinementCriterion" value="1"/></Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="CompressionMethod" command="SetCompressionMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Optimization"/>
          <Entry value="1" text="None"/>
          <Entry value="2" text="MassSpring"/>
          <Entry value="3" text="FiniteElement"/>
        </EnumerationDomain>
        <Documentation>Optimization: fit the boundary to the shape, optimizing quality. MassSpring, FiniteElement: compress the mesh as an elastic body (paper section 7). None: the candidate mesh.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="YoungsModulus" command="SetYoungsModulus" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1e-12"/>
        <Documentation>MassSpring, FiniteElement: the material's Young's modulus (only its ratio to Density matters to the mesh).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="CompressionMethod" values="2 3"/></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PoissonRatio" command="SetPoissonRatio" number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="0" max="0.49"/>
        <Documentation>MassSpring, FiniteElement: the material's Poisson ratio (the Lame coefficients come from it and Young's modulus).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="CompressionMethod" values="2 3"/></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Damping" command="SetDamping" number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="0" max="3"/>
        <Documentation>MassSpring, FiniteElement: damping proportional to stiffness, in times sound takes to cross the body (1 damps the slowest mode about critically); integrated implicitly.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="CompressionMethod" values="2 3"/></Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxSteps" command="SetMaxSteps" number_of_elements="1" default_values="3000">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>MassSpring, FiniteElement: the most time steps; the run stops earlier when the boundary fits and the mesh has settled.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="CompressionMethod" values="2 3"/></Hints>
      </IntVectorProperty>
      <IntVectorProperty name="FinalPolish" command="SetFinalPolish" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>MassSpring, FiniteElement: then the Optimization method's polish, mend and relax on the tets still below Mend Quality (the physics stops where its forces balance, which can leave a few bad tets). Off keeps the pure physics result.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="CompressionMethod" values="2 3"/></Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="PolishQuality" command="SetPolishQuality" number_of_elements="1" default_values="0.45" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Optimization: the polish searches around the tets below this shape quality (1 is the lattice's tet, 0 a flat one; 0 = the worst quarter of the quality range).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="CompressionMethod" values="0"/></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MendQuality" command="SetMendQuality" number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Optimization: tets still below this shape quality after the polish (1 is the lattice's tet, 0 a flat one) get the best edge collapse, 2-3 flip or edge removal that improves them and keeps the boundary rules (0 = off).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="CompressionMethod" values="0"/></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RelaxDistance" command="SetRelaxDistance" number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="2"/>
        <Documentation>Optimization, when the shape is the level set's zero (a label image, a .vdb, a surface the winding number signed): then the boundary of tets still below Mend Quality may stand off the shape by up to this many finest lattice edges where that improves them (sharp concave creases, slits finer than the lattice); a node the fit left farther off may keep its distance. 0 keeps the boundary on the shape. The fit figures say how far it ended.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="CompressionMethod" values="0"/></Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="CellSize" command="SetCellSize" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>0 = automatic (the default): the size comes from Number Of Cells. Otherwise the coarse cube size in world units.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EnvelopeFraction" command="SetEnvelopeFraction" number_of_elements="1" default_values="0.25" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.95"/>
        <Documentation>How far inside, as a fraction of each incident edge, a node must lie to be kept as interior.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PartialSweeps" command="SetPartialSweeps" number_of_elements="1" default_values="5" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="50"/>
        <Documentation>Compression sweeps that move the boundary a third of the way.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FullSweeps" command="SetFullSweeps" number_of_elements="1" default_values="8" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="50"/>
        <Documentation>Compression sweeps that move the boundary all the way.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Voxels" command="SetVoxels" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>0 = automatic (the default): 2 voxels per finest cube, 64 to 384. Otherwise the level-set voxels along the longest side of a surface input.</Documentation>
        <Hints><PropertyWidgetDecorator type="InputDataTypeDecorator" name="vtkPolyData" mode="visibility"/></Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="MemoryLimit" command="SetMemoryLimit" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Bytes the whole run may hold at its peak; 0 = 80% of physical memory (the default). A run that would need more is refused before its big stages allocate, with the NumberOfCells or Levels that would fit.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="LastStage" command="SetLastStage" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Lattice"/>
          <Entry value="1" text="Refine"/>
          <Entry value="2" text="Select"/>
          <Entry value="3" text="Compress"/>
        </EnumerationDomain>
        <Documentation>Stop after this stage, to inspect the pipeline.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Lattice and refinement">
        <Property name="NumberOfCells"/>
        <Property name="CellSize"/>
        <Property name="Levels"/>
        <Property name="RefinementCriterion"/>
        <Property name="CurvatureFactor"/>
      </PropertyGroup>
      <PropertyGroup label="Selection and compression">
        <Property name="EnvelopeFraction"/>
        <Property name="CompressionMethod"/>
        <Property name="PartialSweeps"/>
        <Property name="FullSweeps"/>
        <Property name="YoungsModulus"/>
        <Property name="PoissonRatio"/>
        <Property name="Damping"/>
        <Property name="MaxSteps"/>
        <Property name="FinalPolish"/>
        <Property name="PolishQuality"/>
        <Property name="MendQuality"/>
        <Property name="RelaxDistance"/>
      </PropertyGroup>
      <PropertyGroup label="Level set">
        <Property name="SelectInputScalars"/>
        <Property name="Voxels"/>
        <Property name="MemoryLimit"/>
      </PropertyGroup>
      <PropertyGroup label="Stages">
        <Property name="LastStage"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="CrystalMesh"/>
        <RepresentationType view="RenderView" type="Surface With Edges" port="0"/>
        <View type="SpreadSheetView" port="1"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
