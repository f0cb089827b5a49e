"""The page of `bt-action serve` and `bt-action view` in a real headless Chromium (Debian's chromium and
chromium-driver, driven by Selenium): send a message, see the reply, the nodes coloured, step back on the
timeline, inspect a node, open a saved transcript. BT_ACTION_SCREENSHOT=FILE saves the page as a PNG."""

import os
import shutil
import subprocess
import sys
import time

import pytest

pytest.importorskip("starlette", reason="the serve extra is not installed (pip install -e '.[serve]')")
webdriver = pytest.importorskip("selenium.webdriver", reason="selenium is not installed (pip install -e '.[serve]')")

from benchmarks.scripted_server import ROOT, Server, follow_up, free_port  # noqa: E402

from engine.llm.scripted import ScriptedLLM  # noqa: E402
from engine.runtime.session import Session  # noqa: E402

CHROMIUM = next(filter(None, map(shutil.which, ("chromium", "chromium-browser", "google-chrome"))), None)
DRIVER = shutil.which("chromedriver")
pytestmark = pytest.mark.skipif(not (CHROMIUM and DRIVER), reason="no headless browser: install Debian's chromium "
                                                                   "and chromium-driver (./setup.sh does, as root)")
WAIT = 20


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    from selenium.webdriver.chrome.service import Service

    os.environ.setdefault("SE_AVOID_STATS", "true")
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--disable-dev-shm-usage", "--window-size=1600,900",
                 f"--user-data-dir={tmp_path_factory.mktemp('chromium-profile')}"):
        options.add_argument(flag)
    driver = webdriver.Chrome(options=options, service=Service(executable_path=DRIVER))
    driver.set_page_load_timeout(WAIT)
    yield driver
    driver.quit()


def wait(driver, condition, message):
    from selenium.webdriver.support.ui import WebDriverWait

    return WebDriverWait(driver, WAIT).until(lambda d: condition(d), message)


def css(driver, selector):
    return driver.find_elements("css selector", selector)


def text_of(driver, element_id):
    return driver.find_element("id", element_id).text


def send(driver, text, replies):
    box = driver.find_element("id", "text")
    box.send_keys(text)
    driver.find_element("id", "send").click()
    wait(driver, lambda d: len(css(d, "#chat li.robot")) >= replies, f"no reply to {text!r}")
    return css(driver, "#chat li.robot")[-1].text


def test_chat_colours_the_tree_and_steps_back_through_ticks(browser, tmp_path):
    with Server(tmp_path / "state") as server:
        browser.get(server.url + "/")
        wait(browser, lambda d: "tree bt_action" in text_of(d, "about"), "the page did not load its info")
        wait(browser, lambda d: css(d, "#diagram svg g.node"), "no diagram")
        assert css(browser, "#chat li.robot")[0].text.startswith("Hello! I am Gregory")

        reply = send(browser, "I'm hungry", 2)
        assert reply.startswith("You said 'I'm hungry'. Which dish would you like?")
        assert "ambiguous" in reply
        wait(browser, lambda d: "(1 / 1)" in text_of(d, "tick-label"), "the tick is not on the timeline")
        is_ambiguous = '#diagram g.node[data-path="understand_instruction/ambiguous/is_ambiguous"]'
        assert "st-success" in css(browser, is_ambiguous)[0].get_attribute("class")
        assert css(browser, "#diagram g.node.st-running"), "await_user waits: RUNNING"
        assert css(browser, "#diagram g.node.st-failure"), "the proposal branch failed first"
        assert css(browser, "#diagram g.edge.on-path"), "the path of the tick is highlighted"

        send(browser, "something sweet", 3)
        wait(browser, lambda d: "(2 / 2)" in text_of(d, "tick-label"), "the second tick is not on the timeline")
        assert "turn 2" in text_of(browser, "tick-label")
        browser.find_element("id", "prev").click()
        assert "turn 1 · tick 0 (1 / 2)" in text_of(browser, "tick-label")
        assert css(browser, "#chat li.current")[0].text.startswith("I'm hungry")

        css(browser, is_ambiguous)[0].click()
        node = text_of(browser, "node")
        assert "llm_check" in node and "SUCCESS" in node and "P(yes)" in node and "threshold source" in node
        assert "Prompt 'ambiguity' as rendered" in node and "I'm hungry" in node and "something sweet" not in node
        assert "reply" in text_of(browser, "blackboard")
        if os.environ.get("BT_ACTION_SCREENSHOT"):
            browser.save_screenshot(os.environ["BT_ACTION_SCREENSHOT"])

        browser.refresh()  # the same session comes back from the server, ticks and all
        wait(browser, lambda d: "(2 / 2)" in text_of(d, "tick-label"), "the session did not come back")
        assert len(css(browser, "#chat li.user")) == 2


def test_a_saved_transcript_opens_read_only(browser, tmp_path):
    transcript = tmp_path / "chat.jsonl"
    with Session("bt_action", "kitchen", ScriptedLLM({"*is_ambiguous": "yes", "*follow_up*": follow_up},
                                                     default="no"), transcript=transcript) as session:
        session.send("recorded elsewhere")
        session.send("and once more")
    port = free_port()
    log = (tmp_path / "view.log").open("wb")
    view = subprocess.Popen([sys.executable, "-m", "engine", "view", str(transcript), "--port", str(port)],
                            cwd=ROOT, stdout=log, stderr=subprocess.STDOUT)
    try:
        deadline = time.monotonic() + WAIT
        while True:
            assert view.poll() is None, (tmp_path / "view.log").read_text()
            try:
                browser.get(f"http://127.0.0.1:{port}/")
                break
            except Exception:
                assert time.monotonic() < deadline, "bt-action view did not start"
                time.sleep(0.3)
        wait(browser, lambda d: "read-only" in text_of(d, "mode"), "not in view mode")
        wait(browser, lambda d: "(2 / 2)" in text_of(d, "tick-label"), "the transcript's ticks are not shown")
        assert [li.text for li in css(browser, "#chat li.user")] == ["recorded elsewhere", "and once more"]
        assert not browser.find_element("id", "say").is_displayed(), "read-only: no message box"
        browser.find_element("id", "first").click()
        assert "turn 1" in text_of(browser, "tick-label") and css(browser, "#diagram g.node.st-running")
    finally:
        view.terminate()
        view.wait(15)
        log.close()
