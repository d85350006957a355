#include "flexnav_example.h"

#include "flexnav_board.h"
#include "icm20948.h"

flexnav_example_config flexnav_example_default_config(uint8_t sensors) {
  flexnav_example_config config;
  config.sensors = sensors;
  config.rate_hz = 200u;
  config.accel_fs_sel = 0u;
  config.gyro_fs_sel = 1u;
  return config;
}

static int config_is_sound(const flexnav_example_config* c) {
  return c->sensors >= 1u && c->sensors <= FLEXNAV_EXAMPLE_MAX_SENSORS && c->rate_hz >= ICM20948_RATE_MIN_HZ &&
         c->rate_hz <= ICM20948_RATE_MAX_HZ && c->accel_fs_sel <= ICM20948_FS_SEL_MAX && c->gyro_fs_sel <= ICM20948_FS_SEL_MAX;
}

static void clear(flexnav_example* fw) {
  for (unsigned i = 0u; i < FLEXNAV_EXAMPLE_MAX_SENSORS; ++i) fw->status[i] = FLEXNAV_SENSOR_OK;
  for (unsigned i = 0u; i < FLEXNAV_EXAMPLE_MAX_SENSORS * FLEXNAV_AXES; ++i) fw->samples[i] = 0;
  fw->sequence = 0u;
  fw->failed = 0u;
}

static void mark_failed(flexnav_example* fw, uint8_t sensor, uint8_t status) {
  if (fw->status[sensor] == FLEXNAV_SENSOR_OK) ++fw->failed;
  fw->status[sensor] |= status;
}

int flexnav_example_setup(flexnav_example* fw, const flexnav_example_config* config) {
  clear(fw);
  fw->config = *config;
  if (!config_is_sound(config)) {
    fw->config.sensors = 0u;
    return FLEXNAV_EXAMPLE_BAD_CONFIG;
  }
  fw->period_us = 1000000u / config->rate_hz;
  const uint8_t n = config->sensors;
  /* Each step on all parts, then one wait for all of them: the set-up takes as long for 64 as for 1. */
  for (uint8_t i = 0u; i < n; ++i) icm20948_reset(i);
  flexnav_board_delay_us(ICM20948_RESET_US);
  for (uint8_t i = 0u; i < n; ++i)
    if (icm20948_wake(i) != 0) mark_failed(fw, i, FLEXNAV_SENSOR_NOT_FOUND);
  flexnav_board_delay_us(ICM20948_WAKE_US);
  for (uint8_t i = 0u; i < n; ++i) {
    if (fw->status[i] & FLEXNAV_SENSOR_NOT_FOUND) continue;
    icm20948_configure(i, config->rate_hz, config->accel_fs_sel, config->gyro_fs_sel);
    if (icm20948_start_magnetometer(i) != 0) mark_failed(fw, i, FLEXNAV_SENSOR_NO_MAGNETOMETER);
  }
  return fw->failed ? FLEXNAV_EXAMPLE_SENSOR_FAILED : FLEXNAV_EXAMPLE_OK;
}

/* A missing part is not read: its counts stay the 0 the set-up wrote. */
static void read_sensor(flexnav_example* fw, uint8_t sensor) {
  int16_t* axes = fw->samples + (size_t)sensor * FLEXNAV_AXES;
  if (fw->status[sensor] & FLEXNAV_SENSOR_NOT_FOUND) return;
  icm20948_read_axes(sensor, axes);
  if (fw->status[sensor] & FLEXNAV_SENSOR_NO_MAGNETOMETER) axes[6] = axes[7] = axes[8] = 0;
}

size_t flexnav_example_tick(flexnav_example* fw) {
  /* Stamped at the tick, before the reads: the stamps step by the period, whatever the reads take. */
  const uint32_t now_us = flexnav_board_micros();
  /* DMA: the N burst reads can be one chain of SPI DMA transfers (one descriptor per chip
   * select) started here, the encode in its completion; the UART DMA then sends `frame` while
   * the next tick fills a second buffer (two `frame`s, used in turn). */
  for (uint8_t i = 0u; i < fw->config.sensors; ++i) read_sensor(fw, i);
  const size_t length = flexnav_encode_frame(fw->frame, sizeof fw->frame, fw->sequence, now_us, fw->config.sensors, fw->samples);
  if (length == 0u) return 0u;
  flexnav_board_uart_write(fw->frame, length);
  fw->sequence = (uint16_t)(fw->sequence + 1u);
  return length;
}

void flexnav_example_run(flexnav_example* fw) {
  if (fw->config.sensors == 0u) return;
  flexnav_board_start_tick(fw->period_us);
  while (flexnav_board_wait_tick()) flexnav_example_tick(fw);
}
