#include "io/transport/device_registry.h"

#include <stdexcept>

namespace flexnav {

void DeviceRegistry::add(std::string prefix, std::string form, Factory factory) {
  if (prefix.empty()) {
    path_factory_ = std::move(factory);
    return;
  }
  kinds_.push_back({std::move(prefix), std::move(form), std::move(factory)});
}

std::unique_ptr<ByteSource> DeviceRegistry::open(const std::string& address) const {
  try {
    const Kind* best = nullptr;
    for (const Kind& k : kinds_)
      if (address.rfind(k.prefix, 0) == 0 && (!best || k.prefix.size() > best->prefix.size())) best = &k;
    if (best) return best->factory(address.substr(best->prefix.size()));
    const std::size_t scheme_end = address.find("://");
    if (scheme_end != std::string::npos || !path_factory_) {
      std::string forms = "a device path";
      for (std::size_t i = 0; i < kinds_.size(); ++i) forms += (i + 1 == kinds_.size() ? " or " : ", ") + kinds_[i].form;
      throw std::invalid_argument("unknown scheme '" + address.substr(0, scheme_end) + "' (use " + forms + ")");
    }
    return path_factory_(address);
  } catch (const std::exception& e) {
    throw std::runtime_error(address + ": " + e.what());
  }
}

const DeviceRegistry& DeviceRegistry::transports() {
  static const DeviceRegistry registry = [] {
    DeviceRegistry r;
    r.add("", "a device path", &ByteSource::openPath);
    r.add("tcp://", "tcp://HOST:PORT", &ByteSource::openTcp);
    return r;
  }();
  return registry;
}

}  // namespace flexnav
