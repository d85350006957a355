#include "tests/ui/render/decoded_video.h"

#include <fstream>
#include <memory>
#include <stdexcept>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
}

namespace flexnav {

namespace {

struct FileCloser {
  void operator()(AVFormatContext* file) const { avformat_close_input(&file); }
};
struct DecoderFreer {
  void operator()(AVCodecContext* decoder) const { avcodec_free_context(&decoder); }
};
struct FrameFreer {
  void operator()(AVFrame* frame) const { av_frame_free(&frame); }
};
struct PacketFreer {
  void operator()(AVPacket* packet) const { av_packet_free(&packet); }
};

void keepLuma(const AVFrame& frame, DecodedVideo& video) {
  for (int y = 0; y < frame.height; ++y)
    video.first_luma.insert(video.first_luma.end(), frame.data[0] + y * frame.linesize[0], frame.data[0] + y * frame.linesize[0] + frame.width);
}

// Everything the decoder has ready, counted; `packet` nullptr: the end, what it still holds.
void decode(AVCodecContext* decoder, const AVPacket* packet, AVFrame* frame, DecodedVideo& video) {
  if (avcodec_send_packet(decoder, packet) < 0) throw std::runtime_error("a packet the decoder refuses");
  while (avcodec_receive_frame(decoder, frame) == 0) {
    if (video.frames++ == 0) keepLuma(*frame, video);
    av_frame_unref(frame);
  }
}

void describe(const AVFormatContext& file, const AVStream& stream, DecodedVideo& video) {
  const AVCodecParameters& p = *stream.codecpar;
  video.codec = avcodec_get_name(p.codec_id);
  const char* format = av_get_pix_fmt_name(static_cast<AVPixelFormat>(p.format));
  video.pixel_format = format ? format : "";
  video.width = p.width;
  video.height = p.height;
  video.duration_s = stream.duration != AV_NOPTS_VALUE ? stream.duration * av_q2d(stream.time_base)
                                                        : static_cast<double>(file.duration) / AV_TIME_BASE;
  video.fps = av_q2d(stream.avg_frame_rate);
}

uint64_t bigEndian(const unsigned char* bytes, int count) {
  uint64_t value = 0;
  for (int i = 0; i < count; ++i) value = value << 8 | bytes[i];
  return value;
}

}  // namespace

bool mp4IndexFirst(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char head[16];
  while (in.read(reinterpret_cast<char*>(head), 8)) {
    const std::string type(reinterpret_cast<const char*>(head) + 4, 4);
    if (type == "moov") return true;
    if (type == "mdat") return false;
    uint64_t size = bigEndian(head, 4), read = 8;
    if (size == 1 && in.read(reinterpret_cast<char*>(head) + 8, 8)) size = bigEndian(head + 8, 8), read = 16;
    if (size < read) return false;  // to the file's end, or no box
    in.seekg(static_cast<std::streamoff>(size - read), std::ios::cur);
  }
  return false;
}

DecodedVideo decodeVideo(const std::string& path) {
  AVFormatContext* opened = nullptr;
  if (avformat_open_input(&opened, path.c_str(), nullptr, nullptr) < 0) throw std::runtime_error(path + ": FFmpeg cannot open it");
  std::unique_ptr<AVFormatContext, FileCloser> file(opened);
  if (avformat_find_stream_info(file.get(), nullptr) < 0) throw std::runtime_error(path + ": no stream information");
  const AVCodec* codec = nullptr;
  const int index = av_find_best_stream(file.get(), AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  if (index < 0) throw std::runtime_error(path + ": no video stream");
  std::unique_ptr<AVCodecContext, DecoderFreer> decoder(avcodec_alloc_context3(codec));
  avcodec_parameters_to_context(decoder.get(), file->streams[index]->codecpar);
  if (avcodec_open2(decoder.get(), codec, nullptr) < 0) throw std::runtime_error(path + ": no decoder");
  DecodedVideo video;
  describe(*file, *file->streams[index], video);
  std::unique_ptr<AVPacket, PacketFreer> packet(av_packet_alloc());
  std::unique_ptr<AVFrame, FrameFreer> frame(av_frame_alloc());
  while (av_read_frame(file.get(), packet.get()) >= 0) {
    if (packet->stream_index == index) decode(decoder.get(), packet.get(), frame.get(), video);
    av_packet_unref(packet.get());
  }
  decode(decoder.get(), nullptr, frame.get(), video);
  video.index_first = mp4IndexFirst(path);
  return video;
}

}  // namespace flexnav
