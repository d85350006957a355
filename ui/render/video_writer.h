#pragma once
// A video of rendered frames, its kind chosen by the file's name: .mp4 (H.264, ui/render/mp4_writer.h),
// .ogv (Ogg Theora, VTK's vtkOggTheoraWriter) or .avi (Motion JPEG through VTK's vtkFFMPEGWriter).
#include <memory>
#include <string>

#include <vtkSmartPointer.h>

class vtkGenericMovieWriter;
class vtkImageData;

namespace flexnav {

class Mp4Writer;

enum class VideoKind { kMp4, kOggTheora, kMotionJpeg };

/// The kind a video's name asks for. Throws std::invalid_argument with one line naming the
/// accepted endings, or saying that this machine cannot write .mp4 (no H.264 encoder).
VideoKind videoKindOf(const std::string& path);
/// The name's ending for each kind: ".mp4", ".ogv", ".avi".
std::string videoExtension(VideoKind kind);

class VideoWriter {
 public:
  VideoWriter(VideoKind kind, std::string path, double fps);
  /// Ends the encoder; a video not closed is left as it is (the caller removes its temporary).
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// The first frame sets the video's size. Throws std::runtime_error.
  void add(vtkImageData* frame);
  /// Completes the file. Throws std::runtime_error when it could not be written whole.
  void close();

 private:
  std::string path_;
  double fps_;
  int frames_ = 0;
  vtkSmartPointer<vtkGenericMovieWriter> movie_;  // .ogv and .avi, until closed
  std::unique_ptr<Mp4Writer> mp4_;
};

}  // namespace flexnav
