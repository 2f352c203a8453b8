"""Fuzzing the dialog manager and the CLI: every turn answers one sentence, nothing escapes.

The dialog part sends hypothesis-chosen utterances (word salad, truncated and swapped commands,
unicode) to one real Session (pybullet, full perception) and checks after every turn: the reply
is text, at most one object is held, the object count is constant. The CLI part grounds a batch
of fuzzed instructions in one `robot-assistant ground --json` process: one JSON record each,
exit 0 or 1, no traceback.
"""
from __future__ import annotations

import json
import random
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from assistant.dialog.session import Session
from assistant.language.lexicon import load_lexicon

ROOT = Path(__file__).resolve().parents[3]
COMMANDS = [e["say"] for e in yaml.safe_load((ROOT / "tests/data/language/tune/expressions.yaml").read_text())][:80]
WORDS = sorted(load_lexicon().vocabulary())


def _utterance(draw_kind: int, rng: random.Random) -> str:
    if draw_kind == 0:
        return " ".join(rng.choice(WORDS) for _ in range(rng.randrange(1, 12)))
    words = rng.choice(COMMANDS).split()
    if draw_kind == 1:
        return " ".join(words[: rng.randrange(0, len(words) + 1)])
    a, b = rng.randrange(len(words)), rng.randrange(len(words))
    words[a], words[b] = words[b], words[a]
    return " ".join(words)


@pytest.fixture(scope="module")
def session(config, tmp_path_factory):
    with Session(config, scene=ROOT / "scenes" / "figure10b.yaml",
                 tasks_path=tmp_path_factory.mktemp("fuzz") / "tasks.yaml") as s:
        yield s


@pytest.mark.slow
@settings(max_examples=40, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(st.one_of(st.tuples(st.integers(0, 2), st.integers(0, 10_000)), st.text(max_size=60)))
def test_dialog_answers_every_turn(session, drawn):
    text = drawn if isinstance(drawn, str) else _utterance(drawn[0], random.Random(drawn[1]))
    before = len(session.true_state())
    out = session.handle(text)
    assert isinstance(out.reply, str) and out.reply.strip()
    assert len(session.true_state()) == before
    held = session.holding()
    assert held is None or isinstance(held, str)
    if held is not None and "put" not in text and "move" not in text:
        session.handle("put it down")                   # keep the hand free for the next example


@pytest.mark.slow
def test_cli_ground_batch_of_fuzz_never_aborts():
    rng = random.Random(5)
    texts = [_utterance(k % 3, rng) for k in range(60)] + ["", "!!!", "grab", "\u00e9\u00e8 \u2603", "a" * 500]
    proc = subprocess.run([sys.executable, "-m", "assistant.cli", "ground", "--scene", "scenes/figure2.yaml",
                           "--perception", "oracle", "--json", "--", *texts], capture_output=True, text=True,
                          cwd=ROOT, timeout=600)
    assert proc.returncode in (0, 1), proc.stderr[-2000:]
    assert "Traceback" not in proc.stderr
    records = [json.loads(line) for line in proc.stdout.splitlines()]
    assert [r["instruction"] for r in records] == texts
    for r in records:
        assert r["schema"] == 1 and (r["target"] is not None or r["error"]["message"])
