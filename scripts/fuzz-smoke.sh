#!/usr/bin/env bash
# Bounded fuzz smoke run: every cargo-fuzz target of fuzz/ for SECONDS
# seconds (default 20) from the committed seeds (fuzz/seeds/<target>), with
# ASan (cargo fuzz's default). Installs cargo-fuzz if missing. A crash, a
# sanitizer report or a failed assertion in a target fails the script; the
# reproducer is left in fuzz/artifacts/<target>/.
# Usage: bash scripts/fuzz-smoke.sh [SECONDS] [targets...]
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-20}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(special_radiation atmosphere emission fourier disk)
start=$(date +%s)
if ! cargo fuzz --version >/dev/null 2>&1; then
  cargo install cargo-fuzz --locked
fi
export RUSTC_BOOTSTRAP=1
cargo fuzz build -O
for t in "${targets[@]}"; do
  corpus=fuzz/corpus/$t
  mkdir -p "$corpus"
  echo "--- fuzz $t (${secs} s)"
  log=fuzz/artifacts/$t.log
  mkdir -p fuzz/artifacts
  if cargo fuzz run -O "$t" "$corpus" "fuzz/seeds/$t" -- -max_total_time="$secs" -max_len=512 \
       -print_final_stats=1 >"$log" 2>&1; then ok=1; else ok=0; fi
  grep -E "(INITED|DONE) |stat::number_of_executed_units|ERROR|panicked|SUMMARY" "$log" || true
  if [ "$ok" -ne 1 ]; then
    tail -40 "$log"
    echo "fuzz-smoke: $t FAILED (log $log)"
    exit 1
  fi
done
echo "fuzz-smoke: ${#targets[@]} targets x ${secs} s in $(( $(date +%s) - start )) s"
