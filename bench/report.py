"""Tables of a benchmark run: accuracy (Fig. 9), cue frequency (Fig. 8), Table 4, Table 5, failures.

``summarise(results)`` computes the aggregates stored under ``results["summary"]``;
``write_markdown(results, path)`` writes them as the ``results.md`` report.
"""
from __future__ import annotations

from collections import Counter, defaultdict
from pathlib import Path
from typing import Any

import numpy as np

from bench.evaluate import CONDITIONS, HEADLINE

PAPER_ACCURACY = {1: 92.17, 2: 89.42, 3: 87.33}
PAPER_ATTRIBUTES = {"name": 94.12, "color": 94.69, "shape": 92.53, "material": 94.47}
PAPER_FRAME_S = 1.88
CUE_KINDS = ("name", "color", "shape", "material", "group", "binary")
LEVEL_NAMES = {1: "NL-INST-1 (relations)", 2: "NL-INST-2 (attributes, no names)", 3: "NL-INST-3 (all cues)"}


def _instructions(results: dict[str, Any]) -> list[dict[str, Any]]:
    return [i for s in results["scenes"] for i in s["instructions"]]


def _pct(c: int, n: int) -> float | None:
    return round(100.0 * c / n, 2) if n else None


def _stats(values: list[float]) -> dict[str, float | None]:
    if not values:
        return {"median": None, "p90": None, "n": 0}
    a = np.asarray(values, dtype=float)
    return {"median": round(float(np.median(a)), 2), "p90": round(float(np.percentile(a, 90)), 2), "n": len(values)}


def summarise(results: dict[str, Any]) -> dict[str, Any]:
    ins = _instructions(results)
    subsets = sorted({i["subset"] for i in ins})
    accuracy: dict[str, Any] = {}
    for cond in CONDITIONS:
        table: dict[str, Any] = {}
        for level in (1, 2, 3):
            rows = [i for i in ins if i["level"] == level]
            per = {str(n): _pct(sum(i["outcomes"][cond]["correct"] for i in rows if i["subset"] == n),
                                sum(1 for i in rows if i["subset"] == n)) for n in subsets}
            table[str(level)] = {"all": _pct(sum(i["outcomes"][cond]["correct"] for i in rows), len(rows)),
                                 "n": len(rows), "subsets": per}
        table["all"] = _pct(sum(i["outcomes"][cond]["correct"] for i in ins), len(ins))
        accuracy[cond] = table
    cues: dict[str, Any] = {}
    for level in (1, 2, 3):
        cues[str(level)] = {}
        for n in subsets + ["all"]:
            rows = [i for i in ins if i["level"] == level and (n == "all" or i["subset"] == n)]
            cues[str(level)][str(n)] = {k: round(sum(i["cues"][k] for i in rows) / len(rows), 3) if rows else 0.0
                                        for k in CUE_KINDS}
    failures: dict[str, Any] = {}
    for cond in CONDITIONS:
        wrong = [i for i in ins if not i["outcomes"][cond]["correct"]]
        classes = Counter(i["outcomes"][cond]["failure"] or "unclassified" for i in wrong)
        examples: dict[str, list[str]] = defaultdict(list)
        details: dict[str, Counter] = defaultdict(Counter)
        for i in wrong:
            o = i["outcomes"][cond]
            cls = o["failure"] or "unclassified"
            details[cls][_detail_key(cls, o.get("detail"))] += 1
            if len(examples[cls]) < 3:
                examples[cls].append(f"{i['id']}: \"{i['text']}\" -> {o['predicted']} ({o.get('detail') or ''})")
        failures[cond] = {"total": len(wrong), "classes": classes.most_common(),
                          "details": {k: v.most_common(5) for k, v in details.items()},
                          "examples": dict(examples)}
    frames = [s for s in results["scenes"] if not s.get("error")]
    per_frame, per_frame_capture = [], []
    for s in frames:
        t = s["timing_ms"]
        parse = [i["parse_ms"] for i in s["instructions"]]
        ground = [i["outcomes"][HEADLINE]["ground_ms"] for i in s["instructions"]]
        one = t["segmentation"] + t["attributes"] + (float(np.mean(parse)) if parse else 0.0) + \
            (float(np.mean(ground)) if ground else 0.0)
        per_frame.append(one)
        per_frame_capture.append(one + t["capture"])
    timing = {"capture": _stats([s["timing_ms"]["capture"] for s in frames]),
              "segmentation": _stats([s["timing_ms"]["segmentation"] for s in frames]),
              "attributes": _stats([s["timing_ms"]["attributes"] for s in frames]),
              "perception": _stats([s["timing_ms"]["segmentation"] + s["timing_ms"]["attributes"] for s in frames]),
              "parse": _stats([i["parse_ms"] for i in ins]),
              "grounding": _stats([i["outcomes"][HEADLINE]["ground_ms"] for i in ins]),
              "per_frame": _stats(per_frame), "per_frame_with_capture": _stats(per_frame_capture)}
    seg = {"objects": sum(s["objects"] for s in frames), "segments": sum(s["segments"] for s in frames),
           "missed": sum(len(s["missed"]) for s in frames), "merged": sum(len(s["merged"]) for s in frames),
           "split": sum(len(s["split"]) for s in frames)}
    return {"accuracy": accuracy, "cues": cues, "failures": failures, "timing": timing, "segmentation": seg,
            "truth_changed": sum(not i["truth_ok"] for i in ins), "subsets": subsets,
            "scene_errors": [f"{s['id']}: {s['error']}" for s in results["scenes"] if s.get("error")],
            "distinct_texts": len({i["text"] for i in ins})}


