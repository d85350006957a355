// An OpenIGTLink client for the command-line tests (tests/io/igtl/igtl_test_client.h): connects to
// 127.0.0.1:PORT, asks for TDATA, reads until the server closes or SECONDS pass, and prints what
// came as JSON: counts by type, the distinct names, the last `FlexNav` status, each change of its
// code or of what it says is wrong (when it came, Unix s, and its text), the last centreline's size and how far BaseToTracker
// moved along x; the last `ShapeQuality` status's text and how many came with each code.
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <map>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/io/igtl/igtl_test_client.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: igtl_probe PORT SECONDS\n";
    return 2;
  }
  const int port = std::atoi(argv[1]);
  const double seconds = std::atof(argv[2]);
  std::map<std::string, int> counts;
  std::set<std::string> names;
  std::string status, quality;
  std::map<std::string, int> quality_codes;  // the ShapeQuality STATUS's codes, counted
  nlohmann::json status_changes = nlohmann::json::array();
  std::string status_kind = "none";
  int centreline_points = 0;
  double base_first_x = 0.0, base_last_x = 0.0;
  int bases = 0;
  try {
    flexnav::testing::IgtlTestClient client(port, 2000);
    igtl::StartTrackingDataMessage::Pointer start = igtl::StartTrackingDataMessage::New();
    start->SetDeviceName("probe");
    client.send(start);
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      const flexnav::testing::IgtlMessage m = client.next();
      ++counts[m.type];
      names.insert(m.name);
      if (m.status && m.name == "ShapeQuality") {
        ++quality_codes[std::to_string(m.status->GetCode())];
        quality = m.status->GetStatusString();
        continue;
      }
      if (m.status) status = m.status->GetStatusString();
      // A change of code, or of what the text says is wrong (its words before a number or ';').
      const std::string kind = m.status ? std::to_string(m.status->GetCode()) + " " + status.substr(0, status.find_first_of("0123456789;")) : "";
      if (m.status && kind != status_kind) {
        status_kind = kind;
        const double now_s = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
        status_changes.push_back({{"unix_s", now_s}, {"code", m.status->GetCode()}, {"text", status}});
      }
      if (m.polydata) centreline_points = m.polydata->GetPoints()->GetNumberOfPoints();
      if (m.transform && m.name == "BaseToTracker") {
        igtl::Matrix4x4 matrix;
        m.transform->GetMatrix(matrix);
        (bases++ == 0 ? base_first_x : base_last_x) = matrix[0][3];
      }
    }
  } catch (const std::exception& e) {
    if (counts.empty()) {
      std::cerr << "igtl_probe: " << e.what() << "\n";
      return 1;
    }
  }
  std::cout << nlohmann::json{{"counts", counts}, {"names", names}, {"status", status}, {"status_changes", status_changes},
                              {"quality", quality}, {"quality_codes", quality_codes},
                              {"centreline_points", centreline_points},
                              {"base_moved_mm", bases > 1 ? base_last_x - base_first_x : 0.0}}.dump() << std::endl;
  return 0;
}
