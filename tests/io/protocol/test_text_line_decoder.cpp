// The text line mode of the wire protocol: the firmware's C encoder against FlexNav's decoder,
// on clean, corrupted, gapped, reordered, over-long and garbage streams; and the auto-detecting
// decoder on either form.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <random>
#include <string>

#include "flexnav_frame.h"
#include "flexnav_text_line.h"
#include "io/protocol/text_line_decoder.h"
#include "io/protocol/wire_decoder.h"

using namespace flexnav;

namespace {

std::vector<std::int16_t> counts(int sensors, std::uint16_t sequence) {
  std::vector<std::int16_t> samples(sensors * 9);
  for (size_t i = 0; i < samples.size(); ++i) samples[i] = static_cast<std::int16_t>((i * 37 + sequence * 11) % 65536 - 32768);
  return samples;
}

std::string line(std::uint16_t sequence, std::uint32_t t_us, int sensors) {
  const auto samples = counts(sensors, sequence);
  std::string out(FLEXNAV_TEXT_LINE_MAX_BYTES + 1, '\0');
  out.resize(flexnav_encode_text_line(out.data(), out.size(), sequence, t_us, static_cast<std::uint8_t>(sensors), samples.data()));
  return out;
}

// A line with any body, its checksum made right: for tags, fields and numbers the encoder never writes.
std::string withChecksum(const std::string& body) {
  char sum[4];
  std::snprintf(sum, sizeof sum, "%02X", flexnav_text_checksum(body.data(), body.size()));
  return "$" + body + "*" + sum + "\r\n";
}

std::string lines(int frames, int sensors, std::uint16_t first = 0) {
  std::string s;
  for (int k = 0; k < frames; ++k) s += line(static_cast<std::uint16_t>(first + k), 5000u * k, sensors);
  return s;
}

std::vector<DecodedFrame> decodeAll(TextLineDecoder& d, const std::string& text) {
  return d.push(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

std::uint64_t problems(const DecoderStats& s) {
  return s.crc_errors + s.dropped_frames + s.out_of_order + s.resyncs + s.bytes_skipped + s.unsupported + s.long_lines +
         s.malformed_lines;
}

}  // namespace

TEST(TextLine, EncoderWritesTheDocumentedLine) {
  const std::int16_t samples[9] = {1, -2, 3, 32767, -32768, 0, 5, 6, 7};
  char out[FLEXNAV_TEXT_LINE_BYTES(1) + 1];
  const size_t length = flexnav_encode_text_line(out, sizeof out, 1, 5000, 1, samples);
  const std::string body = "FN1,1,5000,1,1,-2,3,32767,-32768,0,5,6,7";
  EXPECT_EQ(std::string(out, length), withChecksum(body));
  EXPECT_EQ(length, std::strlen(out));
  std::uint8_t sum = 0;
  for (char c : body) sum ^= static_cast<std::uint8_t>(c);
  char hex[3];
  std::snprintf(hex, sizeof hex, "%02X", sum);
  EXPECT_EQ(std::string(out).substr(length - 5), std::string("*") + hex + "\r\n");
}

TEST(TextLine, EncoderLimitsAndTheMaximumLength) {
  std::vector<std::int16_t> extreme(9 * 65, -32768);
  std::vector<char> out(FLEXNAV_TEXT_LINE_MAX_BYTES + 1);
  EXPECT_EQ(FLEXNAV_TEXT_LINE_MAX_BYTES, 4061u);
  EXPECT_EQ(flexnav_encode_text_line(out.data(), out.size(), 0, 0, 0, extreme.data()), 0u);
  EXPECT_EQ(flexnav_encode_text_line(out.data(), out.size(), 0, 0, 65, extreme.data()), 0u);
  // The longest line there is: every field at its widest. It fits exactly, with its NUL.
  EXPECT_EQ(flexnav_encode_text_line(out.data(), out.size(), 65535, 4294967295u, 64, extreme.data()), FLEXNAV_TEXT_LINE_MAX_BYTES);
  EXPECT_EQ(flexnav_encode_text_line(out.data(), FLEXNAV_TEXT_LINE_MAX_BYTES, 65535, 4294967295u, 64, extreme.data()), 0u);
  EXPECT_EQ(out[0], '\0');  // no half line left behind
  EXPECT_EQ(flexnav_encode_text_line(out.data(), 20, 1, 2, 1, extreme.data()), 0u);
  for (int sensors = 1; sensors <= 64; sensors *= 2)
    EXPECT_EQ(flexnav_encode_text_line(out.data(), out.size(), 65535, 4294967295u, static_cast<std::uint8_t>(sensors), extreme.data()),
              FLEXNAV_TEXT_LINE_BYTES(sensors) - (sensors < 10 ? 1 : 0));
}

TEST(TextLine, RoundTripOfEveryFieldIncludingExtremes) {
  std::vector<std::int16_t> samples(9 * 64);
  const std::int16_t special[] = {-32768, -32767, -1, 0, 1, 9, 10, -10, 32766, 32767};
  for (size_t i = 0; i < samples.size(); ++i) samples[i] = i < 10 ? special[i] : static_cast<std::int16_t>(i * 113 - 32768);
  std::string out(FLEXNAV_TEXT_LINE_MAX_BYTES + 1, '\0');
  out.resize(flexnav_encode_text_line(out.data(), out.size(), 65535, 4294967295u, 64, samples.data()));
  TextLineDecoder d;
  const auto frames = decodeAll(d, out);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].sequence, 65535);
  EXPECT_EQ(frames[0].timestamp_us, 4294967295u);
  ASSERT_EQ(frames[0].sensors.size(), 64u);
  for (size_t s = 0; s < 64; ++s)
    for (size_t a = 0; a < 9; ++a) ASSERT_EQ(frames[0].sensors[s][a], samples[9 * s + a]) << s << " " << a;
  EXPECT_FALSE(frames[0].out_of_order);
  EXPECT_EQ(problems(d.stats()), 0u);
}

