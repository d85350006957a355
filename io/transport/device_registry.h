#pragma once
// Device addresses to byte sources: each kind of device is registered under the prefix of its
// addresses (`tcp://`, `replay:`), and a plain path is a file, serial port or pseudo-terminal.
// The transports register their own kinds; a module that adds one (io/recording's `replay:`)
// registers it in a registry of its own level, so no transport knows the modules above it.
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "io/transport/byte_source.h"

namespace flexnav {

class DeviceRegistry {
 public:
  /// Opens what follows the prefix; throws std::runtime_error or std::invalid_argument "reason".
  using Factory = std::function<std::unique_ptr<ByteSource>(const std::string& rest)>;

  /// Adds a kind; `form` is how its address is written, for the error on an unknown scheme.
  void add(std::string prefix, std::string form, Factory factory);

  /// The kind whose prefix the address starts with (the longest), else a path; throws
  /// std::runtime_error "ADDRESS: reason" (no such device, unknown scheme, nobody listening...).
  std::unique_ptr<ByteSource> open(const std::string& address) const;

  /// Files, serial ports, pseudo-terminals and `tcp://HOST:PORT`.
  static const DeviceRegistry& transports();

 private:
  struct Kind {
    std::string prefix, form;
    Factory factory;
  };
  std::vector<Kind> kinds_;
  Factory path_factory_;
};

}  // namespace flexnav
