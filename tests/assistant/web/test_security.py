"""Who may connect (assistant/web/security.py)."""
from __future__ import annotations

import pytest

from assistant.web.security import Guard, is_loopback


@pytest.mark.parametrize("host, loop", [("127.0.0.1", True), ("localhost", True), ("::1", True), ("[::1]", True),
                                        ("127.0.0.2", True), ("0.0.0.0", False), ("192.168.1.5", False),
                                        ("example.org", False)])
def test_loopback(host, loop):
    assert is_loopback(host) is loop


def test_a_token_only_off_loopback():
    assert Guard.for_host("127.0.0.1").token is None
    g = Guard.for_host("0.0.0.0")
    assert g.token and len(g.token) >= 20
    assert g.token_ok(g.token) and not g.token_ok(None) and not g.token_ok(g.token + "x")
    assert Guard.for_host("0.0.0.0").token != g.token          # fresh per server


@pytest.mark.parametrize("origin, host, ok", [
    (None, "127.0.0.1:8765", True),
    ("http://127.0.0.1:8765", "127.0.0.1:8765", True),
    ("http://evil.example", "127.0.0.1:8765", False),
    ("http://127.0.0.1:9999", "127.0.0.1:8765", False),
    ("file://", "127.0.0.1:8765", False),
    ("null", "127.0.0.1:8765", False),
    ("http://127.0.0.1:8765", None, False),
])
def test_origin(origin, host, ok):
    assert Guard.origin_ok(origin, host) is ok
