#include "io/transport/line_source.h"

#include <chrono>

#include "io/transport/device_registry.h"

namespace flexnav {

namespace {

// Lines out of a byte source, buffered.
class ByteSourceLines : public LineSource {
 public:
  explicit ByteSourceLines(std::unique_ptr<ByteSource> bytes) : bytes_(std::move(bytes)) {}

  std::optional<std::string> nextLine(double timeout_s) override {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (true) {
      const size_t end = buffer_.find('\n');
      if (end != std::string::npos) {
        std::string line = buffer_.substr(0, end);
        buffer_.erase(0, end + 1);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        return line;
      }
      if (closed_) {
        if (buffer_.empty()) return std::nullopt;
        std::string last;
        last.swap(buffer_);
        return last;
      }
      const std::chrono::duration<double> left = deadline - std::chrono::steady_clock::now();
      if (left.count() <= 0) return std::nullopt;
      std::uint8_t chunk[4096];
      const ByteRead got = bytes_->read(chunk, sizeof chunk, left.count());
      buffer_.append(reinterpret_cast<const char*>(chunk), got.bytes);
      closed_ = got.ended;
      if (buffer_.size() > kMaxLine && buffer_.find('\n') == std::string::npos) buffer_.clear();  // garbage
    }
  }

 private:
  static constexpr size_t kMaxLine = 1 << 16;
  std::unique_ptr<ByteSource> bytes_;
  std::string buffer_;
  bool closed_ = false;
};

}  // namespace

std::unique_ptr<LineSource> LineSource::open(const std::string& address) {
  return std::make_unique<ByteSourceLines>(DeviceRegistry::transports().open(address));
}

}  // namespace flexnav
