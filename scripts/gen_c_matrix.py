#!/usr/bin/env python3
"""Generates ffi-tests/c/test_matrix.c from the specs of
ffi-tests/python/test_matrix.py (one table for both languages): for every
entry point, the baseline call (RESPECT_OK), every pointer NULL in turn,
every size_t argument zero, NaN/+inf/-inf in every double scalar and in the
first and last element of every double input array, with canary-filled
outputs checked unchanged on every error.

    python3 scripts/gen_c_matrix.py          # rewrite the C file
    python3 scripts/gen_c_matrix.py --check  # exit 1 if it is stale
"""
import ctypes
import math
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "ffi-tests" / "python"))
import test_matrix as M  # noqa: E402

OUT = ROOT / "ffi-tests" / "c" / "test_matrix.c"
STATUS = {0: "RESPECT_OK", 1: "RESPECT_ERR_NULL_POINTER", 2: "RESPECT_ERR_BAD_LENGTH", 3: "RESPECT_ERR_NON_FINITE",
          4: "RESPECT_ERR_DOMAIN", 5: "RESPECT_ERR_NULLSPACE", 6: "RESPECT_ERR_SINGULAR", 7: "RESPECT_ERR_PANIC",
          8: "RESPECT_ERR_NOT_MONOTONIC", 9: "RESPECT_ERR_NOT_PSD", 10: "RESPECT_ERR_BAD_OPTION",
          11: "RESPECT_ERR_MISALIGNED", 12: "RESPECT_ERR_OVERLAP"}
CTYPE = {ctypes.c_double: "double", ctypes.c_int32: "int32_t", ctypes.c_size_t: "size_t"}


def lit(v, t):
    if t is ctypes.c_double:
        if math.isnan(v):
            return "NAN"
        if math.isinf(v):
            return "INFINITY" if v > 0 else "-INFINITY"
        return repr(float(v))
    if t is ctypes.c_int32:
        return f"INT32_C({int(v)})" if v >= -2**31 + 1 else "INT32_MIN"
    return f"(size_t){int(v)}u"


def scalar_lit(v, t, name):
    if t is ctypes.c_double:
        return lit(v, t)
    if t is ctypes.c_int32:
        return lit(v, t)
    if name in M.NOT_LENGTH:
        return f"UINT64_C({int(v)})"
    return f"(size_t){int(v)}u"


