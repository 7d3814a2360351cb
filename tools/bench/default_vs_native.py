#!/usr/bin/env python3
"""sim2 per window: the library as plain `make` builds it against the same
code built with -march=native, measured side by side.

    default_vs_native.py BENCH_DEFAULT BENCH_NATIVE [ROUNDS]

Each round runs `BENCH --sim2 5` of both builds back to back (in alternating
order) and takes the ratio; the keys are medians over the rounds, so a
machine shared with other work biases neither build.
"""
import statistics
import subprocess
import sys


def once(binary):
    out = subprocess.run([binary, "--sim2", "5"], check=True, capture_output=True,
                         text=True).stdout.split()
    return float(out[0]), out[1]


def main():
    default, native = sys.argv[1], sys.argv[2]
    rounds = int(sys.argv[3]) if len(sys.argv) > 3 else 15
    td, tn, ratio = [], [], []
    for r in range(rounds):
        if r % 2 == 0:
            (a, kd), (b, kn) = once(default), once(native)
        else:
            (b, kn), (a, kd) = once(native), once(default)
        td.append(a)
        tn.append(b)
        ratio.append(a / b)
    print(f"sim2.default_build.ms_per_window.t1={statistics.median(td):.4f}")
    print(f"sim2.native_build.ms_per_window.t1={statistics.median(tn):.4f}")
    print(f"sim2.default_vs_native={statistics.median(ratio):.3f}")
    print(f"default_build.kernel={kd}")


if __name__ == "__main__":
    main()
