#!/usr/bin/env python3
"""Generates ffi-tests/c/test_matrix.c from the specs of
ffi-tests/python/test_matrix.py (one table for both languages), with the same
cases and the same expectations as the Python matrix:

- the baseline call (RESPECT_OK);
- every pointer NULL in turn, every size_t argument zero;
- NaN/+inf/-inf in every double scalar and in the first and last element of
  every double input array;
- every pointer misaligned by one byte (RESPECT_ERR_MISALIGNED);
- every double output (or in-place buffer) overlapping every double input,
  fully and partially (RESPECT_ERR_OVERLAP);
- the sweep of awkward values (-1, +-0, subnormals, the smallest normal,
  +-1e308 in every double scalar, in the first and in every element of every
  double input; smaller and overflowing lengths; extreme int32 options): any
  known status but RESPECT_ERR_PANIC;
- each kernel's documented domain, option and length cases (exact status).

Every call checks the status, that canary-filled outputs and in-place
buffers are unchanged on every error, that inputs are never modified, and
that outputs are finite on success (where the Python matrix checks it).
The C file holds one data table per entry point and a generic driver.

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
CTYPE = {ctypes.c_double: "double", ctypes.c_int32: "int32_t", ctypes.c_size_t: "size_t"}
TCODE = {ctypes.c_double: "'d'", ctypes.c_int32: "'i'", ctypes.c_size_t: "'z'"}
KIND = {"in": "IN", "out": "OUT", "inout": "INOUT"}
ANY, SKIP = -1, -2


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


def u64(v):
    return f"UINT64_C({int(v)})"


def want_of(w):
    return ANY if w is None or w == "any" else int(w)


class Entry:
    """The C names and tables of one entry point."""

    def __init__(self, name, sp):
        self.name, self.sp = name, sp
        self.pre = name[len("respect_"):]
        _, types, names = M.API[name]
        self.args = list(zip(names, types))
        a = sp["args"]
        self.ptrs = [n for n, t in self.args if M.is_ptr(t)]
        for n in self.ptrs:
            assert isinstance(a[n], M.Arg), f"{name}: pointer {n} without an Arg in the baseline"
        self.zs = [n for n, t in self.args if t is ctypes.c_size_t]  # size_t and uint64_t
        self.ds = [n for n, t in self.args if t is ctypes.c_double]
        self.i32 = [n for n, t in self.args if t is ctypes.c_int32]
        self.lines = []
        self.maxlen = 1

    def arrays(self, tag, arg):
        """Declares the buffer (and initial values) of one Arg; returns the
        buf_t initialiser."""
        ct = CTYPE[arg.ctype]
        k = max(1, len(arg.values))
        self.maxlen = max(self.maxlen, k)
        base = f"{self.pre}_{tag}"
        init = "NULL"
        if arg.kind != "out":
            self.lines.append(f"static const {ct} {base}_0[{k}] = {{{', '.join(lit(v, arg.ctype) for v in arg.values)}}};")
            init = f"{base}_0"
        self.lines.append(f"static {ct} {base}[{k}];")
        return f"{{{base}, {init}, {len(arg.values)}, sizeof({ct}), {KIND[arg.kind]}, {TCODE[arg.ctype]}}}"

    def gen(self):
        sp, a, pre, L = self.sp, self.sp["args"], self.pre, self.lines
        L.append(f"/* {self.name} */")
        b0 = [self.arrays(n, a[n]) for n in self.ptrs]
        nb, nz, nd, ni = len(self.ptrs), len(self.zs), len(self.ds), len(self.i32)
        L.append(f"static const buf_t {pre}_b0[{nb}] = {{{', '.join(b0)}}};")
        L.append(f"static buf_t {pre}_b[{nb}];")
        if nz:
            L.append(f"static const uint64_t {pre}_z0[{nz}] = {{{', '.join(u64(a[n]) for n in self.zs)}}};")
            L.append(f"static uint64_t {pre}_z[{nz}];")
        if nd:
            L.append(f"static const double {pre}_d0[{nd}] = {{{', '.join(lit(a[n], ctypes.c_double) for n in self.ds)}}};")
            L.append(f"static double {pre}_d[{nd}];")
        if ni:
            L.append(f"static const int32_t {pre}_i0[{ni}] = {{{', '.join(lit(a[n], ctypes.c_int32) for n in self.i32)}}};")
            L.append(f"static int32_t {pre}_i[{ni}];")
        # the call from the current state
        parts = []
        for n, t in self.args:
            if n in self.ptrs:
                k = self.ptrs.index(n)
                ct = CTYPE[a[n].ctype]
                const = "const " if a[n].kind == "in" else ""
                parts.append(f"({const}{ct} *){pre}_b[{k}].p")
            elif n in self.zs:
                parts.append(f"({'uint64_t' if n in M.NOT_LENGTH else 'size_t'}){pre}_z[{self.zs.index(n)}]")
            elif n in self.ds:
                parts.append(f"{pre}_d[{self.ds.index(n)}]")
            else:
                parts.append(f"{pre}_i[{self.i32.index(n)}]")
        L.append(f"static respect_status {pre}_call(void) {{")
        L.append(f"  return {self.name}({', '.join(parts)});")
        L.append("}")
        # expectations
        wnull = [sp["optional"].get(n, M.ERR_NULL_POINTER) for n in self.ptrs]
        wzero = [want_of(sp["zero"].get(n, None if n in M.NOT_LENGTH else M.ERR_BAD_LENGTH)) for n in self.zs]
        vals = (M.NAN, M.INF, -M.INF)
        wnfd = [[M.TestMatrix.nonfinite_want(None, sp, n, v) for v in vals] for n in self.ds]
        wnfb = [[M.TestMatrix.nonfinite_want(None, sp, n, v) for v in vals]
                if a[n].kind != "out" and a[n].ctype is ctypes.c_double else [SKIP] * 3 for n in self.ptrs]
        L.append(f"static const int {pre}_wnull[{nb}] = {{{', '.join(map(str, wnull))}}};")
        L.append(f"static const int {pre}_wnfb[{nb}][3] = {{{', '.join('{' + ', '.join(map(str, w)) + '}' for w in wnfb)}}};")
        if nz:
            L.append(f"static const int {pre}_wzero[{nz}] = {{{', '.join(map(str, wzero))}}};")
            L.append(f"static const int {pre}_zwork[{nz}] = {{{', '.join('1' if n in sp['work'] else '0' for n in self.zs)}}};")
        if nd:
            L.append(f"static const int {pre}_wnfd[{nd}][3] = {{{', '.join('{' + ', '.join(map(str, w)) + '}' for w in wnfd)}}};")
        # documented cases: overrides applied to the reset state
        cases = sp["cases"]
        if cases:
            body = []
            for c, (label, overrides, want) in enumerate(cases):
                body.append(f"  case {c}:")
                for n, v in overrides.items():
                    if n in self.ptrs:
                        k = self.ptrs.index(n)
                        if v is None:
                            body.append(f"    {pre}_b[{k}].p = NULL;")
                        else:
                            init = self.arrays(f"c{c}_{n}", v)
                            body.append(f"    {{ static const buf_t c = {init}; {pre}_b[{k}] = c; arm(&{pre}_b[{k}]); }}")
                    elif n in self.zs:
                        body.append(f"    {pre}_z[{self.zs.index(n)}] = {u64(v)};")
                    elif n in self.ds:
                        body.append(f"    {pre}_d[{self.ds.index(n)}] = {lit(v, ctypes.c_double)};")
                    elif n in self.i32:
                        body.append(f"    {pre}_i[{self.i32.index(n)}] = {lit(v, ctypes.c_int32)};")
                    else:
                        raise KeyError(f"{self.name}: case {label!r}: unknown argument {n}")
                body.append(f"    return {want_of(want)};")
            L.append(f"static const char *const {pre}_labels[{len(cases)}] = {{{', '.join(c_str(c[0]) for c in cases)}}};")
            L.append(f"static int {pre}_case(int c) {{")
            L.append("  switch (c) {")
            L.extend(body)
            L.append("  }")
            L.append("  return ANY;")
            L.append("}")

        def opt(cond, s):
            return s if cond else "NULL"

        L.append(f"static const entry_t {pre}_e = {{")
        L.append(f"  \"{self.name}\", {pre}_call, {pre}_b, {pre}_b0, {pre}_wnull, {pre}_wnfb, {nb},")
        L.append(f"  {opt(nz, pre + '_z')}, {opt(nz, pre + '_z0')}, {opt(nz, pre + '_wzero')}, {opt(nz, pre + '_zwork')}, {nz},")
        L.append(f"  {opt(nd, pre + '_d')}, {opt(nd, pre + '_d0')}, {opt(nd, pre + '_wnfd')}, {nd},")
        L.append(f"  {opt(ni, pre + '_i')}, {opt(ni, pre + '_i0')}, {ni},")
        L.append(f"  {opt(cases, pre + '_case')}, {opt(cases, pre + '_labels')}, {len(cases)}, "
                 f"{1 if sp['sweep'] else 0}, {1 if sp['finite'] else 0}}};")
        return L


def snap_len(sp):
    """Elements of all buffers of the largest call (baseline or case)."""
    def total(args):
        return sum(max(1, len(v.values)) for v in args.values() if isinstance(v, M.Arg))
    return max([total(sp["args"])] + [total({**sp["args"], **o}) for _, o, _ in sp["cases"]])


def c_str(s):
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


DRIVER = r"""
/* The generic driver: reset the entry point's state to the baseline, change
 * one thing, snapshot every buffer, call, check. */
