"""`robot-assistant demo`: the paper's scenarios end to end, headless, with a transcript and pictures.

Plays the Fig. 11 block sequence and the Fig. 12 sort teaching / replay / sort-by-shape as
dialog scripts, checking every expectation (the exit status is 0 only if all pass), and writes to ``--out``: transcript.md, one Kinect image per turn,
before/after images per scenario and an animated GIF.
"""
from __future__ import annotations

import tempfile
from pathlib import Path

from PIL import Image

from assistant.commands.output import note_model_training
from assistant.dialog.script import format_report, load_script, run_script
from assistant.dialog.session import Session
from robot.config import Config

DEMOS = Path(__file__).resolve().parent.parent / "dialog" / "demos"
SCENARIOS = ["figure11.yaml", "figure12_sort.yaml"]


def run(args, config: Config) -> int:
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    lines = ["# robot-assistant demo", ""]
    note_model_training(config)
    ok = True
    with tempfile.TemporaryDirectory() as tmp, \
            Session(config, tasks_path=Path(tmp) / "tasks.yaml", gui=args.gui) as session:
        for name in SCENARIOS:
            script = load_script(DEMOS / name)
            stem = Path(name).stem
            frames: list[Image.Image] = []

            def snap(label: str) -> None:
                img = Image.fromarray(session.body.kinect.capture().rgb)
                img.save(out / f"{stem}_{label}.png")
                frames.append(img.resize((320, 240)))

            def echo(turn_report) -> None:
                t = turn_report.turn
                if t.say is None:
                    lines.append(f"*(new scene: {t.scene.name})*\n")
                    snap(f"{t.index:02d}_scene")
                    return
                mark = "ok" if turn_report.ok else "FAILED: " + "; ".join(
                    r.describe() for r in turn_report.results if not r.ok)
                lines.append(f"- **you:** {t.say}  \n  **robot:** {turn_report.reply}  \n  _check: {mark}_")
                print(f"you> {t.say}\nrobot> {turn_report.reply}")
                snap(f"{t.index:02d}")

            lines += [f"## {script.name}", ""]
            print(f"== {script.name}")
            session.load_scene(script.scene)
            snap("00_before")
            report = run_script(script, session, echo=echo)
            snap("99_after")
            if frames:
                frames[0].save(out / f"{stem}.gif", save_all=True, append_images=frames[1:], duration=900, loop=0)
            lines += ["", f"Result: {'PASS' if report.ok else 'FAIL'}", ""]
            print(format_report(report))
            ok = ok and report.ok
    (out / "transcript.md").write_text("\n".join(lines) + "\n")
    print(f"wrote {out}/transcript.md, per-turn images and GIFs")
    return 0 if ok else 1
