"""The FastAPI app: the page, its static files, the WebSocket and the transcript download.

``create_app(service, guard)`` serves ``/`` (the page), ``/static/*`` (package data, so an
installed wheel works), ``/ws`` (the session: the state on connect, then every change) and
``/transcript`` (markdown). The service starts with the app and stops with it.
"""
from __future__ import annotations

import asyncio
import json
import logging
from contextlib import asynccontextmanager
from pathlib import Path

from fastapi import FastAPI, Request, WebSocket, WebSocketDisconnect
from fastapi.responses import FileResponse, JSONResponse, PlainTextResponse, Response
from fastapi.staticfiles import StaticFiles

from assistant.web.hub import Client, Hub
from assistant.web.messages import Hello, MessageError, error, parse_client, server
from assistant.web.security import Guard
from assistant.web.service import Job, RobotService

log = logging.getLogger(__name__)
STATIC = Path(__file__).resolve().parent / "static"
POLICY_VIOLATION = 1008


def create_app(service: RobotService, guard: Guard | None = None) -> FastAPI:
    """The web app around one running ``service`` (started on startup, stopped on shutdown)."""
    guard = guard or Guard()
    hub = Hub()

    @asynccontextmanager
    async def lifespan(app: FastAPI):
        hub.bind(asyncio.get_running_loop())
        service.publish = hub.publish
        service.start()
        try:
            yield
        finally:
            await asyncio.to_thread(service.stop)

    app = FastAPI(title="robot-assistant", lifespan=lifespan, docs_url=None, redoc_url=None, openapi_url=None)
    app.state.service, app.state.hub, app.state.guard = service, hub, guard
    app.mount("/static", StaticFiles(directory=STATIC), name="static")

    @app.get("/")
    async def page() -> FileResponse:
        return FileResponse(STATIC / "index.html", headers={"Cache-Control": "no-store"})

    @app.get("/transcript")
    async def transcript(request: Request) -> Response:
        if not guard.token_ok(request.query_params.get("token")):
            return PlainTextResponse("a token is needed: open the URL `robot-assistant serve` printed", 403)
        return PlainTextResponse(service.state.transcript_markdown(), media_type="text/markdown",
                                 headers={"Content-Disposition": 'attachment; filename="transcript.md"'})

    @app.get("/api/state")
    async def state(request: Request) -> Response:
        if not guard.token_ok(request.query_params.get("token")):
            return JSONResponse({"error": "token required"}, 403)
        return JSONResponse(service.state.snapshot())

    @app.websocket("/ws")
    async def ws(socket: WebSocket) -> None:
        if not guard.origin_ok(socket.headers.get("origin"), socket.headers.get("host")):
            await socket.close(code=POLICY_VIOLATION, reason="cross-origin WebSocket refused")
            return
        if not guard.token_ok(socket.query_params.get("token")):
            await socket.close(code=POLICY_VIOLATION, reason="token required: open the URL the server printed")
            return
        await socket.accept()
        client = hub.join()
        sender = asyncio.create_task(_send_loop(socket, client))
        await client.outbox.put(server("state", state=service.state.snapshot(), you=client.id))
        try:
            while True:
                raw = await socket.receive()
                if raw.get("type") == "websocket.disconnect":
                    break
                data = raw.get("text") if raw.get("text") is not None else raw.get("bytes")
                await _handle(data or "", client, service)
        except WebSocketDisconnect:
            pass
        finally:
            hub.leave(client)           # its queued jobs still run: the session stays whole
            sender.cancel()

    return app


async def _handle(raw: str | bytes, client: Client, service: RobotService) -> None:
    """One incoming message: a bad one gets an error (nothing changes), a job is queued."""
    try:
        msg = parse_client(raw)
    except MessageError as e:
        await client.outbox.put(error(str(e)))
        return
    if isinstance(msg, Hello):
        await client.outbox.put(server("state", state=service.state.snapshot(), you=client.id, ref=msg.ref))
        return
    if not service.state.ready:
        why = service.state.failed or "the robot is still starting; try again in a moment"
        await client.outbox.put(error(why, msg.ref, "not_ready"))
        return
    ahead = service.submit(Job(msg, client.id))
    await client.outbox.put(server("queued", ref=msg.ref, ahead=ahead, what=msg.type))


async def _send_loop(socket: WebSocket, client: Client) -> None:
    try:
        while True:
            message = await client.outbox.get()
            await socket.send_text(message if isinstance(message, str) else json.dumps(message))
    except (WebSocketDisconnect, RuntimeError, asyncio.CancelledError):
        pass
    except Exception:  # noqa: BLE001 - a send to a closed tab: it has left
        log.debug("sending to %s failed", client.id, exc_info=True)