static const double NF[3] = {NAN, INFINITY, -INFINITY};
static const double SWEEP[NSWEEP] = {SWEEP_VALUES};
static const int32_t ISWEEP[4] = {INT32_MIN, INT32_C(-1), INT32_C(2), INT32_MAX};
static union { double d; int32_t i; size_t z; unsigned char c[SNAP_BYTES]; } SNAP;
static union { double d; int32_t i; size_t z; unsigned char c[MAXLEN * 8 + 16]; } MIS;
static double OVL[2 * MAXLEN + 2];
static const double DCANARY = CANARY;
static const int32_t ICANARY = INT32_C(-777);
static const size_t ZCANARY = 777777u;

static void arm(buf_t *b) {
  size_t i;
  unsigned char *p = (unsigned char *)b->p;
  if (p == NULL) return;
  if (b->kind != OUT) {
    memcpy(p, b->init, b->n * b->size);
    return;
  }
  for (i = 0; i < b->n; i++)
    memcpy(p + i * b->size, b->type == 'd' ? (const void *)&DCANARY
                            : b->type == 'i' ? (const void *)&ICANARY : (const void *)&ZCANARY, b->size);
}

static void reset(const entry_t *e) {
  int k;
  memcpy(e->b, e->b0, (size_t)e->nb * sizeof(buf_t));
  for (k = 0; k < e->nb; k++) arm(&e->b[k]);
  if (e->nz) memcpy(e->z, e->z0, (size_t)e->nz * sizeof(uint64_t));
  if (e->nd) memcpy(e->d, e->d0, (size_t)e->nd * sizeof(double));
  if (e->ni) memcpy(e->i, e->i0, (size_t)e->ni * sizeof(int32_t));
}

