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

    # one call function: the k-th pointer NULL when nul == k, the k-th size_t
    # zero when zero == k, the k-th double scalar = v when sc == k
    parts, ip, iz, isc = [], 0, 0, 0
    zero_want, sc_names = [], []
    for n, t in zip(names, types):
        if isinstance(a[n], M.Arg):
            parts.append(f"nul == {ip} ? NULL : {pre}_{n}")
            ip += 1
        elif t is ctypes.c_size_t and n not in M.NOT_LENGTH:
            parts.append(f"zero == {iz} ? (size_t)0 : {scalar_lit(a[n], t, n)}")
            w = sp["zero"].get(n, M.ERR_BAD_LENGTH)
            zero_want.append(-1 if w is None else w)
            iz += 1
        elif t is ctypes.c_double:
            parts.append(f"sc == {isc} ? v : {scalar_lit(a[n], t, n)}")
            sc_names.append(n)
            isc += 1
        else:
            parts.append(scalar_lit(a[n], t, n))
    lines.append(f"static respect_status {pre}_call(int nul, int zero, int sc, double v) {{")
    lines.append("  (void)nul; (void)zero; (void)sc; (void)v;")
    lines.append(f"  return {name}({', '.join(parts)});")
    lines.append("}")

    body = [f"static void matrix_{pre}(void) {{", "  int k, j;", "  (void)k; (void)j;"]

    def run(args, want, setup=""):
        body.append(f"    {pre}_reset();{setup} {pre}_snap();")
        body.append(f"    expect({pre}_call({args}), {want}, {pre}_untouched(), \"{name}\", __LINE__);")

    body.append("  {")
    run("-1, -1, -1, 0.0", "RESPECT_OK")
    body.append("  }")
    if ptrs:
        nw = [sp["optional"].get(n, M.ERR_NULL_POINTER) for n, _ in ptrs]
        body.append(f"  {{ static const int want[] = {{{', '.join(map(str, nw))}}};")
        body.append(f"    for (k = 0; k < {len(ptrs)}; k++) {{")
        run("k, -1, -1, 0.0", "(respect_status)want[k]")
        body.append("  } }")
    if zero_want:
        body.append(f"  {{ static const int want[] = {{{', '.join(map(str, zero_want))}}};")
        body.append(f"    for (k = 0; k < {len(zero_want)}; k++) {{ if (want[k] < 0) continue;")
        run("-1, k, -1, 0.0", "(respect_status)want[k]")
        body.append("  } }")
    vals = (M.NAN, M.INF, -M.INF)
    if sc_names:
        ws = [[M.TestMatrix.nonfinite_want(None, sp, n, v) for v in vals] for n in sc_names]
        body.append(f"  {{ static const int want[{len(ws)}][3] = {{{', '.join('{' + ', '.join(map(str, w)) + '}' for w in ws)}}};")
        body.append("    for (k = 0; k < %d; k++) for (j = 0; j < 3; j++) {" % len(ws))
        run("-1, -1, k, NF[j]", "(respect_status)want[k][j]")
        body.append("  } }")
    for n, _ in ptrs:
        arg = a[n]
        if arg.kind == "out" or arg.ctype is not ctypes.c_double:
            continue
        w = [M.TestMatrix.nonfinite_want(None, sp, n, v) for v in vals]
        pos = sorted({0, len(arg.values) - 1})
        body.append(f"  {{ static const int want[3] = {{{', '.join(map(str, w))}}}; static const size_t pos[] = {{{', '.join(str(x) for x in pos)}}};")
        body.append(f"    for (k = 0; k < {len(pos)}; k++) for (j = 0; j < 3; j++) {{")
        run("-1, -1, -1, 0.0", "(respect_status)want[j]", f" {pre}_{n}[pos[k]] = NF[j];")
        body.append("  } }")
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
        "static const double NF[3] = {NAN, INFINITY, -INFINITY};",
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
