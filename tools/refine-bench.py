#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The table of docs/refinement.md: `loco refine --emulate` for every case,
method, parameter set and seed, the best trial fitness after 10, 20 and 40
trials (the start's own trial counted). Usage:

    tools/refine-bench.py LOCO [--seeds 3] [--steps 0.05,0.1]

LOCO is the built loco binary; run from the source tree."""
import argparse, json, os, statistics, subprocess, sys, tempfile

CASES = [
    # name, robot, start gait, profile, amplitude factor (a detuned start)
    ("snake5 halved", "robots/snake5.grid", "tests/data/reference-gaits/snake5.json", None, 0.5),
    ("snake5 worn", "robots/snake5.grid", "tests/data/reference-gaits/snake5.json", "robots/profiles/worn-snake5.json", 1.0),
    ("cross", "robots/cross.grid", "tests/data/reference-gaits/cross.json", None, 1.0),
    ("lizard", "robots/lizard.grid", "tests/data/reference-gaits/lizard.json", None, 1.0),
]
CHECKPOINTS = (10, 20, 40)


def start_gait(path, factor, out):
    gait = json.load(open(path))
    for name in gait["cpg"]["parameters"]:
        if name.startswith("A") or name.startswith("R"):
            gait["cpg"]["parameters"][name] *= factor
    json.dump(gait, open(out, "w"))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("loco")
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--steps", default="0.05,0.1")
    ap.add_argument("--methods", default="cmaes,bobyqa,lipo")
    ap.add_argument("--sets", default="all,shared-frequency")
    ap.add_argument("--cases", default=",".join(c[0] for c in CASES), help="comma-separated case names")
    args = ap.parse_args()
    work = tempfile.mkdtemp()
    gains = {}  # (method, set, step) -> per checkpoint, the gain of each case
    print("| case | method | parameters | step | start | best after 10 | 20 | 40 |")
    print("|---|---|---|---|---|---|---|---|")
    for name, robot, gait, profile, factor in CASES:
        if name not in args.cases.split(","):
            continue
        start = os.path.join(work, "start.json")
        start_gait(gait, factor, start)
        for method in args.methods.split(","):
            for pset in args.sets.split(","):
                for step in args.steps.split(","):
                    rows = {c: [] for c in CHECKPOINTS}
                    starts = []
                    for seed in range(1, args.seeds + 1):
                        cmd = [args.loco, "refine", start, "--emulate", "mujoco", "--robot", robot,
                               "--trials", "40", "--method", method, "--parameters", pset, "--step", step,
                               "--seed", str(seed), "--out", os.path.join(work, "out.json"), "--json"]
                        if profile:
                            cmd += ["--profile", profile]
                        res = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
                        f = res["fitness"]
                        starts.append(f[0])
                        for c in CHECKPOINTS:
                            rows[c].append(max(f[:c]))
                    gain = gains.setdefault((method, pset, step), {c: [] for c in CHECKPOINTS})
                    for c in CHECKPOINTS:
                        gain[c].append(statistics.mean(rows[c]) / starts[0] - 1)
                    cells = ["%.2f ± %.2f" % (statistics.mean(rows[c]), statistics.pstdev(rows[c])) for c in CHECKPOINTS]
                    print("| %s | %s | %s | %s | %.2f | %s |" % (name, method, pset, step, starts[0], " | ".join(cells)))
                    sys.stdout.flush()
    print()
    print("| method | parameters | step | mean gain after 10 | 20 | 40 | worst case after 20 |")
    print("|---|---|---|---|---|---|---|")
    for key, gain in sorted(gains.items(), key=lambda kv: -statistics.mean(kv[1][20])):
        cells = ["%+.1f %%" % (100 * statistics.mean(gain[c])) for c in CHECKPOINTS]
        print("| %s | %s | %s | %s | %+.1f %% |" % (key + (" | ".join(cells), 100 * min(gain[20]))))


if __name__ == "__main__":
    main()
