#!/usr/bin/env python3
"""Reference probabilistic-scaling indices from scipy: for each `n,eps,delta` argument, the largest
r >= 1 with scipy.stats.binom.cdf(r - 1, n, eps) <= delta (0 if none), and binom.cdf(k, n, eps)
for k = r - 1. Prints `r cdf` per argument."""
import sys

from scipy.stats import binom


def index(n, eps, delta):
    r = 0
    while r < n and binom.cdf(r, n, eps) <= delta:
        r += 1
    return r


for arg in sys.argv[1:]:
    n, eps, delta = arg.split(",")
    n, eps, delta = int(n), float(eps), float(delta)
    r = index(n, eps, delta)
    print(r, repr(float(binom.cdf(max(r - 1, 0), n, eps))))
