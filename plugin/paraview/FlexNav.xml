<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="FlexNavCenterlineTube" class="vtkFlexNavCenterlineTube"
                 label="FlexNav Centerline Tube">
      <Documentation short_help="Instrument centreline to a tube with arc length (mm).">
        Turns a polyline (proximal to distal) into a tube whose point array ArcLength holds the
        distance in mm from the proximal end; the input's vertices (the sensors) become beads.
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
      <DoubleVectorProperty name="BeadScale" command="SetBeadScale" number_of_elements="1" default_values="1.35">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Sensor bead radius as a multiple of the tube's; 0: no beads.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="FlexNav"/></Hints>
    </SourceProxy>
    <SourceProxy name="FlexNavTransform" class="vtkFlexNavTransformFilter" label="FlexNav Transform">
      <Documentation short_help="Moves data by a transform file from flexnav register or frames.">
        Applies the 4x4 From-to-To transform of a FlexNav transform file (the JSON that `flexnav
        register` and `flexnav frames` write, e.g. InstrumentToModel) to its input, so that the
        instrument is placed in the patient's model. Invert applies the inverse.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="TransformFile" command="SetTransformFile" number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>The transform JSON ({"name": ..., "matrix": 4 rows of 4}).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Invert" command="SetInvert" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Apply the inverse transform (To to From).</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="FlexNav"/></Hints>
    </SourceProxy>
    <SourceProxy name="FlexNavPlanDistance" class="vtkFlexNavPlanDistance" label="FlexNav Plan Distance">
      <Documentation short_help="The instrument's distance to the planned path, and how far along the plan its tip is.">
        Input: the instrument (its first polyline is the centreline, the tip its last point); Plan:
        the planned path (FlexNav Plan Reader). Adds the point arrays DistanceToPlan and PlanArc
        (mm) and the field data TipDistanceToPlan, TipPlanArc, PlanRemaining and PlanLength.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The instrument.</Documentation>
      </InputProperty>
      <InputProperty name="Plan" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The planned path.</Documentation>
      </InputProperty>
      <Hints><ShowInMenu category="FlexNav"/></Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="sources">
    <SourceProxy name="FlexNavPlanReader" class="vtkFlexNavPlanReader" label="FlexNav Plan Reader">
      <Documentation short_help="A planned path: the colon midline JSON, 3D Slicer curve markups or x,y,z CSV.">
        Reads a planned path as one polyline with the point array PlanArc (mm from its start).
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The plan file (.json, .mrk.json or .csv).</Documentation>
      </StringVectorProperty>
      <Hints>
        <!-- Every .json and .csv; CanReadFile keeps those that hold no plan for the other readers. -->
        <ReaderFactory extensions="json csv" file_description="FlexNav planned path"/>
      </Hints>
    </SourceProxy>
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
    <SourceProxy name="FlexNavDeviceSource" class="vtkFlexNavDeviceSource" label="FlexNav Device Source">
      <Documentation short_help="The instrument's live shape from a device streaming FlexNav frames.">
        Reads a device (serial port or pty PATH[?baud=N], tcp://HOST:PORT, or replay:FILE[?speed=S]) on its own thread,
        turns every frame into the instrument's shape and shows the newest: the centreline as a
        polyline and the sensors as vertices (point array ArcLength in mm), with the stream's
        counts (Frames, CrcErrors, DroppedFrames, StatesDropped, Reconnects) as field data.
      </Documentation>
      <StringVectorProperty name="Device" command="SetDevice" number_of_elements="1" default_values="/dev/ttyACM0?baud=921600">
        <Documentation>Device address: PATH[?baud=N], tcp://HOST:PORT or replay:FILE[?speed=S].</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="InstrumentFile" command="SetInstrumentFile" number_of_elements="1">
        <FileListDomain name="files"/>
        <Documentation>The instrument config (JSON).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="CalibrationFile" command="SetCalibrationFile" number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>The chain calibration (JSON); empty: none.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="RecordFile" command="SetRecordFile" number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>Also record the stream to this .fnrec file; empty: no recording.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="BaseAddress" command="SetBaseAddress" number_of_elements="1" default_values="">
        <Documentation>The instrument's base tracked by an OpenIGTLink server, HOST:PORT:NAME (PlusServer's BaseToTracker); empty: the base stays at the instrument's pose.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="EveryMilliseconds" command="SetEveryMilliseconds" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="10000"/>
        <Documentation>One shape every this many ms of the device clock; 0: every frame.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CradleSeconds" command="SetCradleSeconds" number_of_elements="1" default_values="3">
        <DoubleRangeDomain name="range" min="0" max="600"/>
        <Documentation>The instrument rests straight in its cradle this long at the start; 0: no cradle reference (the virtual device).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Reconnect" command="SetReconnect" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Reopen a device that went away, with back-off.</Documentation>
      </IntVectorProperty>
      <Property name="Refresh" command="Refresh" panel_widget="command_button">
        <Documentation>Show the newest state and counts now.</Documentation>
      </Property>
      <Hints>
        <LiveSource interval="20"/>
        <ShowInMenu category="FlexNav"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="FlexNavRecordingReader" class="vtkFlexNavRecordingReader" label="FlexNav Recording Reader">
      <Documentation short_help="A FlexNav recording (.fnrec) replayed as the instrument's shape over time.">
        Runs the live pipeline over the recording once and offers its shapes as time steps, so
        the time controls scrub the replay.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The recording.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="InstrumentFile" command="SetInstrumentFile" number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>The instrument config; empty: the recording's.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="CalibrationFile" command="SetCalibrationFile" number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>The chain calibration; empty: the recording's, if any.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="EveryMilliseconds" command="SetEveryMilliseconds" number_of_elements="1" default_values="100">
        <DoubleRangeDomain name="range" min="0" max="10000"/>
        <Documentation>One time step every this many ms; 0: every frame.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CradleSeconds" command="SetCradleSeconds" number_of_elements="1" default_values="3">
        <DoubleRangeDomain name="range" min="0" max="600"/>
        <Documentation>The instrument rests straight in its cradle this long at the start (or until it moves, if sooner); a recording that moves from its first second goes without a cradle reference; 0: none.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="rec fnrec" file_description="FlexNav recording"/>
        <!-- File > Open fills this one; without the hint ParaView takes the first file property. -->
        <DefaultFileNameProperty name="FileName"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
