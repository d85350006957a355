#pragma once
// Writes rendered frames (each as a PNG, and into a video) on a thread of its own, so that the
// encoding overlaps the rendering of the next frame: a software renderer and the encoders then
// share the cores instead of taking turns. A frame that is blank (almost nothing but background)
// is an error, as a failed write is; either is thrown on the next call.
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include "io/process/stop_request.h"

namespace flexnav {

class VideoWriter;

class PictureWriter {
 public:
  explicit PictureWriter(const double background[3]);
  /// Stops the thread; a video not finished is removed.
  ~PictureWriter();

  /// Every frame also goes into this video, of the kind its name asks for (ui/render/video_writer.h),
  /// written beside `path` and put in its place by finish(). Throws std::invalid_argument for a name
  /// of no kind, std::runtime_error where it cannot be written: before any frame is rendered.
  void startVideo(const std::string& path, double fps);
  /// Queues a copy-free frame (the image must not change afterwards); waits while two frames
  /// wait already, so memory stays bounded.
  void submit(vtkSmartPointer<vtkImageData> image, const std::string& png_path);
  /// Waits for every frame, places the video. Throws the first error of any frame.
  void finish();

 private:
  struct Job {
    vtkSmartPointer<vtkImageData> image;
    std::string png_path;
  };
  void run();
  void write(const Job& job);
  void rethrow();
  void placeVideo();

  double background_[3];
  std::unique_ptr<VideoWriter> video_;
  std::string video_path_, video_temp_;
  std::unique_ptr<StopCleanup> video_cleanup_;  // the video's temporary, for a stop
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> jobs_;
  bool busy_ = false, stopping_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace flexnav
