#!/usr/bin/env bash
# The hardening step of .ci/run: the Rust kernel tests under AddressSanitizer
# (scripts/asan-rust.sh) and a bounded fuzz smoke run of every target
# (scripts/fuzz-smoke.sh, FUZZ_SECONDS per target, default 20). The bad-input
# matrix, the concurrency and property tests run in `cargo test`.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
bash scripts/asan-rust.sh
bash scripts/fuzz-smoke.sh "${FUZZ_SECONDS:-20}"
echo "hardening: done in $(( $(date +%s) - start )) s"
