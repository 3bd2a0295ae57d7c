"""Report sections of the experiments: stopping on eight objects (Fig. 8), the lookahead sweep, the two
dynamic experiments (Fig. 4), the headless benchmark and the frame strips."""

import csv
import glob
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from html_page import fmt, verdict  # noqa: E402

ORDER = ["train_a", "train_b", "object_3", "object_4", "object_5", "object_6", "object_7", "object_8"]
COLOURS = {"dpm_stopper": "#1f5fa8", "oracle_stopper": "#d08a00", "timed_stopper": "#777777"}


def _load(path):
    with open(path) as f:
        data = json.load(f)
    # the paper's object order (Table I), user objects after
    if isinstance(data, dict) and isinstance(data.get("objects"), list):
        data["objects"].sort(key=lambda o: (ORDER.index(o["object"]) if o.get("object") in ORDER else len(ORDER),
                                            str(o.get("object"))))
    return data


def _offsets_figure(stopping, path):
    objects = [o["object"] for o in stopping["objects"]]
    names = sorted({c["controller"] for o in stopping["objects"] for c in o["controllers"]})
    fig, ax = plt.subplots(figsize=(10, 4.2))
    width = 0.8 / max(1, len(names))
    for k, name in enumerate(names):
        for i, o in enumerate(stopping["objects"]):
            for c in o["controllers"]:
                if c["controller"] != name:
                    continue
                x = [i + (k - (len(names) - 1) / 2) * width] * len(c["offsets_deg"])
                ax.scatter(x, c["offsets_deg"], s=14, color=COLOURS.get(name, "C%d" % k),
                           label=name if i == 0 else None, alpha=0.8)
    ax.axhline(0, color="k", lw=0.8)
    for y in (-8, 8):
        ax.axhline(y, color="#b00", lw=0.6, ls="--")
    ax.set_xticks(range(len(objects)))
    ax.set_xticklabels(objects)
    ax.set_ylabel("final offset from 90 deg [deg] (+ = overshoot)")
    ax.legend(loc="upper right", fontsize=8)
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _stopping(page, results, figures):
    path = os.path.join(results, "evaluation", "stopping.json")
    page.heading("Stopping at 90 deg on eight objects (Fig. 8)")
    if not os.path.exists(path):
        page.paragraph("(evaluation/stopping.json missing)", "fail")
        return
    s = _load(path)
    page.paragraph(f"{s['trials']} seeded trials per object and controller (first seed {s['seed']}, initial tilt "
                   f"jitter +-{s['tilt_jitter_deg']} deg), target {s['target_deg']:.0f} deg; wall time "
                   f"{s['wall_time_s']:.0f} s on {s['threads']} threads. Objects 3..8 were never in the training "
                   f"data. The oracle reads the true angle (an upper bound, marked); the timed baseline closes "
                   f"after a calibrated time.")
    rows, classes = [], []
    for o in s["objects"]:
        for c in o["controllers"]:
            rows.append([o["object"], c["controller"] + (" (ORACLE)" if c["oracle"] else ""), o["opening_units"],
                         fmt(c["mean_offset_deg"], 1), fmt(c["std_offset_deg"], 1), fmt(c["mean_abs_offset_deg"], 1),
                         fmt(c["max_abs_offset_deg"], 1), f"{c['stopped']}/{len(c['offsets_deg'])}", c["failed"]])
            classes.append("oracle" if c["oracle"] else None)
    page.table(["object", "controller", "opening", "mean offset [deg]", "std [deg]", "mean |offset| [deg]",
                "max |offset| [deg]", "stopped", "failed"], rows, classes)
    fig = os.path.join(figures, "stopping_offsets.png")
    _offsets_figure(s, fig)
    page.figure(fig, "Final offsets per object and controller (paper Fig. 8: most objects within about +-8 deg; "
                     "Training A overshoots by up to 90 deg). Dashed: +-8 deg.")
    summary = []
    for m in s["summary"]:
        summary.append([m["controller"] + (" (ORACLE)" if m["oracle"] else ""),
                        f"{m['objects_mean_abs_offset_le_8_deg']} / {m['objects']}",
                        f"{m['objects_mean_abs_offset_le_5_deg']} / {m['objects']}"])
    page.table(["controller", "objects with mean |offset| <= 8 deg", "<= 5 deg"], summary)
    dpm = next((m for m in s["summary"] if m["controller"] == "dpm_stopper"), None)
    if dpm:
        page.table(["target", "measured", "verdict"], [
            ["mean |offset| <= 8 deg for at least 6 of 8 objects (the paper)",
             f"{dpm['objects_mean_abs_offset_le_8_deg']} of {dpm['objects']}",
             verdict(dpm["objects_mean_abs_offset_le_8_deg"] >= 6)],
            ["goal: <= 5 deg for all 8", f"{dpm['objects_mean_abs_offset_le_5_deg']} of {dpm['objects']}",
             verdict(dpm["objects_mean_abs_offset_le_5_deg"] == dpm["objects"])],
        ])


