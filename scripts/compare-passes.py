#!/usr/bin/env python3
"""The per-pixel passes alone, of two or more builds, measured in the same sitting.

    scripts/compare-passes.py BASE=STAGES_BINARY OTHER=STAGES_BINARY ... [--rounds 16] [--size 1024]

Each STAGES_BINARY is a build's criterion bench, from `cargo bench --features bench --bench stages
--no-run` (target/release/deps/stages-*; copy it aside before building the next). Every round
runs criterion's `pass-cpu-time/{flat,gouraud,phong,analytic}/SIZE` (process CPU time, one thread,
pinned to the last core) with each build, in an order rotated every second round and reversed
every other round (each build as often in each place), so that neither a change of machine load nor going first or second favours a build.
Prints, per pass, each build's median over the rounds and, against BASE, the median of the
rounds' own ratios (paired), how many rounds the build was faster in, and its fastest run. Keep
the analytic pass as a control when a change does not touch it: a ratio away from 1 there is the
machine, not the change. On a shared VM the rounds' ratios spread by ±30 %: 16 rounds resolve
about 5 %.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

PASSES = ["flat", "gouraud", "phong", "analytic"]


def run(binary, size, home):
    env = dict(os.environ, CRITERION_HOME=home, RAYON_NUM_THREADS="1")
    core = str(os.cpu_count() - 1)
    argv = ["taskset", "-c", core, binary, "--bench", f"^pass-cpu-time/({'|'.join(PASSES)})/{size}$",
            "--warm-up-time", "0.5", "--measurement-time", "1.5", "--noplot"]
    done = subprocess.run(argv, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    if done.returncode != 0:
        sys.exit(f"{' '.join(argv)} failed: {done.stderr.decode().strip()}")
    times = {}
    for name in PASSES:
        with open(os.path.join(home, "pass-cpu-time", name, str(size), "new", "estimates.json")) as f:
            times[name] = json.load(f)["median"]["point_estimate"] / 1e6  # ns → ms
    return times


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("builds", nargs="+", metavar="LABEL=BINARY")
    parser.add_argument("--rounds", type=int, default=16)
    parser.add_argument("--size", type=int, default=1024)
    parser.add_argument("--raw", metavar="FILE", help="also write every run: round, build, pass, ms")
    options = parser.parse_args()
    builds = [b.split("=", 1) for b in options.builds]
    if len(builds) < 2 or any(len(b) != 2 or not os.path.isfile(b[1]) for b in builds):
        print("compare-passes: give two or more LABEL=BINARY, each an existing stages bench binary",
              file=sys.stderr)
        sys.exit(2)
    labels = [label for label, _ in builds]
    base = labels[0]
    samples = {label: [] for label in labels}
    print(f"load average at start: {os.getloadavg()[0]:.2f}; {options.rounds} rounds, {options.size} px\n")
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(options.rounds):
            # Rotated every second round, reversed every other one: A B, B A, B A, A B, … (with
            # two builds a rotation every round would undo the reversal).
            turn = (k // 2) % len(builds)
            order = builds[turn:] + builds[:turn]
            if k % 2 == 1:
                order.reverse()
            print(f"round {k + 1}: {' '.join(label for label, _ in order)}", file=sys.stderr, flush=True)
            for label, binary in order:
                home = os.path.join(tmp, label)
                samples[label].append(run(binary, options.size, home))
                if options.raw:
                    with open(options.raw, "a") as f:
                        for name, ms in samples[label][-1].items():
                            f.write(f"{k + 1} {label} {name} {ms:.4f}\n")
    print("| pass | " + " | ".join(f"{label}, ms" for label in labels) + " | "
          + " | ".join(f"{base} / {label}: paired, faster in, fastest" for label in labels[1:]) + " |")
    print("|---|" + "---:|" * (2 * len(labels) - 1))
    for name in PASSES:
        medians = [statistics.median(s[name] for s in samples[label]) for label in labels]
        cells = [f"{m:.2f}" for m in medians]
        for label in labels[1:]:
            ratios = [b[name] / o[name] for b, o in zip(samples[base], samples[label])]
            fastest = min(s[name] for s in samples[label])
            cells.append(f"{statistics.median(ratios):.3f}×, {sum(r > 1 for r in ratios)} of "
                         f"{len(ratios)}, {fastest:.2f}")
        print(f"| {name} | " + " | ".join(cells) + " |")
    print(f"\nload average at end: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