def _detail_key(cls: str, detail: str | None) -> str:
    """The part of a failure detail worth counting (the unknown word, the confused labels)."""
    if not detail:
        return ""
    if cls.startswith("attribute") and " seen as " in detail:
        head, seen = detail.split(" seen as ", 1)
        return f"{head.split(' ', 1)[-1]} seen as {seen.split(' (')[0]}"
    if cls.startswith("parse: wrong"):
        return detail.split(" [")[0]
    if cls.startswith("segmentation"):
        return ""
    return detail


def _fmt(v: float | None) -> str:
    return "–" if v is None else f"{v:.2f}"


def write_markdown(results: dict[str, Any], path: Path) -> None:
    s = results["summary"]
    meta = results["meta"]
    lines = [f"# Benchmark results ({'quick subset' if meta['quick'] else 'full run'})", "",
             f"- date: {meta['date']}; machine: {meta['machine']['cpu']}, {meta['machine']['cores']} cores, "
             f"Python {meta['machine']['python']}",
             f"- {meta['scenes']} scenes, {meta['instructions']} instructions ({len(meta['writers'])} writers x 3 types), "
             f"{s['distinct_texts']} distinct texts; {meta['workers']} worker process(es)",
             f"- wall time {meta['wall_s']} s (attribute models loaded or trained {meta.get('models_s')} s, "
             f"scene evaluation {meta['evaluation_s']} s, extra timing rows "
             f"{meta['extra_timing_s']} s); segmentation mode `{meta['segmentation_mode']}`, solver `{meta['solver']}`",
             f"- instructions no longer unique after the scene settled in the simulator: {s['truth_changed']}",
             f"- scenes that could not be built or perceived: {len(s['scene_errors'])}"
             + "".join(f"\n  - {e}" for e in s["scene_errors"][:5]), "",
             "## Target-detection accuracy (paper §5.3, Fig. 9)", "",
             "| condition | NL-INST-1 | NL-INST-2 | NL-INST-3 | all |", "|---|---|---|---|---|"]
    lines.append(f"| paper (Bao et al. 2016) | {PAPER_ACCURACY[1]:.2f} | {PAPER_ACCURACY[2]:.2f} | "
                 f"{PAPER_ACCURACY[3]:.2f} | – |")
    for cond in CONDITIONS:
        a = s["accuracy"][cond]
        label = f"**{cond}**" if cond == HEADLINE else cond
        lines.append(f"| {label} | {_fmt(a['1']['all'])} | {_fmt(a['2']['all'])} | {_fmt(a['3']['all'])} | "
                     f"{_fmt(a['all'])} |")
    lines += ["", "Conditions are perception (`full`: Kinect frame -> segmentation -> attribute classifiers; "
              "`oracle`: simulator truth) / relations mode (`paper`: Alg. 1, 2 as published; `improved`). "
              "Accuracy in %, the argmax of Eq. 3 against the marked target.", ""]
    lines += [f"### Per subset ({HEADLINE})", "", "| subset | " + " | ".join(LEVEL_NAMES[l] for l in (1, 2, 3)) + " |",
              "|---|---|---|---|"]
    for n in s["subsets"]:
        a = s["accuracy"][HEADLINE]
        lines.append(f"| RBT-SCENE-{n} | " + " | ".join(_fmt(a[str(l)]["subsets"][str(n)]) for l in (1, 2, 3)) + " |")
    lines += ["", "![accuracy](fig9_accuracy.png)", "", "## Cue frequency per instruction (Fig. 8)", "",
              "| type | subset | " + " | ".join(CUE_KINDS) + " |", "|---|---|" + "---|" * len(CUE_KINDS)]
    for level in ("1", "2", "3"):
        for n, row in s["cues"][level].items():
            lines.append(f"| {level} | {n} | " + " | ".join(f"{row[k]:.2f}" for k in CUE_KINDS) + " |")
    lines += ["", "Paper, NL-INST-1 over all scenes: group 1.44, binary 0.14 per instruction.", "",
              "![cues](fig8_cues.png)", ""]
    lines += _attribute_lines(results.get("attributes"))
    lines += _timing_lines(s["timing"], results.get("perception_modes"), results.get("solvers"),
                           results.get("timing_sequential"), meta.get("workers"))
    lines += ["## Failure analysis", ""]
    for cond in (HEADLINE, "full/paper", "oracle/improved"):
        f = s["failures"][cond]
        lines += [f"### {cond}: {f['total']} wrong", "", "| class | count | most frequent details |", "|---|---|---|"]
        for cls, count in f["classes"]:
            det = "; ".join(f"{d} ({c})" for d, c in f["details"].get(cls, []) if d)
            lines.append(f"| {cls} | {count} | {det} |")
        lines.append("")
        for cls, _ in f["classes"][:5]:
            for ex in f["examples"].get(cls, [])[:2]:
                lines.append(f"- {cls}: {ex}")
        lines.append("")
    seg = s["segmentation"]
    lines += ["## Segmentation", "", f"{seg['objects']} true objects, {seg['segments']} segments; missed "
              f"{seg['missed']}, merged groups {seg['merged']}, split {seg['split']}.", ""]
    if not results["scenes"]:                     # only RBT-SCENE-sim-20 ran: its rows, without empty tables
        lines = lines[:lines.index("## Target-detection accuracy (paper §5.3, Fig. 9)")]
    lines += clutter_lines(results.get("clutter"))
    path.write_text("\n".join(lines) + "\n")


