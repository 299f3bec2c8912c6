#!/usr/bin/env bash
# Release-build no-panic check (a .ci/run step, after nostd-proof.sh): builds
# the no_std C library (profile nostd = release + panic = abort, where a
# panic would abort the host), walks the call graph of every exported
# respect_* symbol in its disassembly (objdump -d, GOT calls resolved through
# the dynamic relocations) and lists every reachable call of a core::panicking
# / panic_bounds_check / slice_*_fail / unwrap_failed function with its source
# file (addr2line -i). Each must be in scripts/no-panic.allow with the reason
# it cannot fire; anything new fails. Needs binutils and python3.
# Usage: bash scripts/no-panic.sh [--verbose]
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
target_dir=${CARGO_TARGET_DIR:-target}
cargo build -q -p respect-capi --no-default-features --profile nostd --lib
python3 scripts/no_panic.py "$target_dir/nostd/librespect.so" scripts/no-panic.allow "$@"
echo "no-panic: done in $(( $(date +%s) - start )) s"
