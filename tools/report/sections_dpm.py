"""Report sections of the learned half: demonstrations, training, the MC dropout analysis (Fig. 5-7)."""

import glob
import json
import os

from html_page import fmt, verdict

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
    _training(page, results)
    _analysis(page, results)
