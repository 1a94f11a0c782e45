<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- Readers: OpenVDB level sets and OFF surfaces (IO/). -->
<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="VDBLevelSetReader" class="vtkVDBLevelSetReader" label="OpenVDB Level Set Reader">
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

    <SourceProxy name="OFFSurfaceReader" class="vtkOFFSurfaceReader" label="OFF Surface Reader">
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
</ServerManagerConfiguration>
