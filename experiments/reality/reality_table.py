#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The tables of docs/reality.md from the files experiments/reality/study.sh
writes: OUT/ROBOT/PROFILE/{sim-trial,gN-default,gN-calibrated,cal-trial}.json
(loco trial --json), calibration.json (loco calibrate --json) and refined.json
(the refined gait, whose "refinement" block lists every trial).

    experiments/reality/reality_table.py OUT
"""
import json
import pathlib
import statistics
import sys

ROBOTS = ["snake5", "cross", "s-shape", "lizard"]
PROFILES = ["none", "slippery", "noisy-sensors", "worn-snake5", "heavy-snake5", "tired-servos", "carpet"]
WRITTEN_FOR_THE_STUDY = {"tired-servos", "carpet"}


def load(path):
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None


def pct(x):
    return "–" if x is None else f"{100 * x:.0f} %"


def metres(x):
    return "–" if x is None else f"{x:.3f}"


def error(predicted, measured):
    if predicted is None or measured is None or abs(measured) < 1e-4:
        return None
    return abs(predicted - measured) / abs(measured)


def cases(out):
    for robot in ROBOTS:
        for profile in PROFILES:
            d = out / robot / profile
            if (d / "done").exists():
                yield robot, profile, d


def label(profile):
    return f"{profile} (new)" if profile in WRITTEN_FOR_THE_STUDY else profile


def main():
    out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "build/reality")
    rows = list(cases(out))
    if not rows:
        sys.exit(f"no finished cases under {out}")

    print("### The simulator-only gait on the robot\n")
    print("| robot | profile | predicted Δx (m) | robot Δx (m) | kept |")
    print("|---|---|---|---|---|")
    sim_dx = {}
    for robot, profile, d in rows:
        t = load(d / "sim-trial.json")
        p, r = t["predicted"]["dx"], t["robot"]["dx"]
        sim_dx[(robot, profile)] = r
        print(f"| {robot} | {label(profile)} | {metres(p)} | {metres(r)} | {pct(r / p if abs(p) > 1e-4 else None)} |")

    print("\n### Prediction error of five gaits, default and calibrated physics\n")
    print("Error = |predicted Δx − robot Δx| / |robot Δx| per gait; mean and worst of the five; "
          "goal: within 15 %.\n")
    print("| robot | profile | fitted (value [determined range]) | default: mean / worst | calibrated: mean / worst | gaits within 15 % |")
    print("|---|---|---|---|---|---|")
    for robot, profile, d in rows:
        cal = load(d / "calibration.json") or {}
        block = cal.get("calibration", cal)
        fitted = ", ".join(
            f"{p['name']} {p['value']:.3g} [{p['determined_low']:.3g}, {p['determined_high']:.3g}]"
            for p in block.get("parameters", []))
        default_errors, calibrated_errors = [], []
        for g in range(1, 6):
            a, b = load(d / f"g{g}-default.json"), load(d / f"g{g}-calibrated.json")
            if not a or not b:
                continue
            robot_dx = (a["robot"]["dx"] + b["robot"]["dx"]) / 2
            default_errors.append(error(a["predicted"]["dx"], robot_dx))
            calibrated_errors.append(error(b["predicted"]["dx"], robot_dx))
        de = [e for e in default_errors if e is not None]
        ce = [e for e in calibrated_errors if e is not None]
        within = sum(1 for e in ce if e <= 0.15)
        print(f"| {robot} | {label(profile)} | {fitted} | {pct(statistics.mean(de) if de else None)} / {pct(max(de) if de else None)} "
              f"| {pct(statistics.mean(ce) if ce else None)} / {pct(max(ce) if ce else None)} | {within} of {len(ce)} |")

    print("\n### The gait optimised on the calibrated simulator, on the robot\n")
    print("Goals: keeps ≥ 85 % of its predicted Δx; walks ≥ 1.3× the simulator-only gait's robot Δx.\n")
    print("| robot | profile | predicted Δx (m) | robot Δx (m) | kept | × simulator-only gait |")
    print("|---|---|---|---|---|---|")
    for robot, profile, d in rows:
        t = load(d / "cal-trial.json")
        p, r = t["predicted"]["dx"], t["robot"]["dx"]
        base = sim_dx[(robot, profile)]
        times = r / base if abs(base) > 1e-4 else None
        print(f"| {robot} | {label(profile)} | {metres(p)} | {metres(r)} | {pct(r / p if abs(p) > 1e-4 else None)} "
              f"| {'–' if times is None else f'{times:.2f}×'} |")

    print("\n### Refinement on the robot from that gait\n")
    print("Best trial so far after 10, 20 and 40 trials (trial 1 is the start gait); fitness in module lengths "
          "and the best trial's Δx; goal: +20 % within 20 trials.\n")
    print("| robot | profile | start fitness | after 10 | after 20 | after 40 | gain at 20 | Δx start → best (m) |")
    print("|---|---|---|---|---|---|---|---|")
    for robot, profile, d in rows:
        g = load(d / "refined.json")
        trials = g["refinement"]["trials"] if g and "refinement" in g else []
        if not trials:
            continue
        fit = [t["fitness"] for t in trials]
        start = fit[0]

        def best(n):
            return max(fit[:n]) if len(fit) >= n else None

        at = {n: best(n) for n in (10, 20, 40)}
        gain = (at[20] - start) / abs(start) if at[20] is not None and abs(start) > 1e-9 else None
        best_trial = max(range(len(fit)), key=lambda i: fit[i])
        cells = " | ".join("–" if at[n] is None else f"{at[n]:.2f}" for n in (10, 20, 40))
        print(f"| {robot} | {label(profile)} | {start:.2f} | {cells} | {'–' if gain is None else f'{100 * gain:+.0f} %'} "
              f"| {trials[0]['dx']:.3f} → {trials[best_trial]['dx']:.3f} |")


if __name__ == "__main__":
    main()
