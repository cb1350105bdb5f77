"""The participant web app (FastAPI): the pages, the JSON API and the clips.

``/s/<participant token>/`` is the participant page and ``/r/<results token>/`` the results
page; each token is random and kept in the database, and a wrong one gets a 404. Every
state-changing request must be JSON and, when the browser says where it comes from
(``Origin``), come from this server's own address: a page elsewhere cannot answer for a
participant. Errors are JSON ``{"error": "..."}`` with a 4xx status, and change nothing.
"""

from __future__ import annotations

import csv
import io
import secrets
from collections.abc import Awaitable, Callable
from importlib import resources
from typing import Annotated, Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, HTMLResponse, JSONResponse, RedirectResponse, Response
from pydantic import BaseModel, ConfigDict, Field
from sqlalchemy.exc import OperationalError
from starlette.exceptions import HTTPException as StarletteHTTPException

from legible_il.study.analysis import analyse
from legible_il.study.export import COLUMNS
from legible_il.study.folder import Study
from legible_il.study.store import Store, StoreError

__all__ = ["make_app"]

STATE_CHANGING = {"POST", "PUT", "PATCH", "DELETE"}
PROLIFIC_ID = r"^[A-Za-z0-9]*$"
_CSP = (
    "default-src 'self'; media-src 'self' blob:; img-src 'self' data:; "
    "style-src 'self'; script-src 'self'; frame-ancestors 'none'; base-uri 'none'"
)


class NewParticipant(BaseModel):
    model_config = ConfigDict(extra="forbid")
    # Prolific's ids are 24 letters and digits; anything else (a formula, markup) is no id.
    prolific_pid: Annotated[str | None, Field(max_length=64, pattern=PROLIFIC_ID)] = None
    prolific_study_id: Annotated[str | None, Field(max_length=64, pattern=PROLIFIC_ID)] = None
    prolific_session_id: Annotated[str | None, Field(max_length=64, pattern=PROLIFIC_ID)] = None
    simulated: bool = False
    simulator: dict[str, Annotated[float, Field(allow_inf_nan=False)]] | None = None


class Started(BaseModel):
    model_config = ConfigDict(extra="forbid")
    clip: Annotated[str, Field(max_length=32)]


class AnswerIn(BaseModel):
    model_config = ConfigDict(extra="forbid")
    clip: Annotated[str, Field(max_length=32)]
    t_pause: Annotated[float | None, Field(allow_inf_nan=False)]
    """The video's currentTime at the press, s; null: the clip ended without a pause."""
    letter: Annotated[str | None, Field(max_length=4)] = None
    click: tuple[float, float] | None = None
    interrupted: bool = False


def _asset(name: str) -> bytes:
    return resources.files("legible_il.study").joinpath("web", name).read_bytes()


def _error(status: int, message: str) -> JSONResponse:
    return JSONResponse({"error": message}, status_code=status)