def gen_entry(name, sp):
    restype, types, names = M.API[name]
    a = sp["args"]
    pre = name[len("respect_"):]
    lines = [f"/* {name} */"]
    ptrs = [(n, t) for n, t in zip(names, types) if isinstance(a[n], M.Arg)]
    for n, _ in ptrs:
        arg = a[n]
        ct = CTYPE[arg.ctype]
        k = len(arg.values)
        if arg.kind != "out":
            lines.append(f"static const {ct} {pre}_{n}_0[{k}] = {{{', '.join(lit(v, arg.ctype) for v in arg.values)}}};")
        lines.append(f"static {ct} {pre}_{n}[{k}];")
        if arg.kind == "inout":
            lines.append(f"static {ct} {pre}_{n}_s[{k}];")
    lines.append(f"static void {pre}_snap(void) {{")
    for n, _ in ptrs:
        if a[n].kind == "inout":
            lines.append(f"  memcpy({pre}_{n}_s, {pre}_{n}, sizeof {pre}_{n});")
    lines.append("}")
    lines.append(f"static void {pre}_reset(void) {{")
    for n, _ in ptrs:
        arg = a[n]
        k = len(arg.values)
        if arg.kind != "out":
            lines.append(f"  memcpy({pre}_{n}, {pre}_{n}_0, sizeof {pre}_{n});")
        elif arg.ctype is ctypes.c_double:
            lines.append(f"  fill_canary({pre}_{n}, {k});")
        else:
            fill = M.canary_of(arg.ctype)
            lines.append(f"  {{ size_t i; for (i = 0; i < {k}; i++) {pre}_{n}[i] = {lit(fill, arg.ctype)}; }}")
    lines.append("}")
    lines.append(f"static int {pre}_untouched(void) {{")
    lines.append("  int ok = 1;")
    for n, _ in ptrs:
        arg = a[n]
        k = len(arg.values)
        if arg.kind == "in":
            continue
        if arg.kind == "inout":
            lines.append(f"  ok &= memcmp({pre}_{n}, {pre}_{n}_s, sizeof {pre}_{n}) == 0;")
        elif arg.ctype is ctypes.c_double:
            lines.append(f"  ok &= untouched({pre}_{n}, {k});")
        else:
            fill = M.canary_of(arg.ctype)
            lines.append(f"  {{ size_t i; for (i = 0; i < {k}; i++) ok &= {pre}_{n}[i] == {lit(fill, arg.ctype)}; }}")
    lines.append("  return ok;")
    lines.append("}")

    def call(over=None, null=None):
        parts = []
        for n, t in zip(names, types):
            if n == null:
                parts.append("NULL")
            elif over and n in over:
                parts.append(scalar_lit(over[n], t, n))
            elif isinstance(a[n], M.Arg):
                parts.append(f"{pre}_{n}")
            else:
                parts.append(scalar_lit(a[n], t, n))
        return f"{name}({', '.join(parts)})"

    body = [f"static void matrix_{pre}(void) {{"]

    def case(expr, want, setup=""):
        body.append(f"  {pre}_reset();{setup} {pre}_snap();")
        body.append(f"  expect({expr}, {STATUS[want]}, {pre}_untouched(), \"{name}\", __LINE__);")

    case(call(), M.OK)
    for n, _ in ptrs:
        case(call(null=n), sp["optional"].get(n, M.ERR_NULL_POINTER))
    for n, t in zip(names, types):
        if t is ctypes.c_size_t and n not in M.NOT_LENGTH:
            want = sp["zero"].get(n, M.ERR_BAD_LENGTH)
            if want is not None:
                case(call({n: 0}), want)
    for n, t in zip(names, types):
        for v in (M.NAN, M.INF, -M.INF):
            want = M.TestMatrix.nonfinite_want(None, sp, n, v)
            if t is ctypes.c_double:
                case(call({n: v}), want)
            elif isinstance(a[n], M.Arg) and a[n].kind != "out" and a[n].ctype is ctypes.c_double:
                for pos in sorted({0, len(a[n].values) - 1}):
                    case(call(), want, f" {pre}_{n}[{pos}] = {lit(v, ctypes.c_double)};")
    body.append("}")
    return lines + body


def generate():
    out = [
        "/* Generated by scripts/gen_c_matrix.py from ffi-tests/python/test_matrix.py: do not edit.",
        " * The bad-input matrix from C: every entry point with its baseline call,",
        " * every pointer NULL in turn, every length zero, NaN/+inf/-inf in every",
        " * double input; outputs canary-filled and checked unchanged on error. */",
        "#include <stdint.h>",
        "#include \"check.h\"",
        "",
        "/* status `got` must be `want`; on error the outputs must be untouched */",
        "static void expect(respect_status got, respect_status want, int untouched_now, const char *fn, int line) {",
        "  check_count++;",
        "  if (got != want) {",
        "    check_failures++;",
        "    fprintf(stderr, \"test_matrix.c:%d: %s: status %d (%s), want %d\\n\", line, fn, (int)got,",
        "            respect_status_message((int)got), (int)want);",
        "  }",
        "  if (got != RESPECT_OK && !untouched_now) {",
        "    check_failures++;",
        "    fprintf(stderr, \"test_matrix.c:%d: %s: output written on error %d\\n\", line, fn, (int)got);",
        "  }",
        "}",
        "",
    ]
    mains = []
    for name, sp in M.SPECS.items():
        if sp is None:
            continue
        out += gen_entry(name, sp)
        out.append("")
        mains.append(f"  matrix_{name[len('respect_'):]}();")
    out.append("int main(void) {")
    out += mains
    out.append("  return check_report(\"test_matrix\");")
    out.append("}")
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    text = generate()
    if "--check" in sys.argv:
        if not OUT.exists() or OUT.read_text() != text:
            print(f"{OUT} is stale: run python3 scripts/gen_c_matrix.py", file=sys.stderr)
            sys.exit(1)
    else:
        OUT.write_text(text)
