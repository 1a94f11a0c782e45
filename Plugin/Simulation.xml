<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- The deformation simulation (Simulation/vtkDeformationSimulation). -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="DeformationSimulation" class="vtkDeformationSimulation" label="Deformation Simulation">
      <Documentation short_help="Simulate a large deformation of a tet mesh and chart its quality per frame (paper section 10, figure 11)."
                     long_help="Makes the mesh a body of a transversely isotropic, quasi-incompressible muscle material (after Weiss et al. 1996) and contracts it isometrically, compresses it along its axis or twists it, with the physics compression's integrator. Port 0 is the deformed mesh over time, with the quality arrays; port 1 a table of each frame's worst quality and energy; port 2 figure 11's series for a line chart.">
        Simulates a tet mesh under large deformation, to see whether it stays well shaped before a solver does. The
        material: volume term (K/2)(ln J)^2, Mooney-Rivlin matrix on the
        isochoric invariants, fibre term with a passive exponential and an
        active part following the standard force-length curve. Fibres follow
        Fibre Array Name or the mesh's principal axis; nodes within End
        Fraction of each end along the axis are held. Contraction holds both
        ends and raises the activation 0 to 1 to 0; Compression pushes one end
        along the axis to Compression Strain; Twist turns one end by Twist
        Angle. The simulation runs once and is cached: playing the animation
        only picks frames. Port 1's table has per frame Time, MaxAspectRatio,
        MinDihedralAngle, MaxDihedralAngle, InvertedTets,
        RelativeMaxAspectChange, Load and Energy (shown in a spreadsheet);
        port 2 has figure 11's series on one scale, MaxAspectChangePercent and
        the min and max dihedral angles against Time (shown in a line chart).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <InputArrayDomain name="fibre_arrays" attribute_type="any-except-field" number_of_components="3" optional="1"/>
        <Documentation>A tetrahedral mesh (the Crystalline Mesher's output).</Documentation>
      </InputProperty>
      <OutputPort name="Frames" index="0"/>
      <OutputPort name="Quality Table" index="1"/>
      <OutputPort name="Figure 11" index="2"/>
      <IntVectorProperty name="Scenario" command="SetScenario" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Contraction"/>
          <Entry value="1" text="Compression"/>
          <Entry value="2" text="Twist"/>
        </EnumerationDomain>
        <Documentation>Contraction: both ends held, activation 0 to 1 to 0. Compression: one end held, the other moved along the axis. Twist: one end held, the other rotated about the axis.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfFrames" command="SetNumberOfFrames" number_of_elements="1" default_values="21">
        <IntRangeDomain name="range" min="2" max="200"/>
        <Documentation>Frames including the rest state (frame 0).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="StepsPerFrame" command="SetStepsPerFrame" number_of_elements="1" default_values="40">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Integrator steps between frames: more is closer to a static solve (and slower). At least: Compression and Twist take more when the moved end would travel over 5% of the shortest edge in a step.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Duration" command="SetDuration" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1e-12"/>
        <Documentation>The time of the last frame (the scenario's time: the load follows it, the mechanics runs in its own pseudo-time).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CompressionStrain" command="SetCompressionStrain" number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="-0.99" max="0.99"/>
        <Documentation>Compression: strain along the axis at the end (negative stretches).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Scenario" value="1"/></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TwistAngle" command="SetTwistAngle" number_of_elements="1" default_values="90">
        <DoubleRangeDomain name="range" min="-3600" max="3600"/>
        <Documentation>Twist: the angle (degrees) of the turned end at the end.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Scenario" value="2"/></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EndFraction" command="SetEndFraction" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0.001" max="0.49"/>
        <Documentation>Held nodes: those within this fraction of the length from each end along the axis.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="FibreArrayName" command="SetFibreArrayName" number_of_elements="1" default_values="None">
        <!-- The mesh's 3-component arrays, and None: the principal axis. -->
        <ArrayListDomain name="array_list" input_domain_name="fibre_arrays" none_string="None">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>A cell or point vector array of fibre directions; None: the mesh's principal axis.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="TendonArrayName" command="SetTendonArrayName" number_of_elements="1" default_values="Tendon" panel_visibility="advanced">
        <Documentation>A cell array: non-zero cells are tendon (never active, Tendon Stiffness times stiffer). Absent: all muscle.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="MaterialParameters" command="SetMaterialParameters" number_of_elements="1" default_values="">
        <Documentation>Tissues by material label, entries separated by ';': "2 stiffness=10 activation=0; 3 stiffness=0.1 activation=0" makes label 2 a tendon (10 times stiffer, never active) and 3 a soft, passive fat. Stiffness scales C1, C2 and C3; activation (0 to 1) the active stress. Unlisted labels are muscle; empty: every cell is.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="MaterialArrayName" command="SetMaterialArrayName" number_of_elements="1" default_values="Material" panel_visibility="advanced">
        <Documentation>The cell array of labels that Material Parameters refers to (the mesher's Material).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="MaxActiveStress" command="SetMaxActiveStress" number_of_elements="1" default_values="10000.0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Contraction: the peak active fibre stress (at activation 1 and the optimal fibre stretch).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Scenario" value="0"/></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MatrixC1" command="SetMatrixC1" number_of_elements="1" default_values="1000">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Mooney-Rivlin C1 of the matrix (the small-strain shear modulus is 2 (C1 + C2)).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MatrixC2" command="SetMatrixC2" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Mooney-Rivlin C2 of the matrix (0: neo-Hookean).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BulkModulus" command="SetBulkModulus" number_of_elements="1" default_values="100000.0">
        <DoubleRangeDomain name="range" min="1e-12"/>
        <Documentation>K of the volume term (K/2)(ln J)^2: 50 times the shear modulus keeps the volume within 1%.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FibreC3" command="SetFibreC3" number_of_elements="1" default_values="50" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Passive fibre stress scale C3 of C3 (exp(C4 (l - 1)) - 1).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FibreC4" command="SetFibreC4" number_of_elements="1" default_values="10" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="50"/>
        <Documentation>Passive fibre exponent C4.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="OptimalFibreStretch" command="SetOptimalFibreStretch" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.5" max="2"/>
        <Documentation>The fibre stretch of peak active force.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TendonStiffness" command="SetTendonStiffness" number_of_elements="1" default_values="10" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-06"/>
        <Documentation>Tendon cells: matrix and passive fibre this many times stiffer.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Density" command="SetDensity" number_of_elements="1" default_values="1000" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-12"/>
        <Documentation>The material's density.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Damping" command="SetDamping" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="5"/>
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
      <PropertyGroup label="Fibres and tissues">
        <Property name="FibreArrayName"/>
        <Property name="TendonArrayName"/>
        <Property name="MaterialParameters"/>
        <Property name="MaterialArrayName"/>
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
        <View type="SpreadSheetView" port="1"/>
        <View type="XYChartView" port="2"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
