"""Who may talk to the server: loopback by default, a token otherwise, same-origin WebSockets only."""
from __future__ import annotations

import hmac
import ipaddress
import secrets
from dataclasses import dataclass
from urllib.parse import urlsplit

LOOPBACK_NAMES = {"localhost", "localhost.localdomain", "ip6-localhost"}


def is_loopback(host: str) -> bool:
    """``127.0.0.1``, ``::1``, ``localhost``: only this machine can connect."""
    h = host.strip("[]").lower()
    if h in LOOPBACK_NAMES:
        return True
    try:
        return ipaddress.ip_address(h).is_loopback
    except ValueError:
        return False


@dataclass(frozen=True)
class Guard:
    """The server's access rules. ``token`` None: no token needed (a loopback host)."""

    token: str | None = None

    @classmethod
    def for_host(cls, host: str) -> "Guard":
        """A loopback host needs no token; any other gets a fresh random one (printed by `serve`)."""
        return cls(None if is_loopback(host) else secrets.token_urlsafe(18))

    def token_ok(self, given: str | None) -> bool:
        if self.token is None:
            return True
        return given is not None and hmac.compare_digest(given.encode(), self.token.encode())

    @staticmethod
    def origin_ok(origin: str | None, host_header: str | None) -> bool:
        """A browser's WebSocket must come from a page this server served (Origin host = Host).

        No Origin header (a non-browser client such as a script) is let through: the token
        (when needed) still guards it.
        """
        if origin is None:
            return True
        if not host_header:
            return False
        parts = urlsplit(origin)
        return parts.scheme in ("http", "https") and parts.netloc.lower() == host_header.lower()
