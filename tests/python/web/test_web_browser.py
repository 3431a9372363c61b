"""The web page in a real browser: ``missionplan serve`` started as a user
starts it, driven in headless Chromium through Selenium (Debian's chromium
and chromium-driver; nothing is downloaded). Open a scenario, add a site by
clicking the map, type a mission with an error and see it underlined, fix
it, plan and check the cost shown is ``missionplan plan``'s, play the
simulation, save and re-open the file."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys

import pytest
from prop_support import EXAMPLES

pytest.importorskip(
    "starlette", reason="the web extra is not installed: pip install 'missionplan[web]'"
)
pytest.importorskip(
    "uvicorn", reason="the web extra is not installed: pip install 'missionplan[web]'"
)
selenium = pytest.importorskip("selenium", reason="selenium is not installed: pip install selenium")

from selenium import webdriver  # noqa: E402
from selenium.common.exceptions import TimeoutException, WebDriverException  # noqa: E402
from selenium.webdriver.chrome.service import Service  # noqa: E402
from selenium.webdriver.common.action_chains import ActionChains  # noqa: E402
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.common.keys import Keys  # noqa: E402
from selenium.webdriver.support.ui import WebDriverWait  # noqa: E402

CHROMEDRIVER = "/usr/bin/chromedriver"
CHROMIUM = next(
    (p for p in ("/usr/lib/chromium/chromium", "/usr/bin/chromium") if os.path.exists(p)), None
)

pytestmark = pytest.mark.skipif(
    CHROMIUM is None or not os.path.exists(CHROMEDRIVER),
    reason="no headless browser: apt-get install chromium chromium-driver (scripts/dev.sh does)",
)


@pytest.fixture
def served(tmp_path):
    """``missionplan serve office.mission --port 0 --no-browser`` on a copy
    of the office example; yields (url, folder, env)."""
    root = tmp_path / "served"
    root.mkdir()
    shutil.copytree(EXAMPLES / "maps", root / "maps")
    shutil.copy(EXAMPLES / "office_mission9.mission", root / "office.mission")
    env = dict(os.environ, MISSIONPLAN_CACHE_DIR=str(tmp_path / "cache"), PYTHONUNBUFFERED="1")
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "missionplan",
            "serve",
            str(root / "office.mission"),
            "--port",
            "0",
            "--no-browser",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    line = proc.stdout.readline()
    m = re.search(r"at (http://\S+)", line)
    if not m:
        proc.kill()
        proc.communicate()
        pytest.fail(f"serve printed {line!r}; stderr: {proc.stderr.read()}")
    try:
        yield m.group(1), root, env
    finally:
        proc.send_signal(2)  # Ctrl-C
        try:
            _, err = proc.communicate(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.communicate()
            raise
        assert proc.returncode == 130 and "Traceback" not in err, err
        assert err.rstrip().endswith("missionplan: stopped"), err


@pytest.fixture
def browser():
    opts = webdriver.ChromeOptions()
    opts.binary_location = CHROMIUM
    for a in (
        "--headless=new",
        "--no-sandbox",
        "--disable-dev-shm-usage",
        "--disable-gpu",
        "--window-size=1400,900",
    ):
        opts.add_argument(a)
    try:
        driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=opts)
    except WebDriverException as e:
        pytest.skip(f"headless Chromium would not start: {e.msg}")
    driver.set_script_timeout(30)
    yield driver
    driver.quit()


def wait_for(driver, check, timeout=60, what="the page"):
    def cond(_):
        try:
            return check()
        except WebDriverException:
            return False

    try:
        return WebDriverWait(driver, timeout, poll_frequency=0.1).until(cond)
    except TimeoutException:
        shot = os.environ.get("MISSIONPLAN_WEB_SCREENSHOT")
        if shot:
            driver.save_screenshot(shot)
        problems = driver.find_element(By.ID, "problems").text
        pytest.fail(f"timed out waiting for {what}; problems shown: {problems!r}")


def labels(driver):
    """The site labels drawn on the map."""
    return driver.execute_script(
        "return [...document.querySelectorAll('.mp-site .label')].map((e) => e.textContent)"
    )


def click_map_at(driver, x, y):
    """Clicks the map at (x, y) metres."""
    px = driver.execute_script(
        "const p = map.latLngToContainerPoint(L.latLng(arguments[1], arguments[0]));"
        "const s = map.getSize(); return [p.x - s.x / 2, p.y - s.y / 2];",
        x,
        y,
    )
    el = driver.find_element(By.ID, "map")
    ActionChains(driver).move_to_element_with_offset(el, int(px[0]), int(px[1])).click().perform()


def type_mission(driver, text):
    cm = driver.find_element(By.CSS_SELECTOR, "#editor .CodeMirror")
    chain = (
        ActionChains(driver).click(cm).key_down(Keys.CONTROL).send_keys("a").key_up(Keys.CONTROL)
    )
    chain.send_keys(Keys.DELETE)
    for i, line in enumerate(text.split("\n")):
        if i:
            chain.send_keys(Keys.ENTER)
        chain.send_keys(line)
    chain.perform()


def editor_text(driver):
    return driver.execute_script("return cm.getValue()")


def test_open_edit_plan_simulate_save_reopen(served, browser):
    url, root, env = served
    d = browser
    d.get(url)
    wait_for(
        d,
        lambda: d.find_element(By.TAG_NAME, "body").get_attribute("data-ready") == "yes",
        what="the scenario to load",
    )
    # the map is in metres: the office map's image spans 0..40 x 0..26
    b = d.execute_script(
        "const b = layers.image.getBounds(); return [b.getWest(), b.getSouth(), b.getEast(), b.getNorth()]"
    )
    assert b == pytest.approx([0, 0, 40, 26])
    before = labels(d)
    assert "R1" in before and "H" in before

    # add a site by clicking the map (in the west corridor)
    d.find_element(By.CSS_SELECTOR, "#tools [data-mode=site]").click()
    click_map_at(d, 6.0, 12.25)
    wait_for(d, lambda: len(labels(d)) == len(before) + 1, what="the new site")
    (new,) = set(labels(d)) - set(before)
    d.find_element(By.CSS_SELECTOR, "#tools [data-mode=select]").click()
    site = next(s for s in d.execute_script("return S.view.scenario.sites") if s["name"] == new)
    assert site["x"] == pytest.approx(6.0, abs=0.2) and site["y"] == pytest.approx(12.25, abs=0.2)
    assert d.execute_script("return S.view.points") == {}

    # a mission with an error: underlined at the unknown site, with the message
    type_mission(d, "atleast(2, A1, A2, A3) & (R1 | R2)\nC & Q7\nH")

    def q7_mark():  # (while typing, other errors come and go)
        marks = d.find_elements(By.CSS_SELECTOR, ".cm-mp-error")
        return next((m for m in marks if m.text == "Q7"), None)

    mark = wait_for(d, q7_mark, what="the underline at Q7")
    assert "unknown site 'Q7'" in mark.get_attribute("title")
    assert "underline" in mark.value_of_css_property("text-decoration-line")
    assert "unknown site 'Q7'" in d.find_element(By.ID, "mission-errors").text
    assert d.find_element(By.ID, "plan").get_property("disabled")

    # fixed: the underline goes, the tasks are listed
    mission = f"atleast(2, A1, A2, A3) & (R1 | R2)\nC & {new}\nH"
    type_mission(d, mission)
    compiled = f"atleast(2, A1, A2, A3) & (R1 | R2) ; C & {new} ; H"
    wait_for(
        d,
        lambda: (
            d.execute_script("return S.view.scenario && S.view.scenario.mission") == compiled
            and not d.find_elements(By.CSS_SELECTOR, ".cm-mp-error")
        ),
        what="the fix",
    )
    assert len(d.find_elements(By.CSS_SELECTOR, "#tasks li")) == 4  # three tasks, and L avoided
    assert new in d.find_element(By.ID, "tasks").text

    # plan with the GA, seed 1
    d.find_element(By.CSS_SELECTOR, "#solver option[value=ga]").click()
    seed = d.find_element(By.ID, "seed")
    seed.clear()
    seed.send_keys("1")
    d.find_element(By.ID, "plan").click()
    total = wait_for(d, lambda: d.find_element(By.ID, "plan-total"), what="the plan")
    shown = float(total.get_attribute("data-cost"))
    n_visits = len(d.find_elements(By.CSS_SELECTOR, ".mp-order:not(.previous)"))
    assert n_visits == len(d.execute_script("return S.plan.visits")) >= 4

    # save, and plan the saved file on the command line: same cost
    path = d.find_element(By.ID, "save-path")
    path.clear()
    path.send_keys("edited.mission")
    d.find_element(By.ID, "save").click()
    wait_for(
        d,
        lambda: "saved edited.mission" in d.find_element(By.ID, "save-status").text,
        what="the save",
    )
    saved = (root / "edited.mission").read_text()
    original = (root / "office.mission").read_text()
    assert f"site {new}:" in saved and f"C & {new}" in saved
    assert saved.count("#") == original.count("#")  # the comments are kept
    out = subprocess.run(
        [
            sys.executable,
            "-m",
            "missionplan",
            "plan",
            str(root / "edited.mission"),
            "--json",
            "--solver",
            "ga",
            "--seed",
            "1",
        ],
        capture_output=True,
        text=True,
        env=env,
        timeout=300,
        check=False,
    )
    assert out.returncode == 0, out.stderr
    assert shown == pytest.approx(json.loads(out.stdout)["cost"], rel=1e-12)

    # plan again with another seed: both costs shown, the previous one dashed
    seed.clear()
    seed.send_keys("2")
    d.find_element(By.ID, "plan").click()
    wait_for(
        d,
        lambda: "previous plan" in d.find_element(By.ID, "plan-compare").text,
        what="the comparison",
    )
    assert d.execute_script("return layers.previous.getLayers().length") > 0

    # simulate and play the run
    people = d.find_element(By.ID, "people")
    people.clear()
    people.send_keys("3")
    d.find_element(By.ID, "simulate").click()
    wait_for(d, lambda: d.find_element(By.ID, "player").is_displayed(), timeout=240, what="the run")
    assert "success" in d.find_element(By.ID, "metrics").text.lower()
    d.execute_script("document.getElementById('speed').value = '64'")
    d.find_element(By.ID, "play").click()
    wait_for(
        d,
        lambda: d.find_element(By.TAG_NAME, "body").get_attribute("data-played") == "yes",
        timeout=120,
        what="the playback to end",
    )
    assert (
        d.execute_script("return layers.sim.getLayers().length") >= 4
    )  # cone, robot, heading, trail
    frames = d.execute_script("return S.run.frames.t.length")
    assert int(d.find_element(By.ID, "frame").get_attribute("value")) == frames - 1

    # re-open the saved file
    d.find_element(By.CSS_SELECTOR, "#file-picker option[value='edited.mission']").click()
    d.find_element(By.ID, "open-file").click()
    wait_for(
        d,
        lambda: (
            d.execute_script("return S.path") == "edited.mission"
            and d.find_element(By.TAG_NAME, "body").get_attribute("data-ready") == "yes"
        ),
        what="the saved file",
    )
    assert new in labels(d)
    assert editor_text(d) == mission


def test_a_site_dragged_into_a_wall_is_flagged_with_plans_words(served, browser):
    url, root, env = served
    d = browser
    d.get(url)
    wait_for(
        d,
        lambda: d.find_element(By.TAG_NAME, "body").get_attribute("data-ready") == "yes",
        what="the scenario to load",
    )
    marker = next(
        m
        for m in d.find_elements(By.CSS_SELECTOR, ".mp-site")
        if m.find_element(By.CLASS_NAME, "label").text == "A2"
    )
    # A2 is at (24, 8.6); the corridor's south wall is along y = 11 there (make_office.py)
    target = d.execute_script(
        "const a = map.latLngToContainerPoint(L.latLng(8.6, 24));"
        "const b = map.latLngToContainerPoint(L.latLng(11.0, 24)); return [b.x - a.x, b.y - a.y];"
    )
    ActionChains(d).click_and_hold(marker).move_by_offset(0, -5).move_by_offset(
        int(target[0]), int(target[1]) + 5
    ).release().perform()
    wait_for(d, lambda: "site A2 at" in d.find_element(By.ID, "problems").text, what="the check")
    text = d.find_element(By.ID, "problems").text
    assert re.search(
        r"site A2 at \([\d.]+, 1[01](\.\d+)?\) is (inside an obstacle|too close to an obstacle)",
        text,
    ), text
    assert d.find_element(By.ID, "plan").get_property("disabled")
    assert "bad" in d.execute_script(
        "return [...document.querySelectorAll('.mp-site')].find((e) => e.textContent === 'A2').className"
    )
    # plan says the same about the same position
    sc = d.execute_script("return S.text")
    (root / "moved.mission").write_text(sc)
    out = subprocess.run(
        [sys.executable, "-m", "missionplan", "plan", str(root / "moved.mission")],
        capture_output=True,
        text=True,
        env=env,
        timeout=300,
        check=False,
    )
    assert out.returncode == 2
    message = re.search(r"site A2 at .*", text).group(0)
    assert message in out.stderr


def test_from_an_uploaded_map_to_a_plan(served, browser):
    """Upload a map (YAML and image), place the start and two sites, type
    the mission, plan: the whole scenario made on the page."""
    url, root, _env = served
    d = browser
    d.get(url)
    wait_for(
        d,
        lambda: d.find_element(By.TAG_NAME, "body").get_attribute("data-ready") == "yes",
        what="the scenario to load",
    )
    upload = root.parent / "upload"
    upload.mkdir()
    shutil.copy(EXAMPLES / "maps" / "tb3_sandbox.pgm", upload / "sandbox.pgm")
    yaml = (
        (EXAMPLES / "maps" / "tb3_sandbox.yaml")
        .read_text()
        .replace("tb3_sandbox.pgm", "sandbox.pgm")
    )
    (upload / "sandbox.yaml").write_text(yaml)
    field = d.find_element(By.ID, "upload-map")
    d.execute_script("arguments[0].hidden = false", field)
    field.send_keys(f"{upload / 'sandbox.yaml'}\n{upload / 'sandbox.pgm'}")
    wait_for(
        d,
        lambda: (
            d.execute_script("return S.view && S.view.map && S.view.map.path") == "sandbox.yaml"
        ),
        what="the uploaded map",
    )
    assert (root / "sandbox.pgm").read_bytes() == (upload / "sandbox.pgm").read_bytes()
    sandbox = (EXAMPLES / "tb3_sandbox.mission").read_text()
    start = re.search(r"(?m)^start:\s*([-\d.]+)[ ,]+([-\d.]+)", sandbox)
    sites = re.findall(r"(?m)^site (\w+):\s*([-\d.]+)[ ,]+([-\d.]+)", sandbox)[:2]
    d.find_element(By.CSS_SELECTOR, "#tools [data-mode=start]").click()
    click_map_at(d, float(start.group(1)), float(start.group(2)))
    d.find_element(By.CSS_SELECTOR, "#tools [data-mode=site]").click()
    for _, x, y in sites:
        n = len(labels(d))
        click_map_at(d, float(x), float(y))
        wait_for(d, lambda n=n: len(labels(d)) == n + 1, what="a new site")
    assert labels(d) == ["S1", "S2"]
    type_mission(d, "S1\nS2")
    wait_for(
        d,
        lambda: (
            d.find_element(By.TAG_NAME, "body").get_attribute("data-ready") == "yes"
            and not d.find_element(By.ID, "plan").get_property("disabled")
        ),
        what="a plannable scenario",
    )
    d.find_element(By.ID, "plan").click()
    total = wait_for(d, lambda: d.find_element(By.ID, "plan-total"), what="the plan")
    assert float(total.get_attribute("data-cost")) > 0
    assert d.execute_script("return S.plan.plan") == ["S1", "S2"]


def test_rename_avoid_delete_and_draw_a_box(served, browser):
    url, _root, _env = served
    d = browser
    d.get(url)

    def ready():
        return d.find_element(By.TAG_NAME, "body").get_attribute("data-ready") == "yes"

    def text():
        return d.execute_script("return S.text")

    wait_for(d, ready, what="the scenario to load")

    def click_site(name):
        d.execute_script(
            "[...document.querySelectorAll('.mp-site')].find((e) => "
            "e.querySelector('.label').textContent === arguments[0]).querySelector('.dot').click()",
            name,
        )

    # rename A2 in the inspector: the mission follows
    click_site("A2")
    name = d.find_element(By.ID, "site-name")
    name.clear()
    name.send_keys("Desk")
    d.find_element(By.ID, "site-apply").click()
    wait_for(
        d, lambda: "Desk" in labels(d) and "A2" not in labels(d) and ready(), what="the rename"
    )
    assert "atleast(2, A1, Desk, A3)" in editor_text(d)
    assert "site Desk: 24 8.6" in text()

    # mark M1 avoided: it joins the avoid line (after L)
    click_site("M1")
    d.find_element(By.ID, "site-avoided").click()
    d.find_element(By.ID, "site-apply").click()
    wait_for(d, lambda: re.search(r"(?m)^avoid: L, M1", text()), what="the avoid line")
    assert "M1" in d.execute_script("return S.view.scenario.avoid")

    # delete S1
    click_site("S1")
    d.find_element(By.ID, "site-delete").click()
    wait_for(d, lambda: "S1" not in labels(d), what="the deletion")
    assert "site S1:" not in text()

    # draw a box (keep-out rectangle) across the west corridor
    d.find_element(By.CSS_SELECTOR, "#tools [data-mode=box]").click()
    click_map_at(d, 8.0, 11.5)
    click_map_at(d, 8.5, 13.0)
    wait_for(d, lambda: re.search(r"(?m)^box: ", text()), what="the box")
    (box,) = d.execute_script("return S.view.scenario.boxes")
    assert box == pytest.approx([8, 11.5, 8.5, 13], abs=0.1)
    assert d.execute_script("return layers.boxes.getLayers().length") == 1


def test_the_page_works_with_its_token_beyond_loopback(tmp_path, browser):
    """With --host beyond loopback the page, its scripts, map image and API
    calls all carry the token; without it the server answers 403."""
    root = tmp_path / "served"
    root.mkdir()
    shutil.copytree(EXAMPLES / "maps", root / "maps")
    shutil.copy(EXAMPLES / "office_mission9.mission", root / "office.mission")
    env = dict(os.environ, MISSIONPLAN_CACHE_DIR=str(tmp_path / "cache"))
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "missionplan",
            "serve",
            str(root / "office.mission"),
            "--host",
            "0.0.0.0",
            "--port",
            "0",
            "--no-browser",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    try:
        line = proc.stdout.readline()
        m = re.search(r"at http://[^:/]+:(\d+)/(\?\S*token=[\w-]+)", line)
        assert m, line
        d = browser
        d.get(f"http://127.0.0.1:{m.group(1)}/")
        assert "needs its token" in d.find_element(By.TAG_NAME, "body").text
        d.get(f"http://127.0.0.1:{m.group(1)}/{m.group(2)}")
        wait_for(
            d,
            lambda: d.find_element(By.TAG_NAME, "body").get_attribute("data-ready") == "yes",
            what="the scenario to load with the token",
        )
        js = "const i = document.querySelector('img.mp-map'); return i && i.complete && i.naturalWidth"
        wait_for(
            d, lambda: d.execute_script(js) == 800, what="the map image"
        )  # it came through too
    finally:
        proc.send_signal(2)
        proc.communicate(timeout=20)
