"""Steps per second of ltt.make_vec under a uniformly random legal policy, through Python
beside the same loop in C++ (ltt._ltt.bench_vec_cpp, the loop of `ltt bench vec-random`), in
one process.

    PYTHONPATH=BUILD/python python3 python/bench_vec.py [--seconds 2] [--domain pacman]

Both loops extract the features of every legal action at every step (the observation) and
pick one legal action per environment; Python picks them with numpy, vectorised over the
environments, C++ with ltt::Rng. "ratio" is Python's steps/s over C++'s; "in step" the share
of the Python loop's time spent inside step(); "2 threads" is the 2-thread steps/s over the
1-thread steps/s of the same loop. Each figure is the best of --repeat measurements, taken in
turn with the other loop's, so that a burst of other work on the machine slows one
measurement rather than one side.
"""

import argparse
import os
import sys
import time

# this file sits beside the package's sources (python/ltt), which lack the compiled core:
# import the built package from PYTHONPATH instead
sys.path = [p for p in sys.path if os.path.abspath(p or ".") != os.path.dirname(os.path.abspath(__file__))]

import numpy as np  # noqa: E402

import ltt  # noqa: E402


def python_steps_per_second(domain, n, threads, seconds, features=None):
    vec = ltt.make_vec(domain, n=n, threads=threads, seed=1, features=features)
    rng = np.random.default_rng(1)
    _, info = vec.reset()
    mask = info["action_mask"]  # a view, refreshed in place by every step
    noise = np.empty(mask.shape)
    steps = 0
    step_time = 0.0
    start = time.perf_counter()
    while True:
        for _ in range(16):
            rng.random(out=noise)
            noise *= mask
            actions = noise.argmax(axis=1)
            t = time.perf_counter()
            vec.step(actions)
            step_time += time.perf_counter() - t
        steps += 16 * n
        elapsed = time.perf_counter() - start
        if elapsed >= seconds:
            return steps / elapsed, step_time / elapsed


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=2.0, help="time per measurement")
    parser.add_argument("--domain", default="pacman")
    parser.add_argument("--features", default=None, help="the view (default: the domain's)")
    parser.add_argument("--sizes", default="64,256")
    parser.add_argument("--repeat", type=int, default=3, help="measurements per figure (best)")
    args = parser.parse_args()
    print(f"{args.domain} ({args.features or 'default view'}), uniformly random legal actions, "
          f"best of {args.repeat} x {args.seconds:g} s")
    header = (f"{'n':>5} {'threads':>7} {'C++ steps/s':>13} {'Python steps/s':>15} "
              f"{'ratio':>6} {'in step':>8} {'2 threads C++':>14} {'2 threads Py':>13}")
    print(header)
    for n in (int(s) for s in args.sizes.split(",")):
        row = {}
        for threads in (1, 2):
            cpp, py, in_step = 0.0, 0.0, 0.0
            for _ in range(args.repeat):
                cpp = max(cpp, ltt._ltt.bench_vec_cpp(args.domain, n, threads, args.seconds,
                                                      args.features))
                sps, share = python_steps_per_second(args.domain, n, threads, args.seconds,
                                                     args.features)
                if sps > py:
                    py, in_step = sps, share
            row[threads] = (cpp, py)
            speedup = ""
            if threads == 2:
                speedup = (f"{cpp / row[1][0]:>13.2f}x {py / row[1][1]:>12.2f}x")
            print(f"{n:>5} {threads:>7} {cpp:>13,.0f} {py:>15,.0f} {py / cpp:>6.0%} "
                  f"{in_step:>8.0%} {speedup}")


if __name__ == "__main__":
    main()
