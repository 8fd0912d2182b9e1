#!/usr/bin/env bash
# wedge_motion.sh > Benchmark_4_run30.txt
#
# The motion table of Case4's sliding wedge (the file the solver reads by
# this fixed name: the number of records, then "time  travel" with the
# travel in centimetres, horizontal, towards -x). Our own model of a block
# released from rest on the 1:2 slope, not measured data:
#
#   dv/dt = A (1 - v^2 / V^2):  X(t) = (V^2 / A) ln cosh(A t / V),  v = V tanh(A t / V)
#
# (a start-up acceleration A, then drag that limits the speed to V), and
# from the time t_b at which stopping with a constant deceleration D ends
# exactly at the toe travel XE, X = X_b + v_b s - D s^2 / 2 (s = t - t_b)
# until it rests at XE. Horizontal values: along the slope they are
# sqrt(5)/2 larger. Records every DT seconds to TEND. The committed
# Benchmark_4_run30.txt is this script's output (tests/CMakeLists.txt
# checks that they agree).
set -eu
awk -v A=1.5 -v V=2.1 -v D=6.0 -v XE=4.0 -v DT=0.005 -v TEND=3.0 'BEGIN {
    # t_b by bisection: X(t) + v(t)^2 / (2 D) = XE
    lo = 0; hi = 10
    for (it = 0; it < 200; it++) {
        mid = 0.5 * (lo + hi)
        if (x1(mid) + v1(mid) ^ 2 / (2 * D) < XE) lo = mid; else hi = mid
    }
    tb = 0.5 * (lo + hi); xb = x1(tb); vb = v1(tb); ts = vb / D
    n = int(TEND / DT + 0.5)
    print n + 1
    for (i = 0; i <= n; i++) {
        t = i * DT
        if (t <= tb) x = x1(t)
        else if (t - tb < ts) { s = t - tb; x = xb + vb * s - D * s * s / 2 }
        else x = XE
        printf "%.3f\t%.6f\n", t, 100 * x
    }
}
function x1(t) { return V * V / A * log(cosh_(A * t / V)) }
function v1(t) { return V * tanh_(A * t / V) }
function cosh_(x) { return (exp(x) + exp(-x)) / 2 }
function tanh_(x) { return x > 20 ? 1 : (exp(2 * x) - 1) / (exp(2 * x) + 1) }'
