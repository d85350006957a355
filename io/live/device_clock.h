#pragma once
// The device's clock on the host's: where on the host's wall clock a device stamp lies. A read
// arrives some delay after its newest frame was sent: a fraction of a millisecond on an idle
// host, hundreds when the host is busy (rendering, another program) and the reads come late. The
// delay is never negative, so the least delayed read of the last seconds, carried to the stamp by
// the clocks' measured ratio, places every frame; a late read does not shift its frames, and the
// tracked base they are matched with stays where it was at the frame.
#include <cstdint>
#include <deque>
#include <optional>

namespace flexnav {

class DeviceClock {
 public:
  /// One read: the newest device stamp it brought and its arrival on the host (us).
  void addRead(std::uint64_t newest_stamp_us, std::uint64_t arrival_unix_us);
  /// The host time of device stamp `stamp_us`; 0 before the first read.
  std::uint64_t hostTime_us(std::uint64_t stamp_us) const;
  /// Host microseconds per device microsecond, measured from the first read to the least delayed
  /// recent one once they lie a second apart (1 until then: a device clock ticks like the host's;
  /// a replayed or sped-up stream not).
  double hostPerDevice() const { return ratio_; }
  /// A device opened again: its clock starts afresh.
  void reset();

 private:
  struct Read {
    std::uint64_t stamp_us, arrival_us;
  };
  const Read& leastDelayed() const;

  std::optional<Read> first_;
  std::deque<Read> recent_;  // the last kWindow_us of stamps
  double ratio_ = 1.0;
};

}  // namespace flexnav
