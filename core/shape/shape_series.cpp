#include "core/shape/shape_series.h"

namespace flexnav {

std::size_t shapesWithin(const std::vector<TimedShape>& shapes, double seconds) {
  if (seconds <= 0.0 || shapes.empty()) return shapes.size();
  const double end_s = shapes.front().t_s + seconds + 1e-9;
  std::size_t count = 0;
  while (count < shapes.size() && shapes[count].t_s <= end_s) ++count;
  return count;
}

}  // namespace flexnav
