// A tracker's OpenIGTLink server for the command-line tests (tests/io/igtl/igtl_test_server.h):
// sends `--name` moving along x at `--speed` mm/s from the origin, every 5 ms, among another
// tool's transform. Prints "port N" once listening; stops after --seconds. With --lie-every N,
// every N-th pose lies (cyclingLies: zero, scaled, far, NaN, stamped ahead).
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>

#include "tests/io/igtl/igtl_test_server.h"

int main(int argc, char** argv) {
  std::string name = "BaseToTracker";
  double speed_mmps = 20.0, seconds = 10.0;
  int lie_every = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--name") name = value;
    else if (key == "--speed") speed_mmps = std::atof(value.c_str());
    else if (key == "--seconds") seconds = std::atof(value.c_str());
    else if (key == "--lie-every") lie_every = std::atoi(value.c_str());
    else {
      std::cerr << "usage: igtl_pose_sender [--name N] [--speed MMPS] [--seconds S] [--lie-every N]\n";
      return 2;
    }
  }
  std::signal(SIGPIPE, SIG_IGN);
  const double start_s = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  flexnav::testing::IgtlPoseSender sender(name, [&](double t) {
    flexnav::Pose pose;
    pose.position_mm.x() = speed_mmps * (t - start_s);
    return pose;
  }, 5, flexnav::testing::cyclingLies(lie_every));
  std::cout << "port " << sender.port() << std::endl;
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  std::cout << "sent " << sender.sent() << std::endl;
  return 0;
}
