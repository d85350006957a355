#include "icm20948.h"

#include "flexnav_board.h"
#include "icm20948_registers.h"

/* An SLV4 transfer completes at the I2C master's next cycle (the sample rate): 20 ms of polls. */
#define SLV4_POLL_US 100u
#define SLV4_POLLS 200u
#define AK09916_RESET_US 1000u

static void write_register(uint8_t cs, uint8_t address, uint8_t value) {
  const uint8_t tx[2] = {(uint8_t)(address & 0x7Fu), value};
  uint8_t rx[2];
  flexnav_board_spi_transfer(cs, tx, rx, 2u);
}

static uint8_t read_register(uint8_t cs, uint8_t address) {
  const uint8_t tx[2] = {(uint8_t)(address | ICM20948_SPI_READ), 0u};
  uint8_t rx[2];
  flexnav_board_spi_transfer(cs, tx, rx, 2u);
  return rx[1];
}

static void select_bank(uint8_t cs, unsigned bank) { write_register(cs, ICM20948_REG_BANK_SEL, (uint8_t)ICM20948_BANK(bank)); }

void icm20948_reset(uint8_t cs) {
  select_bank(cs, 0u);
  write_register(cs, ICM20948_PWR_MGMT_1, ICM20948_PWR_MGMT_1_DEVICE_RESET);
}

int icm20948_wake(uint8_t cs) {
  select_bank(cs, 0u);
  if (read_register(cs, ICM20948_WHO_AM_I) != ICM20948_WHO_AM_I_VALUE) return -1;
  write_register(cs, ICM20948_PWR_MGMT_1, ICM20948_PWR_MGMT_1_CLKSEL_AUTO);
  write_register(cs, ICM20948_USER_CTRL, ICM20948_USER_CTRL_I2C_IF_DIS);
  write_register(cs, ICM20948_PWR_MGMT_2, 0x00u);
  return 0;
}

/* DLPFCFG with a 3 dB bandwidth below half the rate: 2 (about 120 Hz), 3 (51), 4 (24), 5 (12). */
static uint8_t low_pass_for(uint16_t rate_hz) {
  if (rate_hz >= 250u) return 2u;
  if (rate_hz >= 110u) return 3u;
  if (rate_hz >= 50u) return 4u;
  return 5u;
}

void icm20948_configure(uint8_t cs, uint16_t rate_hz, uint8_t accel_fs_sel, uint8_t gyro_fs_sel) {
  /* The largest dividers whose output rate is still at or above the tick's: every tick reads a fresh sample. */
  const unsigned gyro_divider = ICM20948_GYRO_ODR_HZ / rate_hz - 1u;
  const unsigned accel_divider = ICM20948_ACCEL_ODR_HZ / rate_hz - 1u;
  const uint8_t low_pass = (uint8_t)ICM20948_CONFIG_DLPFCFG(low_pass_for(rate_hz));
  select_bank(cs, 2u);
  write_register(cs, ICM20948_GYRO_SMPLRT_DIV, (uint8_t)gyro_divider);
  write_register(cs, ICM20948_GYRO_CONFIG_1, (uint8_t)(low_pass | ICM20948_CONFIG_FS_SEL(gyro_fs_sel) | ICM20948_CONFIG_FCHOICE));
  write_register(cs, ICM20948_ACCEL_SMPLRT_DIV_1, (uint8_t)(accel_divider >> 8));
  write_register(cs, ICM20948_ACCEL_SMPLRT_DIV_2, (uint8_t)(accel_divider & 0xFFu));
  write_register(cs, ICM20948_ACCEL_CONFIG, (uint8_t)(low_pass | ICM20948_CONFIG_FS_SEL(accel_fs_sel) | ICM20948_CONFIG_FCHOICE));
  write_register(cs, ICM20948_ODR_ALIGN_EN, 0x01u);
  select_bank(cs, 0u);
}

/* Polls I2C_MST_STATUS (bank 0) until I2C_SLV4_DONE; returns the status, 0 on a timeout. */
static uint8_t wait_slv4(uint8_t cs) {
  select_bank(cs, 0u);
  for (unsigned i = 0u; i < SLV4_POLLS; ++i) {
    const uint8_t status = read_register(cs, ICM20948_I2C_MST_STATUS);
    if (status & ICM20948_I2C_MST_STATUS_SLV4_DONE) return status;
    flexnav_board_delay_us(SLV4_POLL_US);
  }
  return 0u;
}

