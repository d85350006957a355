// libFuzzer target: any bytes from a client, fed in arbitrary pieces, must never crash the
// server's request reader (io/igtl/igtl_message_reader.h with igtlRequestRules) nor make it hold
// more than one header and one request body; it hands out only the requests the server acts on,
// each within its bound.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "io/igtl/igtl_server.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  flexnav::IgtlMessageReader reader(flexnav::igtlRequestRules());
  std::vector<flexnav::IgtlPeerMessage> messages;
  flexnav::fuzz::inPieces(data, size, [&](const std::uint8_t* bytes, std::size_t n) {
    messages.clear();
    reader.feed(bytes, n, messages);
    if (reader.heldBytes() > flexnav::kIgtlHeaderBytes + 36 + flexnav::kIgtlMaxV2ExtraBytes) __builtin_trap();
    for (const flexnav::IgtlPeerMessage& m : messages) {
      const std::string& type = m.header.type;
      if (type != "STT_TDATA" && type != "STP_TDATA" && type != "GET_STATUS") __builtin_trap();
      if (m.content.size() > flexnav::igtlBodyBounds(type, 0).max_bytes) __builtin_trap();
    }
  });
  return 0;
}