TEST(TextLine, CleanStreamAndTheBinaryDecoderAgree) {
  TextLineDecoder d;
  const auto frames = decodeAll(d, lines(200, 32));
  ASSERT_EQ(frames.size(), 200u);
  EXPECT_EQ(frames[17].sequence, 17);
  EXPECT_EQ(frames[17].timestamp_us, 17u * 5000u);
  EXPECT_EQ(frames[17].sensors[3][4], static_cast<std::int16_t>(((3 * 9 + 4) * 37 + 17 * 11) % 65536 - 32768));
  EXPECT_EQ(d.stats().frames, 200u);
  EXPECT_EQ(problems(d.stats()), 0u);
  // The same samples as a binary frame decode to the same DecodedFrame.
  const auto samples = counts(32, 17);
  std::vector<std::uint8_t> binary(FLEXNAV_MAX_FRAME_BYTES);
  binary.resize(flexnav_encode_frame(binary.data(), binary.size(), 17, 17u * 5000u, 32, samples.data()));
  FrameDecoder b;
  const auto from_binary = b.push(binary.data(), binary.size());
  ASSERT_EQ(from_binary.size(), 1u);
  EXPECT_EQ(from_binary[0].sensors, frames[17].sensors);
}

TEST(TextLine, ByteAtATimeEqualsTheWholeBuffer) {
  std::string text = "boot v1.2\r\n" + lines(10, 8) + "$FN1,3,4*00\r\n" + lines(10, 8, 10);
  text[200] ^= 0x01;  // a checksum error somewhere in the first lines
  TextLineDecoder whole, bytewise;
  const auto a = decodeAll(whole, text);
  std::vector<DecodedFrame> b;
  for (char c : text) {
    auto got = bytewise.push(reinterpret_cast<const std::uint8_t*>(&c), 1);
    b.insert(b.end(), got.begin(), got.end());
  }
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GE(a.size(), 18u);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].sequence, b[i].sequence);
    EXPECT_EQ(a[i].timestamp_us, b[i].timestamp_us);
    EXPECT_EQ(a[i].sensors, b[i].sensors);
    EXPECT_EQ(a[i].out_of_order, b[i].out_of_order);
  }
  const DecoderStats &s = whole.stats(), &t = bytewise.stats();
  EXPECT_EQ(s.crc_errors, t.crc_errors);
  EXPECT_EQ(s.resyncs, t.resyncs);
  EXPECT_EQ(s.bytes_skipped, t.bytes_skipped);
  EXPECT_EQ(s.dropped_frames, t.dropped_frames);
  EXPECT_EQ(s.crc_errors, 2u);  // the flipped byte and the made-up "*00"
}

