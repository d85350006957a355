/* FlexNav wire protocol v1, text line mode: the microcontroller side, portable C99
 * (docs/protocol.md). One ASCII line per sampling instant, for firmware that only has printf:
 *   $FN1,<sequence>,<timestamp_us>,<sensors>,<ax0>,<ay0>,<az0>,<gx0>,...,<mz(N-1)>*<XX>\r\n
 * decimal integers (raw int16 counts, as in the binary frame); XX is the XOR of the bytes between
 * '$' and '*' as two upper-case hex digits (NMEA 0183 style). */
#ifndef FLEXNAV_TEXT_LINE_H
#define FLEXNAV_TEXT_LINE_H

#include <stddef.h>
#include <stdint.h>

#include "flexnav_frame.h"

#ifdef __cplusplus
extern "C" {
#endif

#define FLEXNAV_TEXT_START '$'
#define FLEXNAV_TEXT_TAG "FN1" /* protocol version 1 in the tag: a reader refuses tags it does not know */
#define FLEXNAV_TEXT_CHECKSUM_MARK '*'
/* The longest line of `sensors` sensors, "\r\n" included (one byte less below 10 sensors):
 * "$FN1," 5 + "65535," 6 + "4294967295," 11 + "64" 2 + "*XX\r\n" 5, then ",-32768" 7 per count,
 * 9 counts per sensor. */
#define FLEXNAV_TEXT_LINE_BYTES(sensors) (29u + (sensors) * FLEXNAV_AXES * 7u)
#define FLEXNAV_TEXT_LINE_MAX_BYTES FLEXNAV_TEXT_LINE_BYTES(FLEXNAV_MAX_SENSORS) /* 4061 */

/* XOR of `length` bytes: the line's checksum over the bytes between '$' and '*'. */
uint8_t flexnav_text_checksum(const char* text, size_t length);

/* Writes one line, NUL-terminated, into `out`; `samples` holds sensors x 9 counts. Returns the
 * line's length without the NUL, or 0 (and `out` holds no line) when `capacity` is too small
 * (FLEXNAV_TEXT_LINE_BYTES(sensors) + 1 always suffices) or `sensors` is 0 or above
 * FLEXNAV_MAX_SENSORS. */
size_t flexnav_encode_text_line(char* out, size_t capacity, uint16_t sequence, uint32_t timestamp_us,
                                uint8_t sensors, const int16_t* samples);

#ifdef __cplusplus
}
#endif

#endif
