#pragma once
// What one replayed instant shows: the shape moved into the model's frame, the truth where known,
// and the caption (time, insertion depth, the truth's distance, the tip against the plan, loops
// and a loop forming, a shape not to be trusted and why): `flexnav render`'s and the demo's.
#include <optional>

#include "core/geometry/centreline.h"
#include "core/geometry/polyline.h"
#include "core/registration/transform_graph.h"
#include "core/shape/forming_loop.h"
#include "core/shape/shape_tracker.h"
#include "ui/render/scene_renderer.h"

namespace flexnav {

/// `shape_to_model` (InstrumentToModel, or TrackerToModel for a shape on a tracked base) takes the
/// shape (and `truth`, which is in the shape's frame) into the model.
SceneInstant sceneInstant(const TimedShape& shape, const NamedTransform& shape_to_model, const Polyline& plan,
                          const TruthCentreline* truth, bool tracked_base, const std::optional<FormingLoop>& forming);

}  // namespace flexnav
