#include "io/files/slicer_markups.h"

#include <utility>

namespace flexnav {

nlohmann::json slicerMarkups(const std::string& type, const std::string& coordinate_system, nlohmann::json control_points) {
  return {{"@schema", "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/Schema/markups-schema-v1.0.3.json#"},
          {"markups", {{{"type", type}, {"coordinateSystem", coordinate_system}, {"coordinateUnits", "mm"},
                        {"controlPoints", std::move(control_points)}}}}};
}

}  // namespace flexnav