def _paper_input(page, results):
    """The same stopping experiment with a DPM trained on the paper's input (the raw taxels)."""
    path = os.path.join(results, "paper_input", "stopping.json")
    main = os.path.join(results, "evaluation", "stopping.json")
    if not os.path.exists(path) or not os.path.exists(main):
        return
    paper, ours = _load(path), _load(main)

    def by_object(s):
        return {o["object"]: next(c for c in o["controllers"] if c["controller"] == "dpm_stopper")
                for o in s["objects"]}

    a, b = by_object(paper), by_object(ours)
    page.heading("The DPM's input: the paper's raw taxels against the pads' patch moments")
    page.paragraph("Both models are trained on the same 200 demonstrations of the two training objects with the "
                   "same seed and stop with the same calibrated lookahead. The paper's DPM reads the 56 raw taxels "
                   "and the 2 dynamic values; the default reads the dynamic values and each pad's pressure-image "
                   "moments (its orientation and centroid), which do not scale with the grip force or the object.")
    rows = [[name, fmt(a[name]["mean_abs_offset_deg"], 1), fmt(a[name]["max_abs_offset_deg"], 1),
             fmt(b[name]["mean_abs_offset_deg"], 1), fmt(b[name]["max_abs_offset_deg"], 1)]
            for name in ORDER if name in a and name in b]
    within = lambda d, limit: sum(1 for c in d.values() if c["mean_abs_offset_deg"] <= limit)
    rows.append(["objects within 5 / 8 deg", f"{within(a, 5)} / {within(a, 8)}", "",
                 f"{within(b, 5)} / {within(b, 8)}", ""])
    page.table(["object", "taxels: mean |offset| [deg]", "max", "patch moments: mean |offset| [deg]", "max"], rows)


