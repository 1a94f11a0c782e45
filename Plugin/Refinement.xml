<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- Stage 2: red-green refinement (Filters/vtkRedGreenRefiner). -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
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
  </ProxyGroup>
</ServerManagerConfiguration>
