#!/usr/bin/env bash
# Proves the core's no_std promises (a .ci/run step):
#  1. the core builds as #![no_std] without alloc;
#  2. the no_std static library references no allocator symbol
#     (nm --target=elf64-x86-64 reads rustc's bitcode members too);
#  3. a C program links and calls the no_std static library;
#  4. the core builds for a bare-metal target when that target is installed.
set -euo pipefail
cd "$(dirname "$0")/.."
target_dir=${CARGO_TARGET_DIR:-target}

cargo build -p respect --no-default-features
cargo build -p respect --no-default-features --features ffi
cargo build -p respect-capi --no-default-features --profile nostd --lib
lib="$target_dir/nostd/librespect.a"
test -f "$lib"

undef=$(nm --target=elf64-x86-64 -u "$lib" 2>/dev/null | awk '{print $NF}' | sort -u)
if echo "$undef" | grep -E '^(__rust_alloc|__rust_dealloc|__rust_realloc|__rust_alloc_zeroed|__rg_alloc|__rdl_alloc|malloc|calloc|realloc|free|posix_memalign|aligned_alloc)$'; then
  echo "no_std librespect.a references an allocator symbol (above)" >&2
  exit 1
fi
echo "no_std librespect.a: no allocator symbol among $(echo "$undef" | wc -l) undefined symbols"

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
gcc -std=c99 -Wall -Wextra -Wpedantic -Werror -Iinclude -Iffi-tests/c \
  ffi-tests/c/test_core.c "$lib" -lm -o "$out/test_core_nostd"
"$out/test_core_nostd"

if rustup target list --installed 2>/dev/null | grep -q thumbv7em-none-eabihf; then
  cargo build -p respect --no-default-features --target thumbv7em-none-eabihf
  echo "core builds for thumbv7em-none-eabihf"
else
  echo "NOTICE: thumbv7em-none-eabihf not installed; bare-metal build skipped"
fi
