#pragma once
// A recording (docs/recording.md) played back as a device: `replay:PATH[?speed=S]`. It yields the
// stored wire frames' bytes in order, paced by their stored host receive times scaled by 1/S
// (S = 1: as recorded; S = 2: twice as fast), or as fast as the reader takes them (S = 0), and
// then ends (EOF). Only the first segment is played: the stream ends at a restart marker
// (`record --reconnect`), since a device's stream cannot carry one; a damaged or truncated tail
// ends it too.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "io/recording/recording.h"
#include "io/transport/byte_source.h"

namespace flexnav {

constexpr const char* kReplayScheme = "replay:";

struct ReplayAddress {
  std::string path;
  double speed = 1.0;  // > 0: real time scaled; 0: as fast as possible
};

/// Parses what follows `replay:`; throws std::invalid_argument (empty path, bad speed).
ReplayAddress parseReplayAddress(const std::string& rest);

/// The DeviceRegistry factory of `replay:` (what follows the prefix); throws std::runtime_error
/// or std::invalid_argument "reason" (no such file, not a recording, bad speed).
std::unique_ptr<ByteSource> openReplay(const std::string& rest);

class ReplaySource : public ByteSource {
 public:
  /// Opens the recording; throws std::runtime_error "reason" (no such file, not a recording...).
  explicit ReplaySource(const ReplayAddress& address);

  ByteRead read(std::uint8_t* out, std::size_t capacity, double timeout_s) override;

 private:
  bool loadNext();  // the next frame of the first segment into pending_; false at the end
  using Clock = std::chrono::steady_clock;
  Clock::time_point dueTime() const;

  RecordingReader reader_;
  double speed_;
  std::vector<std::uint8_t> pending_;  // the next frame's bytes not handed out yet
  std::size_t pending_offset_ = 0;
  std::uint64_t pending_unix_us_ = 0;
  bool has_pending_ = false;
  bool ended_ = false;
  bool started_ = false;
  bool have_first_ = false;
  std::uint64_t first_unix_us_ = 0;
  std::uint64_t last_unix_us_ = 0;  // due times never go backwards (a host clock step)
  Clock::time_point start_;
};

}  // namespace flexnav
