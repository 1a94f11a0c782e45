<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- Stage 3: the enveloped-node selection (Filters/vtkEnvelopedNodeSelector). -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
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
        <IntRangeDomain name="range" min="1" max="100"/>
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
  </ProxyGroup>
</ServerManagerConfiguration>
