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
        <Documentation>The instrument's centreline, a polyline from the proximal end to the tip, with its sensors as vertices (the device source, the recording reader, a transform or a plan distance of them).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1" default_values="6.5">
        <DoubleRangeDomain name="range" min="0.001" max="1000"/>
        <Documentation>Tube radius in mm (6.5: a 13 mm colonoscope).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfSides" command="SetNumberOfSides" number_of_elements="1" default_values="16">
        <IntRangeDomain name="range" min="3" max="256"/>
        <Documentation>How many flat faces go round the tube (3 to 256): more look rounder and take longer to draw.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BeadScale" command="SetBeadScale" number_of_elements="1" default_values="1.35">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Radius of the sensor beads as a multiple of the tube's radius (1.35: a bead a third wider than the tube); 0: no beads.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="FlexNav"/>
        <!-- Refreshed by itself when its input is (a device source the view does not show). -->
        <LiveSource interval="20"/>
      </Hints>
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
        <Documentation>What to move, in mm: the instrument's shape (the recording reader, the device source) or any surface.</Documentation>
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
      <Hints>
        <ShowInMenu category="FlexNav"/>
        <LiveSource interval="20"/>
      </Hints>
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
      <Documentation short_help="Organ meshes read with assimp (STL, OBJ, PLY, glTF, ...).">
        Reads an organ or body surface (STL, OBJ, PLY, glTF, ...) as triangles, in the units of the
        file (mm for meshes segmented from CT); binary STL is read directly, its shared corners merged.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The mesh file (STL, OBJ, PLY, glTF, GLB, OFF, DAE, FBX or 3DS).</Documentation>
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
        <Documentation>The instrument config (JSON: sensors, their arc positions in mm, the base pose); empty on replay:FILE: the recording's own.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="CalibrationFile" command="SetCalibrationFile" number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>The chain calibration (JSON, from flexnav calibrate --chain); empty: none, or on replay:FILE the recording's own.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="RecordFile" command="SetRecordFile" number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>Also record the stream to this .fnrec file; empty: no recording.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="BaseAddress" command="SetBaseAddress" number_of_elements="1" default_values="">
        <Documentation>The instrument's base tracked by an OpenIGTLink server, HOST:PORT:NAME (PlusServer's BaseToTracker); empty: the base stays at the instrument's pose.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="EveryMilliseconds" label="Milliseconds Between Shapes" command="SetEveryMilliseconds" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="10000"/>
        <Documentation>One shape every this many milliseconds of the device's clock; 0: a shape for every frame the device sends.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CradleSeconds" label="Seconds Straight In Cradle" command="SetCradleSeconds" number_of_elements="1" default_values="3">
        <DoubleRangeDomain name="range" min="0" max="600"/>
        <Documentation>How many seconds the instrument lies straight in its cradle once the device starts: its straight shape is the reference the bending is measured from; 0: no cradle reference (the virtual device, whose sensors start at the base's orientation).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Reconnect" command="SetReconnect" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Reopen a device that went away, with back-off.</Documentation>
      </IntVectorProperty>
      <!-- Not shown: the source shows each new state by itself (GetNeedsUpdate, GetMTime); scripts may call it. -->
      <Property name="Refresh" command="Refresh" panel_widget="command_button" panel_visibility="never">
        <Documentation>Show the newest state and counts now (not needed: the source updates itself).</Documentation>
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
        <Documentation>The recording (.fnrec, as flexnav record and the device source's RecordFile write it).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="InstrumentFile" command="SetInstrumentFile" number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>The instrument config; empty: the recording's.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="CalibrationFile" command="SetCalibrationFile" number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>The chain calibration; empty: the recording's, if any.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="EveryMilliseconds" label="Milliseconds Between Shapes" command="SetEveryMilliseconds" number_of_elements="1" default_values="100">
        <DoubleRangeDomain name="range" min="0" max="10000"/>
        <Documentation>One shape, one time step, every this many milliseconds of the recording (100: ten a second); 0: one for every frame.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CradleSeconds" label="Seconds Straight In Cradle" command="SetCradleSeconds" number_of_elements="1" default_values="3">
        <DoubleRangeDomain name="range" min="0" max="600"/>
        <Documentation>How many seconds the instrument lies straight in its cradle at the start of the recording (or until it moves, if sooner): the reference its bending is measured from; a recording that moves within its first second goes without one; 0: none.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LookAheadSeconds" label="Seconds Of Look-Ahead" command="SetLookAheadSeconds" number_of_elements="1" default_values="10">
        <DoubleRangeDomain name="range" min="0" max="600"/>
        <Documentation>Each shape also knows this many seconds of the recording after it, as flexnav shape and the demo's replay do: where the sensors went next fills the lumen ahead of the tip, and each sensor's inclination comes from the replay smoother (the recording run forwards and backwards); 0: the shapes as the live view made them.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1">
        <TimeStepsInformationHelper/>
        <Documentation>The recording's times that have a shape, in seconds from its start.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PlacedInModel" command="GetPlacedInModel" information_only="1" number_of_elements="1" default_values="0">
        <SimpleIntInformationHelper/>
        <Documentation>Read-only: 1 when the recording carries its registration (InstrumentToModel, or TrackerToModel on a tracked base) and its shapes are drawn in the model's frame (mm) already, so FlexNav Transform must not place them again; 0 otherwise. The output's field data PlacedInModel and PlacedInModelBy say the same.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="PlacedInModelBy" command="GetPlacedInModelBy" information_only="1" number_of_elements="1">
        <SimpleStringInformationHelper/>
        <Documentation>Read-only: the name of the registration that placed the recording in the model (InstrumentToModel or TrackerToModel); empty without one.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="rec fnrec" file_description="FlexNav recording"/>
        <!-- File > Open fills this one; without the hint ParaView takes the first file property. -->
        <DefaultFileNameProperty name="FileName"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
