/* What the example firmware needs from a board: the functions a port implements (README.md).
 * Nothing here allocates; none of these is called from an interrupt by the example. */
#ifndef FLEXNAV_BOARD_H
#define FLEXNAV_BOARD_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Clocks, pins, SPI, UART (or USB CDC) and the tick's timer: called once, before anything else. */
void flexnav_board_init(void);

/* One SPI transaction with sensor `cs` (0..N-1; the board maps it to that sensor's chip select):
 * chip select low, `n` bytes clocked out of `tx` while `n` bytes are clocked into `rx`, chip
 * select high. The ICM-20948 takes SPI mode 0 or 3, MSB first, up to 7 MHz. `rx` is never NULL.
 * A DMA port starts the transfer here and waits for its completion (or see flexnav_example.c). */
void flexnav_board_spi_transfer(uint8_t cs, const uint8_t* tx, uint8_t* rx, size_t n);

/* A free-running microsecond clock; wraps after 2^32 us (71.6 min), as the wire protocol's does. */
uint32_t flexnav_board_micros(void);

/* Busy-waits (or sleeps) at least `us` microseconds; only the set-up waits. */
void flexnav_board_delay_us(uint32_t us);

/* Starts a periodic timer of `period_us`: from then on flexnav_board_wait_tick returns once per period. */
void flexnav_board_start_tick(uint32_t period_us);

/* Waits for the timer's next period (e.g. WFI until its interrupt has set a flag, then clears
 * it); returns at once when that period has already begun. Returns 0 to end streaming (a board
 * that streams until power-off returns 1 always). */
int flexnav_board_wait_tick(void);

/* Sends `n` bytes to the host, in order, all of them; may return before they have left (a DMA
 * port then must not let the next frame overwrite them: see flexnav_example.c). */
void flexnav_board_uart_write(const uint8_t* bytes, size_t n);

#ifdef __cplusplus
}
#endif

#endif
