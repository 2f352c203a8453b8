"""Helpers of the web tests: the scenes, a message reader, a service on a real Session."""
from __future__ import annotations

from pathlib import Path

from robot.config import REPO_ROOT

TWO_RED = REPO_ROOT / "tests/dialogs/scenes/two_red.yaml"
FIGURE11 = REPO_ROOT / "assistant/dialog/demos/scene_figure11.yaml"
MAX_MESSAGES = 2000          # a reader gives up after this many messages (no test may hang)


class Reader:
    """Reads one WebSocket's messages, keeping those skipped while waiting for another."""

    def __init__(self, ws) -> None:
        self.ws = ws
        self.seen: list[dict] = []

    def until(self, kind: str, pred=lambda m: True) -> dict:
        for _ in range(MAX_MESSAGES):
            m = self.ws.receive_json()
            self.seen.append(m)
            if m["type"] == kind and pred(m):
                return m
        raise AssertionError(f"no {kind!r} message in {MAX_MESSAGES}: {[m['type'] for m in self.seen[-20:]]}")

    def ready(self) -> dict:
        """The first state message that says the session is up."""
        return self.until("state", lambda m: m["state"]["ready"] or m["state"]["failed"])["state"]

    def idle(self) -> dict:
        return self.until("busy", lambda m: not m["busy"])


def make_service(scene: Path, tmp: Path, **kw):
    from assistant.web.service import RobotService
    from robot.config import load_config

    return RobotService(load_config(), scene, tasks_path=tmp / "tasks.yaml", **kw)


class LiveServer:
    """A real uvicorn server in a thread on a free loopback port (for the browser and load tests)."""

    def __init__(self, scene: Path, tmp: Path, **kw) -> None:
        self.service = make_service(scene, tmp, **kw)
        self.url = ""

    def __enter__(self) -> "LiveServer":
        import threading
        import time

        import uvicorn

        from assistant.web.app import create_app

        config = uvicorn.Config(create_app(self.service), host="127.0.0.1", port=0, log_level="warning",
                                lifespan="on", ws_ping_interval=None)
        self.server = uvicorn.Server(config)
        config.load()
        self.socket = config.bind_socket()
        self.thread = threading.Thread(target=self.server.run, kwargs={"sockets": [self.socket]}, daemon=True)
        self.thread.start()
        deadline = time.monotonic() + 120
        while not (self.server.started and (self.service.state.ready or self.service.state.failed)):
            if time.monotonic() > deadline or not self.thread.is_alive():
                raise AssertionError("the server did not start within 120 s")
            time.sleep(0.05)
        assert not self.service.state.failed, self.service.state.failed
        self.url = f"http://127.0.0.1:{self.socket.getsockname()[1]}/"
        return self

    def __exit__(self, *exc) -> None:
        self.server.should_exit = True
        self.thread.join(90)
