#!/usr/bin/env python3
"""Writes a calibration file (format: "Calibration file" in assets/README.md) from the grid search
and the lookahead sweep of tools/reproduce.sh: per object its opening and slip times, and the
dpm_stopper's lookahead, the l with the smallest mean |offset| over the swept (training) objects.

usage: write_calibration.py --gridsearch DIR --sweep SWEEP.json --seed N --root REPO --out FILE
"""

import argparse
import datetime
import glob
import json
import os
import subprocess

ORDER = ["train_a", "train_b", "object_3", "object_4", "object_5", "object_6", "object_7", "object_8"]


def commit_of(root):
    """The tree's short commit, with -dirty when it has uncommitted changes."""
    def git(*args):
        return subprocess.run(["git", *args], cwd=root, capture_output=True, text=True, check=True).stdout.strip()
    try:
        commit = git("rev-parse", "--short", "HEAD")
        return commit + ("-dirty" if git("status", "--porcelain", "--untracked-files=no") else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def time_text(t):
    return "null" if t is None else f"{t:.3f}".rstrip("0").rstrip(".")


def openings(gridsearch_dir):
    """{id: gridsearch JSON} in the paper's object order, others after."""
    found = {}
    for path in glob.glob(os.path.join(gridsearch_dir, "*.json")):
        with open(path) as f:
            found[os.path.splitext(os.path.basename(path))[0]] = json.load(f)
    for oid, g in found.items():
        if g.get("opening_units") is None:
            raise SystemExit(f"{gridsearch_dir}/{oid}.json: no opening in 0..15 units slips past 90 deg in 7 s")
        if "dt_ms" not in g:
            raise SystemExit(f"{gridsearch_dir}/{oid}.json: no dt_ms (the physics step): rerun slipsim gridsearch")
    return sorted(found.items(), key=lambda kv: (ORDER.index(kv[0]) if kv[0] in ORDER else len(ORDER), kv[0]))


def chosen_lookahead(sweep):
    """The l with the smallest mean over the objects of the mean |offset| (ties: the smaller l). An
    object none of whose trial seeds slips to the target without a stop tells nothing and is left out."""
    per_l = {}
    used = []
    for o in sweep["objects"]:
        controllers = [c for c in o["controllers"] if " l=" in c["controller"]]
        if not controllers or all(c["no_slip_trials_excluded"] >= sweep["trials"] for c in controllers):
            continue
        used.append(o["object"])
        for c in controllers:
            per_l.setdefault(int(c["controller"].split(" l=")[1]), []).append(c["mean_abs_offset_deg"])
    if not per_l:
        raise SystemExit("lookahead sweep: no object slipped to the target")
    best = min(sorted(per_l), key=lambda l: sum(per_l[l]) / len(per_l[l]))
    return best, used


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--gridsearch", required=True, help="folder of `slipsim gridsearch --json` outputs, ID.json")
    parser.add_argument("--sweep", required=True, help="`slipsim evaluate --lookahead-sweep --json` output")
    parser.add_argument("--seed", required=True, type=int)
    parser.add_argument("--root", required=True, help="the repository (for the commit)")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()

    with open(args.sweep) as f:
        sweep = json.load(f)
    lookahead, used = chosen_lookahead(sweep)
    searched = openings(args.gridsearch)
    steps = {g["dt_ms"] for _, g in searched}
    if len(steps) != 1:
        raise SystemExit(f"{args.gridsearch}: the grid searches ran at different physics steps: {sorted(steps)} ms")
    commit = commit_of(args.root)
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    lines = [
        "# The calibration of the bundled objects (format: \"Calibration file\" in assets/README.md),",
        "# written by tools/write_calibration.py (tools/run reproduce).",
        "format: slipsim-calibration-1",
        "openings:",
        "  # the paper's grid search: after a full grasp, the smallest opening in 0..15 units at which the",
        "  # object slips past 90 deg within 7 s; times from the slope, null = not within 7 s; the openings",
        "  # hold for the physics step they were searched at",
        f"  physics_step_ms: {steps.pop():g}",
        "  provenance:",
        "    source: slipsim gridsearch --object ID",
        f"    seed: {args.seed}",
        f"    commit: {commit}",
        f"    date: {now}",
        "  objects:",
    ]
    for oid, g in searched:
        lines.append(f"    {oid}: {{open_units: {g['opening_units']}, time_to_90_s: {time_text(g.get('time_to_90_s'))}, "
                     f"time_to_180_s: {time_text(g.get('time_to_180_s'))}}}")
    lines += [
        "lookahead:",
        "  # the dpm_stopper's l (close when the prediction v[l] reaches the target): the l with the smallest",
        "  # mean |offset| over the training objects in the sweep l = 0..19",
        f"  dpm_stopper: {lookahead}",
        f"  chosen_on: [{', '.join(used)}]",
        f"  trials: {sweep['trials']}",
        "  provenance:",
        f"    source: slipsim evaluate --lookahead-sweep --objects {','.join(o['object'] for o in sweep['objects'])} "
        f"--trials {sweep['trials']} "
        f"--target-deg {sweep['target_deg']:g}",
        f"    seed: {sweep['seed']}",
        f"    commit: {commit}",
        f"    date: {now}",
    ]
    with open(args.out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(args.out)


if __name__ == "__main__":
    main()
