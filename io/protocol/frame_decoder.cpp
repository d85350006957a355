#include "io/protocol/frame_decoder.h"

#include <algorithm>

#include "flexnav_frame.h"

namespace flexnav {

namespace {

std::uint16_t get16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }
std::uint32_t get32(const std::uint8_t* p) { return get16(p) | (static_cast<std::uint32_t>(get16(p + 2)) << 16); }

}  // namespace

void FrameDecoder::skip(std::size_t bytes) {
  if (!skipping_) ++stats_.resyncs;
  skipping_ = true;
  stats_.bytes_skipped += bytes;
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(bytes));
}

std::vector<DecodedFrame> FrameDecoder::push(const std::uint8_t* data, std::size_t length) {
  std::vector<DecodedFrame> frames;
  // Feed at most one frame's worth at a time, so the buffer stays within two frames.
  for (std::size_t offset = 0; offset < length;) {
    const std::size_t chunk = std::min<std::size_t>(length - offset, FLEXNAV_MAX_FRAME_BYTES);
    buffer_.insert(buffer_.end(), data + offset, data + offset + chunk);
    offset += chunk;
    DecodedFrame frame;
    while (decodeOne(frame)) frames.push_back(std::move(frame));
  }
  return frames;
}

bool FrameDecoder::decodeOne(DecodedFrame& frame) {
  while (true) {
    // The sync word, at the front.
    std::size_t sync = 0;
    while (sync + 1 < buffer_.size() && !(buffer_[sync] == FLEXNAV_SYNC_0 && buffer_[sync + 1] == FLEXNAV_SYNC_1)) ++sync;
    if (sync > 0) skip(sync);
    if (buffer_.size() < FLEXNAV_HEADER_BYTES) return false;
    const std::size_t sensors = buffer_[10];
    if (buffer_[2] != FLEXNAV_PROTOCOL_VERSION || buffer_[3] != FLEXNAV_FRAME_IMU) {
      ++stats_.unsupported;
      skip(1);
      continue;
    }
    if (sensors == 0 || sensors > FLEXNAV_MAX_SENSORS) {
      skip(1);
      continue;
    }
    const std::size_t length = FLEXNAV_FRAME_BYTES(sensors);
    if (buffer_.size() < length) return false;
    if (flexnav_crc16(buffer_.data() + 2, length - 2 - FLEXNAV_CRC_BYTES) != get16(buffer_.data() + length - FLEXNAV_CRC_BYTES)) {
      ++stats_.crc_errors;
      skip(1);  // the next sync word may sit inside this broken frame
      continue;
    }
    const bool kept = parse(sensors, frame);
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(length));
    skipping_ = false;
    if (kept) return true;
  }
}

bool FrameDecoder::parse(std::size_t sensors, DecodedFrame& f) {
  const std::uint8_t* p = buffer_.data();
  f = DecodedFrame();
  f.sequence = get16(p + 4);
  const std::uint32_t t = get32(p + 6);
  for (std::size_t s = 0; s < sensors; ++s) {
    std::array<std::int16_t, 9> axes{};
    for (std::size_t a = 0; a < 9; ++a)
      axes[a] = static_cast<std::int16_t>(get16(p + FLEXNAV_HEADER_BYTES + 2 * (9 * s + a)));
    f.sensors.push_back(axes);
  }
  return continuity_.accept(f, t, stats_);
}

}  // namespace flexnav
