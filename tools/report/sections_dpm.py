"""Report sections of the learned half: demonstrations, training, the MC dropout analysis (Fig. 5-7)."""

import glob
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from html_page import fmt, verdict  # noqa: E402

PAPER_SIGMA = {20: 6.04, 40: 2.76, 60: 2.50, 80: 2.40, 100: 3.85, 120: 7.11, 140: 8.27, 160: 10.30}


def _load(path):
    with open(path) as f:
        return json.load(f)


def _data(page, results):
    page.heading("Demonstrations and dataset")
    path = os.path.join(results, "collect.json")
    if not os.path.exists(path):
        page.paragraph("(collect.json missing)", "fail")
        return
    c = _load(path)
    openings = ", ".join(f"{k} {v}" for k, v in c.get("openings_units", {}).items())
    page.paragraph(f"{c['demos']} demonstrations (paper: 200), {c['frames']} frames at 100 Hz (paper: 90,200 samples), "
                   f"{c['reached_180']} turned past 180 deg within the time limit, {c['skipped']} skipped; "
                   f"openings [units]: {openings}; seed {c['seed']}; {c['wall_s']:.1f} s wall.")


def _bins_figure(stats, path):
    b = stats["bins"]
    edges = [b["from_deg"] + b["width_deg"] * k for k in range(b["count"])]
    fig, ax = plt.subplots(figsize=(8, 3.4))
    ax.step(edges, b["label"]["counts"], where="post", color="#1f5fa8", lw=1.0, label="by label (what trains)")
    ax.step(edges, b["truth"]["counts"], where="post", color="#d08a00", lw=0.8, alpha=0.8, label="by the true angle")
    ax.axhline(b["required"], color="#b00", lw=0.8, ls="--", label=f"the paper's least, {b['required']}")
    ax.set_yscale("log")
    ax.set_xlabel("angle [deg] (1 deg bins)")
    ax.set_ylabel("frames per bin")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _dataset_stats(page, results):
    """The paper's facts about its data (samples per 1 deg bin, rotation time) against the dataset's."""
    path = os.path.join(results, "dataset_stats.json")
    if not os.path.exists(path):
        page.paragraph("(dataset_stats.json missing)", "fail")
        return
    s = _load(path)
    b, boot = s["bins"], s["bins"]["label_bootstrap"]
    label, truth = b["label"], b["truth"]
    span = f"{b['from_deg']:.0f}..{b['to_deg']:.0f} deg"
    train_b = next((o for o in s["objects"] if o["object"] == "train_b"), None)
    rows = [
        [f"every 1 deg bin of {span} holds >= {b['required']} label samples (the paper: 0..180 deg)",
         f"least {label['least']} at {label['least_at_deg']:.0f} deg, {label['bins_meeting_required']} of "
         f"{b['count']} bins; by the true angle least {truth['least']}", verdict(label["least"] >= b["required"])],
        ["most / least populated bin (the paper: about 25)", fmt(label["most_over_least"], 1),
         verdict(0 < label["most_over_least"] <= 40)],
        ["mean rotation time 3..5 s (the paper: about 4 s)", fmt(s["rotation"]["mean_s"], 2, " s"),
         verdict(3.0 <= s["rotation"]["mean_s"] <= 5.0)],
    ]
    if train_b:
        rows.append(["Training B never turns faster than 150 deg/s over 100 ms (30..170 deg)",
                     fmt(train_b["fastest_turn_deg_s"], 0, " deg/s"), verdict(train_b["fastest_turn_deg_s"] <= 150)])
    page.table(["the paper's data", "this dataset", "verdict"], rows)
    page.paragraph(
        f"Counting noise: the least of the {b['smoothing_bins']}-bin moving average is {fmt(label['least_smoothed'], 1)} "
        f"at {label['least_smoothed_at_deg']:.0f} deg (the density the bins scatter about). Over {boot['resamples']} "
        f"bootstrap resamples of the demonstrations (seed {boot['seed']}) the least bin is "
        f"{boot['least_q05']:.0f} / {boot['least_median']:.0f} / {boot['least_q95']:.0f} (5 / 50 / 95 %), and every bin "
        f"reaches {b['required']} in {100 * boot['share_meeting_required']:.1f} % of them.", "note")
    page.table(["object", "demos", "rotation mean / min / max [s]", "reached 180 deg", "rest angle [deg]",
                "fastest 100 ms [deg/s]"],
               [[o["object"], o["demos"],
                 f"{o['rotation_mean_s']:.2f} / {o['rotation_min_s']:.2f} / {o['rotation_max_s']:.2f}",
                 o["reached_180"], fmt(o["rest_angle_mean_deg"], 1) if o["reached_180"] < o["demos"] else "&ndash;",
                 fmt(o["fastest_turn_deg_s"], 0)] for o in s["objects"]])
    page.paragraph(f"Rotation time: from the slope to 180 deg, or to the first frame within "
                   f"{s['rotation']['rest_tolerance_deg']:g} deg of the recording's last angle (collect keeps 0.3 s of "
                   f"rest, so this reads a little earlier than on a full recording).", "note")
    fig = os.path.join(page.out_dir, "figures", "label_bins.png")
    _bins_figure(s, fig)
    page.figure(fig, f"Frames per 1 deg bin, {span}, log scale (the paper: at least 200 everywhere, the low angles about "
                     f"25 times more).")


