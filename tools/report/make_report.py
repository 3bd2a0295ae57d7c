#!/usr/bin/env python3
"""Builds out/report/index.html from the results of tools/reproduce.sh: every figure and table next
to the paper's numbers, with seeds, versions and the machine.

usage: make_report.py --results out/reproduce --out out/report --slipsim PATH --seed N --root REPO
"""

import argparse
import json
import os
import sys

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import html_page  # noqa: E402
import provenance  # noqa: E402
import sections_dpm  # noqa: E402
import sections_experiments  # noqa: E402
from html_page import fmt  # noqa: E402

PAPER = {
    "mass_g": {"train_a": 519, "train_b": 99, "object_3": 174, "object_4": 119, "object_5": 124,
               "object_6": 121, "object_7": 194, "object_8": 104},
    "radius_cm": {"train_a": 4.6, "train_b": 1.6, "object_3": 3.2, "object_4": 2.0, "object_5": 2.2,
                  "object_6": 3.8, "object_7": 2.1, "object_8": 2.5},
    "rotation_time_s": 4.0,
}
OBJECTS = ["train_a", "train_b", "object_3", "object_4", "object_5", "object_6", "object_7", "object_8"]


def load(path):
    with open(path) as f:
        return json.load(f)


def section_provenance(page, args):
    page.heading("Provenance")
    rows = provenance.collect(args.slipsim, args.root, args.seed)
    page.table(["item", "value"], [[k, fmt(v)] for k, v in rows])
    steps = provenance.step_seconds(args.results)
    if steps:
        page.paragraph("Wall time of each pipeline step (its latest run; a reused step keeps the time of the run "
                       "that made it):")
        page.table(["step", "seconds"], [[n, s] for n, s in steps] + [["total", sum(s for _, s in steps)]])


def section_models(page, results):
    page.heading("Robot and objects")
    ur5 = load(os.path.join(results, "ur5_inspect.json"))
    page.paragraph(f"UR5: {ur5['dof']} joints simulated as a {ur5['simulated_as']}, moving mass "
                   f"{ur5['moving_mass_kg']:.3f} kg (the UR5 link masses of assets/README.md), total {ur5['total_mass_kg']:.3f} kg.")
    objects = {o["id"]: o for o in load(os.path.join(results, "objects.json"))}
    rows = []
    times = []
    for oid in OBJECTS:
        o = objects.get(oid, {})
        g_path = os.path.join(results, "gridsearch", oid + ".json")
        g = load(g_path) if os.path.exists(g_path) else {}
        t180 = g.get("time_to_180_s")
        if oid.startswith("train") and t180 is not None:
            times.append(t180)
        rows.append([oid, fmt(o.get("mass_kg", 0) * 1000, 0), PAPER["mass_g"][oid],
                     fmt(o.get("surface_radius_m", 0) * 100, 1), PAPER["radius_cm"][oid],
                     "yes" if o.get("deformable") else "no", fmt(o.get("description", "")),
                     fmt(g.get("opening_units")), fmt(g.get("time_to_90_s")), fmt(t180)])
    page.table(["object", "mass [g]", "paper [g]", "radius [cm]", "paper [cm]", "deformable", "shape (ours)",
                "opening [units]", "t 90 deg [s]", "t 180 deg [s]"], rows)
    if times:
        mean = sum(times) / len(times)
        page.paragraph(f"Grid search (the paper's rule: the smallest opening of 0..15 units at which the object slips past "
                       f"90 deg within 7 s). Training objects' mean time to 180 deg: <b>{mean:.2f} s</b> "
                       f"(paper: about {PAPER['rotation_time_s']:.0f} s).")


def section_calibration(page, results, root):
    """The calibration this run wrote (openings and the chosen lookahead) against the shipped one."""
    page.heading("Calibration (openings and lookahead as data)")
    path = os.path.join(results, "calibration.yaml")
    shipped_path = os.path.join(root, "assets", "calibration", "calibration.yaml")
    if not os.path.exists(path):
        page.paragraph("(calibration.yaml missing)", "fail")
        return
    with open(path) as f:
        ours = yaml.safe_load(f)
    with open(shipped_path) as f:
        shipped = yaml.safe_load(f)
    rows, differ = [], []
    for oid, o in ours["openings"]["objects"].items():
        s = shipped["openings"]["objects"].get(oid, {}).get("open_units")
        rows.append([oid, o["open_units"], fmt(s, 0)])
        if s != o["open_units"]:
            differ.append(oid)
    # files written before the physics step was recorded searched at the default 1 ms
    step, shipped_step = (c["openings"].get("physics_step_ms", 1) for c in (ours, shipped))
    rows.append(["physics step of the grid search [ms]", fmt(step, 2), fmt(shipped_step, 2)])
    if step != shipped_step:
        differ.append("physics step")
    rows.append(["dpm_stopper lookahead l", ours["lookahead"]["dpm_stopper"], shipped["lookahead"]["dpm_stopper"]])
    if ours["lookahead"]["dpm_stopper"] != shipped["lookahead"]["dpm_stopper"]:
        differ.append("lookahead")
    page.table(["value", "this run (out/reproduce/calibration.yaml)", "shipped (assets/calibration/calibration.yaml)"],
               rows)
    chosen = ours["lookahead"]
    page.paragraph(f"The lookahead was chosen on {', '.join(chosen['chosen_on'])} ({chosen['trials']} trials per l): "
                   f"the l with the smallest mean |offset|. Steps after the sweep read this run's file. "
                   + ("It equals the shipped calibration." if not differ else
                      f"It differs from the shipped calibration in {', '.join(differ)}: copy it to "
                      f"assets/calibration/calibration.yaml to ship it."), None if not differ else "fail")


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--results", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--slipsim", required=True)
    parser.add_argument("--seed", default="1")
    parser.add_argument("--root", required=True)
    args = parser.parse_args()

    page = html_page.Page("slipsim: reproducing Stepputtis et al., ICRA 2018", args.out)
    page.paragraph("Every number below was computed by <code>tools/run reproduce</code> on the machine named "
                   "under Provenance; the paper's values stand beside ours.", "note")
    section_provenance(page, args)
    section_models(page, args.results)
    section_calibration(page, args.results, args.root)
    sections_dpm.add(page, args.results)
    sections_experiments.add(page, args.results)
    path = page.write()
    print(path)


if __name__ == "__main__":
    main()
