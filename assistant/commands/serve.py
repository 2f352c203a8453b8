"""`robot-assistant serve [--scene F] [--host 127.0.0.1] [--port 8765] [--record FILE]`: the browser view.

Checks the scene, prints the URL (with the access token when the host is not loopback) and
serves the page until Ctrl-C (assistant/web/).
"""
from __future__ import annotations

import logging

from assistant.commands.chat import DEFAULT_SCENE
from assistant.commands.output import note_model_training
from robot.config import Config
from robot.errors import RobotAssistantError
from robot.paths import scene_file
from robot.scene import load_scene

log = logging.getLogger(__name__)


class ServeError(RobotAssistantError):
    """The server cannot start (bad port, address in use)."""


def url_for(host: str, port: int, token: str | None) -> str:
    shown = f"[{host}]" if ":" in host else host
    return f"http://{shown}:{port}/" + (f"?token={token}" if token else "")


def run(args, config: Config) -> int:
    import uvicorn

    from assistant.web.app import create_app
    from assistant.web.messages import MAX_MESSAGE_BYTES
    from assistant.web.security import Guard
    from assistant.web.service import RobotService

    if not 0 <= args.port <= 65535:
        raise ServeError(f"--port {args.port} is not a port; use 1-65535 (or 0 for any free one)")
    scene = scene_file(args.scene) if args.scene else DEFAULT_SCENE
    load_scene(scene)                              # a bad scene file: one line, exit 2, nothing started
    note_model_training(config)
    guard = Guard.for_host(args.host)
    service = RobotService(config, scene, tasks_path=args.tasks, record=args.record, warm_speech=True)
    app = create_app(service, guard)
    server = uvicorn.Server(uvicorn.Config(app, host=args.host, port=args.port, log_level="warning",
                                           ws_max_size=2 * MAX_MESSAGE_BYTES, lifespan="on"))
    try:
        server.config.load()
        sockets = [server.config.bind_socket()]
    except (OSError, SystemExit) as e:
        raise ServeError(f"cannot listen on {args.host}:{args.port} ({getattr(e, 'strerror', None) or e}); "
                         "choose another --port or stop what uses it") from None
    port = sockets[0].getsockname()[1]
    print(f"robot-assistant: open {url_for(args.host, port, guard.token)} (scene {scene.name}; Ctrl-C stops)",
          flush=True)
    if guard.token:
        print("the page needs the token in that URL: anyone on the network with it can drive the robot",
              flush=True)
    server.run(sockets=sockets)
    return 0
