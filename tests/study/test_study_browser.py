"""The participant page in a real headless Chromium, against a real uvicorn server on real SQLite
and PostgreSQL: a participant completes the study with the keyboard and the mouse; two get
different, counterbalanced orders; a reload resumes; a double submit is refused."""

from __future__ import annotations

import json
import socket
from typing import Any

import pytest
from playwright.sync_api import Page
from sqlalchemy import select

from legible_il.study.folder import STUDY_FILE, Study, load_study
from legible_il.study.order import balanced_latin_square
from legible_il.study.store import eq3_score
from legible_il.study.tables import Participant

TIMEOUT = 60_000  # ms: a page on a loaded two-core machine


def phase(page: Page, *wanted: str, timeout: float = TIMEOUT) -> str:
    """Wait for the page's trial phase to be one of ``wanted``; return it."""
    handle = page.wait_for_function(
        "(w) => { const p = document.getElementById('stage').dataset.phase;"
        " return w.includes(p) ? p : false; }",
        arg=list(wanted),
        timeout=timeout,
        polling=20,
    )
    return handle.json_value()


def shown_clip(page: Page) -> str:
    return page.locator("#stage").get_attribute("data-clip") or ""


def wait_new_clip(page: Page, previous: str) -> str:
    page.wait_for_function(
        "(prev) => { const s = document.getElementById('stage');"
        " return (s.dataset.phase === 'ready' && s.dataset.clip !== prev)"
        " || !document.getElementById('done').hidden; }",
        arg=previous,
        timeout=TIMEOUT,
        polling=20,
    )
    return "" if page.locator("#done").is_visible() else shown_clip(page)


def click_object(page: Page, study: Study, clip_id: str, obj: str) -> None:
    clip = study.clip(clip_id)
    assert clip is not None
    box = page.locator("#video").bounding_box()
    assert box is not None
    x0, y0, x1, y1 = clip.boxes[obj]
    page.mouse.click(
        box["x"] + (x0 + x1) / 2 * box["width"] / clip.width,
        box["y"] + (y0 + y1) / 2 * box["height"] / clip.height,
    )


def answer(page: Page, study: Study, obj: str, after: float = 0.3, key: bool = True) -> float:
    """Play the shown clip, pause it ``after`` s in, click ``obj``; the page's t_pause."""
    clip = shown_clip(page)
    if key:
        page.keyboard.press("Space")
    else:
        page.locator("#play").click()
    phase(page, "playing")
    page.wait_for_function(
        "(t) => document.getElementById('video').currentTime >= t", arg=after, timeout=TIMEOUT
    )
    if key:
        page.keyboard.press("Space")
    else:
        page.locator("#pause").click()
    phase(page, "choosing")
    t = page.evaluate("() => document.getElementById('video').currentTime")
    # The frame is frozen: the video does not go on while the participant chooses.
    page.wait_for_timeout(150)
    assert page.evaluate("() => document.getElementById('video').currentTime") == t
    click_object(page, study, clip, obj)
    return float(t)


def open_page(browser: Any, url: str) -> Page:
    # A context of its own: a participant's own browser profile (storage).
    page = browser.new_context(viewport={"width": 800, "height": 800}).new_page()
    page.set_default_timeout(TIMEOUT)
    page.goto(url)
    return page


def participants(server) -> list[tuple[str, int, list[str]]]:
    with server.store.engine.connect() as c:
        rows = c.execute(
            select(Participant.id, Participant.latin_row, Participant.order_json).order_by(
                Participant.number
            )
        ).all()
    return [(r[0], r[1], json.loads(r[2])) for r in rows]


@pytest.mark.parametrize("backend", ["sqlite", "postgresql"])
def test_a_participant_completes_the_study(backend, request, study, serve, browser):
    database = None if backend == "sqlite" else request.getfixturevalue("postgres_db")
    # The platform's completion link (here: a page of the same server).
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    data = json.loads((study.root / STUDY_FILE).read_text())
    data["completion_url"] = f"http://127.0.0.1:{port}/healthz?cc=DONE"
    (study.root / STUDY_FILE).write_text(json.dumps(data))
    study = load_study(study.root)
    server = serve(study, database=database, port=port)

    page = open_page(
        browser, server.participant_url + "?PROLIFIC_PID=pp1&STUDY_ID=st1&SESSION_ID=se1"
    )
    page.get_by_role("button", name="I agree").click()
    page.get_by_role("button", name="Begin").click()
    phase(page, "ready")
    assert page.locator("#progress").text_content() == "Practice video 1 of 1 (does not count)"
    expected: list[dict[str, Any]] = []
    clip = shown_clip(page)
    n = 0
    while clip:
        n += 1
        if n == 4:  # let this one end: "not sure"
            page.locator("#play").click()
            phase(page, "ended", timeout=TIMEOUT)
            assert page.locator("#notsure").is_visible()
            page.locator("#notsure").click()
            expected.append({"clip": clip, "t_pause": None, "guess": ""})
        else:
            obj = "goal" if n % 3 else "distractor"
            t = answer(page, study, obj, after=0.2 + 0.1 * (n % 4), key=n % 2 == 1)
            expected.append({"clip": clip, "t_pause": t, "guess": obj})
        clip = wait_new_clip(page, clip)
    assert page.locator("#done").is_visible()
    page.wait_for_url("**/healthz?cc=DONE", timeout=TIMEOUT)  # sent back to the platform

    rows = server.store.rows()
    assert [r["clip"] for r in rows] == [e["clip"] for e in expected]
    assert len(rows) == len(study.clips)
    for r, e in zip(rows, expected, strict=True):
        # t_pause is the video element's own currentTime at the press, exactly.
        assert r["t_pause"] == e["t_pause"] and r["guess"] == e["guess"]
        clip_info = study.clip(r["clip"])
        assert clip_info is not None
        assert r["score"] == pytest.approx(
            eq3_score(r["t_pause"], r["guess"] or None, clip_info.t_video)
        )
        assert not r["simulated"]
        assert (r["prolific_pid"], r["prolific_study_id"], r["prolific_session_id"]) == (
            "pp1",
            "st1",
            "se1",
        )
    assert rows[0]["practice"] and rows[0]["clip"] == study.practice[0].id


