#!/usr/bin/env python3
"""Which panic functions can the exported respect_* symbols of a built C
library reach? Walks the static call graph of `objdump -d -l` (direct calls
and tail jumps, calls through GOT slots, GOT entries loaded into a register
and function addresses taken, all followed; other indirect calls are
counted and reported) from
every exported respect_* symbol, stops at the panic functions, and lists
every call site of a panic function in a reachable function as

    <function> -> <panic function> @ <source file>

(the source file of the call instruction, from the line tables: for inlined
code, the file the panic comes from). Those triples must all be in the
allowlist (scripts/no-panic.allow: one triple per line, `#` reason after);
a new one fails, a stale allowlist entry is reported (and fails with
--strict).

    python3 scripts/no_panic.py LIB ALLOWLIST [--strict] [--verbose]
"""
import collections
import re
import subprocess
import sys

PANIC = re.compile(
    r"^(core::panicking::|core::slice::index::|core::slice::.*_fail|core::option::(unwrap|expect)_failed"
    r"|core::result::unwrap_failed|core::cell::panic_already|core::str::slice_error_fail|core::fmt::.*panic"
    r"|std::panicking::|rust_begin_unwind|rust_panic|__rust_start_panic|core::panic::)"
    r"|panic_bounds_check|_fail$|panic_const_")
FUNC = re.compile(r"^([0-9a-f]+) <(.+)>:$")
CALL = re.compile(r"\s(call|jmp)q?\s+([0-9a-f]+) <([^>]+)>")
INDIRECT = re.compile(r"\s(call|jmp)q?\s+\*")
GOTCALL = re.compile(r"\s(call|jmp)q?\s+\*0x[0-9a-f]+\(%rip\)\s+# ([0-9a-f]+) <")
MOVGOT = re.compile(r"\smov\s+0x[0-9a-f]+\(%rip\),%\w+\s+# ([0-9a-f]+) <")
REGCALL = re.compile(r"\s(call|jmp)q?\s+\*%\w+$")
LEA = re.compile(r"\slea\s+-?0x[0-9a-f]+\(%rip\),%\w+\s+# ([0-9a-f]+) <")
ADDR = re.compile(r"^\s+([0-9a-f]+):\s")


def locations(lib, addrs):
    """address -> (file, line) of the innermost frame in this crate's source
    (src/ or capi/), else the innermost frame: from the inline chains of
    addr2line -i."""
    addrs = sorted(set(addrs))
    if not addrs:
        return {}
    out = subprocess.run(["addr2line", "-i", "-a", "-e", lib] + [hex(a) for a in addrs], capture_output=True,
                         text=True, check=True).stdout
    chains, cur = {}, None
    for line in out.splitlines():
        if line.startswith("0x"):
            cur = int(line, 16)
            chains[cur] = []
        elif cur is not None:
            f, _, n = line.rpartition(":")
            chains[cur].append((short(f), n.split()[0] if n else "?"))
    res = {}
    for a, ch in chains.items():
        own = [c for c in ch if c[0].startswith(("src/", "capi/"))]
        res[a] = (own or ch or [("?", "?")])[0]
    return res


def short(path):
    """A source path without the machine-specific prefix."""
    m = re.search(r"/(library|rustc/[0-9a-f]+/library)/(.+)$", path)
    if m:
        return "library/" + m.group(2)
    m = re.search(r"/registry/src/[^/]+/([^/]+)/(.+)$", path)
    if m:
        return re.sub(r"-[0-9][0-9.]*$", "", m.group(1)) + "/" + m.group(2)
    m = re.search(r"/((src|capi)/.+)$", path)
    if m:
        return m.group(1)
    return path


def exported(lib):
    out = subprocess.run(["nm", "-D", "--defined-only", lib], capture_output=True, text=True, check=True).stdout
    return sorted({line.split()[-1] for line in out.splitlines() if line.split()[-1].startswith("respect_")})


def got_slots(lib):
    """GOT slot address -> target: an address (R_X86_64_RELATIVE) or a
    symbol name (GLOB_DAT / JUMP_SLOT). Rust calls through the GOT (-Z plt=no)."""
    out = subprocess.run(["objdump", "-R", lib], capture_output=True, text=True, check=True).stdout
    slots = {}
    for line in out.splitlines():
        f = line.split()
        if len(f) != 3 or not re.fullmatch(r"[0-9a-f]+", f[0]):
            continue
        if f[1] == "R_X86_64_RELATIVE" and f[2].startswith("*ABS*+0x"):
            slots[int(f[0], 16)] = int(f[2][len("*ABS*+0x"):], 16)
        elif f[1] in ("R_X86_64_GLOB_DAT", "R_X86_64_JUMP_SLOT"):
            slots[int(f[0], 16)] = re.sub(r"@.*$", "", f[2])
    return slots


