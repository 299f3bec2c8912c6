#!/usr/bin/env bash
# The Rust integration tests that exercise the kernels, with the library and
# the tests built under AddressSanitizer (nightly flag on the stable
# toolchain through RUSTC_BOOTSTRAP), so that an over-read or over-write
# inside Rust (unsafe in src/ffi/, or a slice bug) is caught, not only on the
# C side. The target must be given explicitly (the sanitizer runtime is not
# applied to build scripts / proc macros); own target dir under target/.
# Pyrat Bay parity is left to the plain test run (RESPECT_PYTHON unset here).
# Usage: bash scripts/asan-rust.sh [extra test names...]
set -euo pipefail
cd "$(dirname "$0")/.."
target=x86_64-unknown-linux-gnu
tests=(atmosphere disk emission fourier concurrency no_alloc)
for t in special radiation properties; do
  [ -f "tests/$t/main.rs" ] && tests+=("$t")
done
tests+=("$@")
args=()
for t in "${tests[@]}"; do args+=(--test "$t"); done
start=$(date +%s)
env -u RESPECT_PYTHON -u RESPECT_REQUIRE_PYRATBAY \
  RUSTC_BOOTSTRAP=1 RUSTFLAGS="-Zsanitizer=address" RUSTDOCFLAGS="-Zsanitizer=address" \
  ASAN_OPTIONS="detect_leaks=0:abort_on_error=1" \
  CARGO_TARGET_DIR=target/asan \
  cargo test -q --target "$target" -p respect --all-features "${args[@]}"
echo "asan-rust: ${tests[*]} in $(( $(date +%s) - start )) s"
