#include "ui/render/picture_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <unistd.h>

#include <vtkFFMPEGWriter.h>
#include <vtkGenericMovieWriter.h>
#include <vtkOggTheoraWriter.h>

extern "C" {
#include <libavutil/log.h>
}

#include "io/files/atomic_file.h"
#include "io/files/text_format.h"
#include "ui/render/window_capture.h"

namespace flexnav {

namespace {

constexpr long kFewestLitPixels = 1000;  // fewer: the picture is blank (nothing drawn)
constexpr size_t kMostWaiting = 2;

vtkSmartPointer<vtkGenericMovieWriter> movieWriter(bool avi, double fps) {
  const int rate = static_cast<int>(std::lround(std::max(1.0, fps)));
  if (avi) {  // Motion JPEG through FFmpeg: faster to encode than Theora, larger, plays everywhere
    av_log_set_level(AV_LOG_ERROR);  // not a "deprecated pixel format" line for every frame
    auto mjpeg = vtkSmartPointer<vtkFFMPEGWriter>::New();
    mjpeg->SetRate(rate);
    mjpeg->SetQuality(2);
    return mjpeg;
  }
  auto theora = vtkSmartPointer<vtkOggTheoraWriter>::New();
  theora->SetRate(rate);
  theora->SetQuality(2);
  theora->SubsamplingOn();  // 4:2:0, as players expect
  return theora;
}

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
    if (video_started_) video_->End();
    std::remove(video_temp_.c_str());
  }
}

void PictureWriter::startVideo(const std::string& path, double fps) {
  const bool avi = endsWith(path, ".avi");
  video_ = movieWriter(avi, fps);
  video_path_ = path;
  video_temp_ = path + ".tmp." + std::to_string(::getpid()) + (avi ? ".avi" : ".ogv");
  video_cleanup_ = std::make_unique<StopCleanup>(video_temp_);
  video_->SetFileName(video_temp_.c_str());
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
  if (video_path_.empty()) return;
  if (video_started_) video_->End();
  const bool failed = !video_started_ || video_->GetError() != 0;
  if (failed || std::rename(video_temp_.c_str(), video_path_.c_str()) != 0) {
    std::remove(video_temp_.c_str());
    throw std::runtime_error("failed writing " + video_path_);
  }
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
  if (video_) {
    video_->SetInputData(job.image);
    if (!video_started_) {
      video_->Start();  // after its input: it takes the frame size from it
      video_started_ = true;
    }
    video_->Write();
  }
  if (job.png_path.empty()) return;  // a video frame only
  const WindowPng png = imagePng(job.image, background_);
  if (png.lit < kFewestLitPixels) throw std::runtime_error(job.png_path + ": the rendered picture is blank");
  writeFileAtomically(job.png_path, png.bytes);
}

}  // namespace flexnav
