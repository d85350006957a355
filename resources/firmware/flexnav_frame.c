#include "flexnav_frame.h"

uint16_t flexnav_crc16(const uint8_t* data, size_t length) {
  uint16_t crc = 0xFFFFu;
  for (size_t i = 0; i < length; ++i) {
    crc ^= (uint16_t)((uint16_t)data[i] << 8);
    for (int bit = 0; bit < 8; ++bit) crc = (crc & 0x8000u) ? (uint16_t)((crc << 1) ^ 0x1021u) : (uint16_t)(crc << 1);
  }
  return crc;
}

static void put16(uint8_t* p, uint16_t v) {
  p[0] = (uint8_t)(v & 0xFFu);
  p[1] = (uint8_t)(v >> 8);
}

static void put32(uint8_t* p, uint32_t v) {
  put16(p, (uint16_t)(v & 0xFFFFu));
  put16(p + 2, (uint16_t)(v >> 16));
}

size_t flexnav_encode_frame(uint8_t* out, size_t capacity, uint16_t sequence, uint32_t timestamp_us,
                            uint8_t sensors, const int16_t* samples) {
  const size_t length = FLEXNAV_FRAME_BYTES((size_t)sensors);
  if (sensors == 0u || sensors > FLEXNAV_MAX_SENSORS || capacity < length) return 0u;
  out[0] = FLEXNAV_SYNC_0;
  out[1] = FLEXNAV_SYNC_1;
  out[2] = FLEXNAV_PROTOCOL_VERSION;
  out[3] = FLEXNAV_FRAME_IMU;
  put16(out + 4, sequence);
  put32(out + 6, timestamp_us);
  out[10] = sensors;
  out[11] = 0u;
  for (size_t i = 0; i < (size_t)sensors * FLEXNAV_AXES; ++i) put16(out + FLEXNAV_HEADER_BYTES + 2u * i, (uint16_t)samples[i]);
  put16(out + length - FLEXNAV_CRC_BYTES, flexnav_crc16(out + 2, length - 2u - FLEXNAV_CRC_BYTES));
  return length;
}
