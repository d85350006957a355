<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="FlexNavCenterlineTube" class="vtkFlexNavCenterlineTube"
                 label="FlexNav Centerline Tube">
      <Documentation short_help="Instrument centreline to a tube with arc length (mm).">
        Turns a polyline (proximal to distal) into a tube whose point array ArcLength holds the
        distance in mm from the proximal end.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
      </InputProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1" default_values="6.5">
        <DoubleRangeDomain name="range" min="0.001" max="1000"/>
        <Documentation>Tube radius in mm.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfSides" command="SetNumberOfSides" number_of_elements="1" default_values="16">
        <IntRangeDomain name="range" min="3" max="256"/>
      </IntVectorProperty>
      <Hints><ShowInMenu category="FlexNav"/></Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="sources">
    <SourceProxy name="FlexNavMeshReader" class="vtkFlexNavMeshReader" label="FlexNav Mesh Reader">
      <Documentation short_help="Organ meshes read with assimp (STL, OBJ, PLY, glTF, ...)."/>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The mesh file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="obj ply stl gltf glb off dae fbx 3ds" file_description="FlexNav mesh (assimp)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
