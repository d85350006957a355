/* FlexNav wire protocol v1: the microcontroller side, portable C99 (docs/protocol.md).
 * One frame carries one sample of every sensor of the chain:
 *   sync 0xA5 0x5A | version | type | sequence u16 | timestamp_us u32 | sensors u8 | reserved u8
 *   | sensors x 9 x int16 (ax ay az gx gy gz mx my mz, raw counts) | CRC-16/CCITT-FALSE u16
 * All integers little-endian; the CRC covers version .. the last sample byte. */
#ifndef FLEXNAV_FRAME_H
#define FLEXNAV_FRAME_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define FLEXNAV_SYNC_0 0xA5u
#define FLEXNAV_SYNC_1 0x5Au
#define FLEXNAV_PROTOCOL_VERSION 1u
#define FLEXNAV_FRAME_IMU 1u
#define FLEXNAV_HEADER_BYTES 12u
#define FLEXNAV_CRC_BYTES 2u
#define FLEXNAV_MAX_SENSORS 64u
#define FLEXNAV_AXES 9u
#define FLEXNAV_FRAME_BYTES(sensors) (FLEXNAV_HEADER_BYTES + (sensors) * FLEXNAV_AXES * 2u + FLEXNAV_CRC_BYTES)
#define FLEXNAV_MAX_FRAME_BYTES FLEXNAV_FRAME_BYTES(FLEXNAV_MAX_SENSORS)

/* CRC-16/CCITT-FALSE: polynomial 0x1021, initial 0xFFFF, no reflection, no final XOR. */
uint16_t flexnav_crc16(const uint8_t* data, size_t length);

/* Writes one frame; `samples` holds sensors x 9 counts. Returns the frame's length, or 0 when
 * `capacity` is too small or `sensors` is 0 or above FLEXNAV_MAX_SENSORS. */
size_t flexnav_encode_frame(uint8_t* out, size_t capacity, uint16_t sequence, uint32_t timestamp_us,
                            uint8_t sensors, const int16_t* samples);

#ifdef __cplusplus
}
#endif

#endif
