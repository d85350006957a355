#include "simulated_icm20948.h"

#include "icm20948_registers.h"

namespace flexnav {

namespace {

constexpr std::uint8_t kAkWia1 = 0x00, kAkWia1Value = 0x48, kAkSt1 = 0x10, kAkSt1Drdy = 0x01;
constexpr std::uint8_t kPwrMgmt1Default = ICM20948_PWR_MGMT_1_SLEEP | ICM20948_PWR_MGMT_1_CLKSEL_AUTO;  // 0x41

void putBigEndian(std::uint8_t* p, std::int16_t v) {
  p[0] = static_cast<std::uint8_t>(static_cast<std::uint16_t>(v) >> 8);
  p[1] = static_cast<std::uint8_t>(v & 0xFF);
}

}  // namespace

void SimulatedAk09916::reset() {
  registers_.fill(0);
  registers_[kAkWia1] = kAkWia1Value;
  registers_[AK09916_WIA2] = AK09916_WIA2_VALUE;
}

void SimulatedAk09916::write(std::uint8_t address, std::uint8_t value) {
  if (address == AK09916_CNTL3 && (value & AK09916_CNTL3_SRST)) return reset();
  if (address == AK09916_CNTL2) registers_[address] = value;
}

void SimulatedAk09916::measure(std::int16_t hx, std::int16_t hy, std::int16_t hz) {
  if (registers_[AK09916_CNTL2] != AK09916_CNTL2_CONTINUOUS_100HZ) return;
  const std::int16_t h[3] = {hx, hy, hz};
  for (int a = 0; a < 3; ++a) {  // little-endian: HXL first
    registers_[AK09916_HXL + 2 * a] = static_cast<std::uint8_t>(h[a] & 0xFF);
    registers_[AK09916_HXL + 2 * a + 1] = static_cast<std::uint8_t>(static_cast<std::uint16_t>(h[a]) >> 8);
  }
  registers_[kAkSt1] = kAkSt1Drdy;
}

void SimulatedIcm20948::reset() {
  for (auto& bank : banks_) bank.fill(0);
  bank_ = 0;
  banks_[0][ICM20948_WHO_AM_I] = who_am_i_;
  banks_[0][ICM20948_PWR_MGMT_1] = kPwrMgmt1Default;
}

void SimulatedIcm20948::transfer(const std::uint8_t* tx, std::uint8_t* rx, std::size_t n) {
  if (n == 0) return;
  if (!present_) {
    for (std::size_t i = 0; i < n; ++i) rx[i] = 0xFF;
    return;
  }
  const bool reading = tx[0] & ICM20948_SPI_READ;
  const std::uint8_t address = tx[0] & 0x7F;
  rx[0] = 0;
  for (std::size_t i = 1; i < n; ++i) {
    const auto at = static_cast<std::uint8_t>((address + i - 1) & 0x7F);
    rx[i] = reading ? read(at) : 0;
    if (!reading) write(at, tx[i]);
  }
}

std::uint8_t SimulatedIcm20948::read(std::uint8_t address) {
  if (address == ICM20948_REG_BANK_SEL) return static_cast<std::uint8_t>(ICM20948_BANK(bank_));
  const std::uint8_t value = banks_[bank_][address];
  if (bank_ == 0 && address == ICM20948_I2C_MST_STATUS) banks_[0][address] = 0;  // cleared by reading
  return value;
}

void SimulatedIcm20948::write(std::uint8_t address, std::uint8_t value) {
  if (address == ICM20948_REG_BANK_SEL) {
    bank_ = (value >> 4) & 3;
    return;
  }
  if (bank_ == 0 && address == ICM20948_WHO_AM_I) return;  // read-only
  if (bank_ == 0 && address == ICM20948_PWR_MGMT_1 && (value & ICM20948_PWR_MGMT_1_DEVICE_RESET)) return reset();
  banks_[bank_][address] = value;
  if (bank_ == 3 && address == ICM20948_I2C_SLV4_CTRL && (value & ICM20948_I2C_SLV_EN)) runSlv4();
}

bool SimulatedIcm20948::masterOn() const {
  return (banks_[0][ICM20948_USER_CTRL] & ICM20948_USER_CTRL_I2C_MST_EN) && !(banks_[0][ICM20948_PWR_MGMT_1] & ICM20948_PWR_MGMT_1_SLEEP);
}

// A one-byte transfer with the AK09916; a master that is off never completes it.
void SimulatedIcm20948::runSlv4() {
  std::array<std::uint8_t, 128>& b3 = banks_[3];
  b3[ICM20948_I2C_SLV4_CTRL] &= static_cast<std::uint8_t>(~ICM20948_I2C_SLV_EN);
  if (!masterOn()) return;
  const std::uint8_t target = b3[ICM20948_I2C_SLV4_ADDR];
  std::uint8_t status = ICM20948_I2C_MST_STATUS_SLV4_DONE;
  if ((target & 0x7F) != AK09916_I2C_ADDRESS || !ak_.answers)
    status |= ICM20948_I2C_MST_STATUS_SLV4_NACK;
  else if (target & ICM20948_I2C_SLV_RNW)
    b3[ICM20948_I2C_SLV4_DI] = ak_.read(b3[ICM20948_I2C_SLV4_REG]);
  else
    ak_.write(b3[ICM20948_I2C_SLV4_REG], b3[ICM20948_I2C_SLV4_DO]);
  banks_[0][ICM20948_I2C_MST_STATUS] |= status;
}

// I2C_SLV0's read at every sample, into EXT_SLV_SENS_DATA_00 onward.
void SimulatedIcm20948::runSlv0() {
  const std::array<std::uint8_t, 128>& b3 = banks_[3];
  const std::uint8_t ctrl = b3[ICM20948_I2C_SLV0_CTRL];
  if (!masterOn() || !(ctrl & ICM20948_I2C_SLV_EN) || !ak_.answers) return;
  if (b3[ICM20948_I2C_SLV0_ADDR] != (AK09916_I2C_ADDRESS | ICM20948_I2C_SLV_RNW)) return;
  for (int i = 0; i < (ctrl & 0x0F); ++i)
    banks_[0][ICM20948_EXT_SLV_SENS_DATA_00 + i] = ak_.read(static_cast<std::uint8_t>(b3[ICM20948_I2C_SLV0_REG] + i));
}

void SimulatedIcm20948::sample(const ChipCounts& counts) {
  std::array<std::uint8_t, 128>& b0 = banks_[0];
  if ((b0[ICM20948_PWR_MGMT_1] & ICM20948_PWR_MGMT_1_SLEEP) || b0[ICM20948_PWR_MGMT_2] != 0) return;
  for (int a = 0; a < 6; ++a) putBigEndian(&b0[ICM20948_ACCEL_XOUT_H + 2 * a], counts[a]);
  putBigEndian(&b0[ICM20948_TEMP_OUT_H], 1234);
  ak_.measure(counts[6], counts[7], counts[8]);
  runSlv0();
}

}  // namespace flexnav
