"""mpmath side of tests/special/expint_dense.rs: reads `n x_hexbits` lines,
writes `n x_hexbits hi_hexbits lo` with E_n(x) at 40 digits (checked at 60)."""
import struct
import sys

import mpmath as mp


def hexf(v):
    return "%016x" % struct.unpack("<Q", struct.pack("<d", v))[0]


def unhex(s):
    return struct.unpack("<d", struct.pack("<Q", int(s, 16)))[0]


def main(src, dst):
    out = []
    for line in open(src):
        n, xh = line.split()
        n, x = int(n), unhex(xh)
        mx = mp.mpf(x)
        with mp.workdps(40):
            v = mp.expint(n, mx)
        if x > 50:
            # mpmath's large-x path: confirm at higher precision
            with mp.workdps(60):
                w = mp.expint(n, mx)
            assert abs(v / w - 1) < mp.mpf(10) ** -30, (n, x)
        with mp.workdps(40):
            hi = float(v)
            lo = float(v - mp.mpf(hi))
        out.append("%d %s %s %.17e\n" % (n, xh, hexf(hi), lo))
    open(dst, "w").writelines(out)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