TEST(TextLine, CorruptedChecksumsAreCountedAndTheRestDecoded) {
  std::string text;
  std::mt19937_64 rng(1);
  int corrupted = 0;
  for (int k = 0; k < 1000; ++k) {
    std::string l = line(static_cast<std::uint16_t>(k), 5000u * k, 32);
    if (k % 100 == 50) {  // 1 % of lines: one character changed in transit, between '$' and '*'
      l[1 + rng() % (l.size() - 6)] ^= 0x04;
      ++corrupted;
    }
    text += l;
  }
  TextLineDecoder d;
  EXPECT_EQ(decodeAll(d, text).size(), 1000u - corrupted);
  EXPECT_EQ(d.stats().crc_errors, static_cast<std::uint64_t>(corrupted));
  EXPECT_EQ(d.stats().dropped_frames, static_cast<std::uint64_t>(corrupted));
  EXPECT_EQ(d.stats().resyncs, static_cast<std::uint64_t>(corrupted));
  // A wrong checksum digit, either case of hex accepted when right.
  std::string lower = line(2000, 0, 1);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  lower.replace(0, 4, "$FN1");
  TextLineDecoder e;
  EXPECT_EQ(decodeAll(e, lower).size(), 1u);
}

TEST(TextLine, GarbageBetweenLinesIsSkippedAndResynced) {
  const char raw_noise[] = "\x00\xA5\x5A garbage $ cost $5\r\n\n\r***\xFF";
  const std::string noise(raw_noise, sizeof raw_noise - 1);
  std::string text = noise + line(0, 0, 4) + "OK\r\n" + line(1, 5000, 4);
  std::string cut = line(2, 10000, 4);
  text += cut.substr(0, cut.size() / 2);  // cut short by a reset: the next '$' starts afresh
  text += line(3, 15000, 4);
  text += line(4, 20000, 4).substr(0, 30) + "\n";  // ended early: no checksum, skipped
  text += line(5, 25000, 4);
  TextLineDecoder d;
  const auto frames = decodeAll(d, text);
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_EQ(frames[2].sequence, 3);
  EXPECT_EQ(d.stats().resyncs, 4u);  // the noise, "OK", the cut line, the early end
  EXPECT_EQ(d.stats().crc_errors, 0u);
  EXPECT_EQ(d.stats().dropped_frames, 2u);
  EXPECT_EQ(d.stats().bytes_skipped, noise.size() + 4 + cut.size() / 2 + 31);
}

