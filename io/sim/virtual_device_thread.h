#pragma once
// The virtual microcontroller on a thread of its own, as the hardware streams beside the host:
// started, waited for until its link is there, and always joined (stopped early when the host
// side gives up, so an error does not wait for the whole stream).
#include <atomic>
#include <exception>
#include <thread>

#include "io/sim/virtual_device.h"

namespace flexnav {

class VirtualDeviceThread {
 public:
  /// Starts `settings` (its link_path set; its stop is this thread's own) and waits up to
  /// `link_timeout_s` for its link. Throws std::runtime_error (the device's own error, or that
  /// the link did not appear) once the thread is joined.
  VirtualDeviceThread(VirtualDeviceSettings settings, double link_timeout_s);
  /// Stops the stream if it is still going and joins.
  ~VirtualDeviceThread();
  VirtualDeviceThread(const VirtualDeviceThread&) = delete;
  VirtualDeviceThread& operator=(const VirtualDeviceThread&) = delete;

  /// Waits for the stream's end; what it sent. Rethrows the device's error.
  VirtualDeviceCounts finish();

 private:
  void stopAndJoin();

  std::atomic<bool> stop_{false};
  VirtualDeviceSettings settings_;
  VirtualDeviceCounts counts_;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace flexnav
