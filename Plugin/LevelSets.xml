<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- Level sets: a surface or a label image to a signed distance image (Filters/). -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SurfaceToSignedDistance" class="vtkSurfaceToSignedDistance"
                 label="Surface To Signed Distance">
      <Documentation short_help="Any triangle surface to a signed distance image."
                     long_help="Samples the exact distance to a triangle surface on a regular image, negative inside: OpenVDB's sign for a closed surface, the generalized winding number's for open, overlapping or misoriented ones.">
        Samples the exact distance to a triangle surface on a regular image
        covering its bounds plus Padding voxels: true distances in the whole
        box, negative inside. One closed, consistently oriented part takes
        OpenVDB's sign (self-intersections are fine); anything else (holes,
        several overlapping or nested parts, flipped or misoriented
        triangles, soups) takes the generalized winding number's, which spans
        holes: a warning says what was found, and the field data count it
        (SurfaceHoles, SurfaceParts, ...). A shape with no inside (a single
        sheet) is refused. The output feeds BCC Lattice. Several surfaces
        (select them all, then apply) are several materials of one mesh,
        labels 1, 2, ... in the order given, the later winning where they
        overlap: MaterialPhi_1, MaterialPhi_2, ... and their union, which
        the Crystalline Mesher meshes as one conforming mesh with a cell
        array Material.
      </Documentation>
      <InputProperty name="Input" command="AddInputConnection" clean_command="RemoveAllInputs" multiple_input="1">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
          <DataType value="vtkCompositeDataSet"/>
        </DataTypeDomain>
        <Documentation>A triangle surface: closed, or open, holed, in overlapping or flipped parts, or a soup. Several surfaces, or a multiblock of them (Group Datasets): one material each, the later winning where they overlap.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Dimension" command="SetDimension" number_of_elements="1" default_values="128">
        <IntRangeDomain name="range" min="8" max="1024"/>
        <Documentation>Voxels along the longest side of the surface's bounds (used when Voxel Size is 0).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="VoxelSize" command="SetVoxelSize" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>0 = automatic (the default): the size comes from Dimension. Otherwise the voxel size in world units.</Documentation>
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
          <Entry value="2" text="Materials"/>
        </EnumerationDomain>
        <Documentation>Label: inside is Label Value. Threshold: inside is at least Threshold. Materials: every label but Background (or those in Material Labels) is a material; the output holds one level set per material (MaterialPhi_L) and the Crystalline Mesher meshes them as one conforming mesh with a cell array Material.</Documentation>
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
      <DoubleVectorProperty name="Background" command="SetBackground" number_of_elements="1" default_values="0">
        <Documentation>The label that is outside (Mode = Materials).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode" value="2"/></Hints>
      </DoubleVectorProperty>
      <StringVectorProperty name="MaterialLabels" command="SetMaterialLabels" number_of_elements="1" default_values="">
        <Documentation>The labels to mesh, comma-separated ("84,85,255"); the others are background (Mode = Materials). Empty: every label but Background.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode" value="2"/></Hints>
      </StringVectorProperty>
      <DoubleVectorProperty name="SmoothingSigma" command="SetSmoothingSigma" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="5"/>
        <Documentation>Gaussian standard deviation, in input voxels, applied to the mask before its surface is taken.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="VoxelSize" command="SetVoxelSize" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>0 = automatic (the default): the input's smallest spacing. Otherwise the output voxel size in world units.</Documentation>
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
        <Property name="Background"/>
        <Property name="MaterialLabels"/>
      </PropertyGroup>
      <PropertyGroup label="Smoothing and resolution">
        <Property name="SmoothingSigma"/>
        <Property name="VoxelSize"/>
        <Property name="Padding"/>
      </PropertyGroup>
      <Hints><ShowInMenu category="CrystalMesh"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
