#pragma once
// The envelope of a 3D Slicer markups file (.mrk.json, schema v1.0.3): one markup of a type
// (Fiducial, Curve) with its control points, as the fiducial and planned-path writers give it.
#include <string>

#include <nlohmann/json.hpp>

namespace flexnav {

/// `control_points`: [{"id", "label", "position": [x, y, z], "positionStatus": "defined"}, ...].
nlohmann::json slicerMarkups(const std::string& type, const std::string& coordinate_system, nlohmann::json control_points);

}  // namespace flexnav