def test_two_participants_get_different_counterbalanced_orders(study, serve, browser):
    server = serve(study)
    pages = [open_page(browser, server.participant_url) for _ in range(2)]
    firsts = []
    for page in pages:  # one after the other: their Latin-square rows are 0 and 1
        page.get_by_role("button", name="I agree").click()
        page.get_by_role("button", name="Begin").click()
        phase(page, "ready")
        practice = shown_clip(page)
        answer(page, study, "goal")
        firsts.append(wait_new_clip(page, practice))
    (id0, row0, order0), (id1, row1, order1) = participants(server)
    assert (row0, row1) == (0, 1) and id0 != id1
    assert order0 != order1 and sorted(order0) == sorted(order1)
    # The first trial each sees is the first of their order, of the condition their row puts first.
    keys = [c.key for c in study.conditions]
    square = balanced_latin_square(len(keys))
    for first, order, row in ((firsts[0], order0, row0), (firsts[1], order1, row1)):
        assert first == order[1]
        clip = study.clip(first)
        assert clip is not None and clip.condition == keys[square[row][0]]
    assert study.clip(firsts[0]).condition != study.clip(firsts[1]).condition  # type: ignore[union-attr]


def test_reload_resumes_and_a_clip_is_never_replayed(study, serve, browser):
    server = serve(study)
    page = open_page(browser, server.participant_url)
    page.get_by_role("button", name="I agree").click()
    page.get_by_role("button", name="Begin").click()
    phase(page, "ready")
    clip = shown_clip(page)
    for _ in range(2):
        answer(page, study, "goal")
        clip = wait_new_clip(page, clip)
    # Reload before the third clip plays: the page resumes at that clip.
    page.reload()
    phase(page, "ready")
    assert shown_clip(page) == clip
    assert page.locator("#progress").text_content() == "Video 2 of 8"
    # Reload while it plays: it is not shown again, and the next clip follows.
    page.locator("#play").click()
    phase(page, "playing")
    page.reload()
    after = wait_new_clip(page, clip)
    assert after and after != clip
    phase(page, "ready")  # and it says why this clip was skipped
    assert "is skipped: a video is shown only once" in (
        page.locator("#prompt").text_content() or ""
    )
    rows = server.store.rows()
    assert len(rows) == 3 and rows[-1]["clip"] == clip and rows[-1]["interrupted"]
    # A closed tab loses nothing: a new tab of the same browser profile resumes there.
    profile = page.context
    page.close()
    again = profile.new_page()
    again.goto(server.participant_url)
    phase(again, "ready")
    assert shown_clip(again) == after
    assert len(server.store.rows()) == 3
    assert server.store.progress()["participants"] == 1


def test_a_double_submit_is_refused(study, serve, browser):
    server = serve(study)
    page = open_page(browser, server.participant_url)
    page.get_by_role("button", name="I agree").click()
    page.get_by_role("button", name="Begin").click()
    phase(page, "ready")
    clip = shown_clip(page)
    answer(page, study, "goal")
    wait_new_clip(page, clip)
    # The same answer again, as a second click or a resent request would post it.
    reply = page.evaluate(
        """async (clip) => {
            const id = Object.entries(localStorage)
                .find(([k]) => k.startsWith('legible-il-study:'))[1];
            const r = await fetch(`api/participants/${id}/answers`, {method: 'POST',
                headers: {'Content-Type': 'application/json'},
                body: JSON.stringify({clip, t_pause: 0.1, letter: 'A'})});
            return [r.status, await r.json()];
        }""",
        clip,
    )
    assert reply[0] == 409 and "answered already" in reply[1]["error"]
    rows = server.store.rows()
    assert len(rows) == 1 and rows[0]["t_pause"] != 0.1
