"""`robot-assistant bench --quick` end to end: JSON, Markdown and PNG written, numbers sane."""
from __future__ import annotations

import json

import pytest

from assistant.cli import main
from bench.evaluate import CONDITIONS


@pytest.mark.slow
def test_bench_quick_writes_json_markdown_and_png(tmp_path, capsys):
    out = tmp_path / "bench"
    assert main(["bench", "--quick", "--out", str(out), "--workers", "2"]) == 0
    results = json.loads((out / "results.json").read_text())
    meta, summary = results["meta"], results["summary"]
    assert meta["quick"] and meta["scenes"] == 10 and meta["instructions"] == 90
    rows = [i for s in results["scenes"] for i in s["instructions"]]
    assert len(rows) == 90 and {r["level"] for r in rows} == {1, 2, 3}
    for r in rows:
        assert set(r["outcomes"]) == set(CONDITIONS)
        for o in r["outcomes"].values():
            assert o["correct"] == (o["predicted"] == r["target"])
            assert (o["failure"] is None) == o["correct"]
    for cond in CONDITIONS:
        for level in ("1", "2", "3"):
            acc = summary["accuracy"][cond][level]["all"]
            assert acc is not None and 0.0 <= acc <= 100.0
    # oracle perception isolates language + grounding: it must do well on this small set
    assert summary["accuracy"]["oracle/improved"]["all"] >= 70.0
    t = summary["timing"]
    assert t["per_frame"]["median"] > 0 and t["segmentation"]["n"] == 10
    assert isinstance(results["solvers"], list) and results["solvers"]
    seq = results["timing_sequential"]                  # the one-process timing pass beside the in-run one
    assert seq["frames"] == 10 and seq["stages"]["per_frame"]["n"] == 10
    assert seq["stages"]["per_frame"]["median"] > 0 and seq["stages"]["per_frame"]["cpu_median"] > 0
    md = (out / "results.md").read_text()
    for needle in ("92.17", "89.42", "87.33", "Table 4", "Table 5", "Failure analysis", "fig9_accuracy.png",
                   "sequential: median ms", "in run: median ms"):
        assert needle in md
    for png in ("fig8_cues.png", "fig9_accuracy.png"):
        data = (out / png).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000
    assert "accuracy" in capsys.readouterr().out