static void setd(buf_t *b, size_t pos, double v) { memcpy((unsigned char *)b->p + pos * sizeof(double), &v, sizeof v); }

static void fail(const entry_t *e, const char *what, int k, int j, const char *msg, int st) {
  check_failures++;
  fprintf(stderr, "test_matrix.c: %s [%s %d %d]: %s (status %d: %s)\n", e->name, what, k, j, msg, st,
          respect_status_message(st));
}

/* want: a status, or ANY (a known status but RESPECT_ERR_PANIC) */
static void go(const entry_t *e, int want, int finite, const char *what, int k, int j) {
  size_t off = 0, m;
  int q, st;
  for (q = 0; q < e->nb; q++) {
    const buf_t *b = &e->b[q];
    if (b->p == NULL) continue;
    if (off + b->n * b->size > sizeof SNAP.c) {
      fail(e, what, k, j, "snapshot arena too small", -1);
      return;
    }
    memcpy(SNAP.c + off, b->p, b->n * b->size);
    off += b->n * b->size;
  }
  st = (int)e->call();
  check_count++;
  if (want == ANY ? (st < 0 || st > 12 || st == RESPECT_ERR_PANIC) : st != want) {
    char msg[64];
    sprintf(msg, "want status %d", want);
    fail(e, what, k, j, msg, st);
  }
  off = 0;
  for (q = 0; q < e->nb; q++) {
    const buf_t *b = &e->b[q];
    int same;
    if (b->p == NULL) continue;
    same = memcmp(SNAP.c + off, b->p, b->n * b->size) == 0;
    off += b->n * b->size;
    if (b->kind == IN && !same) fail(e, what, k, j, "input modified", st);
    if (b->kind != IN && st != RESPECT_OK && !same) fail(e, what, k, j, "output written on error", st);
    if (st == RESPECT_OK && finite && e->finite && b->kind == OUT && b->type == 'd')
      for (m = 0; m < b->n; m++) {
        double v;
        memcpy(&v, (const unsigned char *)b->p + m * sizeof v, sizeof v);
        if (!isfinite(v)) {
          fail(e, what, k, j, "non-finite output on success", st);
          break;
        }
      }
  }
}

