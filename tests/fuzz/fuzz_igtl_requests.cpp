// libFuzzer target: any bytes from a client, fed in arbitrary pieces, must never crash the
// server's request reader (io/igtl/igtl_message_reader.h with igtlRequestRules) nor make it hold
// more than one header and one request body; it hands out only the requests the server acts on,
// each within its bound. The first byte chooses the piece size.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "io/igtl/igtl_server.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t piece = 1 + data[0] % 128;
  flexnav::IgtlMessageReader reader(flexnav::igtlRequestRules());
  std::vector<flexnav::IgtlPeerMessage> messages;
  for (std::size_t offset = 1; offset < size; offset += piece) {
    const std::size_t n = offset + piece <= size ? piece : size - offset;
    messages.clear();
    reader.feed(data + offset, n, messages);
    if (reader.heldBytes() > flexnav::kIgtlHeaderBytes + 36 + flexnav::kIgtlMaxV2ExtraBytes) __builtin_trap();
    for (const flexnav::IgtlPeerMessage& m : messages) {
      const std::string& type = m.header.type;
      if (type != "STT_TDATA" && type != "STP_TDATA" && type != "GET_STATUS") __builtin_trap();
      if (m.content.size() > flexnav::igtlBodyBounds(type, 0).max_bytes) __builtin_trap();
    }
  }
  return 0;
}
