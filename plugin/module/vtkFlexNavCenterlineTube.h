/**
 * @class   vtkFlexNavCenterlineTube
 * @brief   Turns an instrument centreline (a polyline, proximal to distal) into a tube that
 *          carries the arc length from the proximal end at every point.
 *
 * The output's point array "ArcLength" (mm) lets a colour map show distance along the
 * instrument. The arc length comes from FlexNav's core geometry; the tube from vtkTubeFilter.
 * The input's vertices (the sensors, in FlexNav's readers and device source) become beads on
 * the tube, spheres of BeadScale times the tube's radius carrying their points' arrays.
 */
#ifndef vtkFlexNavCenterlineTube_h
#define vtkFlexNavCenterlineTube_h

#include "FlexNavVTKModule.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h"

class vtkPolyData;

class FLEXNAVVTK_EXPORT vtkFlexNavCenterlineTube : public vtkPolyDataAlgorithm
{
public:
  static vtkFlexNavCenterlineTube* New();
  vtkTypeMacro(vtkFlexNavCenterlineTube, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Tube radius in mm (default 6.5: a 13 mm colonoscope).
  vtkSetClampMacro(Radius, double, 1e-3, 1e3);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /// Number of sides of the tube (default 16).
  vtkSetClampMacro(NumberOfSides, int, 3, 256);
  vtkGetMacro(NumberOfSides, int);
  ///@}

  ///@{
  /// Sensor bead radius as a multiple of the tube's (default 1.35; 0: no beads).
  vtkSetClampMacro(BeadScale, double, 0.0, 100.0);
  vtkGetMacro(BeadScale, double);
  ///@}

  /// True when its input is newer than its output (a device source's new state): ParaView's live
  /// source refresh then updates the views that show this filter (FlexNavLiveInput.h).
  bool GetNeedsUpdate();

protected:
  vtkFlexNavCenterlineTube();
  ~vtkFlexNavCenterlineTube() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Radius;
  int NumberOfSides;
  double BeadScale;

  /// Spheres at the input's vertex points, with their point arrays.
  vtkSmartPointer<vtkPolyData> Beads(vtkPolyData* withArc);

private:
  vtkFlexNavCenterlineTube(const vtkFlexNavCenterlineTube&) = delete;
  void operator=(const vtkFlexNavCenterlineTube&) = delete;
};

#endif
