#include "ui/render/frame_times.h"

#include <vtkCommand.h>
#include <vtkRenderer.h>

namespace flexnav {

RendererTimer::RendererTimer(vtkRenderer* renderer) : renderer_(renderer) {
  started_tag_ = renderer->AddObserver(vtkCommand::StartEvent, this, &RendererTimer::started);
  ended_tag_ = renderer->AddObserver(vtkCommand::EndEvent, this, &RendererTimer::ended);
}

RendererTimer::~RendererTimer() {
  renderer_->RemoveObserver(started_tag_);
  renderer_->RemoveObserver(ended_tag_);
}

}  // namespace flexnav
