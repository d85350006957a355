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

std::ifstream openInput(const std::string& path, const std::string& what, std::ios::openmode mode) {
  std::error_code error;
  // An ifstream opens a directory and then reads nothing: say what it is instead.
  if (std::filesystem::is_directory(path, error)) throw std::runtime_error(path + ": is a directory, not a " + what);
  std::ifstream in(path, mode);
  if (!in) throw std::runtime_error(path + ": cannot open " + what);
  noteInput(path);
  return in;
}

std::string fileText(const std::string& path, const std::string& what) {
  std::ifstream in = openInput(path, what, std::ios::binary | std::ios::ate);
  const std::streamoff size = in.tellg();
  std::string text;
  if (size > 0) {
    text.resize(static_cast<std::size_t>(size));
    in.seekg(0);
    in.read(text.data(), size);
  }
  if (!in) throw std::runtime_error(path + ": cannot read " + what);
  return text;
}

void refuseOutputOverInput(const std::string& path) {
  std::lock_guard<std::mutex> lock(inputs().mutex);
  for (const std::string& input : inputs().paths)
    if (sameFile(path, input)) throw std::runtime_error(path + ": is also this run's input; write the output elsewhere");
}

}  // namespace flexnav
