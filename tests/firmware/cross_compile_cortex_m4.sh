#!/usr/bin/env bash
# Cross-compiles the firmware encoder and the example for a Cortex-M4 with no C library and no
# libgcc, and links them with the board template: an unresolved symbol (a library call, a
# soft-float helper, a board function missing) fails the link. Prints the sizes.
#   cross_compile_cortex_m4.sh FIRMWARE_DIR TEST_DIR OUT_DIR
# Exit 77 (skipped) without arm-none-eabi-gcc (Debian: gcc-arm-none-eabi).
set -euo pipefail
firmware=$1 test_dir=$2 out=$3
if ! command -v arm-none-eabi-gcc > /dev/null; then
  echo "arm-none-eabi-gcc not found: skipped (Debian package gcc-arm-none-eabi)"
  exit 77
fi
mkdir -p "$out"
cflags=(-std=c99 -pedantic -Wall -Wextra -Werror -mcpu=cortex-m4 -mthumb -Os -ffreestanding -fno-builtin
        -ffunction-sections -fdata-sections -I "$firmware" -I "$firmware/example")
sources=("$firmware/flexnav_frame.c" "$firmware/example/icm20948.c" "$firmware/example/flexnav_example.c"
         "$firmware/example/main.c" "$firmware/example/flexnav_board_template.c" "$test_dir/cortex_m4/startup.c")
objects=()
for source in "${sources[@]}"; do
  object="$out/$(basename "$source" .c).o"
  arm-none-eabi-gcc "${cflags[@]}" -c "$source" -o "$object"
  objects+=("$object")
done
arm-none-eabi-gcc "${cflags[@]}" -nostdlib -nostartfiles -Wl,--gc-sections -T "$test_dir/cortex_m4/cortex_m4.ld" \
  -Wl,-Map="$out/firmware.map" "${objects[@]}" -o "$out/firmware.elf"
arm-none-eabi-size "${objects[@]:0:3}" "$out/firmware.elf"
# The link kept the code that runs (gc-sections drops what main cannot reach).
for symbol in flexnav_encode_frame flexnav_crc16 flexnav_example_setup flexnav_example_tick icm20948_read_axes; do
  arm-none-eabi-nm "$out/firmware.elf" | grep -q " T $symbol\$" || { echo "firmware.elf lacks $symbol"; exit 1; }
done
echo "cross_compile_cortex_m4: firmware.elf links for a Cortex-M4 (no libc, no libgcc)"
