#pragma once
// Splits a peer's byte stream into OpenIGTLink messages, each header checked (igtl_header.h)
// before a byte of its body is held: a body outside its type's bounds ends the stream (the
// connection is dropped), a bad CRC drops that message only. Bodies of the types asked for are
// kept (at most their bound); all others are passed over as they come, never held, so memory per
// peer is the kept bound whatever the peer sends.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "io/igtl/igtl_header.h"

namespace flexnav {

/// What a peer's bad messages cost, by reason.
struct IgtlDropCounts {
  std::uint64_t bad_header = 0;     // connections dropped: a header FlexNav does not take (version, type, name)
  std::uint64_t bad_body_size = 0;  // connections dropped: a body size outside its type's bounds
  std::uint64_t bad_body = 0;       // connections dropped: a kept body malformed (its v2 extended header, its content's size)
  std::uint64_t crc_errors = 0;     // messages dropped, the connection kept
};
IgtlDropCounts operator+(const IgtlDropCounts& a, const IgtlDropCounts& b);

struct IgtlReadRules {
  /// Messages whose content is kept and handed out; all others are passed over.
  std::function<bool(const IgtlHeader&)> keep;
  std::uint64_t other_max_bytes = 0;  // the body bound of a type igtlBodyBounds does not name
};

struct IgtlPeerMessage {
  IgtlHeader header;
  std::vector<std::uint8_t> content;  // the body less a v2 message's extended header and metadata
};

class IgtlMessageReader {
 public:
  explicit IgtlMessageReader(IgtlReadRules rules) : rules_(std::move(rules)) {}

  /// Takes the next `size` bytes of the stream; kept messages with a good CRC are appended to
  /// `messages`. Once failed() it takes nothing more.
  void feed(const std::uint8_t* data, std::size_t size, std::vector<IgtlPeerMessage>& messages);

  bool failed() const { return !error_.empty(); }
  /// Why the stream is not one FlexNav takes; empty while it is.
  const std::string& error() const { return error_; }
  const IgtlDropCounts& drops() const { return drops_; }
  std::uint64_t passedOver() const { return passed_over_; }
  /// The bytes held now (a header or a kept body in the making).
  std::size_t heldBytes() const { return header_fill_ + message_.content.size(); }

 private:
  void startBody(std::vector<IgtlPeerMessage>& messages);
  void endBody(std::vector<IgtlPeerMessage>& messages);
  void fail(std::uint64_t& count, std::string reason);
  std::string stripExtendedHeader();

  IgtlReadRules rules_;
  std::uint8_t header_bytes_[kIgtlHeaderBytes] = {};
  std::size_t header_fill_ = 0;
  bool in_body_ = false, keeping_ = false;
  std::uint64_t body_left_ = 0, crc_ = 0;
  IgtlPeerMessage message_;
  IgtlBodyBounds bounds_;
  std::string error_;
  IgtlDropCounts drops_;
  std::uint64_t passed_over_ = 0;
};

}  // namespace flexnav
