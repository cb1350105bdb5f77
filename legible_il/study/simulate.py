"""``legible-il study simulate``: simulated participants take a served study in headless Chromium.

Each simulated participant is a browser context of its own (its own storage, so its own
participant) on Debian's Chromium through Playwright, all at once, and goes through the real
page as a person does: it clicks "I agree" and "Begin", and for each clip clicks Play; while
the video plays, a watcher in the page presses the Pause button when the video's own
``currentTime`` reaches the moment the participant's noisy observer
(:class:`legible_il.study.model.NoisyObserver`) decided on, from the clip's motion (its
perception noise, decision and reaction time drawn per participant and clip from the seed);
it then clicks, with the mouse, the object it names on the frozen frame, or "not sure" when
the clip ended first. Its answers are flagged ``simulated`` (the page is opened with
``simulated=1``), with its parameters, in the database, the export, the report and the fit.
"""

from __future__ import annotations

import asyncio
import json
import os
import time
from pathlib import Path
from typing import Any
from urllib.parse import urlencode, urlsplit

import numpy as np

from legible_il.errors import UserError
from legible_il.study.config import SimulateConfig
from legible_il.study.folder import Study, load_study
from legible_il.study.model import ClipEvidence, NoisyObserver, clip_evidence, decide

__all__ = ["CHROMIUM_FLAGS", "simulate", "simulated_url"]

CHROMIUM_FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--autoplay-policy=no-user-gesture-required",
    # Many pages at once: none of them may be throttled as a background page.
    "--disable-background-timer-throttling",
    "--disable-renderer-backgrounding",
    "--disable-backgrounding-occluded-windows",
]

# Presses Pause once the video's own clock reaches the planned time (a 4 ms timer: finer
# than a frame, and not throttled like requestAnimationFrame in a page nobody looks at).
_WATCH = """(t) => {
  const video = document.getElementById("video");
  const stage = document.getElementById("stage");
  const button = document.getElementById("pause");
  const tick = () => {
    const phase = stage.dataset.phase;
    if (phase === "choosing" || phase === "ended") return;
    if (phase === "playing" && !button.hidden && video.currentTime >= t) { button.click(); return; }
    setTimeout(tick, 4);
  };
  tick();
}"""

_NEXT = """(prev) => {
  const stage = document.getElementById("stage");
  if (!document.getElementById("done").hidden) return "done";
  if (!document.getElementById("error").hidden) return "error";
  if (!document.getElementById("instructions").hidden) return "instructions";
  return stage.dataset.phase === "ready" && stage.dataset.clip !== prev ? "ready" : false;
}"""


def simulated_url(url: str, observer: NoisyObserver) -> str:
    """The participant URL with the flags that mark a simulated participant."""
    query = urlencode({"simulated": "1", "simulator": json.dumps(observer.to_dict())})
    return url + ("&" if urlsplit(url).query else "?") + query


