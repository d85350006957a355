#pragma once
// A simulated board for the example firmware (resources/firmware/example/flexnav_board.h): N
// simulated ICM-20948s on the SPI bus, a microsecond clock that the waits, the SPI bytes (1 us
// each, about 8 MHz) and the ticks move on, and the UART's bytes kept. The board functions act on
// the one SimulatedBoard alive.
#include <cstdint>
#include <functional>
#include <vector>

#include "simulated_icm20948.h"

namespace flexnav {

/// The counts chip `chip` measures at tick `tick`, sweeping the int16 range (the AK09916's +-32752).
ChipCounts sweptCounts(int tick, int chip);
/// What the wire carries for `counts`: ax..gz as they are, the AK09916's axes in the accelerometer's (hx, -hy, -hz).
std::array<std::int16_t, 9> wireCountsOf(const ChipCounts& counts);

class SimulatedBoard {
 public:
  explicit SimulatedBoard(std::size_t sensors, std::uint32_t clock_us = 0);
  ~SimulatedBoard();
  SimulatedBoard(const SimulatedBoard&) = delete;
  SimulatedBoard& operator=(const SimulatedBoard&) = delete;

  /// `flexnav_board_wait_tick` grants this many ticks, then says stop.
  void allowTicks(long ticks) { ticks_left_ = ticks; }

  std::vector<SimulatedIcm20948> chips;
  std::function<ChipCounts(int tick, int chip)> counts = sweptCounts;  // each chip's sample at each tick
  std::vector<std::uint8_t> uart;
  std::uint32_t clock_us;
  std::uint32_t tick_start_us = 0;  // the clock when the tick's timer started
  std::uint32_t period_us = 0;
  long spi_transactions = 0;
  long spi_bytes = 0;
  long bad_chip_selects = 0;

  // The board functions' bodies.
  void spiTransfer(std::uint8_t cs, const std::uint8_t* tx, std::uint8_t* rx, std::size_t n);
  void startTick(std::uint32_t period);
  bool waitTick();

  static SimulatedBoard* current;

 private:
  long ticks_left_ = 0;
  int ticks_ = 0;
  std::uint32_t next_tick_us_ = 0;
};

}  // namespace flexnav
