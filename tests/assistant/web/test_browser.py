"""A real headless browser (Debian's chromium + chromium-driver, through selenium) on the served page.

On the Fig. 11 scene it types "pick up the red object" and sees the reply and the chosen object
marked in the Kinect view and the map; on the two-red-blocks scene it hovers a clarification
button (its candidate is marked) and clicks it; then it records chromium's fake microphone (a test
tone) with the mic button and sees the recogniser's answer to the page's WAV. Screenshots go to
out/web/screenshots/ (``SCREENSHOTS=docs/screenshots`` refreshes the committed ones the README
links); the first-paint time and the phases' durations go to out/web/browser.json.
"""
from __future__ import annotations

import json
import os
import shutil
import time
from pathlib import Path

import pytest
from web_helpers import FIGURE11, TWO_RED, LiveServer

from robot.config import REPO_ROOT

pytestmark = pytest.mark.slow
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
DRIVER = shutil.which("chromedriver")
OUT = REPO_ROOT / "out" / "web"
# the committed copies in docs/screenshots are refreshed with SCREENSHOTS=docs/screenshots (a test
# run leaves tracked files alone otherwise)
SHOTS = REPO_ROOT / os.environ.get("SCREENSHOTS", "out/web/screenshots")
WAIT = 90.0


@pytest.fixture(scope="module")
def browser():
    if CHROMIUM is None or DRIVER is None:
        pytest.skip("chromium and chromium-driver are not installed (make test installs them with apt-get as root)")
    pytest.importorskip("selenium", reason="selenium is in the [test] extra (make test installs it)")
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for arg in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--disable-gpu",
                "--window-size=1400,1150", "--disable-extensions",
                "--use-fake-device-for-media-stream", "--use-fake-ui-for-media-stream"):   # a test tone as the mic
        options.add_argument(arg)
    driver = webdriver.Chrome(service=Service(DRIVER), options=options)
    yield driver
    driver.quit()


def wait_for(driver, script: str, timeout: float = WAIT):
    """Poll a JavaScript expression until it is truthy; returns its value."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = driver.execute_script(f"return ({script});")
        if value:
            return value
        time.sleep(0.1)
    raise AssertionError(f"timed out after {timeout:.0f} s waiting for: {script}")


def last_robot_line(driver) -> str:
    return driver.execute_script(
        "const l = document.querySelectorAll('#transcript li.robot'); return l.length ? l[l.length-1].textContent : '';")


def test_the_page_in_a_real_browser(browser, tmp_path):
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys

    SHOTS.mkdir(parents=True, exist_ok=True)
    OUT.mkdir(parents=True, exist_ok=True)
    d = browser
    t0 = time.perf_counter()
    with LiveServer(FIGURE11, tmp_path, scenes_dir=TWO_RED.parent, warm_speech=True) as live:
        started_s = time.perf_counter() - t0
        t0 = time.perf_counter()
        d.get(live.url)
        wait_for(d, "document.body.dataset.ready === 'true' && window.robotView.firstView !== null"
                    " && document.querySelectorAll('#kinect-svg g.segment').length >= 4")
        loaded_s = time.perf_counter() - t0
        paint = d.execute_script(
            "const p = performance.getEntriesByName('first-contentful-paint')[0];"
            "return {fcp: p ? p.startTime : null, view: window.robotView.firstView};")

        phases = {"server_start": round(started_s, 2), "page_ready": round(loaded_s, 2)}
        t = time.perf_counter()
        box = d.find_element(By.ID, "say")
        box.send_keys("pick up the red object", Keys.ENTER)
        wait_for(d, "[...document.querySelectorAll('#transcript li.robot')].some("
                    "l => l.textContent.includes('picked up the red object'))")
        wait_for(d, "document.body.dataset.busy === 'false'")
        assert "OK, I picked up the red object." in last_robot_line(d)
        chosen = d.execute_script("return [...document.querySelectorAll('g.segment.chosen')].map("
                                  "g => g.closest('svg').id + ':' + g.dataset.segment);")
        assert {c.split(":")[0] for c in chosen} == {"kinect-svg", "map"}, chosen
        chosen_id = d.execute_script("return document.querySelector('#kinect-svg g.segment.chosen').dataset.id;")
        assert chosen_id == "o1"                              # the top red block of the stack
        assert d.find_elements(By.CSS_SELECTOR, "#grounding .candidates li.best")
        d.find_element(By.CSS_SELECTOR, "#annotation summary").click()
        assert d.find_element(By.CSS_SELECTOR, "#annotation code").text
        assert d.execute_script("return document.getElementById('live-img').src.startsWith('data:image/jpeg');")
        d.save_screenshot(str(SHOTS / "figure11_pick.png"))
        phases["figure11_pick"], t = round(time.perf_counter() - t, 2), time.perf_counter()

        picker = d.find_element(By.ID, "scene-picker")
        picker.find_element(By.CSS_SELECTOR, f"option[value='{TWO_RED.name}']").click()
        seq = d.execute_script("return window.robotView.perception.seq;")
        d.find_element(By.ID, "scene-load").click()
        wait_for(d, f"window.robotView.perception.seq > {seq} && document.body.dataset.busy === 'false'")
        d.find_element(By.ID, "say").send_keys("pick up the red block", Keys.ENTER)
        wait_for(d, "document.querySelectorAll('#question-buttons button.answer').length === 2")
        buttons = d.find_elements(By.CSS_SELECTOR, "#question-buttons button.answer")
        right = next(b for b in buttons if "right" in b.text)
        ActionChains(d).move_to_element(right).perform()
        seg = right.get_attribute("data-segment")
        wait_for(d, f"document.querySelector('#kinect-svg g.segment.hovered')?.dataset.segment === '{seg}'", 10)
        d.save_screenshot(str(SHOTS / "two_red_question.png"))
        right.click()
        wait_for(d, "[...document.querySelectorAll('#transcript li.robot')].some("
                    "l => l.textContent.includes('picked up the red block'))")
        wait_for(d, "document.body.dataset.busy === 'false'")
        assert live.service.session.holding() == "r2"
        assert d.find_element(By.ID, "question").get_attribute("hidden") is not None
        d.save_screenshot(str(SHOTS / "two_red_answered.png"))
        phases["two_red_question_and_click"], t = round(time.perf_counter() - t, 2), time.perf_counter()

        mic = d.find_element(By.ID, "mic")                 # record ~1.5 s of the fake microphone
        mic.click()
        wait_for(d, "document.getElementById('mic').classList.contains('recording')", 10)
        time.sleep(1.5)
        mic.click()
        wait_for(d, "!document.getElementById('heard').hidden")      # the recogniser answered the WAV
        errors = d.execute_script("return [...document.querySelectorAll('#transcript li.error')].map(l => l.textContent);")
        assert not errors, errors
        phases["microphone"] = round(time.perf_counter() - t, 2)
    figures = {"first_contentful_paint_ms": paint["fcp"], "first_view_ms": paint["view"], "phases_s": phases}
    (OUT / "browser.json").write_text(json.dumps(figures, indent=1))
    print("browser figures:", figures)
    # the page drew its first view (its own timestamp); how fast is the benchmark's business, not a
    # test's (shared machines): chromium's paint-timing entry is absent on some loaded headless runs
    assert paint["view"] is not None and paint["view"] > 0
    for name in ("figure11_pick.png", "two_red_question.png", "two_red_answered.png"):
        assert (SHOTS / name).stat().st_size > 10_000
