"""Load: 20 tabs on a real local server send 200 commands in a bounded loop.

Each tab sends its next command when its previous one is answered (at most 20 in flight; every
wait is bounded). Every command must be answered, in order, exactly once, every tab must see all
200 turns in one order, and the server must still answer afterwards. The per-command latency
(send to reply, queueing included) is written to out/web/load.json (docs/VIEW.md reports it).
"""
from __future__ import annotations

import asyncio
import json
import statistics
import time

import pytest
from web_helpers import FIGURE11, LiveServer

from robot.config import REPO_ROOT

pytestmark = pytest.mark.slow
CLIENTS = 20
COMMANDS = 200
WAIT = 60.0
# mostly questions answered without the camera; one in twenty perceives and grounds ("where is ...")
CHEAP = ["what is sort", "what is stack"]
LOOK = "where is the blue block"


def command(client: int, k: int) -> str:
    return LOOK if client % 2 == 0 and k == client // 2 else CHEAP[(client + k) % 2]   # spread over the run


async def tab(url: str, client: int, count: int, latencies: list[float], turns: list[list[str]],
              joined: list[int], start: asyncio.Event, service_ms: list[float]) -> None:
    import websockets

    async with websockets.connect(url, max_size=8 * 2**20, open_timeout=WAIT) as ws:
        seen: list[str] = []
        turns[client] = seen
        while json.loads(await asyncio.wait_for(ws.recv(), WAIT))["type"] != "state":
            pass                                     # joined: from here on it sees every turn
        joined.append(client)
        if len(joined) == CLIENTS:
            start.set()
        await asyncio.wait_for(start.wait(), WAIT)

        async def next_own(ref: str) -> dict:
            while True:
                raw = await asyncio.wait_for(ws.recv(), WAIT)
                if not raw.startswith(('{"type": "turn"', '{"type": "error"')):
                    continue                          # frames, perceptions, busy: not counted here
                m = json.loads(raw)
                if m["type"] == "turn":
                    seen.append(m["ref"])
                    if m["ref"].startswith(f"c{client}-"):
                        assert m["ref"] == ref, f"tab {client} expected {ref}, got {m['ref']}"
                        return m
                elif m["type"] == "error":
                    raise AssertionError(f"tab {client}: {m['message']}")

        for k in range(count):
            ref = f"c{client}-{k}"
            t0 = time.perf_counter()
            await ws.send(json.dumps({"type": "say", "text": command(client, k), "ref": ref}))
            turn = await next_own(ref)
            latencies.append((time.perf_counter() - t0) * 1e3)
            service_ms.append(float(turn["ms"]))
            assert turn["reply"]
        # drain the turns of the others still running, so this tab's view of the order is whole
        deadline = time.monotonic() + WAIT
        while len(seen) < COMMANDS and time.monotonic() < deadline:
            try:
                raw = await asyncio.wait_for(ws.recv(), max(0.1, deadline - time.monotonic()))
            except asyncio.TimeoutError:
                break
            if raw.startswith('{"type": "turn"'):
                seen.append(json.loads(raw)["ref"])


async def run_load(url: str) -> tuple[list[float], list[list[str]], float, list[float]]:
    latencies: list[float] = []
    service_ms: list[float] = []
    turns: list[list[str]] = [[] for _ in range(CLIENTS)]
    joined: list[int] = []
    start = asyncio.Event()
    t0 = time.perf_counter()
    await asyncio.gather(*(tab(url, c, COMMANDS // CLIENTS, latencies, turns, joined, start, service_ms)
                           for c in range(CLIENTS)))
    return latencies, turns, time.perf_counter() - t0, service_ms


def test_twenty_tabs_two_hundred_commands(tmp_path):
    import websockets

    with LiveServer(FIGURE11, tmp_path) as live:
        ws_url = live.url.replace("http://", "ws://") + "ws"
        latencies, turns, wall, service_ms = asyncio.run(run_load(ws_url))
        assert len(latencies) == COMMANDS
        for c, seen in enumerate(turns):
            assert len(seen) == COMMANDS and len(set(seen)) == COMMANDS, f"tab {c} saw {len(seen)} turns"
            assert seen == turns[0], f"tab {c} saw another order"
            own = [r for r in seen if r.startswith(f"c{c}-")]
            assert own == [f"c{c}-{k}" for k in range(COMMANDS // CLIENTS)]

        async def still_answers() -> dict:
            async with websockets.connect(ws_url) as ws:
                await ws.send(json.dumps({"type": "hello", "ref": "after"}))
                while True:
                    m = json.loads(await asyncio.wait_for(ws.recv(), WAIT))
                    if m.get("ref") == "after":
                        return m
        assert (asyncio.run(still_answers()))["state"]["ready"]
        transcript = live.service.state.snapshot()["transcript"]
        assert sum(1 for line in transcript if line["who"] == "you") == COMMANDS
    lat = sorted(latencies)
    figures = {"clients": CLIENTS, "commands": COMMANDS, "wall_s": round(wall, 2),
               "latency_ms_median": round(statistics.median(lat), 1),
               "latency_ms_p90": round(lat[int(0.9 * (len(lat) - 1))], 1), "latency_ms_max": round(lat[-1], 1),
               "commands_per_s": round(COMMANDS / wall, 1),
               "turn_ms_median": round(statistics.median(service_ms), 1),     # the session's own time per turn
               "turn_ms_p90": round(sorted(service_ms)[int(0.9 * (len(service_ms) - 1))], 1)}
    out = REPO_ROOT / "out" / "web"
    out.mkdir(parents=True, exist_ok=True)
    (out / "load.json").write_text(json.dumps(figures, indent=1))
    print("load figures:", figures)