def clutter_lines(clutter: dict[str, Any] | None) -> list[str]:
    """The RBT-SCENE-sim-20 rows (``results["clutter"]``, bench.clutter_report); none when it did not run."""
    if not clutter:
        return []
    s, name = clutter["summary"], clutter["name"]
    out = [f"## {name} (clutter: 12, 16, 20 objects, gaps down to 1 cm, stacks, contents)", "",
           f"{len(clutter['scenes'])} scenes, {clutter['instructions']} instructions; reported on their own, "
           "not part of the RBT-SCENE-sim figures.", "",
           "| condition | NL-INST-1 | NL-INST-2 | NL-INST-3 | all |", "|---|---|---|---|---|"]
    for cond in CONDITIONS:
        a = s["accuracy"][cond]
        label = f"**{cond}**" if cond == HEADLINE else cond
        out.append(f"| {label} | {_fmt(a['1']['all'])} | {_fmt(a['2']['all'])} | {_fmt(a['3']['all'])} | "
                   f"{_fmt(a['all'])} |")
    out += ["", f"### {name} per object count ({HEADLINE})", "",
            "| objects | " + " | ".join(LEVEL_NAMES[lv] for lv in (1, 2, 3)) + " | in run: per frame median ms |",
            "|---|---|---|---|---|"]
    a = s["accuracy"][HEADLINE]
    for n in s["subsets"]:
        t = clutter["per_frame_by_subset"].get(str(n), {})
        out.append(f"| {n} | " + " | ".join(_fmt(a[str(lv)]["subsets"][str(n)]) for lv in (1, 2, 3))
                   + f" | {_fmt(t.get('median'))} |")
    seq = clutter.get("timing_sequential")
    n_obj = seq.get("subset", 20) if isinstance(seq, dict) else 20
    out += ["", f"### {name}: per frame, sequential, {n_obj}-object scenes", ""]
    if isinstance(seq, dict) and "stages" in seq:
        out += [f"{seq['frames']} frames.", "", "| stage | median ms | p90 ms | CPU median ms | n |",
                "|---|---|---|---|---|"]
        for key, row in seq["stages"].items():
            out.append(f"| {key} | {_fmt(row['median'])} | {_fmt(row['p90'])} | {_fmt(row['cpu_median'])} | "
                       f"{row['n']} |")
        out += ["", "Per frame = perception (segmentation + attributes) + mean parse + mean grounding per "
                "instruction, one frame at a time in the runner's process; capture excluded."]
    else:
        out.append("not measured: " + (str(seq.get("error", "no rows")) if isinstance(seq, dict) else
                                       "skipped (--no-extra-timing)"))
    seg = s["segmentation"]
    f = s["failures"][HEADLINE]
    out += ["", f"Segmentation: {seg['objects']} true objects, {seg['segments']} segments; missed {seg['missed']}, "
            f"merged groups {seg['merged']}, split {seg['split']}. {HEADLINE}: {f['total']} wrong"
            + (" (" + ", ".join(f"{cls} {n}" for cls, n in f["classes"][:6]) + ")" if f["classes"] else "") + ".", ""]
    return out


