#include "ui/render/picture_writer.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <unistd.h>

#include "io/files/atomic_file.h"
#include "ui/render/video_writer.h"
#include "ui/render/window_capture.h"

namespace flexnav {

namespace {

constexpr long kFewestLitPixels = 1000;  // fewer: the picture is blank (nothing drawn)
constexpr size_t kMostWaiting = 2;

}  // namespace

PictureWriter::PictureWriter(const double background[3]) : thread_([this] { run(); }) {
  std::copy(background, background + 3, background_);
}

PictureWriter::~PictureWriter() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
  if (!video_path_.empty()) {  // not finished: an error ended the run
    video_.reset();
    std::remove(video_temp_.c_str());
  }
}

void PictureWriter::startVideo(const std::string& path, double fps) {
  const VideoKind kind = videoKindOf(path);
  const std::string temp = path + ".tmp." + std::to_string(::getpid()) + videoExtension(kind);
  auto cleanup = std::make_unique<StopCleanup>(temp);
  if (!std::ofstream(temp, std::ios::binary)) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  video_cleanup_ = std::move(cleanup);
  video_ = std::make_unique<VideoWriter>(kind, temp, fps);
  video_path_ = path;
  video_temp_ = temp;
}

void PictureWriter::submit(vtkSmartPointer<vtkImageData> image, const std::string& png_path) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return jobs_.size() < kMostWaiting || error_; });
  rethrow();
  jobs_.push_back({std::move(image), png_path});
  changed_.notify_all();
}

void PictureWriter::finish() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return (jobs_.empty() && !busy_) || error_; });
    rethrow();
  }
  if (!video_path_.empty()) placeVideo();
}

void PictureWriter::placeVideo() {
  try {
    video_->close();
  } catch (const std::runtime_error& e) {
    std::remove(video_temp_.c_str());
    throw std::runtime_error("failed writing " + video_path_ + ": " + e.what());
  }
  if (std::rename(video_temp_.c_str(), video_path_.c_str()) != 0) {
    std::remove(video_temp_.c_str());
    throw std::runtime_error("failed writing " + video_path_ + ": " + std::strerror(errno));
  }
  video_.reset();
  video_cleanup_.reset();
  video_path_.clear();
}

void PictureWriter::rethrow() {
  if (error_) std::rethrow_exception(error_);
}

void PictureWriter::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait(lock, [this] { return !jobs_.empty() || stopping_; });
    if (jobs_.empty()) return;  // stopping, with nothing left
    const Job job = jobs_.front();
    jobs_.pop_front();
    busy_ = true;
    lock.unlock();
    std::exception_ptr failure;
    try {
      write(job);
    } catch (...) {
      failure = std::current_exception();
    }
    lock.lock();
    busy_ = false;
    if (failure && !error_) error_ = failure;
    if (error_) jobs_.clear();
    changed_.notify_all();
  }
}

void PictureWriter::write(const Job& job) {
  if (video_) video_->add(job.image);
  if (job.png_path.empty()) return;  // a video frame only
  const WindowPng png = imagePng(job.image, background_);
  if (png.lit < kFewestLitPixels) throw std::runtime_error(job.png_path + ": the rendered picture is blank");
  writeFileAtomically(job.png_path, png.bytes);
}

}  // namespace flexnav
