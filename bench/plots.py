"""Fig. 8-like cue-frequency and Fig. 9-like accuracy plots of a run (matplotlib, Agg backend)."""
from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from bench.evaluate import CONDITIONS  # noqa: E402
from bench.report import CUE_KINDS, LEVEL_NAMES, PAPER_ACCURACY  # noqa: E402

_STYLE = {"full/improved": ("tab:blue", "-", "o"), "full/paper": ("tab:blue", "--", "s"),
          "oracle/improved": ("tab:green", "-", "^"), "oracle/paper": ("tab:green", "--", "v")}


def plot_cues(results: dict[str, Any], path: Path) -> None:
    """Occurrences of each cue kind per instruction, per subset, one panel per type (Fig. 8)."""
    s = results["summary"]
    subsets = [str(n) for n in s["subsets"]]
    fig, axes = plt.subplots(1, 3, figsize=(14, 3.8), sharey=True)
    width = 0.8 / max(len(subsets), 1)
    for ax, level in zip(axes, ("1", "2", "3")):
        kinds = [k for k in CUE_KINDS if any(s["cues"][level][n][k] for n in subsets)] or list(CUE_KINDS)
        x = np.arange(len(kinds))
        for j, n in enumerate(subsets):
            ax.bar(x + (j - (len(subsets) - 1) / 2) * width, [s["cues"][level][n][k] for k in kinds], width,
                   label=f"RBT-SCENE-{n}")
        ax.set_xticks(x, kinds, rotation=20)
        ax.set_title(f"({'abc'[int(level) - 1]}) {LEVEL_NAMES[int(level)]}", fontsize=9)
        ax.grid(axis="y", alpha=0.3)
    axes[0].set_ylabel("occurrences per instruction")
    axes[-1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_accuracy(results: dict[str, Any], path: Path) -> None:
    """Accuracy per subset for each condition, one panel per type, paper average dashed (Fig. 9)."""
    s = results["summary"]
    subsets = s["subsets"]
    fig, axes = plt.subplots(1, 3, figsize=(14, 3.8), sharey=True)
    for ax, level in zip(axes, (1, 2, 3)):
        for cond in CONDITIONS:
            color, ls, marker = _STYLE[cond]
            ys = [s["accuracy"][cond][str(level)]["subsets"][str(n)] for n in subsets]
            ax.plot(subsets, [np.nan if y is None else y for y in ys], color=color, ls=ls, marker=marker, label=cond)
        ax.axhline(PAPER_ACCURACY[level], color="tab:red", ls=":", label=f"paper mean {PAPER_ACCURACY[level]}%")
        ax.set_xticks(subsets)
        ax.set_xlabel("objects per scene")
        ax.set_title(f"({'abc'[level - 1]}) {LEVEL_NAMES[level]}", fontsize=9)
        ax.set_ylim(0, 102)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("target-detection accuracy (%)")
    axes[-1].legend(fontsize=7, loc="lower left")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_plots(results: dict[str, Any], out: Path) -> list[Path]:
    paths = [out / "fig8_cues.png", out / "fig9_accuracy.png"]
    plot_cues(results, paths[0])
    plot_accuracy(results, paths[1])
    return paths


def plot_reliability(reports: dict[str, dict[str, Any]], path: Path) -> None:
    """Reliability diagrams of attribute classifiers: one panel per kind, one line per labelled
    report (label -> {kind: perception.attributes.KindReport}); accuracy against the mean top
    probability of each confidence bin, marker area by count, the diagonal is perfect calibration."""
    kinds = list(next(iter(reports.values())))
    fig, axes = plt.subplots(1, len(kinds), figsize=(3.4 * len(kinds), 3.4), sharey=True)
    for ax, kind in zip(np.atleast_1d(axes), kinds):
        ax.plot([0, 1], [0, 1], color="0.6", ls=":", lw=1)
        for label, rep in reports.items():
            r = rep[kind]
            conf, acc, n = (np.array(v, float) for v in zip(*r.reliability)) if r.reliability else ([], [], [])
            line, = ax.plot(conf, acc, marker="", lw=1.2,
                            label=f"{label}: {100 * r.accuracy:.1f} %, ECE {r.ece:.3f}")
            ax.scatter(conf, acc, s=8 + 120 * np.sqrt(np.asarray(n) / max(r.n_test, 1)), color=line.get_color())
        ax.set_title(kind, fontsize=10)
        ax.set_xlim(0, 1.02)
        ax.set_ylim(0, 1.02)
        ax.set_xlabel("mean top probability")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper left")
    np.atleast_1d(axes)[0].set_ylabel("fraction correct")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