def _attribute_lines(att: Any) -> list[str]:
    lines = ["## Attribute classifiers, held-out accuracy (Table 4)", ""]
    if not att or "error" in att:
        return lines + [f"not available: {att.get('error') if att else 'no evaluation stored with the models'}", ""]
    acc = att.get("accuracy", att)
    lines += ["| | " + " | ".join(PAPER_ATTRIBUTES) + " |", "|---|" + "---|" * len(PAPER_ATTRIBUTES),
              "| paper | " + " | ".join(f"{v:.2f}" for v in PAPER_ATTRIBUTES.values()) + " |"]
    vals = []
    for k in PAPER_ATTRIBUTES:
        v = acc.get(k)
        if isinstance(v, dict):
            v = v.get("accuracy")
        vals.append("–" if v is None else f"{100 * v if v <= 1 else v:.2f}")
    lines += ["| ours (held out) | " + " | ".join(vals) + " |", ""]
    return lines


def _timing_lines(t: dict[str, Any], modes: Any, solvers: Any, sequential: Any = None,
                  workers: Any = None) -> list[str]:
    seq = sequential.get("stages", {}) if isinstance(sequential, dict) else {}
    n_seq = sequential.get("frames", 0) if isinstance(sequential, dict) else 0
    lines = ["## Running time (Table 5)", "",
             f"| stage | in run: median ms ({workers} workers) | in run: p90 ms | n | sequential: median ms "
             "| sequential: p90 ms | sequential: CPU median ms | n |", "|---|---|---|---|---|---|---|---|"]
    names = {"capture": "capture (simulated Kinect render)", "segmentation": "segmentation",
             "attributes": "attributes", "perception": "perception (segmentation + attributes)",
             "parse": "parse (per instruction)", "grounding": "grounding (per instruction)",
             "per_frame": "**per frame** (perception + parse + grounding)",
             "per_frame_with_capture": "per frame incl. capture"}
    for key, label in names.items():
        row = t[key]
        sr = seq.get(key)
        tail = (f"{_fmt(sr['median'])} | {_fmt(sr['p90'])} | {_fmt(sr['cpu_median'])} | {sr['n']}" if sr
                else "– | – | – | –")
        lines.append(f"| {label} | {_fmt(row['median'])} | {_fmt(row['p90'])} | {row['n']} | {tail} |")
    if isinstance(sequential, dict) and "error" in sequential:
        lines += ["", f"Sequential pass not available: {sequential['error']}"]
    lines += ["", f"In run: timed inside the {workers} worker processes while they perceive concurrently (on a "
              "2-core machine each waits for a core). Sequential: the same per-frame work re-timed one frame at a "
              f"time in the runner's process after the workers finished ({n_seq} frames, the first scenes of "
              "every subset), wall-clock and process-CPU time; parse and grounding are means per instruction of "
              "the frame. Per frame excludes the capture (render).", "",
              f"Paper (C++, 2.4 GHz dual core): {PAPER_FRAME_S} s per 640x480 frame. Budget here: per frame "
              "<= 100 ms median.", ""]
    lines += ["### Perception per frame: paper (Open3D) vs fast segmentation", ""]
    if isinstance(modes, list) and modes:
        keys = list(modes[0].keys())
        lines += ["| " + " | ".join(keys) + " |", "|" + "---|" * len(keys)]
        for r in modes:
            lines.append("| " + " | ".join(_cell(r[k]) for k in keys) + " |")
    else:
        lines.append(f"not available: {modes.get('error') if isinstance(modes, dict) else 'no rows'}")
    lines += ["", "### Grounding solver scaling (M objects, N references)", ""]
    if isinstance(solvers, list) and solvers:
        keys = list(solvers[0].keys())
        lines += ["| " + " | ".join(keys) + " |", "|" + "---|" * len(keys)]
        for r in solvers:
            lines.append("| " + " | ".join(_cell(r[k]) for k in keys) + " |")
    else:
        lines.append(f"not available: {solvers.get('error') if isinstance(solvers, dict) else 'no rows'}")
    return lines + [""]


