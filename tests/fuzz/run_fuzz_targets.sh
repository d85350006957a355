#!/usr/bin/env bash
# Builds every libFuzzer target (FLEXNAV_FUZZ, clang, ASan + UBSan) in BUILD and runs each one for
# SECONDS on a scratch copy of its committed seeds (tests/fuzz/corpus_<target minus fuzz_>).
# Fails on the first crash, leak or sanitizer report. Usage: run_fuzz_targets.sh SOURCE BUILD SECONDS
set -euo pipefail
source_dir="$1" build_dir="$2" seconds="${3:-30}"
cmake -S "$source_dir" -B "$build_dir" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DFLEXNAV_FUZZ=ON -DFLEXNAV_WITH_VTK=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo > "$build_dir.log" 2>&1 \
  || { tail -20 "$build_dir.log"; exit 1; }
targets=$(cd "$source_dir/tests/fuzz" && ls fuzz_*.cpp | sed 's/\.cpp$//')
[ -n "$targets" ] || { echo "no fuzz targets found"; exit 1; }
for target in $targets; do
  cmake --build "$build_dir" -j "$(nproc)" --target "$target" >> "$build_dir.log" 2>&1 || { tail -20 "$build_dir.log"; exit 1; }
  corpus=$(mktemp -d)
  cp -r "$source_dir/tests/fuzz/corpus_${target#fuzz_}/." "$corpus/"
  echo "$target: $seconds s from $(ls "$corpus" | wc -l) seeds"
  status=0
  "$build_dir/bin/$target" "$corpus" -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="$build_dir/" \
    > "$build_dir/$target.log" 2>&1 || status=$?
  grep -E "stat::number_of_executed_units|ERROR|SUMMARY|Done|error text" "$build_dir/$target.log" || true
  rm -rf "$corpus"
  [ "$status" -eq 0 ] || { tail -40 "$build_dir/$target.log"; echo "$target: crashed (exit $status; the input is in $build_dir)"; exit 1; }
done
echo "all fuzz targets ran without a crash"
