#include "io/files/input_paths.h"

#include <filesystem>
#include <mutex>
#include <set>
#include <stdexcept>

namespace flexnav {

namespace {

struct Inputs {
  std::mutex mutex;
  bool on = false;
  std::set<std::string> paths;
};

Inputs& inputs() {
  static Inputs registry;
  return registry;
}

bool sameFile(const std::string& a, const std::string& b) {
  std::error_code error;
  if (std::filesystem::exists(a, error) && std::filesystem::exists(b, error))
    return std::filesystem::equivalent(a, b, error);
  return std::filesystem::weakly_canonical(a, error) == std::filesystem::weakly_canonical(b, error);
}

}  // namespace

void guardInputs(bool on) {
  std::lock_guard<std::mutex> lock(inputs().mutex);
  inputs().on = on;
  if (!on) inputs().paths.clear();
}

void noteInput(const std::string& path) {
  std::lock_guard<std::mutex> lock(inputs().mutex);
  if (inputs().on) inputs().paths.insert(path);
}

void refuseOutputOverInput(const std::string& path) {
  std::lock_guard<std::mutex> lock(inputs().mutex);
  for (const std::string& input : inputs().paths)
    if (sameFile(path, input)) throw std::runtime_error(path + ": is also this run's input; write the output elsewhere");
}

}  // namespace flexnav
