#include "ui/render/mp4_writer.h"

#include <stdexcept>

#include <vtkImageData.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace flexnav {

namespace {

// x264 settings, measured by tests/bench/bench_video.cpp on the demo's pictures (2 loaded cores):
// "superfast" encodes within the time of the .avi's Motion JPEG ("veryfast" took 1.1 to 1.3 times
// it) at a sixth of its size; crf 23, x264's default quality, keeps the captions and thin plan
// lines clean. One thread: the encoder runs on the frame writer's thread beside the renderer,
// which needs the other core (more threads were slower on 2 shared cores).
constexpr const char* kPreset = "superfast";
constexpr const char* kQuality = "23";
constexpr int kEncoderThreads = 1;

std::string errorText(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof(text));
  return text;
}

void check(int code, const std::string& what) {
  if (code < 0) throw std::runtime_error(what + ": " + errorText(code));
}

int evenBelow(int size) { return size & ~1; }

}  // namespace

bool h264EncoderAvailable() { return avcodec_find_encoder_by_name("libx264") != nullptr; }

struct Mp4Writer::Codec {
  std::string path;
  int width = 0, height = 0;  // of the frames given; the video's are the even sizes below them
  AVFormatContext* file = nullptr;
  AVCodecContext* encoder = nullptr;
  AVStream* stream = nullptr;
  SwsContext* to_yuv = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  int64_t next_pts = 0;

  ~Codec() {
    sws_freeContext(to_yuv);
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&encoder);
    if (file && file->pb) avio_closep(&file->pb);
    avformat_free_context(file);
  }
  void openEncoder(double fps);
  void openFile();
  void encode(AVFrame* picture);  // nullptr: flush
};

void Mp4Writer::Codec::openEncoder(double fps) {
  const AVCodec* x264 = avcodec_find_encoder_by_name("libx264");
  if (!x264) throw std::runtime_error(path + ": this machine's FFmpeg has no H.264 encoder (libx264)");
  encoder = avcodec_alloc_context3(x264);
  encoder->width = evenBelow(width);
  encoder->height = evenBelow(height);
  encoder->pix_fmt = AV_PIX_FMT_YUV420P;
  encoder->framerate = av_d2q(fps, 100000);
  encoder->time_base = av_inv_q(encoder->framerate);
  encoder->thread_count = kEncoderThreads;
  encoder->colorspace = AVCOL_SPC_SMPTE170M;  // swscale's RGB to YUV matrix (BT.601), limited range
  encoder->color_range = AVCOL_RANGE_MPEG;
  if (file->oformat->flags & AVFMT_GLOBALHEADER) encoder->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* options = nullptr;
  av_dict_set(&options, "preset", kPreset, 0);
  av_dict_set(&options, "crf", kQuality, 0);
  const int opened = avcodec_open2(encoder, x264, &options);
  av_dict_free(&options);
  check(opened, path + ": cannot start the H.264 encoder");
}

void Mp4Writer::Codec::openFile() {
  stream = avformat_new_stream(file, nullptr);
  if (!stream) throw std::runtime_error(path + ": cannot add the video stream");
  check(avcodec_parameters_from_context(stream->codecpar, encoder), path);
  stream->time_base = encoder->time_base;
  stream->avg_frame_rate = encoder->framerate;
  check(avio_open(&file->pb, path.c_str(), AVIO_FLAG_WRITE), "cannot write " + path);
  AVDictionary* options = nullptr;
  av_dict_set(&options, "movflags", "+faststart", 0);  // the index before the data: plays while it loads
  const int written = avformat_write_header(file, &options);
  av_dict_free(&options);
  check(written, path);
}

void Mp4Writer::Codec::encode(AVFrame* picture) {
  check(avcodec_send_frame(encoder, picture), path + ": H.264 encoding");
  while (true) {
    const int got = avcodec_receive_packet(encoder, packet);
    if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;
    check(got, path + ": H.264 encoding");
    if (packet->duration == 0) packet->duration = 1;  // one frame: the last one's length in the file
    av_packet_rescale_ts(packet, encoder->time_base, stream->time_base);
    packet->stream_index = stream->index;
    check(av_interleaved_write_frame(file, packet), "cannot write " + path);
  }
}

Mp4Writer::Mp4Writer() = default;
Mp4Writer::~Mp4Writer() = default;

void Mp4Writer::open(const std::string& path, int width, int height, double fps) {
  av_log_set_level(AV_LOG_ERROR);  // not x264's statistics on stderr at every close
  codec_ = std::make_unique<Codec>();
  Codec& c = *codec_;
  c.path = path;
  c.width = width;
  c.height = height;
  check(avformat_alloc_output_context2(&c.file, nullptr, "mp4", path.c_str()), path);
  c.openEncoder(fps);
  c.openFile();
  c.frame = av_frame_alloc();
  c.packet = av_packet_alloc();
  c.frame->format = c.encoder->pix_fmt;
  c.frame->width = c.encoder->width;
  c.frame->height = c.encoder->height;
  check(av_frame_get_buffer(c.frame, 0), path);
}

void Mp4Writer::addFrame(vtkImageData* image) {
  Codec& c = *codec_;
  const int* size = image->GetDimensions();
  const int channels = image->GetNumberOfScalarComponents();
  if (size[0] != c.width || size[1] != c.height || image->GetScalarType() != VTK_UNSIGNED_CHAR || (channels != 3 && channels != 4))
    throw std::runtime_error(c.path + ": a frame of another size or kind than the video's");
  c.to_yuv = sws_getCachedContext(c.to_yuv, c.frame->width, c.frame->height, channels == 3 ? AV_PIX_FMT_RGB24 : AV_PIX_FMT_RGBA,
                                  c.frame->width, c.frame->height, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (!c.to_yuv) throw std::runtime_error(c.path + ": no RGB to YUV conversion");
  check(av_frame_make_writable(c.frame), c.path);
  // From the top row down (VTK's rows go bottom-up): the first row read is the last one held.
  const int row_bytes = c.width * channels;
  const uint8_t* top = static_cast<const uint8_t*>(image->GetScalarPointer()) + static_cast<size_t>(c.height - 1) * row_bytes;
  const int stride = -row_bytes;
  sws_scale(c.to_yuv, &top, &stride, 0, c.frame->height, c.frame->data, c.frame->linesize);
  c.frame->pts = c.next_pts++;
  c.encode(c.frame);
}

void Mp4Writer::close() {
  Codec& c = *codec_;
  c.encode(nullptr);
  check(av_write_trailer(c.file), "cannot write " + c.path);  // with +faststart: moves the index to the front
  check(avio_closep(&c.file->pb), "cannot write " + c.path);
  codec_.reset();
}

}  // namespace flexnav
