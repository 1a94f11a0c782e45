<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- Stage 4: compression onto the shape (Filters/vtkBoundaryCompressor). -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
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
      <DoubleVectorProperty name="PartialFraction" command="SetPartialFraction" number_of_elements="1" default_values="0.33333333333333331" panel_visibility="advanced">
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
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Sharpness of the soft minimum over a node's tets (0 = the plain minimum, on whose ridges the search stalls).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PolishSweeps" command="SetPolishSweeps" number_of_elements="1" default_values="4" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="20"/>
        <Documentation>Sweeps after the full ones over the neighbourhoods of the tets below Polish Quality, for the best shape quality (short altitudes, uneven edges and both dihedral extremes score low; 1 is the lattice's tet).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PolishQuality" command="SetPolishQuality" number_of_elements="1" default_values="0.45" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>The polish searches around the tets below this shape quality (1 is the lattice's tet, 0 a flat one; 0 = the worst quarter of the quality range). The polish and the mend leave alone the tets still as good as in the candidate mesh.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MendQuality" command="SetMendQuality" number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Tets still below this shape quality after the polish (1 is the lattice's tet, 0 a flat one) get the best edge collapse, 2-3 flip or edge removal that improves them and keeps the boundary rules, then more polish (0 = off). The MendCollapses and MendFlips field arrays count them.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RelaxDistance" command="SetRelaxDistance" number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="2"/>
        <Documentation>Optimization, when the shape is the level set's zero (no surface to fit): then the boundary of tets still below Mend Quality may stand off the shape by up to this many finest lattice edges where that improves them (sharp concave creases, slits finer than the lattice); a node the fit left farther off may keep its distance. 0 keeps the boundary on the shape. The fit figures say how far it ended.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxMovesPerNode" command="SetMaxMovesPerNode" number_of_elements="1" default_values="30" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100"/>
        <Documentation>The most accepted pattern-search moves per node and sweep.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FitTolerance" command="SetFitTolerance" number_of_elements="1" default_values="0.05" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>How far from the shape a boundary node may stay, as a fraction of the finest edge.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="YoungsModulus" command="SetYoungsModulus" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1e-12"/>
        <Documentation>MassSpring, FiniteElement: the material's Young's modulus (only its ratio to Density matters to the mesh).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="2 3"/></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PoissonRatio" command="SetPoissonRatio" number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="0" max="0.49"/>
        <Documentation>MassSpring, FiniteElement: the material's Poisson ratio (the Lame coefficients come from it and Young's modulus).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="2 3"/></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Damping" command="SetDamping" number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="0" max="3"/>
        <Documentation>MassSpring, FiniteElement: damping proportional to stiffness, in times sound takes to cross the body (1 damps the slowest mode about critically); integrated implicitly.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="2 3"/></Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxSteps" command="SetMaxSteps" number_of_elements="1" default_values="3000">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>MassSpring, FiniteElement: the most time steps; the run stops earlier when the boundary fits and the mesh has settled.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="2 3"/></Hints>
      </IntVectorProperty>
      <IntVectorProperty name="FinalPolish" command="SetFinalPolish" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>MassSpring, FiniteElement: then the Optimization method's polish, mend and relax on the tets still below Mend Quality (the physics stops where its forces balance, which can leave a few bad tets). Off keeps the pure physics result.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="2 3"/></Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="Density" command="SetDensity" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-12"/>
        <Documentation>MassSpring, FiniteElement: the material's density.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeStepFraction" command="SetTimeStepFraction" number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="1"/>
        <Documentation>MassSpring, FiniteElement: the time step as a fraction of the largest stable explicit one.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ForceStiffness" command="SetForceStiffness" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>MassSpring, FiniteElement: strength of the force boundary conditions, relative to the stiffness of the tets under a boundary node.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ForceSteps" command="SetForceSteps" number_of_elements="1" default_values="200" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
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
        <Property name="PolishQuality"/>
        <Property name="MendQuality"/>
        <Property name="RelaxDistance"/>
      </PropertyGroup>
      <PropertyGroup label="Physics (MassSpring, FiniteElement)">
        <Property name="YoungsModulus"/>
        <Property name="PoissonRatio"/>
        <Property name="Damping"/>
        <Property name="MaxSteps"/>
        <Property name="FinalPolish"/>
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
  </ProxyGroup>
</ServerManagerConfiguration>
