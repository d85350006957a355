#include "ui/render/video_writer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <vtkFFMPEGWriter.h>
#include <vtkGenericMovieWriter.h>
#include <vtkImageData.h>
#include <vtkOggTheoraWriter.h>

extern "C" {
#include <libavutil/log.h>
}

#include "io/files/text_format.h"
#include "ui/render/mp4_writer.h"

namespace flexnav {

namespace {

vtkSmartPointer<vtkGenericMovieWriter> movieWriter(VideoKind kind, double fps) {
  const int rate = static_cast<int>(std::lround(std::max(1.0, fps)));
  if (kind == VideoKind::kMotionJpeg) {  // through FFmpeg: faster to encode than Theora, larger, plays everywhere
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

VideoKind videoKindOf(const std::string& path) {
  if (endsWith(path, ".ogv")) return VideoKind::kOggTheora;
  if (endsWith(path, ".avi")) return VideoKind::kMotionJpeg;
  if (!endsWith(path, ".mp4"))
    throw std::invalid_argument(path + ": give a .mp4 (H.264), .ogv (Ogg Theora) or .avi (Motion JPEG) name");
  if (!h264EncoderAvailable())
    throw std::invalid_argument(path + ": this machine's FFmpeg has no H.264 encoder (libx264); give a .ogv or .avi name");
  return VideoKind::kMp4;
}

std::string videoExtension(VideoKind kind) {
  return kind == VideoKind::kMp4 ? ".mp4" : kind == VideoKind::kOggTheora ? ".ogv" : ".avi";
}

VideoWriter::VideoWriter(VideoKind kind, std::string path, double fps) : path_(std::move(path)), fps_(fps) {
  if (kind == VideoKind::kMp4) {
    mp4_ = std::make_unique<Mp4Writer>();
    return;
  }
  movie_ = movieWriter(kind, fps_);
  movie_->SetFileName(path_.c_str());
}

VideoWriter::~VideoWriter() {
  if (movie_ && frames_ > 0) movie_->End();  // not closed: frees the encoder
}

void VideoWriter::add(vtkImageData* frame) {
  if (mp4_) {
    if (frames_ == 0) mp4_->open(path_, frame->GetDimensions()[0], frame->GetDimensions()[1], fps_);
    mp4_->addFrame(frame);
  } else {
    movie_->SetInputData(frame);
    if (frames_ == 0) movie_->Start();  // after its input: it takes the frame size from it
    movie_->Write();
  }
  ++frames_;
}

void VideoWriter::close() {
  if (frames_ == 0) throw std::runtime_error(path_ + ": a video without frames");
  if (mp4_) {
    mp4_->close();
    return;
  }
  movie_->End();
  const bool failed = movie_->GetError() != 0;
  movie_ = nullptr;
  if (failed) throw std::runtime_error("cannot write " + path_);
}

}  // namespace flexnav
