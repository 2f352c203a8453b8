"""The page's static files ship as package data (an installed wheel serves the same page)."""
from __future__ import annotations

import fnmatch
import tomllib

from assistant.web.app import STATIC
from robot.config import REPO_ROOT


def test_every_static_file_is_package_data():
    data = tomllib.loads((REPO_ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["package-data"]
    patterns = data.get("assistant", [])
    files = sorted(p.relative_to(STATIC.parent.parent).as_posix() for p in STATIC.iterdir() if p.is_file())
    assert {"web/static/index.html", "web/static/app.js", "web/static/style.css"} <= set(files)
    missing = [f for f in files if not any(fnmatch.fnmatch(f, pat) for pat in patterns)]
    assert not missing, f"add these to [tool.setuptools.package-data] assistant in pyproject.toml: {missing}"


def test_the_page_loads_only_its_own_files():
    html = (STATIC / "index.html").read_text()
    assert 'src="/static/app.js"' in html and 'href="/static/style.css"' in html
    assert "http://" not in html and "https://" not in html          # nothing fetched from elsewhere
