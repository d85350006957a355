/* The example firmware: N ICM-20948s on one SPI bus, one chip select each, sampled at every
 * tick of a timer and sent as one FlexNav binary frame per tick (docs/protocol.md) through the
 * board's UART or USB write. Portable C99: no allocation, no stdio, no floating point; the
 * board is flexnav_board.h. */
#ifndef FLEXNAV_EXAMPLE_H
#define FLEXNAV_EXAMPLE_H

#include <stddef.h>
#include <stdint.h>

#include "flexnav_frame.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The most sensors one firmware state holds (its RAM: 37 bytes a sensor, plus 28): a build for
 * fewer may define it smaller, for every file alike (-DFLEXNAV_EXAMPLE_MAX_SENSORS=32). */
#ifndef FLEXNAV_EXAMPLE_MAX_SENSORS
#define FLEXNAV_EXAMPLE_MAX_SENSORS FLEXNAV_MAX_SENSORS
#endif

/* flexnav_example_setup's results. */
#define FLEXNAV_EXAMPLE_OK 0
#define FLEXNAV_EXAMPLE_BAD_CONFIG (-1)    /* nothing was touched and nothing will be sent */
#define FLEXNAV_EXAMPLE_SENSOR_FAILED (-2) /* some sensors failed (status[]); the rest stream */

/* A sensor's status (bits). A failed part's counts are sent as 0: the host sees the failure in
 * the stream itself, as nine zero counts (or three), which no live sensor sends (its
 * accelerometer reads gravity, its magnetometer the earth's field). */
#define FLEXNAV_SENSOR_OK 0u
#define FLEXNAV_SENSOR_NOT_FOUND 1u      /* WHO_AM_I was not 0xEA: all nine counts 0 */
#define FLEXNAV_SENSOR_NO_MAGNETOMETER 2u /* the AK09916 did not answer: mx my mz 0 */

typedef struct {
  uint8_t sensors;      /* N, 1..FLEXNAV_EXAMPLE_MAX_SENSORS; sensor i on chip select i, in arc order */
  uint16_t rate_hz;     /* the tick's rate, ICM20948_RATE_MIN_HZ..ICM20948_RATE_MAX_HZ */
  uint8_t accel_fs_sel; /* ACCEL_FS_SEL 0..3: +-2, 4, 8, 16 g (16384 >> fs counts per g) */
  uint8_t gyro_fs_sel;  /* GYRO_FS_SEL 0..3: +-250, 500, 1000, 2000 dps (131, 65.5, 32.8, 16.4 counts per dps) */
} flexnav_example_config;

typedef struct {
  flexnav_example_config config; /* sensors 0 after a refused set-up */
  uint32_t period_us;
  uint16_t sequence; /* the next frame's */
  uint8_t failed;    /* sensors whose status is not FLEXNAV_SENSOR_OK */
  uint8_t status[FLEXNAV_EXAMPLE_MAX_SENSORS];
  int16_t samples[FLEXNAV_EXAMPLE_MAX_SENSORS * FLEXNAV_AXES];
  uint8_t frame[FLEXNAV_FRAME_BYTES(FLEXNAV_EXAMPLE_MAX_SENSORS)];
} flexnav_example;

/* N sensors at 200 Hz, +-2 g and +-500 dps: the raw scale FlexNav assumes when an instrument
 * config names none (core/common/raw_counts.h; resources/instruments/demo_colonoscope.json). */
flexnav_example_config flexnav_example_default_config(uint8_t sensors);

/* Resets, checks and configures every sensor. FLEXNAV_EXAMPLE_BAD_CONFIG for a sensor count of
 * 0 or above FLEXNAV_EXAMPLE_MAX_SENSORS, a rate or a full scale out of range (no SPI traffic
 * then); FLEXNAV_EXAMPLE_SENSOR_FAILED when a sensor is missing or its magnetometer is, with
 * each one's status in `status`; else FLEXNAV_EXAMPLE_OK. Takes 0.14 s, then up to 15 ms a
 * sensor for its magnetometer (README.md). */
int flexnav_example_setup(flexnav_example* fw, const flexnav_example_config* config);

/* One tick: stamps the frame with the microsecond clock, reads every sensor (one burst each),
 * sends the frame and steps the sequence. Returns the frame's length (0 after a refused set-up). */
size_t flexnav_example_tick(flexnav_example* fw);

/* Starts the tick's timer and runs a tick per period until flexnav_board_wait_tick says stop. */
void flexnav_example_run(flexnav_example* fw);

#ifdef __cplusplus
}
#endif

#endif
