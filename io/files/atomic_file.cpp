#include "io/files/atomic_file.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

#include "io/files/input_paths.h"

namespace flexnav {

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), temp_path_(path_ + ".tmp." + std::to_string(::getpid())), cleanup_(temp_path_) {
  refuseOutputOverInput(path_);
  std::error_code error;
  if (std::filesystem::is_directory(path_, error)) throw std::runtime_error(path_ + ": is a folder; give a file name");
  out_.open(temp_path_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write " + path_ + " (is the folder there and writable?)");
  out_.precision(9);
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(temp_path_.c_str());
  }
}

void AtomicFile::finish() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok) throw std::runtime_error("failed writing " + path_ + " (is the disk full?)");
}

void AtomicFile::place() {
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) throw std::runtime_error("failed writing " + path_);
  committed_ = true;
  cleanup_.release();
}

AtomicFile& OutputFiles::add(const std::string& path) {
  std::error_code error;
  const auto canonical = std::filesystem::weakly_canonical(path, error);
  for (const auto& file : files_)
    if (std::filesystem::weakly_canonical(file->path(), error) == canonical)
      throw std::runtime_error(path + ": given for two outputs of this run");
  files_.push_back(std::make_unique<AtomicFile>(path));
  return *files_.back();
}

void OutputFiles::commitAll() {
  for (auto& file : files_) file->finish();
  for (auto& file : files_) file->place();
}

void prepareOutputFolder(const std::string& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw std::runtime_error("cannot write to output folder " + folder + ": " + error.message());
  const std::string probe = (std::filesystem::path(folder) / (".flexnav-write-test." + std::to_string(::getpid()))).string();
  std::ofstream test(probe);
  const bool writable = static_cast<bool>(test);
  test.close();
  std::remove(probe.c_str());
  if (!writable) throw std::runtime_error("cannot write to output folder " + folder);
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  AtomicFile file(path);
  file.stream() << content;
  file.commit();
}

}  // namespace flexnav
