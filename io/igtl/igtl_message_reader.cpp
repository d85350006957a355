#include "io/igtl/igtl_message_reader.h"

#include <algorithm>

#include "io/files/text_format.h"

namespace flexnav {

IgtlDropCounts operator+(const IgtlDropCounts& a, const IgtlDropCounts& b) {
  return {a.bad_header + b.bad_header, a.bad_body_size + b.bad_body_size, a.bad_body + b.bad_body,
          a.crc_errors + b.crc_errors};
}

void IgtlMessageReader::feed(const std::uint8_t* data, std::size_t size, std::vector<IgtlPeerMessage>& messages) {
  while (size > 0 && !failed()) {
    if (!in_body_) {
      const std::size_t n = std::min(size, kIgtlHeaderBytes - header_fill_);
      std::copy(data, data + n, header_bytes_ + header_fill_);
      header_fill_ += n;
      data += n;
      size -= n;
      if (header_fill_ == kIgtlHeaderBytes) startBody(messages);
      continue;
    }
    const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(size, body_left_));
    crc_ = igtlCrc64(data, n, crc_);
    if (keeping_) message_.content.insert(message_.content.end(), data, data + n);
    body_left_ -= n;
    data += n;
    size -= n;
    if (body_left_ == 0) endBody(messages);
  }
}

// The header is whole: checked before any of its body is taken.
void IgtlMessageReader::startBody(std::vector<IgtlPeerMessage>& messages) {
  header_fill_ = 0;
  message_.content.clear();
  const std::string bad_header = parseIgtlHeader(header_bytes_, message_.header);
  if (!bad_header.empty()) return fail(drops_.bad_header, bad_header);
  bounds_ = igtlBodyBounds(message_.header.type, rules_.other_max_bytes);
  const std::string bad_size = checkIgtlBodySize(message_.header, bounds_);
  if (!bad_size.empty()) return fail(drops_.bad_body_size, bad_size);
  keeping_ = rules_.keep(message_.header);
  if (keeping_) message_.content.reserve(static_cast<std::size_t>(message_.header.body_bytes));  // within its bound
  in_body_ = true;
  body_left_ = message_.header.body_bytes;
  crc_ = 0;
  if (body_left_ == 0) endBody(messages);
}

void IgtlMessageReader::endBody(std::vector<IgtlPeerMessage>& messages) {
  in_body_ = false;
  if (crc_ != message_.header.crc) {
    ++drops_.crc_errors;
    message_.content.clear();
    return;
  }
  if (!keeping_) {
    ++passed_over_;
    return;
  }
  const std::string bad_body = stripExtendedHeader();
  if (!bad_body.empty()) return fail(drops_.bad_body, bad_body);
  messages.push_back(std::move(message_));
  message_ = {};
}

// A v2 body: extended header (its size u16, the metadata header's size u16, the metadata's size
// u32, a message id u32), the content, the metadata header, the metadata. Leaves the content.
std::string IgtlMessageReader::stripExtendedHeader() {
  std::vector<std::uint8_t>& body = message_.content;
  std::size_t begin = 0, end = body.size();
  if (message_.header.version == 2) {
    const std::uint64_t extended = igtlBigEndian(body.data(), 2);
    const std::uint64_t metadata = igtlBigEndian(body.data() + 2, 2) + igtlBigEndian(body.data() + 4, 4);
    if (extended < kIgtlExtendedHeaderBytes || extended + metadata > body.size())
      return formatted("a %s body of %zu bytes with an extended header of %llu and metadata of %llu",
                       message_.header.type.c_str(), body.size(), static_cast<unsigned long long>(extended),
                       static_cast<unsigned long long>(metadata));
    begin = static_cast<std::size_t>(extended);
    end = body.size() - static_cast<std::size_t>(metadata);
  }
  const std::size_t content = end - begin;
  if (content < bounds_.min_bytes || content > bounds_.max_bytes)
    return formatted("a %s content of %zu bytes (%llu to %llu)", message_.header.type.c_str(), content,
                     static_cast<unsigned long long>(bounds_.min_bytes), static_cast<unsigned long long>(bounds_.max_bytes));
  body.erase(body.begin() + static_cast<std::ptrdiff_t>(end), body.end());
  body.erase(body.begin(), body.begin() + static_cast<std::ptrdiff_t>(begin));
  return "";
}

void IgtlMessageReader::fail(std::uint64_t& count, std::string reason) {
  ++count;
  error_ = std::move(reason);
  message_.content.clear();
}

}  // namespace flexnav