/* huge values and divisions by subnormals may overflow to inf in valid
 * arithmetic: finiteness is checked for -1 and +-0 only (as in Python) */
static int sweep_finite(double v) { return fabs(v) < 1e300 && (v == 0.0 || fabs(v) >= 1e-300); }

static void matrix(const entry_t *e) {
  int k, j, q;
  size_t m;
  reset(e);
  go(e, RESPECT_OK, 1, "baseline", 0, 0);
  for (k = 0; k < e->nb; k++) {
    reset(e);
    e->b[k].p = NULL;
    go(e, e->wnull[k], 1, "NULL", k, 0);
  }
  for (k = 0; k < e->nz; k++) {
    reset(e);
    e->z[k] = 0;
    go(e, e->wzero[k], 1, "zero", k, 0);
  }
  for (k = 0; k < e->nd; k++)
    for (j = 0; j < 3; j++) {
      reset(e);
      e->d[k] = NF[j];
      go(e, e->wnfd[k][j], 1, "non-finite scalar", k, j);
    }
  for (k = 0; k < e->nb; k++) {
    size_t pos[2];
    if (e->wnfb[k][0] == SKIP) continue;
    pos[0] = 0;
    pos[1] = e->b0[k].n - 1;
    for (q = 0; q < (pos[1] > 0 ? 2 : 1); q++)
      for (j = 0; j < 3; j++) {
        reset(e);
        setd(&e->b[k], pos[q], NF[j]);
        go(e, e->wnfb[k][j], 1, "non-finite element", k, j);
      }
  }
  /* one byte past an aligned buffer holding the initial values */
  for (k = 0; k < e->nb; k++) {
    reset(e);
    e->b[k].p = MIS.c + 1;
    arm(&e->b[k]);
    go(e, RESPECT_ERR_MISALIGNED, 1, "misaligned", k, 0);
  }
  /* every double output (or in-place buffer) over every double input: the
   * same buffer (padded with the input's last value to the output's length),
   * then the output starting at the input's last element */
  for (k = 0; k < e->nb; k++) {
    if (e->b0[k].kind == IN || e->b0[k].type != 'd') continue;
    for (q = 0; q < e->nb; q++) {
      size_t ni = e->b0[q].n, no = e->b0[k].n;
      if (q == k || e->b0[q].kind != IN || e->b0[q].type != 'd') continue;
      for (j = 0; j < 2; j++) {
        if (j == 1 && ni < 2) continue;
        reset(e);
        memcpy(OVL, e->b0[q].init, ni * sizeof(double));
        for (m = ni; m < ni + no + 1 && m < sizeof OVL / sizeof OVL[0]; m++) OVL[m] = OVL[ni - 1];
        e->b[q].p = OVL;
        e->b[k].p = j == 0 ? OVL : OVL + (ni - 1);
        go(e, RESPECT_ERR_OVERLAP, 1, j == 0 ? "output overlaps input" : "output partly overlaps input", k, q);
      }
    }
  }
  if (e->sweep) {
    for (k = 0; k < e->nd; k++)
      for (j = 0; j < NSWEEP; j++) {
        reset(e);
        e->d[k] = SWEEP[j];
        go(e, ANY, sweep_finite(SWEEP[j]), "sweep scalar", k, j);
      }
    for (k = 0; k < e->nb; k++) {
      if (e->b0[k].kind == OUT || e->b0[k].type != 'd') continue;
      for (j = 0; j < NSWEEP; j++) {
        reset(e);
        setd(&e->b[k], 0, SWEEP[j]);
        go(e, ANY, sweep_finite(SWEEP[j]), "sweep first element", k, j);
        reset(e);
        for (m = 0; m < e->b0[k].n; m++) setd(&e->b[k], m, SWEEP[j]);
        go(e, ANY, sweep_finite(SWEEP[j]), "sweep every element", k, j);
      }
    }
    /* lengths: smaller than the baseline (never reads past a buffer) or so
     * large that every buffer size overflows, except work counts */
    for (k = 0; k < e->nz; k++) {
      uint64_t a = e->z0[k], v[6];
      int nv = 0;
      if (a > 0) v[nv++] = 0;
      if (a > 1) v[nv++] = 1;
      if (a > 0) v[nv++] = a - 1;
      if (!e->zwork[k]) {
        v[nv++] = UINT64_C(1) << 60;
        v[nv++] = UINT64_C(1) << 63;
        v[nv++] = UINT64_MAX;
      }
      for (j = 0; j < nv; j++) {
        reset(e);
        e->z[k] = v[j];
        go(e, ANY, 1, "sweep length", k, j);
      }
    }
    for (k = 0; k < e->ni; k++)
      for (j = 0; j < 4; j++) {
        reset(e);
        e->i[k] = ISWEEP[j];
        go(e, ANY, 1, "sweep int32", k, j);
      }
  }
  for (k = 0; k < e->ncase; k++) {
    int want;
    reset(e);
    want = e->cases(k);
    go(e, want, 1, e->labels[k], k, 0);
  }
}
"""


def generate():
    entries = [Entry(name, sp) for name, sp in M.SPECS.items() if sp is not None]
    body = []
    for e in entries:
        body += e.gen()
        body.append("")
    maxlen = max(e.maxlen for e in entries)
    snap = 8 * max(snap_len(e.sp) for e in entries)
    head = [
        "/* Generated by scripts/gen_c_matrix.py from ffi-tests/python/test_matrix.py: do not edit.",
        " * The bad-input matrix from C, with the cases and expectations of the",
        " * Python matrix: baseline, every pointer NULL in turn, every length zero,",
        " * NaN/+inf/-inf in every double input, misaligned pointers, outputs",
        " * overlapping inputs (fully and partly), the awkward-value sweep and the",
        " * documented cases; outputs canary-filled and checked unchanged on error,",
        " * inputs checked unmodified, outputs finite on success. */",
        "#include <stdint.h>",
        "#include \"check.h\"",
        "",
        f"#define MAXLEN {maxlen}",
        f"#define SNAP_BYTES {snap}",
        f"#define NSWEEP {len(M.SWEEP)}",
        f"#define SWEEP_VALUES {', '.join(lit(v, ctypes.c_double) for v in M.SWEEP)}",
        f"#define ANY ({ANY})",
        f"#define SKIP ({SKIP})",
        "enum { IN, OUT, INOUT };",
        "/* one pointer argument: its buffer, initial values (NULL for outputs:",
        " * canary-filled), elements, element size, kind, element type d/i/z */",
        "typedef struct { void *p; const void *init; size_t n, size; int kind; char type; } buf_t;",
        "typedef struct {",
        "  const char *name;",
        "  respect_status (*call)(void);",
        "  buf_t *b; const buf_t *b0; const int *wnull; const int (*wnfb)[3]; int nb;",
        "  uint64_t *z; const uint64_t *z0; const int *wzero; const int *zwork; int nz;",
        "  double *d; const double *d0; const int (*wnfd)[3]; int nd;",
        "  int32_t *i; const int32_t *i0; int ni;",
        "  int (*cases)(int); const char *const *labels; int ncase;",
        "  int sweep, finite;",
        "} entry_t;",
        "static void arm(buf_t *b);",
        "",
    ]
    driver = DRIVER.lstrip("\n").split("\n")
    mains = ["int main(void) {", "  (void)fill_canary; /* check.h helpers this file does not need */", "  (void)untouched;"]
    mains += [f"  matrix(&{e.pre}_e);" for e in entries]
    mains += ["  return check_report(\"test_matrix\");", "}"]
    return "\n".join(head + driver + body + mains) + "\n"


if __name__ == "__main__":
    text = generate()
    if "--check" in sys.argv:
        if not OUT.exists() or OUT.read_text() != text:
            print(f"{OUT} is stale: run python3 scripts/gen_c_matrix.py", file=sys.stderr)
            sys.exit(1)
    else:
        OUT.write_text(text)
