"""The connected tabs: each has an outgoing queue drained by its own sender; the worker publishes to all.

``publish`` may be called from any thread (the session's worker): it hands the message to the
event loop, which puts it on every tab's queue (or one tab's). Live frames are dropped for a tab
that lags more than ``FRAME_BACKLOG`` messages behind; every other message is kept, in order.
"""
from __future__ import annotations

import asyncio
import itertools
import json
from dataclasses import dataclass, field

FRAME_BACKLOG = 8


@dataclass
class Client:
    """One open WebSocket (one tab); its outbox holds messages as JSON text (or dicts, encoded on send)."""

    id: str
    outbox: asyncio.Queue = field(default_factory=asyncio.Queue)


class Hub:
    """Every open tab of this server."""

    def __init__(self) -> None:
        self.clients: dict[str, Client] = {}
        self.loop: asyncio.AbstractEventLoop | None = None
        self._ids = itertools.count(1)

    def bind(self, loop: asyncio.AbstractEventLoop) -> None:
        self.loop = loop

    def join(self) -> Client:
        client = Client(id=f"tab{next(self._ids)}")
        self.clients[client.id] = client
        return client

    def leave(self, client: Client) -> None:
        self.clients.pop(client.id, None)

    def publish(self, message: dict, to: str | None = None) -> None:
        """Thread-safe: queue ``message`` for tab ``to`` (None: every tab)."""
        loop = self.loop
        if loop is None or loop.is_closed():
            return
        try:
            loop.call_soon_threadsafe(self._fan_out, message, to)
        except RuntimeError:            # the loop is shutting down
            pass

    def _fan_out(self, message: dict, to: str | None) -> None:
        targets = [self.clients[to]] if to in self.clients else ([] if to else list(self.clients.values()))
        if not targets:
            return
        text = json.dumps(message)                  # encoded once for every tab
        frame = message.get("type") == "frame"
        for c in targets:
            if frame and c.outbox.qsize() > FRAME_BACKLOG:
                continue
            c.outbox.put_nowait(text)
