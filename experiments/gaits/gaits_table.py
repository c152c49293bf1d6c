#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Medians over seeds for docs/gaits.md, from a finished (or partial) study.

    experiments/gaits/gaits_table.py STUDY_DIR [LOCO]

For every robot, CPG and method (with its starts and sharing): median over the runs of dx (m) and |dheading| (rad)
of the best gait (simulated again with `loco simulate --json`), of the best
fitness, and of the run's wall time; a markdown table on stdout.
"""
import json
import os
import statistics
import subprocess
import sys


def main():
    study = sys.argv[1]
    loco = sys.argv[2] if len(sys.argv) > 2 else os.path.join("build", "release", "bin", "loco")
    spec = json.load(open(os.path.join(study, "study.json")))
    spec_dir = os.path.dirname(os.path.abspath(os.path.join(study, "study.json")))
    groups = {}
    runs_dir = os.path.join(study, "runs")
    for run_id in sorted(os.listdir(runs_dir)):
        path = os.path.join(runs_dir, run_id)
        if not os.path.exists(os.path.join(path, "run.json")):
            continue
        run = json.load(open(os.path.join(path, "run.json")))
        robot = next(r for r in spec["robots"] if os.path.basename(r).removesuffix(".grid") == run["robot"]
                     or r == run["robot"])
        grid = robot if robot.endswith(".grid") else os.path.join("robots", robot + ".grid")
        if not os.path.exists(grid):
            grid = os.path.join("experiments", "gaits", robot)
        sim = json.loads(subprocess.run([loco, "simulate", grid, "--gait", os.path.join(path, "best.json"), "--json"],
                                        check=True, capture_output=True, text=True).stdout)
        starts = run.get("request", {}).get("starts", "random")
        sharing = run.get("request", {}).get("sharing", "none")
        key = (run["robot"], run["cpg"], run["method"] + (" from structured starts" if starts == "structured" else "")
               + (", mirror sharing" if sharing == "mirror" else ""))
        groups.setdefault(key, []).append((sim["dx"], abs(sim["dheading"]), run["best_fitness"], run["wall_seconds"]))
    print("| robot | CPG | method | runs | median dx (m) | median \\|Δheading\\| (rad) | median fitness | median wall time (s) | dx of each run (m) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for (robot, cpg, method), rows in groups.items():
        med = [statistics.median(r[i] for r in rows) for i in range(4)]
        each = ", ".join("%.3f" % r[0] for r in rows)
        print("| %s | %s | %s | %d | %.3f | %.3f | %.3f | %.0f | %s |"
              % (robot, cpg, method, len(rows), med[0], med[1], med[2], med[3], each))


if __name__ == "__main__":
    main()
