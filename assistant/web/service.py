"""One robot session per server, driven by one worker thread that takes commands one at a time.

Every simulator call happens on the worker thread (the session is built there too). Tabs
``submit`` jobs (an utterance, a clicked answer, a recording, a scene, a task to forget); the
worker answers them in order and ``publish``es what changed to every tab (busy, each perception,
live frames while the arm moves, the turn with its grounding and question, the task list). A
tab that goes away mid-action changes nothing: its job runs to the end like any other.
"""
from __future__ import annotations

import base64
import binascii
import logging
import queue
import tempfile
import threading
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Callable

import numpy as np

from assistant.dialog.record import Recorder, run_turn
from assistant.web.frames import FrameStreamer
from assistant.web.messages import Answer, Audio, ClientMessage, Forget, LoadScene, Say, error, server
from assistant.web.state import ViewState
from assistant.web.views import map_view, perception_view, workspace_region
from robot.config import Config
from robot.errors import RobotAssistantError
from robot.paths import SCENES

if TYPE_CHECKING:
    from assistant.speech.base import Recognizer

log = logging.getLogger(__name__)
Publish = Callable[[dict, "str | None"], None]      # (message, to client id or None for all)
VIEW_SEED = 12345           # the view's own captures never draw from the world's generator


@dataclass
class Job:
    """One queued request of one tab."""

    message: ClientMessage
    client: str


def scene_choices(scenes_dir: Path, first: Path) -> dict[str, Path]:
    """The scene picker's list: the shipped scenes, plus the scene the server started with."""
    out = {p.name: p for p in sorted(Path(scenes_dir).glob("*.yaml"))}
    if first.name not in out or out[first.name].resolve() != first.resolve():
        out = {first.name: first, **{k: v for k, v in out.items() if k != first.name}}
    return out


