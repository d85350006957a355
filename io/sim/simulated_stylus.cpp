#include "io/sim/simulated_stylus.h"

#include <random>
#include <string>
#include <thread>

#include "io/devices/digitizer.h"
#include "io/files/text_format.h"
#include "io/transport/line_source.h"
#include "io/transport/pseudo_terminal.h"

namespace flexnav {

namespace {

// The lines the digitizer sends, each point with the stylus's error drawn per axis.
std::string stylusLines(const FiducialSet& in_tracker, double fle_mm, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> fle(0.0, fle_mm);
  std::string lines;
  for (size_t k = 0; k < in_tracker.points_mm.size(); ++k) {
    const Eigen::Vector3d p = in_tracker.points_mm[k] + Eigen::Vector3d(fle(rng), fle(rng), fle(rng));
    lines += formatted("%s,%.3f,%.3f,%.3f\n", in_tracker.labels[k].c_str(), p.x(), p.y(), p.z());
  }
  return lines;
}

}  // namespace

FiducialSet touchedWithStylus(const FiducialSet& in_tracker, double fle_mm, std::uint64_t seed, double timeout_s) {
  const std::string lines = stylusLines(in_tracker, fle_mm, seed);
  PseudoTerminal digitizer;
  std::thread stylus([&] {
    if (!digitizer.waitForReader(timeout_s)) return;
    digitizer.write(reinterpret_cast<const std::uint8_t*>(lines.data()), lines.size(), 1.0);
    digitizer.drain(1.0);
    digitizer.hangUp();
  });
  DigitizedPoints got;
  try {
    const auto source = LineSource::open(digitizer.devicePath());
    got = readDigitizer(*source, static_cast<int>(in_tracker.points_mm.size()), timeout_s);
  } catch (...) {
    stylus.join();
    throw;
  }
  stylus.join();
  return got.points;
}

}  // namespace flexnav
