/**
 * @class   vtkFlexNavPlanDistance
 * @brief   The instrument against the pre-operative plan: input 0 is the instrument (its first
 *          polyline, proximal to distal, is the centreline; the tip is its last point), input 1
 *          the plan (its first polyline, e.g. from vtkFlexNavPlanReader).
 *
 * The output is the instrument with the point arrays DistanceToPlan and PlanArc (mm: to the
 * nearest point of the plan, and the plan's arc there; active scalars DistanceToPlan, to colour
 * the tube by it) and the field data TipDistanceToPlan, TipPlanArc, PlanRemaining (along the plan
 * from the tip to the plan's end) and PlanLength. Empty inputs give an empty output.
 */
#ifndef vtkFlexNavPlanDistance_h
#define vtkFlexNavPlanDistance_h

#include "FlexNavVTKModule.h"
#include "vtkPolyDataAlgorithm.h"

class FLEXNAVVTK_EXPORT vtkFlexNavPlanDistance : public vtkPolyDataAlgorithm
{
public:
  static vtkFlexNavPlanDistance* New();
  vtkTypeMacro(vtkFlexNavPlanDistance, vtkPolyDataAlgorithm);
  /// Prints the plan's producer (its class), or (none) while no plan is connected.
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The plan's output port (input 1).
  void SetPlanConnection(vtkAlgorithmOutput* plan) { this->SetInputConnection(1, plan); }

  /// True when its input is newer than its output (a device source's new state): ParaView's live
  /// source refresh then updates the views that show this filter (FlexNavLiveInput.h).
  bool GetNeedsUpdate();

protected:
  vtkFlexNavPlanDistance();
  ~vtkFlexNavPlanDistance() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkFlexNavPlanDistance(const vtkFlexNavPlanDistance&) = delete;
  void operator=(const vtkFlexNavPlanDistance&) = delete;
};

#endif
