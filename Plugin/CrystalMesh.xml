<ServerManagerConfiguration>
  <ProxyGroup name="filters">

    <!-- ============================================================== -->
    <SourceProxy name="SurfaceToSignedDistance" class="vtkSurfaceToSignedDistance"
                 label="Surface To Signed Distance">
      <Documentation short_help="Closed surface to a signed distance image."
                     long_help="Samples the exact signed distance to a closed triangle surface (negative inside) on a regular image, with OpenVDB.">
        Samples the exact signed distance to a closed triangle surface on a
        regular image covering its bounds plus Padding voxels: true distances
        in the whole box, negative inside. Copes with self-intersecting
        surfaces. Open surfaces are refused. The output feeds BCC Lattice.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>A closed triangle surface.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Dimension" command="SetDimension" number_of_elements="1" default_values="128">
        <IntRangeDomain name="range" min="8" max="1024"/>
        <Documentation>Voxels along the longest side of the surface's bounds (used when Voxel Size is 0).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="VoxelSize" command="SetVoxelSize" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Voxel size in world units; 0 means use Dimension.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Padding" command="SetPadding" number_of_elements="1" default_values="6" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="64"/>
        <Documentation>Voxels added around the bounds on every side.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="OutputArrayName" command="SetOutputArrayName" number_of_elements="1" default_values="SignedDistance" panel_visibility="advanced">
        <Documentation>Name of the output signed distance array.</Documentation>
      </StringVectorProperty>
      <PropertyGroup label="Resolution">
        <Property name="Dimension"/>
        <Property name="VoxelSize"/>
        <Property name="Padding"/>
      </PropertyGroup>
      <PropertyGroup label="Output">
        <Property name="OutputArrayName"/>
      </PropertyGroup>
      <Hints><ShowInMenu category="CrystalMesh"/></Hints>
    </SourceProxy>

    <!-- ============================================================== -->
    <SourceProxy name="LabelsToSignedDistance" class="vtkLabelsToSignedDistance"
                 label="Labels To Signed Distance">
      <Documentation short_help="Label or mask image to a signed distance image."
                     long_help="Selects one label (or a threshold) of a segmented image and turns it into a smooth signed distance image.">
        Selects the voxels equal to Label Value (or at least Threshold),
        smooths the mask, extracts its 0.5 isosurface and samples the exact
        signed distance to it (negative inside) on a regular image.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"/>
        <Documentation>A label or mask image.</Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars" label="Labels" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2" animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array that holds the labels.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Label"/>
          <Entry value="1" text="Threshold"/>
        </EnumerationDomain>
        <Documentation>Label: inside is Label Value. Threshold: inside is at least Threshold.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LabelValue" command="SetLabelValue" number_of_elements="1" default_values="1">
        <ArrayRangeDomain name="range" default_mode="max">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
            <Property name="SelectInputScalars" function="ArraySelection"/>
          </RequiredProperties>
        </ArrayRangeDomain>
        <Documentation>The label of the shape (Mode = Label). Defaults to the largest label of the image (255, the liver, in Data/liver.mha; 1 in a 0/1 mask).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode" value="0"/></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Threshold" command="SetThreshold" number_of_elements="1" default_values="0.5">
        <ArrayRangeDomain name="range" default_mode="mid">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
            <Property name="SelectInputScalars" function="ArraySelection"/>
          </RequiredProperties>
        </ArrayRangeDomain>
        <Documentation>Voxels at least this value are inside (Mode = Threshold). Defaults to the middle of the image's range (0.5 in a 0/1 mask).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode" value="1"/></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SmoothingSigma" command="SetSmoothingSigma" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="5"/>
        <Documentation>Gaussian standard deviation, in input voxels, applied to the mask before its surface is taken.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="VoxelSize" command="SetVoxelSize" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Output voxel size; 0 means the input's smallest spacing.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Padding" command="SetPadding" number_of_elements="1" default_values="6" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="64"/>
        <Documentation>Voxels added around the shape on every side.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Shape">
        <Property name="SelectInputScalars"/>
        <Property name="Mode"/>
        <Property name="LabelValue"/>
        <Property name="Threshold"/>
      </PropertyGroup>
      <PropertyGroup label="Smoothing and resolution">
        <Property name="SmoothingSigma"/>
        <Property name="VoxelSize"/>
        <Property name="Padding"/>
      </PropertyGroup>
      <Hints><ShowInMenu category="CrystalMesh"/></Hints>
    </SourceProxy>

    <!-- ============================================================== -->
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
        <Documentation>Coarse cube size H in world units; 0 means use Number Of Cells.</Documentation>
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

    <!-- ============================================================== -->
    <SourceProxy name="RedGreenRefiner" class="vtkRedGreenRefiner" label="Red Green Refiner">
      <Documentation short_help="Refine the BCC lattice red-green near the surface."
                     long_help="Stage 2 of the crystalline mesher: red 1:8 refinement of BCC tets where the criteria ask, green families close the T-junctions.">
        Refines the lattice where the criteria ask: red tets split 1:8 into
        the BCC tets of half the size, the mesh stays graded (no face
        neighbours more than one level apart), and green families (one edge,
        one face or two opposite edges split) close every T-junction. Green
        tets are never refined; their red parent is. Run it again on its own
        output (or a saved .vtu) to refine further. The level set's array is
        SignedDistance, or else its active point scalars.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The lattice (BCC Lattice) or an earlier refinement.</Documentation>
      </InputProperty>
      <InputProperty name="LevelSet" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
        <Documentation>The level set image the lattice was built from.</Documentation>
      </InputProperty>
      <IntVectorProperty name="MaxLevel" command="SetMaxLevel" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" max="8"/>
        <Documentation>Refinement levels below the coarse lattice.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RefineInterface" command="SetRefineInterface" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Refine every tet that contains part of the surface (phi = 0) down to Max Level.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RefineCurvature" command="SetRefineCurvature" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Refine surface tets whose longest edge exceeds Curvature Factor / (|k1| + |k2|).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CurvatureFactor" command="SetCurvatureFactor" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0.01" max="10"/>
        <Documentation>Longest edge allowed, in units of the radius of curvature 1 / (|k1| + |k2|).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RefineCurvature" value="1"/></Hints>
      </DoubleVectorProperty>
      <StringVectorProperty name="IndicatorArrayName" command="SetIndicatorArrayName" number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation>A cell array of the input; cells whose value exceeds Indicator Threshold are refined one level (a-posteriori error estimates).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="IndicatorThreshold" command="SetIndicatorThreshold" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <Documentation>Threshold for the indicator array.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Refinement criteria">
        <Property name="MaxLevel"/>
        <Property name="RefineInterface"/>
        <Property name="RefineCurvature"/>
        <Property name="CurvatureFactor"/>
      </PropertyGroup>
      <PropertyGroup label="Refine from a cell array">
        <Property name="IndicatorArrayName"/>
        <Property name="IndicatorThreshold"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="CrystalMesh"/>
        <RepresentationType view="RenderView" type="Surface With Edges"/>
      </Hints>
    </SourceProxy>

    <!-- ============================================================== -->
    <SourceProxy name="EnvelopedNodeSelector" class="vtkEnvelopedNodeSelector" label="Enveloped Node Selector">
      <Documentation short_help="Select the tets around enveloped nodes: a topology that survives large deformation."
                     long_help="Stage 3 of the crystalline mesher: keeps every tet incident on a node well inside the shape, and repairs the boundary until it is manifold with no tet of four boundary nodes and no interior edge joining two boundary nodes.">
        Keeps every tet incident on an enveloped node (inside the shape, each
        incident edge at least Envelope Fraction inside the surface), so every
        tet has an interior node. Where the lattice under-resolves the shape,
        bad interior edges and edges at non-manifold nodes are bisected
        red-green, then problem nodes are added, until the boundary is a
        manifold, no tet has four boundary nodes and no interior edge joins two
        boundary nodes. Outputs BoundaryNode and the repair figures as field data.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The refined lattice (Red Green Refiner or BCC Lattice).</Documentation>
      </InputProperty>
      <InputProperty name="LevelSet" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
        <Documentation>The level set image the lattice was built from.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="EnvelopeFraction" command="SetEnvelopeFraction" number_of_elements="1" default_values="0.25">
        <DoubleRangeDomain name="range" min="0" max="0.95"/>
        <Documentation>How far inside, as a fraction of each incident edge, a node must lie to be enveloped.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AddDegreeThreeNodes" command="SetAddDegreeThreeNodes" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Also envelop boundary nodes of surface degree three (they make surface angles over 120 degrees).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AddProblemNodes" command="SetAddProblemNodes" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>After the bisection passes, envelop remaining non-manifold nodes and the deeper end of each bad interior edge.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BisectionPasses" command="SetBisectionPasses" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10"/>
        <Documentation>Passes that bisect bad edges red-green before nodes are added instead.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxIterations" command="SetMaxIterations" number_of_elements="1" default_values="20" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>The most selection passes before giving up with an error.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Envelope">
        <Property name="EnvelopeFraction"/>
        <Property name="AddDegreeThreeNodes"/>
      </PropertyGroup>
      <PropertyGroup label="Topology repair">
        <Property name="AddProblemNodes"/>
        <Property name="BisectionPasses"/>
        <Property name="MaxIterations"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="CrystalMesh"/>
        <RepresentationType view="RenderView" type="Surface With Edges"/>
      </Hints>
    </SourceProxy>

    <!-- ============================================================== -->
    <SourceProxy name="BoundaryCompressor" class="vtkBoundaryCompressor" label="Boundary Compressor">
      <Documentation short_help="Compress the candidate mesh onto the surface, optimizing tet quality."
                     long_help="Stage 4 of the crystalline mesher: moves the boundary nodes onto the zero isocontour (or the given surface) in gradual sweeps, each followed by a pattern search that optimizes the quality of every poorly shaped node's tets. No tet is ever inverted.">
        Moves the boundary nodes of the candidate mesh onto the shape: for
        Partial Sweeps sweeps by a third of phi along the mesh normal, then for
        Full Sweeps sweeps all the way. After each move a pattern search
        optimizes the nodes whose tets are poorly shaped (paper section 8,
        with a term against large dihedral angles). With a Surface connected,
        the boundary lands on it exactly. No move inverts a tet.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The candidate mesh (Enveloped Node Selector).</Documentation>
      </InputProperty>
      <InputProperty name="LevelSet" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
        <Documentation>The level set image the candidate mesh was built from.</Documentation>
      </InputProperty>
      <InputProperty name="Surface" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Hints><Optional/></Hints>
        <Documentation>Optional: the closed surface the level set was made from; the boundary is fitted to it exactly.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Optimization"/>
          <Entry value="1" text="None"/>
          <Entry value="2" text="MassSpring"/>
          <Entry value="3" text="FiniteElement"/>
        </EnumerationDomain>
        <Documentation>Optimization: move and optimize (paper section 8). MassSpring, FiniteElement: compress the mesh as an elastic body of springs or of St. Venant-Kirchhoff finite elements (paper section 7). None: keep the candidate mesh.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PartialSweeps" command="SetPartialSweeps" number_of_elements="1" default_values="5">
        <IntRangeDomain name="range" min="0" max="50"/>
        <Documentation>Sweeps that move the boundary a Partial Fraction of phi.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FullSweeps" command="SetFullSweeps" number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="1" max="50"/>
        <Documentation>Sweeps that move the boundary all the way onto the shape.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PartialFraction" command="SetPartialFraction" number_of_elements="1" default_values="0.3333333333" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="1"/>
        <Documentation>The fraction of phi a partial sweep moves the boundary.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SkipFraction" command="SetSkipFraction" number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Optimize only nodes whose worst tet is below worst + this fraction of the way to the BCC tet's quality (1 = every node).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CapWeight" command="SetCapWeight" number_of_elements="1" default_values="0.25" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="2"/>
        <Documentation>Weight of the term against large dihedral angles (0 = the paper's metric).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SoftMinSharpness" command="SetSoftMinSharpness" number_of_elements="1" default_values="20" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Sharpness of the soft minimum over a node's tets (0 = the plain minimum, on whose ridges the search stalls).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PolishSweeps" command="SetPolishSweeps" number_of_elements="1" default_values="4" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>Sweeps after the full ones over the worst tets' neighbourhoods, for the best aspect ratio within Polish Dihedral Range.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PolishDihedralRange" command="SetPolishDihedralRange" number_of_elements="2" default_values="20 133" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Dihedral angles (degrees) the polish sweeps keep tets within while they improve the aspect ratio.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MendAspectRatio" command="SetMendAspectRatio" number_of_elements="1" default_values="4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Tets still above this aspect ratio after the polish get the best edge collapse or 2-3/3-2 flip that improves them and keeps the boundary rules, then more polish (0 = off). The MendCollapses and MendFlips field arrays count them.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxMovesPerNode" command="SetMaxMovesPerNode" number_of_elements="1" default_values="30" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>The most accepted pattern-search moves per node and sweep.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FitTolerance" command="SetFitTolerance" number_of_elements="1" default_values="0.05" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>How far from the shape a boundary node may stay, as a fraction of the finest edge.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="YoungsModulus" command="SetYoungsModulus" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1e-12" max="1e12"/>
        <Documentation>MassSpring, FiniteElement: the material's Young's modulus (only its ratio to Density matters to the mesh).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="2 3"/></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PoissonRatio" command="SetPoissonRatio" number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="0" max="0.49"/>
        <Documentation>MassSpring, FiniteElement: the material's Poisson ratio (the Lame coefficients come from it and Young's modulus).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="2 3"/></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Damping" command="SetDamping" number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="0" max="1000"/>
        <Documentation>MassSpring, FiniteElement: damping proportional to stiffness, in times sound takes to cross the body (1 damps the slowest mode about critically); integrated implicitly.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="2 3"/></Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxSteps" command="SetMaxSteps" number_of_elements="1" default_values="3000">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>MassSpring, FiniteElement: the most time steps; the run stops earlier when the boundary fits and the mesh has settled.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="2 3"/></Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="Density" command="SetDensity" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-12" max="1e12"/>
        <Documentation>MassSpring, FiniteElement: the material's density.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeStepFraction" command="SetTimeStepFraction" number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="1"/>
        <Documentation>MassSpring, FiniteElement: the time step as a fraction of the largest stable explicit one.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ForceStiffness" command="SetForceStiffness" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>MassSpring, FiniteElement: strength of the force boundary conditions, relative to the stiffness of the tets under a boundary node.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ForceSteps" command="SetForceSteps" number_of_elements="1" default_values="200" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="100000"/>
        <Documentation>MassSpring, FiniteElement: the most steps with force boundary conditions before velocity ones (fewer when the boundary stops approaching).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="VelocityRate" command="SetVelocityRate" number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001" max="1"/>
        <Documentation>MassSpring, FiniteElement: the fraction of the remaining distance the velocity boundary conditions close per step.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Sweeps">
        <Property name="Method"/>
        <Property name="PartialSweeps"/>
        <Property name="FullSweeps"/>
        <Property name="PartialFraction"/>
        <Property name="FitTolerance"/>
      </PropertyGroup>
      <PropertyGroup label="Optimization">
        <Property name="SkipFraction"/>
        <Property name="CapWeight"/>
        <Property name="SoftMinSharpness"/>
        <Property name="MaxMovesPerNode"/>
        <Property name="PolishSweeps"/>
        <Property name="PolishDihedralRange"/>
        <Property name="MendAspectRatio"/>
      </PropertyGroup>
      <PropertyGroup label="Physics (MassSpring, FiniteElement)">
        <Property name="YoungsModulus"/>
        <Property name="PoissonRatio"/>
        <Property name="Damping"/>
        <Property name="MaxSteps"/>
        <Property name="Density"/>
        <Property name="TimeStepFraction"/>
        <Property name="ForceStiffness"/>
        <Property name="ForceSteps"/>
        <Property name="VelocityRate"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="CrystalMesh"/>
        <RepresentationType view="RenderView" type="Surface With Edges"/>
      </Hints>
    </SourceProxy>

    <!-- ============================================================== -->
    <SourceProxy name="CrystallineMesher" class="vtkCrystallineMesher" label="Crystalline Mesher">
      <Documentation short_help="Mesh a surface or a level set with well-shaped tetrahedra for large deformation."
                     long_help="The whole CrystalMesh pipeline (Molino, Bridson, Teran, Fedkiw 2003) in one filter: BCC lattice, red-green refinement near the surface, topology selection, and compression onto the surface by optimization.">
        Meshes the inside of a closed surface or a level set image: a BCC
        lattice of Number Of Cells cubes along the longest side, refined Levels
        times red-green near the surface, the tets around enveloped nodes
        selected for a robust topology, and the boundary compressed onto the
        shape by optimization. Apply it straight to a loaded surface such as
        Data/bunny.ply. The mesh shows as Surface With Edges coloured by
        AspectRatio; the Information panel's field data give the mesh-wide
        figures (MeshTets, MeshMinDihedralAngle, MeshMaxDihedralAngle,
        MeshMaxAspectRatio, ...) and the record of every stage (Stage*).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1" optional="1"/>
        <Documentation>A closed triangle surface, or a level set image (signed distance, negative inside).</Documentation>
      </InputProperty>
      <InputProperty name="Surface" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Hints><Optional/></Hints>
        <Documentation>Optional, for a level set input: the surface it was made from, fitted exactly.</Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars" label="Signed Distance" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2" animateable="0" panel_visibility="advanced">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>For a level set input: the signed distance point array.</Documentation>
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
        <DoubleRangeDomain name="range" min="1e-12" max="1e12"/>
        <Documentation>MassSpring, FiniteElement: the material's Young's modulus (only its ratio to Density matters to the mesh).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="CompressionMethod" values="2 3"/></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PoissonRatio" command="SetPoissonRatio" number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="0" max="0.49"/>
        <Documentation>MassSpring, FiniteElement: the material's Poisson ratio (the Lame coefficients come from it and Young's modulus).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="CompressionMethod" values="2 3"/></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Damping" command="SetDamping" number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="0" max="1000"/>
        <Documentation>MassSpring, FiniteElement: damping proportional to stiffness, in times sound takes to cross the body (1 damps the slowest mode about critically); integrated implicitly.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="CompressionMethod" values="2 3"/></Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxSteps" command="SetMaxSteps" number_of_elements="1" default_values="3000">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>MassSpring, FiniteElement: the most time steps; the run stops earlier when the boundary fits and the mesh has settled.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="CompressionMethod" values="2 3"/></Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="MendAspectRatio" command="SetMendAspectRatio" number_of_elements="1" default_values="4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Optimization: tets still above this aspect ratio after the polish get the best edge collapse or 2-3/3-2 flip that improves them and keeps the boundary rules (0 = off).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="CompressionMethod" values="0"/></Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="CellSize" command="SetCellSize" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Coarse cube size in world units; overrides Number Of Cells when positive.</Documentation>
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
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation>Level-set voxels along the longest side of a surface input (0 = 2 per finest cube, 64 to 384).</Documentation>
      </IntVectorProperty>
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
        <Property name="MendAspectRatio"/>
      </PropertyGroup>
      <PropertyGroup label="Level set">
        <Property name="SelectInputScalars"/>
        <Property name="Voxels"/>
      </PropertyGroup>
      <PropertyGroup label="Stages">
        <Property name="LastStage"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="CrystalMesh"/>
        <RepresentationType view="RenderView" type="Surface With Edges"/>
      </Hints>
    </SourceProxy>

    <!-- ============================================================== -->
    <SourceProxy name="DeformationTest" class="vtkDeformationTest" label="Deformation Test">
      <Documentation short_help="Simulate a large deformation of a tet mesh and chart its quality per frame (paper section 10, figure 11)."
                     long_help="Makes the mesh a body of a transversely isotropic, quasi-incompressible muscle material (after Weiss et al. 1996) and contracts it isometrically, compresses it along its axis or twists it, with the physics compression's integrator. Port 0 is the deformed mesh over time, with the quality arrays; port 1 a table of each frame's worst quality, for a line chart.">
        Tests a tet mesh under large deformation before a simulation does. The
        material: volume term (K/2)(ln J)^2, Mooney-Rivlin matrix on the
        isochoric invariants, fibre term with a passive exponential and an
        active part following the standard force-length curve. Fibres follow
        Fibre Array Name or the mesh's principal axis; nodes within End
        Fraction of each end along the axis are held. Contraction holds both
        ends and raises the activation 0 to 1 to 0; Compression pushes one end
        along the axis to Compression Strain; Twist turns one end by Twist
        Angle. The simulation runs once and is cached: playing the animation
        only picks frames. Port 1's table has per frame Time, MaxAspectRatio,
        MinDihedralAngle, MaxDihedralAngle, InvertedTets and
        RelativeMaxAspectChange (show it in a Line Chart View against Time).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>A tetrahedral mesh (the Crystalline Mesher's output).</Documentation>
      </InputProperty>
      <OutputPort name="Frames" index="0"/>
      <OutputPort name="Quality Table" index="1"/>
      <IntVectorProperty name="Scenario" command="SetScenario" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Contraction"/>
          <Entry value="1" text="Compression"/>
          <Entry value="2" text="Twist"/>
        </EnumerationDomain>
        <Documentation>Contraction: both ends held, activation 0 to 1 to 0. Compression: one end held, the other moved along the axis. Twist: one end held, the other rotated about the axis.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfFrames" command="SetNumberOfFrames" number_of_elements="1" default_values="21">
        <IntRangeDomain name="range" min="2" max="1000"/>
        <Documentation>Frames including the rest state (frame 0).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="StepsPerFrame" command="SetStepsPerFrame" number_of_elements="1" default_values="40">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>Integrator steps between frames: more is closer to a static solve (and slower). At least: Compression and Twist take more when the moved end would travel over 5% of the shortest edge in a step.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Duration" command="SetDuration" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1e-12" max="1000000000000.0"/>
        <Documentation>The time of the last frame (the scenario's time: the load follows it, the mechanics runs in its own pseudo-time).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CompressionStrain" command="SetCompressionStrain" number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="-0.99" max="0.99"/>
        <Documentation>Compression: strain along the axis at the end (negative stretches).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TwistAngle" command="SetTwistAngle" number_of_elements="1" default_values="90">
        <DoubleRangeDomain name="range" min="-3600" max="3600"/>
        <Documentation>Twist: the angle (degrees) of the turned end at the end.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EndFraction" command="SetEndFraction" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0.001" max="0.49"/>
        <Documentation>Held nodes: those within this fraction of the length from each end along the axis.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="FibreArrayName" command="SetFibreArrayName" number_of_elements="1" default_values="">
        <Documentation>A cell or point vector array of fibre directions; empty: the mesh's principal axis.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="TendonArrayName" command="SetTendonArrayName" number_of_elements="1" default_values="Tendon" panel_visibility="advanced">
        <Documentation>A cell array: non-zero cells are tendon (never active, Tendon Stiffness times stiffer). Absent: all muscle.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="MaxActiveStress" command="SetMaxActiveStress" number_of_elements="1" default_values="10000.0">
        <DoubleRangeDomain name="range" min="0" max="1000000000000.0"/>
        <Documentation>Contraction: the peak active fibre stress (at activation 1 and the optimal fibre stretch).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MatrixC1" command="SetMatrixC1" number_of_elements="1" default_values="1000">
        <DoubleRangeDomain name="range" min="0" max="1000000000000.0"/>
        <Documentation>Mooney-Rivlin C1 of the matrix (the small-strain shear modulus is 2 (C1 + C2)).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MatrixC2" command="SetMatrixC2" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1000000000000.0"/>
        <Documentation>Mooney-Rivlin C2 of the matrix (0: neo-Hookean).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BulkModulus" command="SetBulkModulus" number_of_elements="1" default_values="100000.0">
        <DoubleRangeDomain name="range" min="1e-12" max="1000000000000000.0"/>
        <Documentation>K of the volume term (K/2)(ln J)^2: 50 times the shear modulus keeps the volume within 1%.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FibreC3" command="SetFibreC3" number_of_elements="1" default_values="50" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1000000000000.0"/>
        <Documentation>Passive fibre stress scale C3 of C3 (exp(C4 (l - 1)) - 1).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FibreC4" command="SetFibreC4" number_of_elements="1" default_values="10" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Passive fibre exponent C4.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="OptimalFibreStretch" command="SetOptimalFibreStretch" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="100"/>
        <Documentation>The fibre stretch of peak active force.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TendonStiffness" command="SetTendonStiffness" number_of_elements="1" default_values="10" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-06" max="1000000.0"/>
        <Documentation>Tendon cells: matrix and passive fibre this many times stiffer.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Density" command="SetDensity" number_of_elements="1" default_values="1000" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-12" max="1000000000000.0"/>
        <Documentation>The material's density.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Damping" command="SetDamping" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Damping, in times a shear wave takes to cross the body (1 damps the slowest mode about critically); integrated implicitly.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeStepFraction" command="SetTimeStepFraction" number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="1"/>
        <Documentation>The time step as a fraction of the largest stable explicit one.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1">
        <TimeStepsInformationHelper/>
        <Documentation>The frames' times.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Scenario">
        <Property name="Scenario"/>
        <Property name="NumberOfFrames"/>
        <Property name="StepsPerFrame"/>
        <Property name="Duration"/>
        <Property name="CompressionStrain"/>
        <Property name="TwistAngle"/>
        <Property name="EndFraction"/>
        <Property name="TimestepValues"/>
      </PropertyGroup>
      <PropertyGroup label="Fibres and tendons">
        <Property name="FibreArrayName"/>
        <Property name="TendonArrayName"/>
      </PropertyGroup>
      <PropertyGroup label="Material">
        <Property name="MaxActiveStress"/>
        <Property name="MatrixC1"/>
        <Property name="MatrixC2"/>
        <Property name="BulkModulus"/>
        <Property name="FibreC3"/>
        <Property name="FibreC4"/>
        <Property name="OptimalFibreStretch"/>
        <Property name="TendonStiffness"/>
        <Property name="Density"/>
      </PropertyGroup>
      <PropertyGroup label="Integrator">
        <Property name="Damping"/>
        <Property name="TimeStepFraction"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="CrystalMesh"/>
        <RepresentationType view="RenderView" type="Surface With Edges" port="0"/>
        <View type="XYChartView" port="1"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="sources">

    <!-- ============================================================== -->
    <SourceProxy name="OpenVDBReader" class="vtkOpenVDBReader" label="OpenVDB Level Set Reader">
      <Documentation short_help="Read a .vdb FloatGrid level set as a signed distance image."
                     long_help="Reads a float level-set grid from an OpenVDB file; outside the narrow band the exact distance to its zero isosurface is filled in.">
        Reads a FloatGrid level set from a .vdb file as a signed distance
        image. Outside the grid's narrow band the exact distance to its zero
        isosurface is computed, so every voxel holds a distance.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The .vdb file.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="GridName" command="SetGridName" number_of_elements="1" default_values="">
        <Documentation>The grid to read; empty means the first float grid.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Padding" command="SetPadding" number_of_elements="1" default_values="6" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="64"/>
        <Documentation>Voxels added around the band on every side.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="vdb" file_description="OpenVDB Level Set"/>
      </Hints>
    </SourceProxy>

    <!-- ============================================================== -->
    <SourceProxy name="OFFReader" class="vtkOFFReader" label="OFF Surface Reader">
      <Documentation short_help="Read an Object File Format (.off) surface."
                     long_help="Reads the vertices and polygons of an .off file.">
        Reads the vertices and polygons of an Object File Format (.off) surface.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The .off file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="off" file_description="Object File Format surface"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <!-- Solver-format writers (File > Save Data): each writes the tets and the
       boundary faces with their nodes as a set or tagged surface. -->
  <ProxyGroup name="writers">
    <!-- ============================================================== -->
    <WriterProxy name="GmshMeshWriter" class="vtkGmshMeshWriter" label="Gmsh Mesh Writer">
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

    <!-- ============================================================== -->
    <WriterProxy name="MeditMeshWriter" class="vtkMeditMeshWriter" label="Medit Mesh Writer">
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

    <!-- ============================================================== -->
    <WriterProxy name="TetGenMeshWriter" class="vtkTetGenMeshWriter" label="TetGen Mesh Writer">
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

    <!-- ============================================================== -->
    <WriterProxy name="AbaqusMeshWriter" class="vtkAbaqusMeshWriter" label="Abaqus Mesh Writer">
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
