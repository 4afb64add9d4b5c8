#!/usr/bin/env bash
# Regenerates every figure in output/ from the examples (and the tradeoff chart from the CLI).
set -euo pipefail
cd "$(dirname "$0")/.."
for example in examples/*.rs; do
  name=$(basename "$example" .rs)
  case "$name" in stage_table|adaptive_tradeoff) continue ;; esac   # print tables, write no figure
  cargo run --release --quiet --example "$name"
done
cargo run --release --quiet -- tradeoff --plot output/tradeoff.png --csv output/tradeoff.csv > output/tradeoff.txt
du -ch output/* | tail -1
