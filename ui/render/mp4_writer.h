#pragma once
// H.264 video in an MP4 file, through FFmpeg's libraries and their libx264 encoder: the video a
// clinician can put into slides, a web page or a message (4:2:0, the index at the front so that it
// plays while it loads). Odd picture sizes lose their last row or column: H.264 4:2:0 wants even.
#include <memory>
#include <string>

class vtkImageData;

namespace flexnav {

/// Whether this machine's FFmpeg has the libx264 encoder Mp4Writer needs.
bool h264EncoderAvailable();

class Mp4Writer {
 public:
  Mp4Writer();
  /// Frees the encoder; a file not closed is left as it is (its writer's temporary, to remove).
  ~Mp4Writer();
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;

  /// Creates `path` for frames of width x height pixels at `fps`. Throws std::runtime_error.
  void open(const std::string& path, int width, int height, double fps);
  /// One frame: 8-bit RGB or RGBA, rows bottom-up as VTK holds them, of the size opened.
  void addFrame(vtkImageData* image);
  /// Encodes what the encoder still holds, writes the index at the front and closes the file.
  void close();

 private:
  struct Codec;
  std::unique_ptr<Codec> codec_;
};

}  // namespace flexnav
