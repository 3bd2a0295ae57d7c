#!/usr/bin/python3
"""Plots of `slipsim analyze` (the paper's Fig. 5-7, MAE per step) from the CSVs in DIR.

Usage: /usr/bin/python3 tools/plot_dpm_analysis.py DIR   (needs Debian's python3-matplotlib)
"""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main(out):
    out = Path(out)
    # Fig. 5: step-19 error histogram, 500 passes, targets 90 deg
    errors = [float(r["error_deg"]) for r in rows(out / "fig5_step19_errors_90deg.csv")]
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.hist(errors, bins=60, color="tab:blue")
    ax.set_xlabel("step-19 error [deg]")
    ax.set_ylabel("MC passes")
    ax.set_title("Fig. 5: test windows at 90 deg, all MC passes")
    fig.tight_layout()
    fig.savefig(out / "fig5_step19_error_90deg.png", dpi=120)

    # Fig. 6: sigma per target, ours vs the paper
    t = rows(out / "per_target.csv")
    target = [float(r["target_deg"]) for r in t]
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot(target, [float(r["sigma_step19_deg"]) for r in t], "o-", label="slipsim")
    ax.plot(target, [float(r["paper_sigma_step19_deg"]) for r in t], "s--", label="paper")
    ax.set_xlabel("target angle [deg]")
    ax.set_ylabel("MC sigma at step 19 [deg]")
    ax.set_title("Fig. 6: uncertainty per target")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "fig6_sigma_per_target.png", dpi=120)

    # Fig. 7: error distribution per target over all 20 steps (5/25/50/75/95 %)
    fig, ax = plt.subplots(figsize=(5, 3.5))
    stats = [{"med": float(r["all_median_deg"]), "q1": float(r["all_q25_deg"]), "q3": float(r["all_q75_deg"]),
              "whislo": float(r["all_q05_deg"]), "whishi": float(r["all_q95_deg"]), "label": r["target_deg"]}
             for r in t]
    ax.bxp(stats, showfliers=False)
    ax.axhline(0.0, color="grey", lw=0.5)
    for y in (-4, 4):
        ax.axhline(y, color="tab:red", lw=0.5, ls=":")
    ax.set_xlabel("target angle [deg]")
    ax.set_ylabel("error, all 20 steps [deg]")
    ax.set_title("Fig. 7: box 25..75 %, whiskers 5..95 %")
    fig.tight_layout()
    fig.savefig(out / "fig7_error_per_target.png", dpi=120)

    # MAE per horizon step
    m = rows(out / "mae_per_step.csv")
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot([int(r["step"]) for r in m], [float(r["mae_deg"]) for r in m], "o-", label="deterministic")
    ax.plot([int(r["step"]) for r in m], [float(r["mae_mc_mean_deg"]) for r in m], "x--", label="MC mean")
    ax.set_xlabel("horizon step (10 ms)")
    ax.set_ylabel("MAE vs true angle [deg]")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "mae_per_step.png", dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