async def _participant(
    browser: Any,
    url: str,
    study: Study,
    evidence: dict[str, ClipEvidence],
    observer: NoisyObserver,
    seed: int,
    index: int,
) -> dict[str, Any]:
    context = await browser.new_context(viewport={"width": 900, "height": 900})
    # Generous: many pages at once on a small machine start slowly (the whole run is still
    # bounded by --timeout).
    context.set_default_timeout(180_000)
    context.set_default_navigation_timeout(180_000)
    page = await context.new_page()
    sent: list[dict[str, Any]] = []
    page.on(
        "request",
        lambda r: (
            sent.append(json.loads(r.post_data or "{}"))
            if r.method == "POST" and r.url.endswith("/answers")
            else None
        ),
    )
    t0 = time.monotonic()
    planned: list[dict[str, Any]] = []
    try:
        response = await page.goto(simulated_url(url, observer), wait_until="domcontentloaded")
        if response is None or response.status >= 400:
            status = None if response is None else response.status
            raise UserError(
                f"--url {url}: the server answered {status}; give the participant URL serve printed"
            )
        await page.locator("#agree").click()
        prev = ""
        while True:
            handle = await page.wait_for_function(_NEXT, arg=prev, polling=50)
            what = await handle.json_value()
            if what == "done":
                break
            if what == "error":
                raise RuntimeError(
                    f"the page reports: {await page.locator('#error').text_content()}"
                )
            if what == "instructions":
                await page.locator("#begin").click()
                continue
            clip_id = await page.locator("#stage").get_attribute("data-clip") or ""
            clip = study.clip(clip_id)
            if clip is None:
                raise RuntimeError(f"the page shows clip {clip_id!r}, which the study folder lacks")
            rng = np.random.default_rng([seed, index, study.clips.index(clip)])
            decision = decide(evidence[clip_id], observer, rng)
            planned.append({"clip": clip_id, "t_press": decision.t_press, "named": decision.named})
            if decision.t_press is not None:
                await page.evaluate(_WATCH, decision.t_press)
            await page.locator("#play").click()
            state = await page.wait_for_function(
                "() => { const p = document.getElementById('stage').dataset.phase;"
                " return ['choosing', 'ended'].includes(p) && p; }",
                timeout=clip.duration * 1000 + 60_000,
                polling=20,
            )
            if await state.json_value() == "choosing":
                assert decision.named is not None
                box = await page.locator("#video").bounding_box()
                assert box is not None
                x0, y0, x1, y1 = clip.boxes[decision.named]
                jitter = rng.uniform(-0.25, 0.25, 2) * [x1 - x0, y1 - y0]
                x = box["x"] + ((x0 + x1) / 2 + jitter[0]) * box["width"] / clip.width
                y = box["y"] + ((y0 + y1) / 2 + jitter[1]) * box["height"] / clip.height
                await page.mouse.click(float(x), float(y))
            else:
                await page.locator("#notsure").click()
            prev = clip_id
    finally:
        await context.close()
    lags = [
        s["t_pause"] - p["t_press"]
        for s, p in zip(sent, planned, strict=False)
        if s.get("t_pause") is not None and p["t_press"] is not None
    ]
    return {"clips": len(planned), "seconds": round(time.monotonic() - t0, 1), "lags": lags}


async def _run(cfg: SimulateConfig, study: Study, observer: NoisyObserver) -> list[dict[str, Any]]:
    from playwright.async_api import async_playwright

    evidence = {c.id: clip_evidence(c) for c in study.clips}
    async with async_playwright() as pw:
        browser = await pw.chromium.launch(
            executable_path=str(cfg.browser), args=CHROMIUM_FLAGS, headless=True
        )
        try:
            jobs = [
                asyncio.wait_for(
                    _participant(browser, cfg.url, study, evidence, observer, cfg.seed, i),
                    timeout=cfg.timeout,
                )
                for i in range(cfg.participants)
            ]
            return await asyncio.gather(*jobs)
        finally:
            await browser.close()


def simulate(cfg: SimulateConfig) -> dict[str, Any]:
    """Run the simulated participants; return what they did (clips, time, press lags)."""
    study = load_study(cfg.study, check_videos=False)
    if cfg.participants < 1:
        raise UserError(f"--participants {cfg.participants}: simulate at least 1")
    if not os.access(cfg.browser, os.X_OK):
        raise UserError(
            f"--browser {cfg.browser}: no Chromium there; install Debian's chromium "
            "(bash scripts/setup.sh does)"
        )
    if not cfg.url.startswith(("http://", "https://")) or "/s/" not in cfg.url:
        raise UserError(f"--url {cfg.url}: give the participant URL legible-il study serve printed")
    try:
        observer = cfg.observer.validate()
    except ValueError as err:
        raise UserError(f"simulated observer: {err}") from None
    t0 = time.monotonic()
    try:
        done = asyncio.run(_run(cfg, study, observer))
    except TimeoutError:
        raise UserError(
            f"a simulated participant took over --timeout {cfg.timeout} s; is the server at "
            f"{cfg.url} the one serving {cfg.study}?"
        ) from None
    except Exception as err:
        if type(err).__name__ == "Error" and "net::" in str(err):  # Playwright: no server there
            raise UserError(
                f"--url {cfg.url}: cannot open it ({str(err).splitlines()[0]})"
            ) from None
        raise
    lags = [lag for d in done for lag in d["lags"]]
    return {
        "participants": len(done),
        "clips_answered": sum(d["clips"] for d in done),
        "seconds": round(time.monotonic() - t0, 1),
        "observer": observer.to_dict(),
        "simulated": True,
        "press_lag_s": {
            "mean": float(np.mean(lags)) if lags else None,
            "median": float(np.median(lags)) if lags else None,
            "min": float(np.min(lags)) if lags else None,
            "max": float(np.max(lags)) if lags else None,
            "note": "recorded t_pause minus the planned press time (the page's own clock)",
        },
        "study": str(Path(cfg.study)),
    }
