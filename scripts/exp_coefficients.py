"""Generator of the coefficients A2..A11 of src/special/exp.rs (mpmath).

e^r = 1 + r q(r) with q of degree 10 interpolating (e^r - 1)/r at the 11
Chebyshev nodes of |r| <= 1.0001 ln2/2 (near-minimax); prints the maximal
relative error of 1 + r q(r) (8.5e-18 with mpmath 1.3, 40 digits) and the
coefficients rounded to double. Run: python3 scripts/exp_coefficients.py
"""
import mpmath as mp

mp.mp.dps = 40
a = mp.log(2) / 2 * mp.mpf("1.0001")
N = 11
nodes = [a * mp.cos(mp.pi * (k + mp.mpf(1) / 2) / N) for k in range(N)]
A = mp.matrix([[x**j for j in range(N)] for x in nodes])
b = mp.matrix([mp.expm1(x) / x for x in nodes])
c = mp.lu_solve(A, b)
grid = [a * mp.mpf(i) / 500 - a for i in range(1001)]
err = max(abs((1 + r * sum(c[j] * r**j for j in range(N))) / mp.exp(r) - 1) for r in grid)
print("max rel err", mp.nstr(err, 5))
print("A1 =", repr(float(c[0])), "(must be 1.0)")
for j in range(1, N):
    print(f"A{j + 1} =", repr(float(c[j])))
