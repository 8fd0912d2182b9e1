#!/usr/bin/env bash
# focused_wave_paddle.sh > FocusWavePaddle.dat
#
# The motion of Case7's piston paddle (type 3: one line "time x u" per
# step): a focused wave group. N linear components of equal amplitude a_n =
# A/N, frequencies evenly over [F1, F2], are phased so that their crests
# meet at x = XF at t = TF over still water of depth H:
#
#   eta(x, t) = sum_n a_n cos(k_n (x - XF) - w_n (t - TF)),  w_n^2 = g k_n tanh(k_n H)
#
# A piston of stroke S_n makes a wave of height H_n = S_n T(k_n H) with the
# transfer function T(kh) = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh) (Dean &
# Dalrymple, Water Wave Mechanics, 6.2), and its displacement leads the
# elevation at the paddle by a quarter period, so
#
#   X(t) = X0 + r(t) sum_n (a_n / T_n) sin(w_n (t - TF) + k_n XF),  u = dX/dt,
#
# with r(t) a half-cosine ramp over the first TR seconds, so that the paddle
# starts from rest. The committed FocusWavePaddle.dat is this script's
# output (tests/CMakeLists.txt checks that they agree).
set -eu
awk -v N=30 -v A=0.2 -v F1=0.5 -v F2=1.5 -v H=0.5 -v XF=10.0 -v TF=8.0 -v X0=0.13 \
    -v TR=2.0 -v DT=0.02 -v TEND=12.0 'BEGIN {
    g = 9.81; pi = 4 * atan2(1, 1)
    for (n = 1; n <= N; n++) {
        f = F1 + (F2 - F1) * (n - 1) / (N - 1); w[n] = 2 * pi * f
        k = w[n] * w[n] / g                          # deep water, then Newton on the dispersion relation
        for (it = 0; it < 50; it++) {
            t = tanh_(k * H); fk = g * k * t - w[n] * w[n]
            dk = g * t + g * k * H * (1 - t * t)
            k -= fk / dk
        }
        kn[n] = k
        tf = 2 * (cosh_(2 * k * H) - 1) / (sinh_(2 * k * H) + 2 * k * H)
        s[n] = (A / N) / tf
    }
    steps = int(TEND / DT + 0.5)
    for (i = 0; i <= steps; i++) {
        t = i * DT; sx = 0; su = 0
        for (n = 1; n <= N; n++) {
            ph = w[n] * (t - TF) + kn[n] * XF
            sx += s[n] * sin(ph); su += s[n] * w[n] * cos(ph)
        }
        if (t < TR) { r = 0.5 * (1 - cos(pi * t / TR)); dr = 0.5 * pi / TR * sin(pi * t / TR) }
        else { r = 1; dr = 0 }
        printf "%.2f\t%.7f\t%.6f\n", t, X0 + r * sx, r * su + dr * sx
    }
}
function cosh_(x) { return (exp(x) + exp(-x)) / 2 }
function sinh_(x) { return (exp(x) - exp(-x)) / 2 }
function tanh_(x) { return x > 20 ? 1 : (exp(2 * x) - 1) / (exp(2 * x) + 1) }'
