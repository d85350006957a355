// flexnav digitize: fiducial points from a 3D digitizer (serial, TCP or a file) into a points file.
#include <iostream>
#include <memory>

#include "io/devices/digitizer.h"
#include "ui/cli/commands.h"

namespace flexnav {

void addDigitizeCommand(CLI::App& app) {
  auto device = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto count = std::make_shared<int>(0);
  auto timeout = std::make_shared<double>(10.0);
  CLI::App* c = app.add_subcommand("digitize", "Read fiducial points from a 3D digitizer: one 'label,x,y,z' (or 'x,y,z')\n"
                                   "line per point (mm) over a serial port, TCP, or from a file");
  c->add_option("--device", *device, "/dev/ttyUSB0[?baud=115200], tcp://HOST:PORT, or a file")->required();
  c->add_option("--out", *out, "points file: .csv, .fcsv or .mrk.json")->required();
  c->add_option("--count", *count, "stop after this many points (default: at the end of the stream)")->check(CLI::Range(0, 1000000));
  c->add_option("--timeout-s", *timeout, "stop after this long without a line")->check(CLI::Range(0.001, 86400.0))->capture_default_str();
  c->callback([device, out, count, timeout] {
    const auto source = LineSource::open(*device);
    const DigitizedPoints got = readDigitizer(*source, *count, *timeout);
    if (got.points.labels.empty()) throw std::invalid_argument(*device + ": no points received");
    if (*count > 0 && static_cast<int>(got.points.labels.size()) < *count)
      throw std::invalid_argument(*device + ": only " + std::to_string(got.points.labels.size()) + " of " +
                                  std::to_string(*count) + " points received");
    writeFiducials(*out, got.points);
    std::cout << got.points.labels.size() << " points, " << got.touched_again << " touched again (the last touch kept), "
              << got.malformed_lines << " malformed lines skipped\n";
    std::cout << "wrote " << *out << "\n";
  });
}

}  // namespace flexnav
