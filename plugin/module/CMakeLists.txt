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
  SOURCES FlexNavTransform.cxx FlexNavMeshPolyData.cxx FlexNavShapePolyData.cxx FlexNavLiveInput.cxx
  HEADERS FlexNavMeshPolyData.h
  PRIVATE_HEADERS FlexNavTransform.h FlexNavShapePolyData.h FlexNavLiveInput.h)
vtk_module_link(FlexNav::VTK PRIVATE flexnav_io flexnav_core)
