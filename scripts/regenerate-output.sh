#!/usr/bin/env bash
# Regenerates every figure in output/ from the examples (and the tradeoff chart from the CLI).
set -euo pipefail
cd "$(dirname "$0")/.."
for example in examples/*.rs; do
  name=$(basename "$example" .rs)
  case "$name" in stage_table|adaptive_tradeoff|gif_palette|thread_scaling) continue ;; esac   # print tables, write no figure
  cargo run --release --quiet --example "$name"
done
# The chart is redrawn from the saved rows; pass --measure to measure them again (on a quiet
# machine: the times are what the chart shows).
if [[ "${1:-}" == "--measure" ]]; then
  cargo run --release --quiet -- tradeoff --plot output/tradeoff.png --csv output/tradeoff.csv > output/tradeoff.txt
else
  cargo run --release --quiet -- tradeoff --from-csv output/tradeoff.csv --plot output/tradeoff.png > output/tradeoff.txt
fi
du -ch output/* | tail -1
