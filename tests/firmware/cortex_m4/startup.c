/* The least start-up a Cortex-M4 needs to run main (the build check's; a port uses its vendor's):
 * the vector table's stack pointer and reset handler, .data copied from flash, .bss zeroed. */
#include <stdint.h>

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
int main(void);
void Reset_Handler(void);

__attribute__((section(".isr_vector"), used)) static const uintptr_t vectors[2] = {(uintptr_t)&_estack,
                                                                                  (uintptr_t)Reset_Handler};

void Reset_Handler(void) {
  /* volatile: the compiler must not make these loops a call to memcpy or memset, which is not linked. */
  volatile uint32_t* dst = &_sdata;
  for (const uint32_t* src = &_sidata; dst < &_edata;) *dst++ = *src++;
  for (dst = &_sbss; dst < &_ebss;) *dst++ = 0u;
  main();
  for (;;) {
  }
}
