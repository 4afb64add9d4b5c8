#!/usr/bin/env python3
"""Whole-process times of two phong-figures builds, measured in the same sitting.

    scripts/compare-builds.py BEFORE_BINARY AFTER_BINARY [--rounds 15] [--only SUBSTRING]

Runs each case of CASES with both binaries, alternating before/after every round so that a change
of machine load hits both alike, and reversing their order every other round (before, after;
after, before; ...), since a build that always runs second can gain or lose from going second
(issue 12's eleventh pass saw an untouched pass 1.09-1.14x "faster" that way). Prints a Markdown
table of the medians: wall-clock time, CPU time (user + system of the child, all its threads),
the ratio of the medians before / after, and the median of the rounds' own ratios (paired). Outputs go
to a temporary directory; the first run of each case is a discarded warm-up. Numbers from a
shared machine are only as good as its load: note `uptime` beside them. The last column is the
host's steal time during the case (of all CPUs' time, from /proc/stat): on this project's VM it
reached 26-43 % whenever both CPUs were busy in some quarter hours, and then two threads gain
nothing; discard such rows.
"""

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

SIZE = ["--size", "1024", "--vertices", "6400"]
CASES = [
    # (label, arguments after the binary; {out} is replaced by an output path)
    ("render Phong 1024 px, 1 thread", ["render", *SIZE, "--threads", "1", "-o", "{out}.png"]),
    ("render Gouraud 1024 px, 1 thread", ["render", *SIZE, "--shading", "gouraud", "--threads", "1", "-o", "{out}.png"]),
    ("render flat 1024 px, 1 thread", ["render", *SIZE, "--shading", "flat", "--threads", "1", "-o", "{out}.png"]),
    ("render analytic 1024 px, 1 thread", ["render", *SIZE, "--shading", "analytic", "--threads", "1", "-o", "{out}.png"]),
    ("render nothing (16 px, 5 vertices)", ["render", "--size", "16", "--vertices", "5", "--threads", "1", "-o", "{out}.png"]),
    *[
        (f"render {mode} 2048 px, {threads} thread{'s' if threads > 1 else ''}",
         ["render", "--size", "2048", "--vertices", "6400", "--shading", mode, "--threads", str(threads), "-o", "{out}.png"])
        for mode in ["phong", "gouraud", "flat", "analytic"]
        for threads in [1, 2]
    ],
    *[
        (f"sweep 16 panels 256 px, {threads} thread{'s' if threads > 1 else ''}",
         ["sweep", "--shininess", "1..32768", "--size", "256", "--vertices", "1600", "--threads", str(threads), "-o", "{out}.png"])
        for threads in [1, 2]
    ],
    *[
        ("render adaptive terrain (hills) 6400 vertices 512 px, 1 thread",
         ["render", "--object", "terrain", "--mesh", "adaptive", "--vertices", "6400", "--size", "512", "--threads", "1", "-o", "{out}.png"])
    ],
]


def run(binary, args, out):
    argv = [binary, *[a.replace("{out}", out) for a in args]]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        sys.exit(f"{' '.join(argv)} failed: {done.stderr.decode().strip()}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall * 1e3, cpu * 1e3


def steal_ms():
    """The host's steal time so far, all CPUs, in ms (Linux's /proc/stat; None elsewhere): time
    the hypervisor gave this VM's CPUs to others. A two-thread row measured while it is high says
    more about the host than the build."""
    try:
        with open("/proc/stat") as stat:
            fields = stat.readline().split()
        return int(fields[8]) * 1000 / os.sysconf("SC_CLK_TCK")
    except (OSError, IndexError, ValueError):
        return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("before")
    parser.add_argument("after")
    parser.add_argument("--rounds", type=int, default=15)
    parser.add_argument("--only", default="")
    options = parser.parse_args()
    print(f"load average at start: {os.getloadavg()[0]:.2f}; median of {options.rounds} rounds\n")
    print("| case | before wall / CPU, ms | after wall / CPU, ms | before / after (wall) | paired (wall), after faster in | host steal |")
    print("|---|---:|---:|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as tmp:
        for label, args in CASES:
            if options.only not in label:
                continue
            samples = {"before": [], "after": []}
            steal_start, start = steal_ms(), time.perf_counter()
            for which in ["before", "after"]:
                run(getattr(options, which), args, os.path.join(tmp, which))
            for k in range(options.rounds):
                order = ["before", "after"] if k % 2 == 0 else ["after", "before"]
                for which in order:
                    samples[which].append(run(getattr(options, which), args, os.path.join(tmp, which)))
            steal_end, elapsed = steal_ms(), time.perf_counter() - start
            steal = (
                f"{(steal_end - steal_start) / (elapsed * 1e3 * os.cpu_count()):.0%}"
                if steal_start is not None and steal_end is not None
                else "-"
            )
            paired = [b[0] / a[0] for b, a in zip(samples["before"], samples["after"])]
            wins = sum(r > 1 for r in paired)
            med = {
                which: (statistics.median(s[0] for s in runs), statistics.median(s[1] for s in runs))
                for which, runs in samples.items()
            }
            (bw, bc), (aw, ac) = med["before"], med["after"]
            print(
                f"| {label} | {bw:.1f} / {bc:.1f} | {aw:.1f} / {ac:.1f} | {bw / aw:.2f}× "
                f"| {statistics.median(paired):.2f}×, {wins} of {len(paired)} | {steal} |",
                flush=True,
            )
    print(f"\nload average at end: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
