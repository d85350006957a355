#pragma once
// A simulated ICM-20948 with its AK09916 behind the auxiliary I2C master: a register file per
// bank that answers SPI transactions as the part does, as far as the example firmware uses it
// (resources/firmware/example/icm20948_registers.h). A new output sample fills the big-endian
// accel and gyro registers and, through I2C_SLV0, the AK09916's little-endian ones.
#include <array>
#include <cstddef>
#include <cstdint>

namespace flexnav {

// ax ay az gx gy gz in the ICM-20948's axes, then hx hy hz in the AK09916's own: counts as the parts measure them.
using ChipCounts = std::array<std::int16_t, 9>;

class SimulatedAk09916 {
 public:
  SimulatedAk09916() { reset(); }
  void reset();
  std::uint8_t read(std::uint8_t address) const { return registers_[address]; }
  void write(std::uint8_t address, std::uint8_t value);
  /// A measurement, stored when in continuous mode (CNTL2).
  void measure(std::int16_t hx, std::int16_t hy, std::int16_t hz);

  bool answers = true;  // false: every I2C transfer to it is NACKed

 private:
  std::array<std::uint8_t, 256> registers_{};
};

class SimulatedIcm20948 {
 public:
  explicit SimulatedIcm20948(std::uint8_t who_am_i = 0xEA) : who_am_i_(who_am_i) { reset(); }

  /// One SPI transaction: the address byte, then `n - 1` bytes read or written at consecutive addresses.
  void transfer(const std::uint8_t* tx, std::uint8_t* rx, std::size_t n);
  /// A new output sample (nothing while asleep or with the axes off).
  void sample(const ChipCounts& counts);

  /// No part on this chip select: MISO floats high, every byte reads 0xFF.
  static SimulatedIcm20948 absent() {
    SimulatedIcm20948 chip(0xFF);
    chip.present_ = false;
    return chip;
  }

  std::uint8_t registerAt(int bank, std::uint8_t address) const { return banks_[bank][address]; }
  int bank() const { return bank_; }
  SimulatedAk09916& magnetometer() { return ak_; }
  const SimulatedAk09916& magnetometer() const { return ak_; }

 private:
  void reset();
  std::uint8_t read(std::uint8_t address);
  void write(std::uint8_t address, std::uint8_t value);
  void runSlv4();
  void runSlv0();
  bool masterOn() const;

  std::uint8_t who_am_i_;
  bool present_ = true;
  int bank_ = 0;
  std::array<std::array<std::uint8_t, 128>, 4> banks_{};
  SimulatedAk09916 ak_;
};

}  // namespace flexnav