def _sweep(page, results, figures):
    path = os.path.join(results, "evaluation", "lookahead_sweep.json")
    if not os.path.exists(path):
        return
    s = _load(path)
    page.heading("Lookahead sweep l = 0..19 (the paper chose l = 19)")
    fig, ax = plt.subplots(figsize=(8, 3.6))
    rows = []
    for o in s["objects"]:
        ls, means = [], []
        for c in o["controllers"]:
            name = c["controller"]
            if " l=" not in name:
                continue
            ls.append(int(name.split(" l=")[1]))
            means.append(c["mean_offset_deg"])
            rows.append([o["object"], ls[-1], fmt(c["mean_offset_deg"], 1), fmt(c["mean_abs_offset_deg"], 1)])
        ax.plot(ls, means, marker="o", label=o["object"])
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xlabel("lookahead step l")
    ax.set_ylabel("mean offset [deg] (+ = overshoot)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    out = os.path.join(figures, "lookahead_sweep.png")
    fig.savefig(out, dpi=110)
    plt.close(fig)
    page.figure(out, f"Mean offset against the lookahead, {s['trials']} trials per point: a small l closes too late "
                     "(overshoot), a large l too early.")
    page.table(["object", "l", "mean offset [deg]", "mean |offset| [deg]"], rows)


def _trace_figure(csv_path, title, out):
    t, angle, tool, est = [], [], [], []
    with open(csv_path) as f:
        for row in csv.DictReader(f):
            t.append(float(row["t_s"]))
            angle.append(float(row["angle_deg"]))
            tool.append(float(row["tool_rotation_deg"]))
            est.append(float(row["estimate_deg"]) if row["estimate_deg"] else float("nan"))
    fig, ax = plt.subplots(figsize=(8, 3.4))
    ax.plot(t, angle, label="object, world tilt (truth)", color="k")
    ax.plot(t, tool, label="tool rotation about the grasp axis", color="#d08a00")
    ax.plot(t, est, label="controller's estimate (DPM)", color="#1f5fa8", lw=0.8)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("[deg]")
    ax.set_title(title)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def _dynamic(page, results, figures):
    page.heading("Dynamic experiments (Fig. 4)")
    files = sorted(glob.glob(os.path.join(results, "dynamic", "*.json")))
    if not files:
        page.paragraph("(no dynamic experiment results)", "fail")
        return
    rows = []
    checks = []
    for path in files:
        r = _load(path)
        stem = os.path.splitext(os.path.basename(path))[0]
        model = r.get("params", {}).get("model", "")
        rows.append([r["scene"], r["controller"] + (" (ORACLE)" if r["oracle"] else ""),
                     os.path.relpath(model, os.path.dirname(os.path.dirname(os.path.abspath(results)))) if model else "",
                     fmt(r["final_angle_deg"], 1), fmt(r["target_deg"], 0), fmt(r["offset_deg"], 1),
                     fmt(r["max_tool_rotation_deg"], 1), fmt(r.get("max_orientation_drift_deg"), 1),
                     fmt(r["real_time_factor"], 1)])
        if "keep_orientation" in stem:
            # drift and turn both count from the start of the hold (the slope's 10 deg come before it)
            turn = r.get("orientation_turn_deg", r["max_tool_rotation_deg"])
            checks.append(["keep-orientation: world orientation within 10 deg while the wrist turns >= 90 deg",
                           f"drift {r['max_orientation_drift_deg']:.1f} deg while the wrist turned {turn:.1f} deg",
                           verdict(r["max_orientation_drift_deg"] <= 10 and turn >= 90)])
        if "centrifugal" in stem:
            checks.append(["centrifugal: final angle within 10 deg of the 90 deg target",
                           f"{r['final_angle_deg']:.1f} deg, tool rotation {r['max_tool_rotation_deg']:.1f} deg",
                           verdict(abs(r["final_angle_deg"] - 90) <= 10)])
        trace = os.path.join(results, "dynamic", stem + ".csv")
        if os.path.exists(trace):
            out = os.path.join(figures, stem + "_trace.png")
            _trace_figure(trace, r["scene"], out)
            page.figure(out, f"{r['scene']}: the object's world tilt, the tool's rotation and the DPM estimate.")
    if rows and all("paper_input" in row[2] for row in rows):
        page.paragraph("Both run Training B, a training object, with the model trained on the paper's input (the raw "
                       "taxels, out/reproduce/paper_input): on the training objects it reads the hold's low angles "
                       "more sharply than the patch moments, the default for the eight-object stopping experiment "
                       "above.")
    page.table(["scene", "controller", "model", "final angle [deg]", "target [deg]", "offset [deg]",
                "max tool rotation [deg]", "max orientation drift [deg]", "real-time factor"], rows)
    page.table(["target", "measured", "verdict"], checks)


def _bench(page, results):
    path = os.path.join(results, "bench.json")
    if not os.path.exists(path):
        return
    b = _load(path)
    page.heading("Headless benchmark (slipsim bench)")
    rows = []
    for e in b["experiments"]:
        r = e["results"]
        rows.append([e["experiment"], r["controller"] + (" (ORACLE)" if r["oracle"] else ""), fmt(e["simulated_s"], 1),
                     fmt(e["real_time_factor"], 1), fmt(e["physics_share"] * 100, 0, " %"),
                     fmt(e["step_latency_p50_us"], 1), fmt(e["step_latency_p99_us"], 1),
                     fmt(r["final_angle_deg"], 1), fmt(r["offset_deg"], 1), fmt(r.get("max_orientation_drift_deg"), 1)])
    page.table(["experiment", "controller", "simulated [s]", "real-time factor", "physics share", "Step p50 [us]",
                "Step p99 [us]", "final angle [deg]", "offset [deg]", "orientation drift [deg]"], rows)
    page.paragraph(f"Estimator: {b['estimator']}; model {fmt(b['model'])}. The same seed gives the same results "
                   "(a CLI test runs it twice).", "note")


def _strips(page, results):
    strips = sorted(glob.glob(os.path.join(results, "strips", "*", "strip.png")))
    if not strips:
        return
    page.heading("Frame strips (like the paper's Fig. 1 and Fig. 4)")
    for png in strips:
        page.figure(png, os.path.basename(os.path.dirname(png)))


def add(page, results):
    figures = os.path.join(page.out_dir, "figures")
    _stopping(page, results, figures)
    _paper_input(page, results)
    _sweep(page, results, figures)
    _dynamic(page, results, figures)
    _bench(page, results)
    _strips(page, results)
