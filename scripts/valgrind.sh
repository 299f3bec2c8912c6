#!/usr/bin/env bash
# valgrind --leak-check=full over the C tests and examples that the test
# command built (target/tmp/ffi-tests/, not the sanitizer builds): 0 errors.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${CARGO_TARGET_DIR:-target}/tmp/ffi-tests
data=${RESPECT_DATA:-../shared/data/wasp43b}
n=0
for exe in "$dir"/test_* "$dir"/example-*; do
  case "$exe" in *-asan|*-shared|*'*') continue ;; esac
  [ -x "$exe" ] || continue
  args=()
  case "$(basename "$exe")" in example-resolve_wasp43b)
    args=("$data/stevenson2017_disk_spectra.csv")
    if [ ! -f "${args[0]}" ]; then echo "NOTICE: ${args[0]} absent; $(basename "$exe") not run"; continue; fi ;;
  esac
  valgrind -q --leak-check=full --error-exitcode=99 --suppressions=ffi-tests/valgrind.supp "$exe" "${args[@]}" >/dev/null
  echo "valgrind: $(basename "$exe"): 0 errors"
  n=$((n + 1))
done
[ "$n" -gt 0 ] || { echo "valgrind: no C binaries found in $dir" >&2; exit 1; }
