#include "simulated_board.h"

#include <stdexcept>

#include "flexnav_board.h"

namespace flexnav {

SimulatedBoard* SimulatedBoard::current = nullptr;

namespace {

std::int16_t swept(long v, int lo, int hi) { return static_cast<std::int16_t>(lo + v % (hi - lo + 1)); }
std::int16_t negated(std::int16_t v) { return v == INT16_MIN ? INT16_MAX : static_cast<std::int16_t>(-v); }

}  // namespace

ChipCounts sweptCounts(int tick, int chip) {
  ChipCounts c;
  for (int a = 0; a < 9; ++a) {
    const long v = 7919L * tick + 104729L * chip + 15485863L * a;
    c[a] = a < 6 ? swept(v, -32768, 32767) : swept(v, -32752, 32752);
  }
  return c;
}

std::array<std::int16_t, 9> wireCountsOf(const ChipCounts& c) {
  return {c[0], c[1], c[2], c[3], c[4], c[5], c[6], negated(c[7]), negated(c[8])};
}

SimulatedBoard::SimulatedBoard(std::size_t sensors, std::uint32_t clock) : chips(sensors), clock_us(clock) {
  if (current) throw std::logic_error("one SimulatedBoard at a time");
  current = this;
}

SimulatedBoard::~SimulatedBoard() { current = nullptr; }

void SimulatedBoard::spiTransfer(std::uint8_t cs, const std::uint8_t* tx, std::uint8_t* rx, std::size_t n) {
  ++spi_transactions;
  spi_bytes += static_cast<long>(n);
  clock_us += static_cast<std::uint32_t>(n);
  if (cs >= chips.size()) {
    ++bad_chip_selects;
    for (std::size_t i = 0; i < n; ++i) rx[i] = 0xFF;  // nobody drives MISO
    return;
  }
  chips[cs].transfer(tx, rx, n);
}

void SimulatedBoard::startTick(std::uint32_t period) {
  period_us = period;
  tick_start_us = clock_us;
  next_tick_us_ = clock_us + period;
}

// Each chip has a new sample at the tick (its output rate is at or above the tick's).
bool SimulatedBoard::waitTick() {
  if (ticks_left_ <= 0) return false;
  --ticks_left_;
  if (static_cast<std::int32_t>(next_tick_us_ - clock_us) > 0) clock_us = next_tick_us_;
  next_tick_us_ += period_us;
  for (std::size_t c = 0; c < chips.size(); ++c) chips[c].sample(counts(ticks_, static_cast<int>(c)));
  ++ticks_;
  return true;
}

}  // namespace flexnav

extern "C" {

void flexnav_board_init(void) {}

void flexnav_board_spi_transfer(uint8_t cs, const uint8_t* tx, uint8_t* rx, size_t n) {
  flexnav::SimulatedBoard::current->spiTransfer(cs, tx, rx, n);
}

uint32_t flexnav_board_micros(void) { return flexnav::SimulatedBoard::current->clock_us; }

void flexnav_board_delay_us(uint32_t us) { flexnav::SimulatedBoard::current->clock_us += us; }

void flexnav_board_start_tick(uint32_t period_us) { flexnav::SimulatedBoard::current->startTick(period_us); }

int flexnav_board_wait_tick(void) { return flexnav::SimulatedBoard::current->waitTick() ? 1 : 0; }

void flexnav_board_uart_write(const uint8_t* bytes, size_t n) {
  std::vector<std::uint8_t>& uart = flexnav::SimulatedBoard::current->uart;
  uart.insert(uart.end(), bytes, bytes + n);
}

}  // extern "C"