def _cell(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:.3g}" if abs(v) < 1e4 else f"{v:.2e}"
    if isinstance(v, dict):
        return ", ".join(f"{k}={_cell(x)}" for k, x in v.items())
    return "–" if v is None else str(v)


def write_results_doc(results_json: Path, docs: Path) -> Path:
    """docs/RESULTS.md from a run's results.json, with the run's plots copied next to it."""
    import json
    import shutil

    results = json.loads(Path(results_json).read_text())
    src = Path(results_json).parent
    docs.mkdir(parents=True, exist_ok=True)
    names = {"fig8_cues.png": "bench_fig8_cues.png", "fig9_accuracy.png": "bench_fig9_accuracy.png"}
    for a, b in names.items():
        if (src / a).exists():
            shutil.copyfile(src / a, docs / b)
    path = docs / "RESULTS.md"
    write_markdown(results, path)
    text = path.read_text()
    for a, b in names.items():
        text = text.replace(f"({a})", f"({b})")
    text = text.replace("# Benchmark results", "# Results: RBT-SCENE-sim / NL-INST-sim benchmark", 1)
    how = ("\nReproduce: `robot-assistant bench --out out/bench` (about the wall time above on this machine), then "
           "`python -m bench.report out/bench/results.json --docs docs`. Data: `bench/data/` "
           "(regenerate with `python -m bench.dataset --regenerate`). Every instruction's result is in "
           "`results.json`.\n")
    lines = text.split("\n")
    lines.insert(1, how)
    path.write_text("\n".join(lines))
    return path


def main(argv: list[str] | None = None) -> int:
    import argparse

    ap = argparse.ArgumentParser(prog="python -m bench.report", description="write docs/RESULTS.md from a run")
    ap.add_argument("results", help="results.json of a `robot-assistant bench` run")
    ap.add_argument("--docs", default="docs")
    args = ap.parse_args(argv)
    print(write_results_doc(Path(args.results), Path(args.docs)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())


def emit(text: str, out: str | Path | None, shown: str | None = None) -> None:
    """A side benchmark's markdown: written to ``out`` (folders made) if given, and printed
    (``shown``: a shorter part for the terminal, e.g. the table without its failures)."""
    if out:
        Path(out).parent.mkdir(parents=True, exist_ok=True)
        Path(out).write_text(text, encoding="utf-8")
    print(text if shown is None else shown)
