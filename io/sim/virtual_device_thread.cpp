#include "io/sim/virtual_device_thread.h"

#include <sstream>
#include <stdexcept>

namespace flexnav {

VirtualDeviceThread::VirtualDeviceThread(VirtualDeviceSettings settings, double link_timeout_s) : settings_(std::move(settings)) {
  settings_.stop = &stop_;
  thread_ = std::thread([this] {
    try {
      std::ostringstream device_line;
      counts_ = runVirtualDevice(settings_, device_line);
    } catch (...) {
      error_ = std::current_exception();
    }
  });
  if (waitForDevice(settings_.link_path, link_timeout_s)) return;
  stopAndJoin();
  if (error_) std::rethrow_exception(error_);
  throw std::runtime_error("the virtual device's link " + settings_.link_path + " did not appear");
}

VirtualDeviceThread::~VirtualDeviceThread() { stopAndJoin(); }

void VirtualDeviceThread::stopAndJoin() {
  if (!thread_.joinable()) return;
  stop_ = true;
  thread_.join();
}

VirtualDeviceCounts VirtualDeviceThread::finish() {
  if (thread_.joinable()) thread_.join();
  if (error_) std::rethrow_exception(error_);
  return counts_;
}

}  // namespace flexnav
