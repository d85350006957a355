set(classes
  vtkFlexNavCenterlineTube
  vtkFlexNavMeshReader)
vtk_module_add_module(FlexNav::VTK CLASSES ${classes})
vtk_module_link(FlexNav::VTK PRIVATE flexnav_io flexnav_core)