def _training(page, results):
    path = os.path.join(results, "training.json")
    if not os.path.exists(path):
        page.paragraph("(training.json missing)", "fail")
        return
    m = _load(path)
    t = m["training"]
    a = m["architecture"]
    page.heading("The Deep Predictive Model")
    page.paragraph(
        f"{a['lstm_layers']} LSTM layers of {a['lstm_hidden']} units -> flatten -> dense {a['dense1']} -> dropout "
        f"{a['dropout']} -> dense {a['dense2']} -> dropout -> dense {m['horizon']} (the paper: two recurrent layers, "
        f"three dense layers separated by dropout; sizes not published). Input: {m['input_layout']}.")
    page.table(["quantity", "ours", "paper"], [
        ["balanced samples", t["balanced"], "32,000"],
        ["train / validation / test examples",
         f"{t['train_examples']} / {t['validation_examples']} / {t['test_examples']}", "70 / 20 / 10 %"],
        ["split", f"by demonstration ({len(t['train_demos'])} / {len(t['validation_demos'])} / "
                  f"{len(t['test_demos'])} demos)", "by sample"],
        ["optimizer", f"Adam, lr {t['learning_rate']}, batch {t['batch_size']}, MSE", "Adam, lr 0.001, MSE"],
        ["epochs (best)", f"{t['epochs_run']} ({t['best_epoch']})", "&ndash;"],
        ["best validation RMSE [deg]", fmt(t["best_validation_rmse_rad"] * 57.29577951308232), "&ndash;"],
        ["training time [s]", fmt(t["seconds"], 1), "&ndash;"],
    ] + ([["per epoch [s], peak memory [MiB] (the file streamed)",
           f"{fmt(t['seconds_per_epoch'], 1)}, {fmt(m['peak_rss_bytes'] / 1048576.0, 0)}", "&ndash;"]]
         if "seconds_per_epoch" in t and "peak_rss_bytes" in m else []))
    page.paragraph("The split is by demonstration, stricter than the paper's split by sample: no window of a test "
                   "demonstration is seen in training.", "note")


def _analysis(page, results):
    folder = os.path.join(results, "analysis")
    path = os.path.join(folder, "analysis.json")
    page.heading("Monte Carlo dropout analysis on the test split (Fig. 5-7)")
    if not os.path.exists(path):
        page.paragraph("(analysis.json missing)", "fail")
        return
    a = _load(path)
    page.paragraph(f"{a['test_windows']} test windows of {a['test_demos']} demonstrations, {a['passes']} MC passes "
                   f"each (split: {a['split']}).")
    rows, ok_mae, ok_iqr = [], True, True
    for t in a["per_target"]:
        target = int(round(t["target_deg"]))
        s19, all_steps = t["step19"], t["all_steps"]
        in_band = 60 <= target <= 100
        if in_band:
            ok_mae = ok_mae and s19["mae_deg"] <= 3.0
            ok_iqr = ok_iqr and all_steps["q25_deg"] >= -4.0 and all_steps["q75_deg"] <= 4.0
        rows.append([target, t["windows"], fmt(t["sigma_step19_deg"]), fmt(PAPER_SIGMA.get(target)),
                     fmt(s19["mae_deg"]), f"{all_steps['q25_deg']:+.2f} .. {all_steps['q75_deg']:+.2f}",
                     f"{all_steps['q05_deg']:+.1f} .. {all_steps['q95_deg']:+.1f}",
                     fmt(100 * t["coverage95_all_steps"], 1, " %")])
    page.table(["target [deg]", "windows", "sigma step 19 [deg]", "paper sigma [deg]", "step-19 MAE [deg]",
                "all-step IQR [deg]", "all-step 5..95 % [deg]", "in 95 % MC interval"], rows)
    coverage = 100 * a["coverage95"]
    page.table(["target", "measured", "verdict"], [
        ["step-19 MAE <= 3 deg for targets 60..100 deg",
         ", ".join(fmt(t["step19"]["mae_deg"]) for t in a["per_target"] if 60 <= t["target_deg"] <= 100),
         verdict(ok_mae)],
        ["all-step IQR within +-4 deg for targets 60..100 deg (paper's figure)", "see table", verdict(ok_iqr)],
        ["95 % MC interval holds 90..99 % of the true angles", fmt(coverage, 1, " %"),
         verdict(90.0 <= coverage <= 99.0)],
    ])
    f5 = a["fig5"]["errors"]
    page.paragraph(f"Fig. 5 (step 19, test windows labelled 90 +- 5 deg, {a['fig5']['windows']} windows x "
                   f"{a['passes']} passes): median {f5['median_deg']:+.2f} deg, IQR {f5['q25_deg']:+.2f} .. "
                   f"{f5['q75_deg']:+.2f} deg, 5..95 % {f5['q05_deg']:+.1f} .. {f5['q95_deg']:+.1f} deg.")
    step_rows = [[s["step"], fmt(s["mae_deg"]), fmt(s["mae_vs_label_deg"]), fmt(100 * s["coverage95"], 1, " %")]
                 for s in a["per_step"]]
    page.table(["horizon step", "MAE vs truth [deg]", "MAE vs label [deg]", "in 95 % interval"], step_rows)
    for png in sorted(glob.glob(os.path.join(folder, "*.png"))):
        page.figure(png, os.path.splitext(os.path.basename(png))[0].replace("_", " "))


def add(page, results):
    _data(page, results)
    _dataset_stats(page, results)
    _training(page, results)
    _analysis(page, results)