def graph(lib):
    """Direct calls and jumps to another function, calls and jumps through a
    GOT slot, and function addresses taken (lea: a possible indirect call
    target, followed conservatively)."""
    dis = subprocess.run(["objdump", "-d", "-C", "--no-show-raw-insn", lib], capture_output=True, text=True,
                         check=True).stdout
    starts = {}
    for line in dis.splitlines():
        m = FUNC.match(line)
        if m:
            starts[int(m.group(1), 16)] = m.group(2)
    slots = got_slots(lib)
    calls = collections.defaultdict(set)  # function -> callees
    sites = collections.defaultdict(set)  # function -> {(panic fn, source)}
    indirect = collections.Counter()
    cur, addr = None, 0

    def edge(target, is_call):
        if target == cur or target.endswith("@plt"):
            return
        calls[cur].add(target)
        if is_call and PANIC.search(target):
            sites[cur].add((target, addr))

    for line in dis.splitlines():
        m = FUNC.match(line)
        if m:
            cur = m.group(2)
            continue
        if cur is None:
            continue
        m = ADDR.match(line)
        if not m:
            continue
        addr = int(m.group(1), 16)
        m = CALL.search(line)
        if m:
            edge(re.sub(r"\+0x[0-9a-f]+$", "", m.group(3)), True)
            continue
        m = GOTCALL.search(line)
        if m:
            t = slots.get(int(m.group(2), 16))
            if isinstance(t, int):
                t = starts.get(t)
            if t is None:
                indirect[cur] += 1
            else:
                edge(t, True)
            continue
        m = MOVGOT.search(line)
        if m and int(m.group(1), 16) in slots:
            # a GOT entry loaded into a register for `call *%reg` later
            t = slots[int(m.group(1), 16)]
            t = starts.get(t) if isinstance(t, int) else t
            if t is not None:
                edge(t, True)
            continue
        if INDIRECT.search(line):
            if not REGCALL.search(line):
                indirect[cur] += 1
            continue
        m = LEA.search(line)
        if m and int(m.group(1), 16) in starts:
            edge(starts[int(m.group(1), 16)], True)
    return calls, sites, indirect


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    strict, verbose = "--strict" in sys.argv, "--verbose" in sys.argv
    lib, allow_path = args
    roots = exported(lib)
    calls, sites, indirect = graph(lib)
    # breadth-first from every root, not entering panic functions
    reach = collections.defaultdict(set)  # function -> roots reaching it
    for r in roots:
        seen, todo = {r}, [r]
        while todo:
            f = todo.pop()
            reach[f].add(r)
            for g in calls.get(f, ()):
                if g not in seen and not PANIC.search(g):
                    seen.add(g)
                    todo.append(g)
    live = [(f, p, a) for f in reach if not PANIC.search(f) for p, a in sites.get(f, ())]
    loc = locations(lib, [a for _, _, a in live])
    found, lines = {}, collections.defaultdict(set)
    for f, p, a in live:
        src, n = loc[a]
        found[(f, p, src)] = reach[f]
        lines[(f, p, src)].add(n)
    allow = {}
    with open(allow_path) as fh:
        for n, line in enumerate(fh, 1):
            body = line.split("#", 1)[0].strip()
            if not body:
                continue
            m = re.match(r"^(.+?) -> (.+?) @ (\S+)$", body)
            if not m:
                sys.exit(f"{allow_path}:{n}: not `<function> -> <panic function> @ <source file>  # reason`")
            if "#" not in line or not line.split("#", 1)[1].strip():
                sys.exit(f"{allow_path}:{n}: an allowlist entry needs a reason after `#`")
            allow[m.groups()] = n
    new = sorted(set(found) - set(allow))
    stale = sorted(set(allow) - set(found))
    panic_roots = sorted({r for k, rs in found.items() for r in rs})
    print(f"no-panic: {len(roots)} exported respect_* symbols, {len(reach)} reachable functions, "
          f"{len(found)} panic call sites ({len(set(p for _, p, _ in found))} panic functions) reachable "
          f"from {len(panic_roots)} symbols")
    ind = sum(indirect[f] for f in reach)
    if ind:
        print(f"no-panic: {ind} indirect calls in reachable functions (not followed): "
              + ", ".join(f"{f} ({indirect[f]})" for f in sorted(reach) if indirect[f]))
    if verbose:
        for k in sorted(found):
            print(f"  {k[0]} -> {k[1]} @ {k[2]}   [lines {','.join(sorted(lines[k], key=lambda x: (len(x), x)))}] [from {len(found[k])}: {', '.join(sorted(found[k])[:4])}"
                  f"{' ...' if len(found[k]) > 4 else ''}]")
    for k in stale:
        print(f"no-panic: allowlisted but no longer reachable (remove from {allow_path}:{allow[k]}): "
              f"{k[0]} -> {k[1]} @ {k[2]}")
    for k in new:
        print(f"no-panic: NEW panic path: {k[0]} -> {k[1]} @ {k[2]} (from {', '.join(sorted(found[k]))})")
    if new or (strict and stale):
        sys.exit(1)


if __name__ == "__main__":
    main()