class RobotService:
    """The session, its worker thread and the shared view state."""

    def __init__(self, config: Config, scene: Path, tasks_path: str | Path | None = None,
                 record: str | Path | None = None, scenes_dir: Path = SCENES, warm_speech: bool = False) -> None:
        self.config = config
        self.warm_speech = warm_speech          # build the recogniser (about 10 s) while the page is idle
        self.scene = Path(scene)
        self.tasks_path = tasks_path
        self.choices = scene_choices(scenes_dir, self.scene)
        self.recorder = Recorder(record) if record else None
        self.state = ViewState(scenes=list(self.choices), scene=self.scene.name)
        self.publish: Publish = lambda msg, to=None: None
        self.streamer = FrameStreamer(lambda msg: self.publish(msg, None))
        self.session = None
        self.recognizer = None
        self._speech_lock = threading.Lock()
        self._jobs: queue.Queue[Job | None] = queue.Queue()
        self._thread: threading.Thread | None = None
        self._seq = 0
        self._seqs: dict[int, int] = {}       # id(percept) -> its view seq, for the turn's grounding
        self.region: tuple[int, int, int, int] | None = None   # the part of the image the page shows
        self.idle = threading.Event()
        self.idle.set()

    # ------------------------------------------------------------------ life cycle
    def start(self) -> None:
        self._thread = threading.Thread(target=self._run, name="robot-session", daemon=True)
        self._thread.start()

    def stop(self, timeout: float = 60.0) -> None:
        """Finish the running job, drop the queued ones, close the simulator and the record."""
        while True:
            try:
                self._jobs.get_nowait()
            except queue.Empty:
                break
        self._jobs.put(None)
        if self._thread is not None:
            self._thread.join(timeout)

    def submit(self, job: Job) -> int:
        """Queue a job; returns how many jobs are ahead of it."""
        ahead = self._jobs.qsize() + (0 if self.idle.is_set() else 1)
        self.idle.clear()
        self._jobs.put(job)
        self.state.update(queued=self._jobs.qsize())
        return ahead

    def _run(self) -> None:
        try:
            self._open()
        except Exception as e:  # noqa: BLE001 - the page says why instead of a dead server
            log.error("the robot session could not start: %s", e, exc_info=not isinstance(e, RobotAssistantError))
            self.state.update(failed=" ".join(str(e).split()) or type(e).__name__)
            self.publish(server("state", state=self.state.snapshot()), None)
            return
        try:
            while True:
                job = self._jobs.get()
                if job is None:
                    break
                try:
                    self._do(job)
                except Exception:  # noqa: BLE001 - the worker outlives any job
                    log.exception("job %r failed", job.message)
                if self._jobs.empty():
                    self.idle.set()
        finally:
            if self.session is not None:
                self.session.close()
            if self.recorder is not None:
                self.recorder.close()

    def _open(self) -> None:
        from assistant.dialog.session import Session

        self.session = Session(self.config, tasks_path=self.tasks_path)
        for warning in self.session.warnings:
            log.warning("warning: %s", warning)
        self.session.body.on_perceive = self._perceived
        self._load(self.scene)
        self.state.update(ready=True, tasks=self._tasks())
        self.publish(server("state", state=self.state.snapshot()), None)
        if self.warm_speech:
            threading.Thread(target=self._speech, kwargs={"quiet": True}, name="speech-warm-up", daemon=True).start()

    def _speech(self, quiet: bool = False) -> Recognizer | None:
        """The recogniser of `chat --speech`, built once (by the warm-up thread or the first recording);
        ``quiet``: the warm-up's failure is only logged (the recording that needs it will say why)."""
        from assistant.speech.base import make_recognizer

        with self._speech_lock:
            if self.recognizer is None:
                try:
                    self.recognizer = make_recognizer(self.config)
                except Exception:
                    if not quiet:
                        raise
                    log.debug("speech warm-up failed", exc_info=True)
            return self.recognizer

    # ------------------------------------------------------------------ jobs
    def _do(self, job: Job) -> None:
        msg = job.message
        text = getattr(msg, "text", None) or type(msg).__name__.lower()
        self.state.update(busy=True, current=text, queued=self._jobs.qsize())
        self.publish(server("busy", busy=True, current=text, queued=self._jobs.qsize()), None)
        try:
            if isinstance(msg, Say):
                self._turn(msg.text, job)
            elif isinstance(msg, Answer):
                self._answer(msg, job)
            elif isinstance(msg, Audio):
                self._audio(msg, job)
            elif isinstance(msg, LoadScene):
                self._scene(msg, job)
            elif isinstance(msg, Forget):
                self._forget(msg, job)
        except RobotAssistantError as e:
            self.publish(error(" ".join(str(e).split()), msg.ref, getattr(e, "kind", "error")), job.client)
        except Exception as e:  # noqa: BLE001 - one bad job must not stop the server
            log.debug("job %r failed", msg, exc_info=True)
            self.publish(error(f"something went wrong ({type(e).__name__}); please try again", msg.ref,
                               "internal"), job.client)
        finally:
            self.state.update(busy=False, current=None, queued=self._jobs.qsize())
            self.publish(server("busy", busy=False, current=None, queued=self._jobs.qsize()), None)

    def _turn(self, text: str, job: Job, said: str | None = None) -> dict:
        """Answer one utterance and publish the turn (``said``: how the transcript shows it)."""
        self.state.add_line("you", said or text)
        self.publish(server("said", text=said or text, client=job.client), None)
        self.streamer.start()
        outcome, rec, first = run_turn(self.session, text)
        if self.streamer.stats.frames:           # the arm moved: the scene as the action left it
            self.streamer.send()
        if self.recorder is not None:
            self.recorder.turn(rec)
        self.state.add_line("robot", rec.reply)
        turn = server("turn", ref=job.message.ref, client=job.client, say=text, reply=rec.reply, ok=rec.ok,
                      grounded=rec.grounded, holding=rec.holding, grounding=rec.grounding, question=rec.question,
                      view=self._seqs.get(id(first)), ms=rec.ms, fps=round(self.streamer.stats.rate(), 1))
        self._seqs.clear()
        tasks = self._tasks()
        changed = tasks != self.state.tasks
        self.state.update(turn=turn, question=rec.question, tasks=tasks)
        self.publish(turn, None)
        if changed:                              # learned (or forgotten) in this turn
            self.publish(server("tasks", tasks=tasks), None)
        return turn

    def _answer(self, msg: Answer, job: Job) -> None:
        q = self.state.question
        option = next((o for o in (q or {}).get("options", []) if o["segment"] == msg.segment), None)
        if option is None:
            why = "no question is open" if q is None else f"segment {msg.segment} is not one of the candidates"
            self.publish(error(f"answer: {why}; click one of the buttons under the question", msg.ref), job.client)
            return
        self._turn(option["answer"], job)

    def _audio(self, msg: Audio, job: Job) -> None:
        try:
            wav = base64.b64decode(msg.wav, validate=True)
        except (binascii.Error, ValueError):
            self.publish(error("audio: the recording is not base64; send a WAV file as base64", msg.ref), job.client)
            return
        if len(wav) < 44 or wav[:4] != b"RIFF" or wav[8:12] != b"WAVE":
            self.publish(error("audio: not a WAV file (RIFF/WAVE header missing); record 16 kHz mono PCM",
                               msg.ref), job.client)
            return
        recognizer = self._speech()
        with tempfile.NamedTemporaryFile(suffix=".wav") as f:
            f.write(wav)
            f.flush()
            hyp = recognizer.recognize_file(f.name)        # SpeechError: a bad file, as in `chat --speech`
        if not hyp.text:
            self.publish(server("heard", ref=msg.ref, text="", confirm=False, reply="I heard nothing."), job.client)
            return
        if hyp.needs_confirmation:
            self.publish(server("heard", ref=msg.ref, text=hyp.text, confirm=True,
                                reply=f"I heard \"{hyp.text}\". Is that right?"), job.client)
            return
        self.publish(server("heard", ref=msg.ref, text=hyp.text, confirm=False, reply=None), job.client)
        self._turn(hyp.text, job, said=f"{hyp.text} (heard)")

    def _scene(self, msg: LoadScene, job: Job) -> None:
        path = self.choices.get(msg.name)
        if path is None:
            self.publish(error(f"scene: no scene {msg.name[:80]!r}; choose one of {', '.join(self.choices)}",
                               msg.ref), job.client)
            return
        self._load(path)
        self.state.add_line("robot", f"New scene: {path.name}.")
        self.publish(server("state", state=self.state.snapshot()), None)

    def _forget(self, msg: Forget, job: Job) -> None:
        library = self.session.desk.library
        if msg.task not in library.tasks:
            why = "it is built in" if msg.task in library.builtins else "I don't know it"
            self.publish(error(f"forget: I can't forget {msg.task[:80]!r}: {why}", msg.ref), job.client)
            return
        library.remove(msg.task)
        library.save()
        self.state.add_line("robot", f"I forgot how to {msg.task}.")
        tasks = self._tasks()
        self.state.update(tasks=tasks)
        self.publish(server("tasks", tasks=tasks, note=f"I forgot how to {msg.task}."), None)

    # ------------------------------------------------------------------ views
    def _load(self, path: Path) -> None:
        """A fresh scene (learned tasks kept), seen once with the view's own noise generator."""
        self.session.load_scene(path)
        if self.recorder is not None:
            self.recorder.scene(path)
        body = self.session.body
        self.region = workspace_region(body.kinect)
        self.streamer.attach(body, self.region)
        frame = body.kinect.capture(rng=np.random.default_rng(VIEW_SEED))
        percept = body.perceiver.perceive(frame)
        self._seq += 1
        self.state.update(scene=path.name, question=None, turn=None, map=map_view(body),
                          perception=perception_view(frame.rgb, percept, self._seq, self.region))
        self.streamer.send()

    def _perceived(self, percept) -> None:
        """The body's perception hook: every perception goes to the page as it happens."""
        body = self.session.body
        if body.last_frame is None:
            return
        self._seq += 1
        self._seqs[id(percept)] = self._seq
        view = perception_view(body.last_frame.rgb, percept, self._seq, self.region)
        self.state.update(perception=view)
        self.publish(server("perception", perception=view), None)

    def _tasks(self) -> list[dict]:
        from tasks.goals import describe

        library = self.session.desk.library
        out = []
        for word in library.names():
            task = library.get(word)
            try:
                words = describe(task)
            except Exception:  # noqa: BLE001 - a task that cannot be described is still listed
                words = word
            out.append({"word": word, "description": words, "builtin": word not in library.tasks})
        return out
