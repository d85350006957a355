#include "FlexNavLiveInput.h"

#include "vtkAlgorithm.h"
#include "vtkDataObject.h"
#include "vtkDemandDrivenPipeline.h"

namespace flexnav
{
bool InputIsNewer(vtkAlgorithm* filter)
{
  auto* executive = vtkDemandDrivenPipeline::SafeDownCast(filter->GetExecutive());
  if (!executive || filter->GetNumberOfInputConnections(0) == 0)
  {
    return false;
  }
  vtkDataObject* output = filter->GetOutputDataObject(0);
  // Asks every algorithm upstream for its modified time (the device source's follows its waiting state).
  executive->UpdatePipelineMTime();
  return output && executive->GetPipelineMTime() > output->GetUpdateTime();
}
}
