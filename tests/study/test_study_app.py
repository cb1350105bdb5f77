"""The web app on a real uvicorn server: tokens, Origin, JSON errors, clips, the results side."""

from __future__ import annotations

import csv
import io

import httpx
import pytest


@pytest.fixture
def app(study, serve):
    server = serve(study)
    with httpx.Client(base_url=server.base_url, timeout=20) as client:
        yield server, client


def api(server) -> str:
    return f"/s/{server.participant_token}/api"


def test_wrong_tokens_get_404_json(app):
    server, http = app
    for path in (
        "/s/wrong-token/",
        "/s/wrong-token/api/study",
        f"/s/{server.results_token}/api/study",  # the results token is no participant token
        "/r/wrong-token/",
        f"/r/{server.participant_token}/responses.csv",  # nor the other way round
    ):
        r = http.get(path)
        assert r.status_code == 404, path
        assert "unknown" in r.json()["error"]
    r = http.post("/s/wrong-token/api/participants", json={})
    assert r.status_code == 404 and "error" in r.json()
    assert server.store.progress()["participants"] == 0


def test_participant_page_and_texts(app, study):
    server, http = app
    page = http.get(f"/s/{server.participant_token}/")
    assert page.status_code == 200 and "<video" in page.text
    assert "default-src 'self'" in page.headers["content-security-policy"]
    texts = http.get(f"{api(server)}/study").json()
    assert texts["consent"] == study.consent and texts["trials"] == 8 and texts["practice"] == 1
    redirect = http.get(f"/s/{server.participant_token}?PROLIFIC_PID=abc")
    assert redirect.status_code == 307
    assert redirect.headers["location"].endswith(f"/s/{server.participant_token}/?PROLIFIC_PID=abc")


def test_the_client_sees_no_goal(app):
    server, http = app
    state = http.post(f"{api(server)}/participants", json={}).json()
    text = str(state)
    assert "goal" not in text and "distractor" not in text and "condition" not in text
    assert {o["letter"] for o in state["clip"]["objects"]} == {"A", "B"}
    video = http.get(f"/s/{server.participant_token}/{state['clip']['video']}")
    assert video.status_code == 200 and video.headers["content-type"] == "video/mp4"
    assert video.content[4:8] == b"ftyp"  # an MP4
    ranged = http.get(
        f"/s/{server.participant_token}/{state['clip']['video']}", headers={"Range": "bytes=0-99"}
    )
    assert ranged.status_code == 206 and len(ranged.content) == 100
    assert http.get(f"/s/{server.participant_token}/clips/../study.json").status_code == 404
    assert http.get(f"/s/{server.participant_token}/clips/nothing.mp4").status_code == 404


def test_foreign_origin_and_non_json_are_refused(app):
    server, http = app
    url = f"{api(server)}/participants"
    r = http.post(url, json={}, headers={"Origin": "http://evil.example"})
    assert r.status_code == 403 and "another site" in r.json()["error"]
    r = http.post(url, json={}, headers={"Sec-Fetch-Site": "cross-site"})
    assert r.status_code == 403
    r = http.post(url, content=b"{}", headers={"Content-Type": "text/plain"})
    assert r.status_code == 415 and "JSON" in r.json()["error"]
    assert server.store.progress()["participants"] == 0
    # The page's own origin, and no Origin at all (a script), are accepted.
    own = http.post(url, json={}, headers={"Origin": server.base_url})
    assert own.status_code == 200
    state = own.json()
    r = http.post(
        f"{api(server)}/participants/{state['participant']}/answers",
        json={"clip": state["clip"]["id"], "t_pause": 1.0, "letter": "A"},
        headers={"Origin": "http://127.0.0.1:1"},  # another port is another origin
    )
    assert r.status_code == 403
    assert server.store.progress()["answers"] == 0


def test_prolific_ids_that_are_not_ids_are_refused_on_arrival(app):
    server, http = app
    url = f"{api(server)}/participants"
    for bad in ('=HYPERLINK("http://evil.example","x")', "<b>x</b>", "a b", "x" * 65):
        r = http.post(url, json={"prolific_pid": bad})
        assert r.status_code == 422, bad
    assert server.store.progress()["participants"] == 0
    ok = http.post(
        url, json={"prolific_pid": "5f1a2b3c4d5e6f7a8b9c0d1e", "prolific_study_id": "S1"}
    )
    assert ok.status_code == 200


def test_bad_answers_get_4xx_json_and_change_nothing(app):
    server, http = app
    state = http.post(f"{api(server)}/participants", json={}).json()
    pid, clip = state["participant"], state["clip"]
    answers = f"{api(server)}/participants/{pid}/answers"
    unstarted = http.post(answers, json={"clip": clip["id"], "t_pause": 1.0, "letter": "A"})
    assert unstarted.status_code == 409 and "never started" in unstarted.json()["error"]
    started = http.post(f"{api(server)}/participants/{pid}/start", json={"clip": clip["id"]})
    assert started.status_code == 200 and started.json()["clip"]["started"]
    bad = [
        ({"clip": clip["id"], "t_pause": clip["duration"] + 5, "letter": "A"}, 422),
        ({"clip": clip["id"], "t_pause": "soon", "letter": "A"}, 422),
        ({"clip": clip["id"], "letter": "A"}, 422),  # t_pause missing
        ({"clip": clip["id"], "t_pause": 1.0, "letter": "A", "extra": 1}, 422),
        ({"clip": "0" * 12, "t_pause": 1.0, "letter": "A"}, 409),
    ]
    for body, status in bad:
        r = http.post(answers, json=body)
        assert r.status_code == status, (body, r.text)
        assert isinstance(r.json()["error"], str)
    r = http.post(
        answers,
        content=b'{"clip": "x", "t_pause": NaN}',
        headers={"Content-Type": "application/json"},
    )
    assert r.status_code == 422
    assert http.get(f"{api(server)}/participants/nobody").status_code == 404
    assert server.store.progress()["answers"] == 0
    ok = http.post(answers, json={"clip": clip["id"], "t_pause": 1.0, "letter": "A"})
    assert ok.status_code == 200 and ok.json()["position"] == 1
    again = http.post(answers, json={"clip": clip["id"], "t_pause": 1.0, "letter": "A"})
    assert again.status_code == 409 and "answered already" in again.json()["error"]
    assert server.store.progress()["answers"] == 1


def test_results_side(app):
    server, http = app
    state = http.post(f"{api(server)}/participants", json={}).json()
    pid = state["participant"]
    while not state["done"]:
        clip = state["clip"]["id"]
        http.post(f"{api(server)}/participants/{pid}/start", json={"clip": clip})
        state = http.post(  # a pause within the server's tolerance of its start
            f"{api(server)}/participants/{pid}/answers",
            json={"clip": clip, "t_pause": 0.05, "letter": "B"},
        ).json()
    page = http.get(f"/r/{server.results_token}/")
    assert page.status_code == 200 and "People" in page.text
    # The counts as a table, not raw JSON.
    assert "<tr><th>finished the study</th><td>1</td></tr>" in page.text
    assert "{&quot;" not in page.text and '{"participants"' not in page.text
    rows = list(
        csv.DictReader(io.StringIO(http.get(f"/r/{server.results_token}/responses.csv").text))
    )
    assert len(rows) == 9 and {r["participant"] for r in rows} == {pid}
    summary = http.get(f"/r/{server.results_token}/summary.json").json()
    assert summary["progress"]["completed"] == 1
    assert summary["results"]["people"]["answers"] == 8 and summary["results"]["simulated"] is None
