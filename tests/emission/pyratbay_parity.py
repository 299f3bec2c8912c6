"""Pyrat Bay 2.1.2 side of the emission parity test (tests/emission/main.rs).

Usage: pyratbay_parity.py DIR
Reads the plain-text tables the Rust test wrote in DIR and writes Pyrat Bay's
results next to them (numpy.savetxt '%.17e'):
  od_ext.txt [nlayers][nwave], od_alt.txt, od_params.txt (itop, maxdepth)
    -> od_depth.txt, od_ideep.txt (plane_parallel_optical_depth, as
       pyratbay.opacity.optical_depth does for emission)
  rt_tau.txt, rt_bb.txt [nlayers][nwave], rt_ideep.txt, rt_mu.txt, rt_itop.txt
    -> rt_intensity.txt [nmu][nwave] (lib._trapezoid.intensity)
  -> pb_angles.txt: Pyrat Bay's default raygrid cosines and weights
     (as pyratbay.pyrat.spectrum.Spectrum builds them).
"""
import pathlib
import sys

import numpy as np
import scipy.constants as sc
from pyratbay.lib import _trapezoid as t
from pyratbay.lib import cutils as cu

d = pathlib.Path(sys.argv[1])
load = lambda name: np.atleast_1d(np.loadtxt(d / name))

# optical depth
ext = np.atleast_2d(np.loadtxt(d / "od_ext.txt"))
alt = load("od_alt.txt")
itop, maxdepth = load("od_params.txt")
nlayers, nwave = ext.shape
depth = np.zeros((nlayers, nwave))
ideep = np.tile(nlayers - 1, nwave)
raypath = -cu.ediff(alt)
t.plane_parallel_optical_depth(depth, ideep, ext, raypath, maxdepth, int(itop), nlayers)
np.savetxt(d / "od_depth.txt", depth, fmt="%.17e")
np.savetxt(d / "od_ideep.txt", ideep, fmt="%d")

# intensity
tau = np.atleast_2d(np.loadtxt(d / "rt_tau.txt"))
bb = np.atleast_2d(np.loadtxt(d / "rt_bb.txt"))
rt_ideep = load("rt_ideep.txt").astype(int)
mu = load("rt_mu.txt")
rt_itop = int(load("rt_itop.txt")[0])
intens = t.intensity(tau, rt_ideep, bb, mu, rt_itop)
np.savetxt(d / "rt_intensity.txt", np.atleast_2d(intens), fmt="%.17e")

# default angles (pyratbay.pyrat.spectrum.Spectrum, raygrid = 0,20,40,60,80 deg)
raygrid = np.array([0, 20, 40, 60, 80.0]) * sc.degree
qmu = np.cos(raygrid)
bounds = np.linspace(0, 0.5 * np.pi, len(raygrid) + 1)
bounds[1:-1] = 0.5 * (raygrid[:-1] + raygrid[1:])
weights = np.pi * (np.sin(bounds[1:]) ** 2 - np.sin(bounds[:-1]) ** 2)
np.savetxt(d / "pb_angles.txt", np.vstack([qmu, weights]), fmt="%.17e")
