/* The example firmware's entry: FLEXNAV_EXAMPLE_SENSORS ICM-20948s at FLEXNAV_EXAMPLE_RATE_HZ
 * (compile-time, e.g. -DFLEXNAV_EXAMPLE_SENSORS=16). */
#include "flexnav_board.h"
#include "flexnav_example.h"

#ifndef FLEXNAV_EXAMPLE_SENSORS
#define FLEXNAV_EXAMPLE_SENSORS 32u
#endif
#ifndef FLEXNAV_EXAMPLE_RATE_HZ
#define FLEXNAV_EXAMPLE_RATE_HZ 200u
#endif

static flexnav_example firmware; /* static: its 2.4 kB (FLEXNAV_EXAMPLE_MAX_SENSORS 64) stay off the stack */

int main(void) {
  flexnav_board_init();
  flexnav_example_config config = flexnav_example_default_config(FLEXNAV_EXAMPLE_SENSORS);
  config.rate_hz = FLEXNAV_EXAMPLE_RATE_HZ;
  /* A failed sensor streams as zero counts (flexnav_example.h); a refused set-up streams nothing. */
  flexnav_example_setup(&firmware, &config);
  flexnav_example_run(&firmware);
  for (;;) {
  }
}
