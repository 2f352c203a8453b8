"""Plots and Markdown tables of ``python -m bench.scaling``'s scaling.json (docs/SCALING.md)."""
from __future__ import annotations

from pathlib import Path
from typing import Any


def _fmt(v: Any, nd: int = 1) -> str:
    if v is None:
        return "–"
    if isinstance(v, float):
        return f"{v:.{nd}f}"
    return str(v)


def write_plots(data: dict[str, Any], out: Path) -> list[Path]:
    """One PNG per measured section; returns the files written (also ``tables.md``)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    written: list[Path] = []

    def save(fig, name: str) -> None:
        fig.tight_layout()
        fig.savefig(out / name, dpi=110)
        plt.close(fig)
        written.append(out / name)

    if "perception" in data:
        rows = data["perception"]["rows"]
        fig, ax = plt.subplots(figsize=(5.5, 3.6))
        xs = [r["objects"] for r in rows]
        ax.plot(xs, [r["median_ms"] for r in rows], "o-", label="wall, median")
        ax.plot(xs, [r["cpu_median_ms"] for r in rows], "s--", label="CPU, median")
        ax.set(xlabel="objects in the scene", ylabel="ms per frame", title="Perception per frame (640x480, fast)")
        ax.set_ylim(bottom=0)
        ax.legend()
        save(fig, "perception_objects.png")
    if "images" in data:
        rows = data["images"]["rows"]
        fig, ax = plt.subplots(figsize=(5.5, 3.6))
        px = [r["width"] * r["height"] / 1e3 for r in rows]
        ax.plot(px, [r["median_ms"] for r in rows], "o-", label="wall, median")
        ax.plot(px, [r["cpu_median_ms"] for r in rows], "s--", label="CPU, median")
        for r, x in zip(rows, px):
            ax.annotate(f"{r['width']}x{r['height']}", (x, r["median_ms"]), textcoords="offset points", xytext=(4, 6))
        ax.set(xlabel="kilopixels", ylabel="ms per frame", title="Perception per frame vs image size (10 objects)")
        ax.set_ylim(bottom=0)
        ax.legend()
        save(fig, "perception_image_size.png")
    if "grounding" in data:
        rows = data["grounding"]["rows"]
        fig, axes = plt.subplots(1, 2, figsize=(9, 3.8), sharey=True)
        for ax, solver in zip(axes, ("exhaustive", "factorized")):
            for n in sorted({r["N"] for r in rows}):
                pts = [(r["M"], r["median_ms"]) for r in rows if r["solver"] == solver and r["N"] == n and r["median_ms"]]
                if pts:
                    ax.plot(*zip(*pts), "o-", label=f"N = {n}")
            ax.set(xscale="log", yscale="log", xlabel="M objects", title=f"{solver} ({'paper' if solver == 'exhaustive' else 'ours'})")
            ax.legend(fontsize=7)
        axes[0].set_ylabel("ms per grounding (median)")
        save(fig, "grounding_solvers.png")
    if "dialog" in data:
        rows = data["dialog"]["rows"]
        fig, ax = plt.subplots(figsize=(5.5, 3.6))
        for done, style, label in ((True, "o", "pick executed"), (False, "x", "refused or asked")):
            pts = [(r["objects"], r["turn_s"]) for r in rows if r.get("executed", True) == done]
            if pts:
                ax.plot(*zip(*pts), style, label=label)
        ax.legend()
        ax.set(xlabel="objects in the scene", ylabel="s wall", title="One dialog turn (pick up ...)")
        ax.set_ylim(bottom=0)
        save(fig, "dialog_turn.png")
    if "throughput" in data:
        rows = [r for r in data["throughput"]["rows"] if "instructions_per_s" in r]
        fig, ax = plt.subplots(figsize=(6.5, 3.6))
        names = list(dict.fromkeys(r["engine"] for r in rows))
        for i, name in enumerate(names):
            ys = [r["instructions_per_s"] for r in rows if r["engine"] == name]
            ax.bar(i, float(np.median(ys)), color=["#888", "#47a", "#a74"][i % 3], alpha=0.7)
            ax.plot([i] * len(ys), ys, "k.", label="one run" if i == 0 else None)
            loaded = [r["instructions_per_s"] for key in data if key.startswith("throughput_loaded")
                      for r in data[key]["rows"] if r.get("engine") == name and "instructions_per_s" in r]
            if loaded:
                ax.plot([i + 0.15] * len(loaded), loaded, "x", color="#c33",
                        label="one run, machine loaded (load 2.2-6.9)" if i == 0 else None)
        ax.set_xticks(range(len(names)), [n.replace(" (", "\n(") for n in names], fontsize=7)
        ax.legend()
        ax.set(ylabel="instructions / s", title="Benchmark throughput (--scale L sample)")
        save(fig, "throughput_workers.png")
    (out / "tables.md").write_text(tables(data))
    written.append(out / "tables.md")
    return written


def tables(data: dict[str, Any]) -> str:
    """The Markdown tables of every measured section."""
    lines: list[str] = []
    if "perception" in data:
        lines += ["| objects | frames | median ms | CPU median ms | max ms | segments found |", "|---|---|---|---|---|---|"]
        lines += [f"| {r['objects']} | {r['frames']} | {_fmt(r['median_ms'])} | {_fmt(r['cpu_median_ms'])} | "
                  f"{_fmt(r['max_ms'])} | {_fmt(r['segments'])} |" for r in data["perception"]["rows"]]
        lines.append("")
    if "images" in data:
        lines += ["| image | frames | median ms | CPU median ms | segments found |", "|---|---|---|---|---|"]
        lines += [f"| {r['width']}x{r['height']} | {r['frames']} | {_fmt(r['median_ms'])} | {_fmt(r['cpu_median_ms'])} | "
                  f"{_fmt(r['segments'])} |" for r in data["images"]["rows"]]
        lines.append("")
    if "grounding" in data:
        rows = data["grounding"]["rows"]
        ns = sorted({r["N"] for r in rows})
        for solver in ("exhaustive", "factorized"):
            lines += [f"{solver}: median ms per grounding (– : M^N above the timing budget)", "",
                      "| M \\ N | " + " | ".join(map(str, ns)) + " |", "|---|" + "---|" * len(ns)]
            for m in sorted({r["M"] for r in rows}):
                cells = {r["N"]: r["median_ms"] for r in rows if r["solver"] == solver and r["M"] == m}
                lines.append(f"| {m} | " + " | ".join(_fmt(cells.get(n), 2) for n in ns) + " |")
            lines.append("")
    if "dialog" in data:
        lines += ["| objects | said | turn s (wall) | perception ms (frames) | simulated s | session start s | reply |",
                  "|---|---|---|---|---|---|---|"]
        lines += [f"| {r['objects']} | {r.get('said', '')} | {_fmt(r['turn_s'], 2)} | "
                  f"{_fmt(r.get('perception_ms'), 0)} ({r.get('frames', '–')}) | {_fmt(r.get('sim_s'), 1)} | "
                  f"{_fmt(r['load_s'], 2)} | {r['reply']} |" for r in data["dialog"]["rows"]]
        lines.append("")
    if "engine" in data:
        lines += ["| engine | no-op jobs | start-up s | jobs wall s | per job ms | worker RSS MB |", "|---|---|---|---|---|---|"]
        lines += [f"| {r['engine']} | {r['jobs']} | {_fmt(r['startup_s'], 2)} | {_fmt(r['wall_s'], 2)} | "
                  f"{_fmt(r['per_job_ms'], 2)} | {', '.join(map(str, r['worker_rss_mb']))} |" for r in data["engine"]["rows"]]
        lines.append("")
    for key in sorted((k for k in data if k.startswith("throughput")), key=lambda k: (k != "throughput", k)):
        rows = data[key]["rows"]
        lines += ["| engine | round | load before | workers | scenes | instructions | start-up s | jobs wall s | "
                  "instructions / s | worker RSS MB | JSON equal to 1 worker |", "|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in rows:
            if "instructions_per_s" in r:
                lines.append(f"| {r['engine']} | {r.get('round', 0)} | {_fmt(r.get('load_before'), 2)} | {r['workers']} | "
                             f"{r['scenes']} | {r['instructions']} | "
                             f"{_fmt(r['startup_s'])} | {_fmt(r['jobs_wall_s'])} | {_fmt(r['instructions_per_s'], 2)} | "
                             f"{', '.join(map(str, r['worker_rss_mb']))} | {'yes' if r['same_as_1_worker'] else 'NO'} |")
            else:
                lines.append(f"| {r['engine']} ({r['jobs']} jobs) | – | – | {len(r['worker_rss_mb'])} | – | – | "
                             f"{_fmt(r['startup_s'])} | {_fmt(r['wall_s'], 2)} | {_fmt(r['per_job_ms'], 2)} ms/job | "
                             f"{', '.join(map(str, r['worker_rss_mb']))} | – |")
        lines.append("")
    return "\n".join(lines)