def make_app(
    study: Study,
    store: Store,
    participant_token: str,
    results_token: str,
    *,
    origins: tuple[str, ...] = (),
) -> FastAPI:
    """The app of ``study`` answering into ``store`` (connected).

    Args:
        origins: origins accepted besides the request's own host (a public URL behind a proxy).
    """
    app = FastAPI(title="legible-il study", docs_url=None, redoc_url=None, openapi_url=None)
    assets = {
        "study.js": ("text/javascript", _asset("study.js")),
        "study.css": ("text/css", _asset("study.css")),
    }
    page = _asset("participant.html").decode()
    extra_origins = {o.rstrip("/") for o in origins}

    @app.middleware("http")
    async def guard(
        request: Request, call_next: Callable[[Request], Awaitable[Response]]
    ) -> Response:
        if request.method in STATE_CHANGING:
            origin = request.headers.get("origin")
            own = f"{request.url.scheme}://{request.headers.get('host', '')}"
            if origin is not None and origin.rstrip("/") not in {own, *extra_origins}:
                return _error(403, f"requests from another site ({origin}) are refused")
            if request.headers.get("sec-fetch-site") == "cross-site":
                return _error(403, "requests from another site are refused")
            kind = request.headers.get("content-type", "").split(";")[0].strip().lower()
            if kind != "application/json":
                return _error(415, "send JSON (Content-Type: application/json)")
        response = await call_next(request)
        response.headers.setdefault("Content-Security-Policy", _CSP)
        response.headers.setdefault("X-Content-Type-Options", "nosniff")
        response.headers.setdefault("Referrer-Policy", "no-referrer")
        return response

    @app.exception_handler(StarletteHTTPException)
    async def http_error(_request: Request, exc: StarletteHTTPException) -> JSONResponse:
        return _error(exc.status_code, str(exc.detail))

    @app.exception_handler(RequestValidationError)
    async def invalid(_request: Request, exc: RequestValidationError) -> JSONResponse:
        first = exc.errors()[0] if exc.errors() else {}
        where = ".".join(str(p) for p in first.get("loc", ()) if p != "body")
        return _error(422, f"invalid request: {where or 'body'}: {first.get('msg', 'malformed')}")

    @app.exception_handler(StoreError)
    async def refused(_request: Request, exc: StoreError) -> JSONResponse:
        return _error(exc.status, exc.message)

    @app.exception_handler(OperationalError)
    async def database_down(_request: Request, _exc: OperationalError) -> JSONResponse:
        # Nothing was committed (the transaction rolled back); the page tries again.
        return _error(503, "the database is busy or unreachable; try again in a moment")

    def participant(token: str) -> None:
        if not secrets.compare_digest(token.encode(), participant_token.encode()):
            raise StarletteHTTPException(
                404, "unknown study link: check the address you were given"
            )

    def results(token: str) -> None:
        if not secrets.compare_digest(token.encode(), results_token.encode()):
            raise StarletteHTTPException(404, "unknown results link: check the address")

    @app.get("/healthz")
    def healthz() -> dict[str, bool]:
        return {"ok": True}

    @app.get("/favicon.ico")
    def favicon() -> Response:
        return Response(status_code=204)

    @app.get("/static/{name}")
    def static(name: str) -> Response:
        if name not in assets:
            raise StarletteHTTPException(404, f"no such file: {name}")
        kind, body = assets[name]
        return Response(body, media_type=kind, headers={"Cache-Control": "no-cache"})

    # -- the participant's side -------------------------------------------------------------

    @app.get("/s/{token}")
    def page_redirect(token: str, request: Request) -> RedirectResponse:
        participant(token)
        query = f"?{request.url.query}" if request.url.query else ""
        return RedirectResponse(f"/s/{token}/{query}", status_code=307)

    @app.get("/s/{token}/", response_class=HTMLResponse)
    def participant_page(token: str) -> HTMLResponse:
        participant(token)
        return HTMLResponse(
            page.replace("{{TITLE}}", _html(study.title)), headers={"Cache-Control": "no-store"}
        )

    @app.get("/s/{token}/api/study")
    def study_texts(token: str) -> dict[str, Any]:
        participant(token)
        return {
            "title": study.title,
            "consent": study.consent,
            "instructions": study.instructions,
            "completion_url": study.completion_url,
            "practice": len(study.practice),
            "trials": len(study.trials),
        }

    @app.post("/s/{token}/api/participants")
    def new_participant(token: str, body: NewParticipant, request: Request) -> dict[str, Any]:
        participant(token)
        return store.create_participant(
            simulated=body.simulated,
            simulator=body.simulator,
            prolific_pid=body.prolific_pid or None,
            prolific_study_id=body.prolific_study_id or None,
            prolific_session_id=body.prolific_session_id or None,
            user_agent=request.headers.get("user-agent"),
        )

    @app.get("/s/{token}/api/participants/{pid}")
    def participant_state(token: str, pid: str) -> dict[str, Any]:
        participant(token)
        return store.state(pid)

    @app.post("/s/{token}/api/participants/{pid}/start")
    def start(token: str, pid: str, body: Started) -> dict[str, Any]:
        participant(token)
        return store.start(pid, body.clip)

    @app.post("/s/{token}/api/participants/{pid}/answers")
    def answer(token: str, pid: str, body: AnswerIn) -> dict[str, Any]:
        participant(token)
        return store.answer(
            pid,
            body.clip,
            t_pause=body.t_pause,
            letter=body.letter,
            click=body.click,
            interrupted=body.interrupted,
        )

    @app.get("/s/{token}/clips/{name}")
    def video(token: str, name: str) -> FileResponse:
        participant(token)
        clip = study.clip(name.removesuffix(".mp4")) if name.endswith(".mp4") else None
        if clip is None:
            raise StarletteHTTPException(404, f"no such clip: {name}")
        return FileResponse(
            study.video(clip),
            media_type="video/mp4",
            headers={"Cache-Control": "private, max-age=3600"},
        )

    # -- the researcher's side --------------------------------------------------------------

    @app.get("/r/{token}/summary.json")
    def summary(token: str) -> dict[str, Any]:
        results(token)
        return {"progress": store.progress(), "results": analyse(study, store.rows(), bootstrap=0)}

    @app.get("/r/{token}/responses.csv")
    def responses(token: str) -> Response:
        results(token)
        out = io.StringIO()
        writer = csv.DictWriter(out, fieldnames=COLUMNS, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(store.rows())
        return Response(
            out.getvalue(),
            media_type="text/csv",
            headers={"Content-Disposition": 'attachment; filename="responses.csv"'},
        )

    @app.get("/r/{token}/", response_class=HTMLResponse)
    def results_page(token: str) -> HTMLResponse:
        results(token)
        progress = store.progress()
        analysed = analyse(study, store.rows(), bootstrap=0)
        return HTMLResponse(
            _results_html(study, progress, analysed), headers={"Cache-Control": "no-store"}
        )

    return app


def _html(text: str) -> str:
    import html

    return html.escape(text, quote=True)


def _fmt(stat: dict[str, Any] | None) -> str:
    if not stat or stat.get("mean") is None:
        return "n/a"
    sem = stat.get("sem")
    return f"{stat['mean']:.3f}" + (f" ± {sem:.3f}" if sem is not None else "")


def _results_html(study: Study, progress: dict[str, Any], analysed: dict[str, Any]) -> str:
    rows = []
    for group, title in (
        ("people", "People"),
        ("simulated", "Simulated participants (not people)"),
    ):
        result = analysed.get(group)
        if not result:
            continue
        rows.append(
            f"<h2>{title}</h2><table><tr><th>condition</th><th>n</th><th>score</th>"
            "<th>right guesses</th><th>automatic observer</th></tr>"
        )
        for c in result["conditions"]:
            right = c["correct_share"]
            rows.append(
                f"<tr><td>{_html(c['label'])}</td><td>{c['n_participants']}</td>"
                f"<td>{_fmt(c['score'])}</td><td>{'n/a' if right is None else f'{right:.0%}'}</td>"
                f"<td>{_fmt(c['automatic_score'])}</td></tr>"
            )
        rows.append("</table>")
    body = "".join(rows) or "<p>No answers yet.</p>"
    excluded = analysed.get("excluded", {})
    counts = (
        ("participants (people)", progress["participants"]),
        ("simulated participants", progress["simulated_participants"]),
        ("finished the study", progress["completed"]),
        ("answers", progress["answers"]),
        ("interrupted clips (not analysed)", excluded.get("interrupted", 0)),
        (
            "answers sooner than the clip could be watched (not analysed)",
            excluded.get("too_soon", 0),
        ),
    )
    stats = (
        "<table class='counts'>"
        + "".join(f"<tr><th>{_html(name)}</th><td>{int(n)}</td></tr>" for name, n in counts)
        + "</table>"
    )
    return (
        "<!doctype html><html lang='en'><head><meta charset='utf-8'><title>Results: "
        f"{_html(study.title)}</title><link rel='stylesheet' href='/static/study.css'></head>"
        f"<body class='results'><main><h1>Results</h1>{stats}{body}"
        "<p><a href='responses.csv'>Download every answer (CSV)</a> · "
        "<a href='summary.json'>summary.json</a></p><p>The full report with its plot: "
        "<code>legible-il study report STUDY</code>.</p></main></body></html>"
    )
