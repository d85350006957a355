/* The board functions a port fills in (flexnav_board.h), each empty here: a new board starts
 * from this file. It compiles and links as it is (the Cortex-M4 build check links it), sending
 * frames of zero counts to nowhere. */
#include "flexnav_board.h"

void flexnav_board_init(void) {
  /* Clocks; SPI master (mode 0 or 3, <= 7 MHz, MSB first) and one GPIO chip select per sensor,
   * all high; the UART (e.g. 2 Mbaud 8N1) or USB CDC; a microsecond timer. */
}

void flexnav_board_spi_transfer(uint8_t cs, const uint8_t* tx, uint8_t* rx, size_t n) {
  /* Chip select `cs` low; per byte: write tx[i] to the data register, wait RXNE, rx[i] = data
   * register; wait until not busy; chip select `cs` high. */
  (void)cs;
  (void)tx;
  for (size_t i = 0; i < n; ++i) rx[i] = 0u;
}

uint32_t flexnav_board_micros(void) {
  /* A 32-bit timer counting at 1 MHz (or the cycle counter divided by the clock in MHz). */
  return 0u;
}

void flexnav_board_delay_us(uint32_t us) {
  /* Spin until flexnav_board_micros() - start >= us (unsigned: right across the wrap). */
  (void)us;
}

void flexnav_board_start_tick(uint32_t period_us) {
  /* A timer interrupt every `period_us`, whose handler sets a volatile flag. */
  (void)period_us;
}

int flexnav_board_wait_tick(void) {
  /* while (!tick_flag) __WFI(); tick_flag = 0; */
  return 1;
}

void flexnav_board_uart_write(const uint8_t* bytes, size_t n) {
  /* Per byte: wait TXE, write the data register (or hand `bytes` to the UART's DMA). */
  (void)bytes;
  (void)n;
}