/* One byte to (`in` NULL) or from the AK09916 through I2C_SLV4. Bank 3 on entry and on return;
 * 0, or -1 on a NACK or a timeout. */
static int ak09916_transfer(uint8_t cs, uint8_t reg, uint8_t out, uint8_t* in) {
  write_register(cs, ICM20948_I2C_SLV4_ADDR, (uint8_t)(AK09916_I2C_ADDRESS | (in ? ICM20948_I2C_SLV_RNW : 0u)));
  write_register(cs, ICM20948_I2C_SLV4_REG, reg);
  if (!in) write_register(cs, ICM20948_I2C_SLV4_DO, out);
  write_register(cs, ICM20948_I2C_SLV4_CTRL, ICM20948_I2C_SLV_EN);
  const uint8_t status = wait_slv4(cs);
  select_bank(cs, 3u);
  if (!(status & ICM20948_I2C_MST_STATUS_SLV4_DONE) || (status & ICM20948_I2C_MST_STATUS_SLV4_NACK)) return -1;
  if (in) *in = read_register(cs, ICM20948_I2C_SLV4_DI);
  return 0;
}

static int ak09916_start(uint8_t cs) {
  uint8_t id = 0u;
  if (ak09916_transfer(cs, AK09916_CNTL3, AK09916_CNTL3_SRST, 0) != 0) return -1;
  flexnav_board_delay_us(AK09916_RESET_US);
  if (ak09916_transfer(cs, AK09916_WIA2, 0u, &id) != 0 || id != AK09916_WIA2_VALUE) return -1;
  return ak09916_transfer(cs, AK09916_CNTL2, AK09916_CNTL2_CONTINUOUS_100HZ, 0);
}

int icm20948_start_magnetometer(uint8_t cs) {
  select_bank(cs, 0u);
  write_register(cs, ICM20948_USER_CTRL, ICM20948_USER_CTRL_I2C_IF_DIS | ICM20948_USER_CTRL_I2C_MST_EN);
  select_bank(cs, 3u);
  write_register(cs, ICM20948_I2C_MST_CTRL, ICM20948_I2C_MST_CTRL_P_NSR | ICM20948_I2C_MST_CLK_345_KHZ);
  const int result = ak09916_start(cs);
  if (result == 0) {
    write_register(cs, ICM20948_I2C_SLV0_ADDR, AK09916_I2C_ADDRESS | ICM20948_I2C_SLV_RNW);
    write_register(cs, ICM20948_I2C_SLV0_REG, AK09916_HXL);
    write_register(cs, ICM20948_I2C_SLV0_CTRL, ICM20948_I2C_SLV_EN | AK09916_READ_BYTES);
  }
  select_bank(cs, 0u);
  return result;
}

/* Two's complement without the implementation-defined conversion of a uint16_t above 32767. */
static int16_t as_int16(unsigned u) { return u < 0x8000u ? (int16_t)u : (int16_t)((int32_t)u - 65536); }
static int16_t big_endian(const uint8_t* p) { return as_int16(((unsigned)p[0] << 8) | p[1]); }
static int16_t little_endian(const uint8_t* p) { return as_int16(((unsigned)p[1] << 8) | p[0]); }
static int16_t negated(int16_t v) { return v == INT16_MIN ? INT16_MAX : (int16_t)-v; }

void icm20948_read_axes(uint8_t cs, int16_t axes[9]) {
  static const uint8_t tx[ICM20948_BURST_BYTES] = {ICM20948_ACCEL_XOUT_H | ICM20948_SPI_READ};
  uint8_t rx[ICM20948_BURST_BYTES];
  flexnav_board_spi_transfer(cs, tx, rx, ICM20948_BURST_BYTES);
  const uint8_t* data = rx + 1;  /* ACCEL_XOUT_H onward */
  for (unsigned a = 0u; a < 6u; ++a) axes[a] = big_endian(data + 2u * a);
  const uint8_t* mag = data + (ICM20948_EXT_SLV_SENS_DATA_00 - ICM20948_ACCEL_XOUT_H);
  axes[6] = little_endian(mag);
  axes[7] = negated(little_endian(mag + 2));
  axes[8] = negated(little_endian(mag + 4));
}
