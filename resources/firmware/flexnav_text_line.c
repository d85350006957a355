#include "flexnav_text_line.h"

#include <stdio.h>

uint8_t flexnav_text_checksum(const char* text, size_t length) {
  uint8_t sum = 0u;
  for (size_t i = 0; i < length; ++i) sum ^= (uint8_t)text[i];
  return sum;
}

/* snprintf at `*used`; false when the rest did not fit. */
#define FLEXNAV_APPEND(out, capacity, used, ...)                                  \
  do {                                                                            \
    const int n_ = snprintf((out) + (used), (capacity) - (used), __VA_ARGS__);    \
    if (n_ < 0 || (size_t)n_ >= (capacity) - (used)) goto too_small;              \
    (used) += (size_t)n_;                                                         \
  } while (0)

size_t flexnav_encode_text_line(char* out, size_t capacity, uint16_t sequence, uint32_t timestamp_us,
                                uint8_t sensors, const int16_t* samples) {
  size_t used = 0u;
  if (sensors == 0u || sensors > FLEXNAV_MAX_SENSORS || capacity == 0u) return 0u;
  FLEXNAV_APPEND(out, capacity, used, "%c%s,%u,%lu,%u", FLEXNAV_TEXT_START, FLEXNAV_TEXT_TAG, (unsigned)sequence,
                 (unsigned long)timestamp_us, (unsigned)sensors);
  for (size_t i = 0; i < (size_t)sensors * FLEXNAV_AXES; ++i) FLEXNAV_APPEND(out, capacity, used, ",%d", (int)samples[i]);
  FLEXNAV_APPEND(out, capacity, used, "%c%02X\r\n", FLEXNAV_TEXT_CHECKSUM_MARK,
                 (unsigned)flexnav_text_checksum(out + 1, used - 1u));
  return used;
too_small:
  out[0] = '\0';
  return 0u;
}
