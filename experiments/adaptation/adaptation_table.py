#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Tables of docs/adaptation.md from the JSON experiments/adaptation/study.sh kept.

    experiments/adaptation/adaptation_table.py OUT [--detail]

Per robot: onset -> diagnosis and onset -> switch (median, worst), the
distance in the seconds after onset of (a) the healthy gait kept, (b) the
robust gait, (c) the library with switching, and (c) against (a), (b) and
the scenario's own gait run with the failure from the start (ratios of
the medians over every scenario and onset); false alarms in the healthy run.
"""
import glob
import json
import os
import re
import statistics
import sys


def load(path):
    with open(path) as f:
        return json.load(f)


def window_dx(trial, index=0):
    w = trial.get("windows", [])
    if len(w) <= index or "dx" not in w[index]:
        return None
    return w[index]["dx"]


def fmt(x, digits=2):
    return "—" if x is None else f"{x:.{digits}f}"


def ratio(num, den):
    if num is None or den is None or abs(den) < 1e-3:
        return None
    return num / den


def median(xs):
    xs = [x for x in xs if x is not None]
    return statistics.median(xs) if xs else None


def worst(xs):
    xs = [x for x in xs if x is not None]
    return max(xs) if xs else None


def robot_rows(directory):
    index = {}
    with open(os.path.join(directory, "gaits", "index.txt")) as f:
        for line in f:
            k, _, scenario = line.strip().partition(" ")
            if scenario:
                index[int(k)] = scenario
    cases = []
    for path in sorted(glob.glob(os.path.join(directory, "library-*-at-*.json"))):
        k, onset = map(int, re.match(r".*library-(\d+)-at-(\d+)\.json$", path).groups())
        scenario = index[k]
        module = int(scenario.split(":")[0])
        lib = load(path)
        kept_path = os.path.join(directory, f"kept-{k}-at-{onset}.json")
        robust_path = os.path.join(directory, f"robust-{k}-at-{onset}.json")
        thesis_path = os.path.join(directory, f"thesis-{k}-at-{onset}.json")
        own_path = os.path.join(directory, f"own-{k}.json")
        if not (os.path.exists(kept_path) and os.path.exists(robust_path) and os.path.exists(own_path)):
            continue
        own = load(own_path)
        onsets = [w["from"] for w in own.get("windows", [])]
        own_dx = window_dx(own, onsets.index(onset)) if onset in onsets else None
        # A diagnosis before the onset is a failure that struck early or a
        # false alarm: counted, so a table shows it if it happens.
        early = [d for d in lib.get("diagnosed", []) if d["t"] < onset and d["fault"] != "none"]
        diagnosed = [d for d in lib.get("diagnosed", []) if d["t"] >= onset and d["fault"] != "none"]
        right = [d["t"] - onset for d in diagnosed if d["module"] == module]
        wrong = [d for d in diagnosed if d["module"] != module]
        switches = [s for s in lib.get("switches", []) if s["t"] >= onset]
        to_entry = [s["t"] - onset for s in switches if s.get("entry") == k]
        cases.append({
            "index": k, "scenario": scenario, "onset": onset,
            "diagnosis": right[0] if right else None, "switch": to_entry[0] if to_entry else None,
            "wrong": len(wrong), "early": len(early),
            "kept": window_dx(load(kept_path)), "robust": window_dx(load(robust_path)),
            "thesis": window_dx(load(thesis_path)) if os.path.exists(thesis_path) else None,
            "library": window_dx(lib), "own": own_dx,
        })
    cases.sort(key=lambda c: (c["index"], c["onset"]))
    healthy = os.path.join(directory, "healthy-run.json")
    alarms = None
    minutes = None
    if os.path.exists(healthy):
        h = load(healthy)
        alarms = len([d for d in h.get("diagnosed", []) if d["fault"] != "none"])
        minutes = h.get("seconds", 0) / 60
    return cases, alarms, minutes


def sequence_rows(directory, robot):
    """One row per --sequence run: each variant's windows, the library's events."""
    rows = []
    for text_path in sorted(glob.glob(os.path.join(directory, "sequence-*.txt"))):
        n = re.match(r".*sequence-(\d+)\.txt$", text_path).group(1)
        with open(text_path) as f:
            failures = f.read().strip().replace("+", ", then ")
        cells = []
        for variant in ("kept", "thesis", "robust", "library"):
            path = os.path.join(directory, f"sequence-{n}-{variant}.json")
            if not os.path.exists(path):
                cells.append("—")
                continue
            trial = load(path)
            cells.append(" / ".join(fmt(window_dx(trial, i), 3) for i in range(len(trial.get("windows", [])))))
        events = []
        lib_path = os.path.join(directory, f"sequence-{n}-library.json")
        if os.path.exists(lib_path):
            lib = load(lib_path)
            for d in lib.get("diagnosed", []):
                if d["fault"] != "none":
                    events.append((d["t"], f"{d['t']:.2f} s module {d['module']} {d['fault']}"))
            for sw in lib.get("switches", []):
                events.append((sw["t"], f"{sw['t']:.2f} s → {sw.get('gait', sw.get('choice'))}"))
        events.sort()
        rows.append(f"| {robot} | {failures} | " + " | ".join(cells) + " | " + "; ".join(e for _, e in events) + " |")
    return rows


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    detail = "--detail" in sys.argv[2:]
    print("| robot | cases | diagnosis: median / worst (s) | switch: median / worst (s) | missed | wrong module | before onset | "
          "Δx after onset (m): kept / thesis robust / library robust / library / own gait | library ÷ kept | "
          "library ÷ thesis robust | library ÷ library robust | library ÷ own gait | false alarms (healthy min) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    details = []
    sequences = []
    for directory in sorted(glob.glob(os.path.join(out, "*"))):
        if not os.path.exists(os.path.join(directory, "gaits", "index.txt")):
            continue
        robot = os.path.basename(directory)
        cases, alarms, minutes = robot_rows(directory)
        if not cases:
            continue
        diag = [c["diagnosis"] for c in cases]
        sw = [c["switch"] for c in cases]
        missed = sum(1 for c in cases if c["switch"] is None)
        wrong = sum(c["wrong"] for c in cases)
        early = sum(c["early"] for c in cases)
        # Ratios of the medians over the cases: a gait that walks backwards
        # under one failure makes a per-case ratio meaningless (its sign flips).
        m = {v: median([c[v] for c in cases]) for v in ("kept", "thesis", "robust", "library", "own")}
        r_kept = ratio(m["library"], m["kept"])
        r_thesis = ratio(m["library"], m["thesis"])
        r_robust = ratio(m["library"], m["robust"])
        r_own = ratio(m["library"], m["own"])
        dx = " / ".join(fmt(m[v], 3) for v in ("kept", "thesis", "robust", "library", "own"))
        fa = "—" if alarms is None else f"{alarms} ({minutes:g})"
        print(f"| {robot} | {len(cases)} | {fmt(median(diag))} / {fmt(worst(diag))} | {fmt(median(sw))} / {fmt(worst(sw))} "
              f"| {missed} | {wrong} | {early} | {dx} | {fmt(r_kept)}× | {fmt(r_thesis)}× | {fmt(r_robust)}× | {fmt(r_own)}× | {fa} |")
        for c in cases:
            details.append((robot, c))
        sequences += sequence_rows(directory, robot)
    if sequences:
        print()
        print("Failures one after the other: Δx (m) between the onsets / after the second / from the first to the end")
        print()
        print("| robot | failures | kept | thesis robust | library robust | library | the library's switches and diagnoses |")
        print("|---|---|---|---|---|---|---|")
        for row in sequences:
            print(row)
    if detail:
        print()
        print("| robot | scenario | onset (s) | diagnosis (s) | switch (s) | kept | thesis robust | library robust | library | own gait |")
        print("|---|---|---|---|---|---|---|---|---|---|")
        for robot, c in details:
            print(f"| {robot} | {c['scenario']} | {c['onset']} | {fmt(c['diagnosis'])} | {fmt(c['switch'])} | "
                  f"{fmt(c['kept'], 3)} | {fmt(c['thesis'], 3)} | {fmt(c['robust'], 3)} | {fmt(c['library'], 3)} | {fmt(c['own'], 3)} |")


if __name__ == "__main__":
    main()
