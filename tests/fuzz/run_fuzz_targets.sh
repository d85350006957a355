#!/usr/bin/env bash
# Builds every libFuzzer target (FLEXNAV_FUZZ, clang, ASan + UBSan) in BUILD and runs each one for
# SECONDS on a scratch copy of its committed seeds (tests/fuzz/corpus_<target minus fuzz_>).
# Fails on the first crash, leak or sanitizer report. Usage: run_fuzz_targets.sh SOURCE BUILD SECONDS
set -euo pipefail
source_dir="$1" build_dir="$2" seconds="${3:-30}"
cmake -S "$source_dir" -B "$build_dir" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DFLEXNAV_FUZZ=ON -DFLEXNAV_WITH_VTK=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo > "$build_dir.log" 2>&1 \
  || { tail -20 "$build_dir.log"; exit 1; }
targets=$(sed -n 's/^ *add_executable(\(fuzz_[a-z_]*\) .*/\1/p' "$source_dir/tests/CMakeLists.txt")
[ -n "$targets" ] || { echo "no fuzz targets found"; exit 1; }
for target in $targets; do
  cmake --build "$build_dir" -j "$(nproc)" --target "$target" >> "$build_dir.log" 2>&1 || { tail -20 "$build_dir.log"; exit 1; }
  corpus=$(mktemp -d)
  cp -r "$source_dir/tests/fuzz/corpus_${target#fuzz_}/." "$corpus/"
  echo "$target: $seconds s from $(ls "$corpus" | wc -l) seeds"
  "$build_dir/bin/$target" "$corpus" -max_total_time="$seconds" -print_final_stats=1 2>&1 | grep -E "stat::number_of_executed_units|ERROR|SUMMARY|Done" || true
  status=${PIPESTATUS[0]}
  rm -rf "$corpus"
  [ "$status" -eq 0 ] || { echo "$target: crashed (exit $status)"; exit 1; }
done
echo "all fuzz targets ran without a crash"
