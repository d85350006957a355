// ParaView's GUI keeps a live source current (its <LiveSource> hint) by asking its
// GetNeedsUpdate() every 100 ms and re-rendering the views that show that source, and only those:
// a device source that is never shown, only the tube made from it, would leave the tube at its
// first shape. The FlexNav filters are live sources too, and answer with this.
// Private to the module (not wrapped).
#ifndef FlexNavLiveInput_h
#define FlexNavLiveInput_h

class vtkAlgorithm;

namespace flexnav
{
/// True when something upstream of `filter` (a device source with a new state, a changed
/// property) is newer than the filter's output: its pipeline's modified time, brought up to date,
/// against the time its output was made. False while it has no input.
bool InputIsNewer(vtkAlgorithm* filter);
}

#endif