TEST(TextLine, AnOverLongLineIsDiscardedAndCounted) {
  std::string text = line(0, 0, 2);
  text += "$FN1,1,5000,2" + std::string(10000, '7') + "*00\r\n";  // 10 kB, a bounded buffer cannot hold it
  text += line(2, 10000, 2);
  TextLineDecoder d;
  std::vector<DecodedFrame> frames;
  for (size_t at = 0; at < text.size(); at += 100) {  // in pieces, watching the buffer
    const auto got = d.push(reinterpret_cast<const std::uint8_t*>(text.data() + at), std::min<size_t>(100, text.size() - at));
    frames.insert(frames.end(), got.begin(), got.end());
    ASSERT_LT(d.bufferedBytes(), FLEXNAV_TEXT_LINE_MAX_BYTES);
  }
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[1].sequence, 2);
  EXPECT_EQ(d.stats().long_lines, 1u);
  EXPECT_EQ(d.stats().crc_errors, 0u);
  EXPECT_EQ(d.stats().resyncs, 1u);
  EXPECT_EQ(d.stats().bytes_skipped, 13u + 10000 + 5);
  // A line of exactly the maximum length is still read (a stream of 64 sensors: in this one of 2
  // it would be refused for its count).
  std::vector<std::int16_t> widest(9 * 64, -32768);
  std::string longest(FLEXNAV_TEXT_LINE_MAX_BYTES + 1, '\0');
  longest.resize(flexnav_encode_text_line(longest.data(), longest.size(), 3, 4294967295u, 64, widest.data()));
  TextLineDecoder wide;
  EXPECT_EQ(decodeAll(wide, longest).size(), 1u);
  EXPECT_EQ(wide.stats().long_lines, 0u);
  EXPECT_EQ(decodeAll(d, longest).size(), 0u);
  EXPECT_EQ(d.stats().wrong_sensors, 1u);
  EXPECT_EQ(d.stats().long_lines, 1u);
}

std::string repeated(const std::string& piece, int times) {
  std::string s;
  for (int k = 0; k < times; ++k) s += piece;
  return s;
}

TEST(TextLine, UnknownVersionsAndBadFieldsAreRejected) {
  const std::string nine = ",1,2,3,4,5,6,7,8,9";
  const std::string unsupported[] = {withChecksum("FN2,1,5000,1" + nine), withChecksum("GPGGA,123519,4807.038,N"),
                                     withChecksum("FN10,1,5000,1" + nine), withChecksum("FN1;1,5000,1" + nine)};
  const std::string malformed[] = {
      withChecksum("FN1,1,5000,1,1,2,3,4,5,6,7,8"),     // a count missing
      withChecksum("FN1,1,5000,1" + nine + ",10"),      // one too many
      withChecksum("FN1,1,5000,2" + nine),              // N says 2 sensors, 1 sent
      withChecksum("FN1,1,5000,0"),                     // no sensors
      withChecksum("FN1,1,5000,65" + repeated(",0", 9 * 65)),  // more than 64
      withChecksum("FN1,1,5000,1,1,2,3,4,5,6,7,8,32768"),   // above int16
      withChecksum("FN1,1,5000,1,1,2,3,4,5,6,7,8,-32769"),  // below int16
      withChecksum("FN1,65536,5000,1" + nine),              // sequence above u16
      withChecksum("FN1,1,4294967296,1" + nine),            // clock above u32
      withChecksum("FN1,1,5000,1,1,2,3,4,5,6,7,8,+9"),      // not printf's %d
      withChecksum("FN1,1,5000,1,1,2,3,4,5,6,7,8, 9"),
      withChecksum("FN1,1,5000,1,1,2,3,4,5,6,7,8,9x"),
      withChecksum("FN1,1,5000,1,1,2,3,4,5,6,7,,9"),
      withChecksum("FN1,-1,5000,1" + nine),
      withChecksum("FN1,1,5000,1,1,2,3,4,5,6,7,8,-"),
      withChecksum("FN1,1,5000,1" + nine + ","),
      withChecksum("FN1,,5000,1" + nine),
      withChecksum("FN1"),
  };
  std::string text = line(0, 0, 1);
  for (const auto& l : unsupported) text += l;
  for (const auto& l : malformed) text += l;
  text += line(1, 5000, 1);
  text += withChecksum("FN1,2,10000,1,-0,00,0007,4,5,6,7,8,9");  // odd but sound: -0, leading zeros
  TextLineDecoder d;
  const auto frames = decodeAll(d, text);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[2].sensors[0][2], 7);
  EXPECT_EQ(d.stats().unsupported, std::size(unsupported));
  EXPECT_EQ(d.stats().malformed_lines, std::size(malformed));
  EXPECT_EQ(d.stats().crc_errors, 0u);
  EXPECT_EQ(d.stats().dropped_frames, 0u);
  EXPECT_EQ(d.stats().resyncs, 1u);  // all the rejected lines in one run
}

