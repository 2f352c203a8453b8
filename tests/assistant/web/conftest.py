"""Fixtures of the web tests: a served real Session (FastAPI's TestClient)."""
from __future__ import annotations

import pytest
from web_helpers import TWO_RED, make_service


@pytest.fixture(scope="module")
def served(tmp_path_factory):
    """(TestClient, service) on the two-red-blocks scene, one session for the module."""
    from fastapi.testclient import TestClient

    from assistant.web.app import create_app

    tmp = tmp_path_factory.mktemp("serve")
    service = make_service(TWO_RED, tmp, record=tmp / "record.jsonl")
    with TestClient(create_app(service)) as client:
        yield client, service
