/* One ICM-20948 and its AK09916 on the SPI bus, through the board's flexnav_board_spi_transfer:
 * the set-up steps and the tick's burst read. Portable C99, no allocation, no floating point. */
#ifndef ICM20948_H
#define ICM20948_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Waits the caller owes the parts (the set-up runs them once for all sensors together). */
#define ICM20948_RESET_US 100000u  /* after DEVICE_RESET: the part's start-up time, with margin */
#define ICM20948_WAKE_US 40000u    /* after leaving sleep: the gyroscope's start-up time, with margin */
#define ICM20948_RATE_MIN_HZ 25u   /* the low-pass filters used have cut-offs below half of these rates */
#define ICM20948_RATE_MAX_HZ 1100u /* the gyroscope's output rate with GYRO_SMPLRT_DIV = 0 */
#define ICM20948_FS_SEL_MAX 3u

/* What one burst read clocks: the address byte, ACCEL_XOUT_H .. TEMP_OUT_L, the AK09916's HXL .. ST2. */
#define ICM20948_BURST_BYTES 23u

/* Sets DEVICE_RESET in PWR_MGMT_1 (bank 0): every register to its default, the part asleep. */
void icm20948_reset(uint8_t cs);

/* After the reset wait: checks WHO_AM_I, wakes the part (PWR_MGMT_1: SLEEP off, CLKSEL auto),
 * turns its I2C slave interface off (USER_CTRL I2C_IF_DIS: SPI only) and every axis on
 * (PWR_MGMT_2). Returns 0, or -1 when WHO_AM_I is not 0xEA (and leaves that part asleep). */
int icm20948_wake(uint8_t cs);

/* Bank 2: sample-rate dividers for an output rate at or just above `rate_hz`, the low-pass
 * filters below half of it, full scales ACCEL_FS_SEL `accel_fs_sel` (0: +-2 g, 16384 LSB/g ...
 * 3: +-16 g) and GYRO_FS_SEL `gyro_fs_sel` (0: +-250 dps, 131 LSB/dps; 1: +-500 dps, 65.5 ...
 * 3: +-2000 dps); outputs aligned (ODR_ALIGN_EN). Needs ICM20948_RATE_MIN_HZ <= rate_hz <=
 * ICM20948_RATE_MAX_HZ and full scales up to ICM20948_FS_SEL_MAX. Leaves bank 0 selected. */
void icm20948_configure(uint8_t cs, uint16_t rate_hz, uint8_t accel_fs_sel, uint8_t gyro_fs_sel);

/* Starts the auxiliary I2C master (USER_CTRL I2C_MST_EN, I2C_MST_CTRL), resets the AK09916
 * (CNTL3 SRST), checks it (WIA2), sets its continuous 100 Hz mode (CNTL2) and lets I2C_SLV0 read
 * HXL .. ST2 into EXT_SLV_SENS_DATA_00 .. 07 at every sample. Returns 0, or -1 when the AK09916
 * does not answer or is not one. Leaves bank 0 selected. */
int icm20948_start_magnetometer(uint8_t cs);

/* One burst read from ACCEL_XOUT_H (bank 0 selected): `axes` = ax ay az gx gy gz mx my mz, raw
 * counts, all in the accelerometer's axes: the big-endian accel and gyro registers as they are,
 * the little-endian AK09916 registers turned into those axes (mx, -my, -mz; -32768 held at
 * 32767, a count the AK09916 never gives: its range is +-32752). */
void icm20948_read_axes(uint8_t cs, int16_t axes[9]);

#ifdef __cplusplus
}
#endif

#endif
