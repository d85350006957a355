set(classes
  vtkFlexNavCenterlineTube
  vtkFlexNavDeviceSource
  vtkFlexNavMeshReader
  vtkFlexNavPlanDistance
  vtkFlexNavPlanReader
  vtkFlexNavRecordingReader
  vtkFlexNavTransformFilter)
vtk_module_add_module(FlexNav::VTK
  CLASSES ${classes}
  SOURCES FlexNavShapePolyData.cxx
  PRIVATE_HEADERS FlexNavShapePolyData.h)
vtk_module_link(FlexNav::VTK PRIVATE flexnav_io flexnav_core)