TEST(TextLine, SequenceGapsWrapsAndLateLines) {
  std::string text;
  text += line(65534, 0xFFFFF000u, 4);
  text += line(65535, 0xFFFFFF00u, 4);
  text += line(0, 0x00000100u, 4);  // sequence and device clock both wrap
  text += line(1, 0x00001100u, 4);
  text += line(4, 0x00004100u, 4);  // 2 and 3 lost
  text += line(6, 0x00006100u, 4);
  text += line(5, 0x00005100u, 4);  // late
  text += line(7, 0x00007100u, 4);
  TextLineDecoder d;
  const auto frames = decodeAll(d, text);
  ASSERT_EQ(frames.size(), 8u);
  EXPECT_EQ(frames[1].timestamp_us, 0xFFFFFF00u);
  EXPECT_EQ(frames[2].timestamp_us, (1ull << 32) + 0x100u);
  EXPECT_EQ(frames[7].timestamp_us, (1ull << 32) + 0x7100u);
  EXPECT_TRUE(frames[6].out_of_order);
  EXPECT_FALSE(frames[7].out_of_order);
  EXPECT_EQ(d.stats().out_of_order, 1u);
  EXPECT_EQ(d.stats().dropped_frames, 2u);
  EXPECT_EQ(d.stats().resyncs, 0u);
}

TEST(TextLine, RandomBytesNeverCrashAndTheBufferStaysBounded) {
  std::mt19937_64 rng(3);
  std::string noise(1 << 20, '\0');
  const char alphabet[] = "$FN1,0123456789-*\r\nABCDEF";
  for (auto& c : noise) c = (rng() & 1) ? alphabet[rng() % (sizeof alphabet - 1)] : static_cast<char>(rng());
  TextLineDecoder d;
  decodeAll(d, noise);
  EXPECT_GT(d.stats().bytes_skipped, noise.size() / 2);
  const auto after = decodeAll(d, "\n" + lines(2, 3, 40));
  ASSERT_EQ(after.size(), 2u);
  EXPECT_EQ(after.back().sequence, 41);
}

TEST(WireDecoder, AutoSettlesOnTheFormatTheDeviceSends) {
  const std::string text = "boot\r\n" + lines(5, 4);
  WireDecoder from_text(WireFormat::kAuto);
  EXPECT_EQ(from_text.format(), WireFormat::kAuto);
  size_t got = 0;
  for (char c : text) got += from_text.push(reinterpret_cast<const std::uint8_t*>(&c), 1).size();
  EXPECT_EQ(got, 5u);
  EXPECT_EQ(from_text.format(), WireFormat::kText);
  EXPECT_EQ(from_text.stats().frames, 5u);
  EXPECT_EQ(from_text.stats().bytes_skipped, 6u);

  std::vector<std::uint8_t> binary = {'$', 'F', 'N', 0x00};  // "$FN" noise before the first sync word
  for (std::uint16_t k = 0; k < 5; ++k) {
    const auto samples = counts(4, k);
    std::vector<std::uint8_t> f(FLEXNAV_MAX_FRAME_BYTES);
    f.resize(flexnav_encode_frame(f.data(), f.size(), k, 5000u * k, 4, samples.data()));
    binary.insert(binary.end(), f.begin(), f.end());
  }
  WireDecoder from_binary(WireFormat::kAuto);
  EXPECT_EQ(from_binary.push(binary.data(), binary.size()).size(), 5u);
  EXPECT_EQ(from_binary.format(), WireFormat::kBinary);
  EXPECT_EQ(from_binary.stats().bytes_skipped, 4u);
  // Once settled it stays: text after binary is garbage to it.
  EXPECT_TRUE(from_binary.push(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()).empty());

  WireDecoder named(WireFormat::kBinary);
  EXPECT_TRUE(named.push(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()).empty());
  EXPECT_EQ(parseWireFormat("text"), WireFormat::kText);
  EXPECT_THROW(parseWireFormat("ascii"), std::invalid_argument);
}
