// The participant page of a legible-il study: consent, instructions, then each clip once.
// A clip is fetched whole before Play is offered, plays from its start without controls,
// and is paused by the big button or the space bar; t_pause is the video element's own
// currentTime at the press. The participant then clicks an object on the frozen frame.
// Every answer is stored by the server before the next clip; a reload resumes there.
"use strict";

(() => {
  const base = location.pathname.endsWith("/") ? location.pathname : location.pathname + "/";
  const params = new URLSearchParams(location.search);
  const storeKey = "legible-il-study:" + base;
  const $ = (id) => document.getElementById(id);
  const video = $("video");
  const stage = $("stage");
  const sections = ["consent", "instructions", "trial", "done"];

  let info = null;
  let state = null;
  let clip = null;
  let skipped = false; // the clip before was interrupted by a reload: say so once
  let phase = "idle"; // loading, ready, starting, playing, choosing, ended, sending
  let tPause = null;
  let blobUrl = null;
  let wasPractice = false;

  class ApiError extends Error {
    constructor(status, message) {
      super(message);
      this.status = status;
    }
  }

  async function api(method, path, body) {
    const init = { method, cache: "no-store", headers: {} };
    if (body !== undefined) {
      init.headers["Content-Type"] = "application/json";
      init.body = JSON.stringify(body);
    }
    let res = await fetch(base + "api/" + path, init);
    // 503: the database was busy and nothing was stored; try again, a little later each time.
    for (let wait = 500; res.status === 503 && wait <= 4000; wait *= 2) {
      await new Promise((resolve) => setTimeout(resolve, wait));
      res = await fetch(base + "api/" + path, init);
    }
    let data = null;
    try {
      data = await res.json();
    } catch (_) {
      data = { error: res.statusText };
    }
    if (!res.ok) throw new ApiError(res.status, (data && data.error) || res.statusText);
    return data;
  }

  function show(id) {
    $("loading").hidden = true;
    for (const s of sections) $(s).hidden = s !== id;
  }

  function paragraphs(el, text) {
    el.replaceChildren();
    for (const part of String(text).split(/\n\s*\n/)) {
      const p = document.createElement("p");
      p.textContent = part.trim();
      el.appendChild(p);
    }
  }

  function say(text) {
    $("prompt").textContent = text;
  }

  function fail(err) {
    const box = $("error");
    box.textContent = "Something went wrong: " + (err && err.message ? err.message : err) +
      ". Reload the page to go on where you were.";
    box.hidden = false;
  }

  function setPhase(p) {
    phase = p;
    stage.dataset.phase = p;
  }

  function pid() {
    return state.participant;
  }

  async function main() {
    info = await api("GET", "study");
    document.title = info.title;
    $("title").textContent = info.title;
    paragraphs($("consent-text"), info.consent);
    paragraphs($("instructions-text"), info.instructions);
    const saved = localStorage.getItem(storeKey);
    if (saved) {
      try {
        state = await api("GET", "participants/" + encodeURIComponent(saved));
        return resume();
      } catch (err) {
        if (!(err instanceof ApiError) || err.status !== 404) throw err;
        localStorage.removeItem(storeKey);
      }
    }
    show("consent");
    $("agree").addEventListener("click", consent, { once: true });
  }

  async function consent() {
    $("agree").disabled = true;
    let simulator = null;
    try {
      simulator = params.get("simulator") ? JSON.parse(params.get("simulator")) : null;
    } catch (_) {
      simulator = null;
    }
    state = await api("POST", "participants", {
      prolific_pid: params.get("PROLIFIC_PID"),
      prolific_study_id: params.get("STUDY_ID"),
      prolific_session_id: params.get("SESSION_ID"),
      simulated: params.get("simulated") === "1",
      simulator,
    });
    localStorage.setItem(storeKey, state.participant);
    resume();
  }

  function resume() {
    if (state.done) return finish();
    if (state.position === 0 && !state.clip.started) {
      show("instructions");
      $("begin").addEventListener("click", () => next().catch(fail), { once: true });
      return;
    }
    next().catch(fail);
  }

  async function next() {
    if (state.done) return finish();
    clip = state.clip;
    if (clip.started) {
      // Reloaded or left while this clip played: it is not shown again (no replay).
      state = await api("POST", `participants/${pid()}/answers`, {
        clip: clip.id,
        t_pause: null,
        letter: null,
        interrupted: true,
      });
      skipped = true;
      return next();
    }
    show("trial");
    setPhase("loading");
    tPause = null;
    clearTargets();
    stage.classList.remove("choosing");
    $("play").hidden = false;
    $("play").disabled = true;
    $("pause").hidden = true;
    $("notsure").hidden = true;
    const label = clip.practice
      ? `Practice video ${clip.number} of ${clip.of} (does not count)`
      : `Video ${clip.number} of ${clip.of}`;
    $("progress").textContent = label;
    stage.dataset.clip = clip.id;
    const note = skipped
      ? "The video you were watching when the page was reloaded (or left) is skipped: " +
        "a video is shown only once. "
      : "";
    skipped = false;
    say(note + (wasPractice && !clip.practice
      ? "The practice is over: from now on every video counts. Loading…"
      : "Loading the video…"));
    wasPractice = clip.practice;
    const res = await fetch(base + clip.video, { cache: "force-cache" });
    if (!res.ok) throw new ApiError(res.status, "the video could not be loaded");
    const blob = await res.blob();
    if (blobUrl) URL.revokeObjectURL(blobUrl);
    blobUrl = URL.createObjectURL(blob);
    const ready = new Promise((resolve, reject) => {
      video.addEventListener("loadeddata", resolve, { once: true });
      video.addEventListener("error", () => reject(new Error("the video cannot be played")), {
        once: true,
      });
    });
    video.src = blobUrl;
    video.load();
    await ready;
    setPhase("ready");
    $("play").disabled = false;
    say(note + "Press Play (or the space bar) to start. Pause as soon as you are confident " +
      "which object the robot is reaching for.");
  }

  async function play() {
    if (phase !== "ready") return;
    setPhase("starting");
    // Recorded before the video starts: a reload from here on skips this clip.
    state = await api("POST", `participants/${pid()}/start`, { clip: clip.id });
    $("play").hidden = true;
    $("pause").hidden = false;
    say("Press Pause (or the space bar) as soon as you are confident.");
    setPhase("playing");
    await video.play();
  }

  function pause() {
    if (phase !== "playing") return;
    video.pause();
    tPause = video.currentTime;
    setPhase("choosing");
    $("pause").hidden = true;
    stage.classList.add("choosing");
    drawTargets();
    say("Click the object you think the robot is reaching for.");
  }

  function ended() {
    if (phase !== "playing") return;
    setPhase("ended");
    $("pause").hidden = true;
    $("notsure").hidden = false;
    say("The video ended before you paused.");
  }

  function scale() {
    const rect = video.getBoundingClientRect();
    return { rect, sx: rect.width / clip.width, sy: rect.height / clip.height };
  }

  function clearTargets() {
    $("targets").replaceChildren();
  }

  function drawTargets() {
    clearTargets();
    const { sx, sy } = scale();
    const minSize = 36; // CSS px: a target a person can hit
    for (const obj of clip.objects) {
      const [x0, y0, x1, y1] = obj.box;
      const w = Math.max((x1 - x0) * sx + 12, minSize);
      const h = Math.max((y1 - y0) * sy + 12, minSize);
      const el = document.createElement("div");
      el.className = "target";
      el.style.left = `${((x0 + x1) / 2) * sx - w / 2}px`;
      el.style.top = `${((y0 + y1) / 2) * sy - h / 2}px`;
      el.style.width = `${w}px`;
      el.style.height = `${h}px`;
      el.dataset.letter = obj.letter;
      $("targets").appendChild(el);
    }
  }

  // The object a click at video pixel (x, y) means: inside an object's box grown by a margin,
  // the nearer one if both; none when the click is far from both.
  function objectAt(x, y) {
    const margin = Math.max(0.06 * clip.height, 8);
    let best = null;
    for (const obj of clip.objects) {
      const [x0, y0, x1, y1] = obj.box;
      const dx = Math.max(x0 - x, 0, x - x1);
      const dy = Math.max(y0 - y, 0, y - y1);
      const d = Math.hypot(dx, dy);
      if (d <= margin && (best === null || d < best.d)) best = { obj, d };
    }
    return best && best.obj;
  }

  async function choose(event) {
    if (phase !== "choosing") return;
    const { rect, sx, sy } = scale();
    const x = (event.clientX - rect.left) / sx;
    const y = (event.clientY - rect.top) / sy;
    const obj = objectAt(x, y);
    if (!obj) {
      say("Click on one of the two objects (the circled ones).");
      return;
    }
    await send({ clip: clip.id, t_pause: tPause, letter: obj.letter, click: [x, y] });
  }

  async function notSure() {
    if (phase !== "ended") return;
    await send({ clip: clip.id, t_pause: null, letter: null });
  }

  async function send(answer) {
    setPhase("sending");
    try {
      state = await api("POST", `participants/${pid()}/answers`, answer);
    } catch (err) {
      if (!(err instanceof ApiError) || err.status !== 409) throw err;
      state = await api("GET", "participants/" + pid()); // answered already: go on from there
    }
    await next();
  }

  function finish() {
    show("done");
    setPhase("done");
    if (blobUrl) URL.revokeObjectURL(blobUrl);
    const url = info && info.completion_url;
    if (url) {
      $("complete-link").href = url;
      $("complete").hidden = false;
      setTimeout(() => location.assign(url), 2500);
    }
  }

  $("play").addEventListener("click", () => play().catch(fail));
  $("pause").addEventListener("click", pause);
  $("notsure").addEventListener("click", () => notSure().catch(fail));
  stage.addEventListener("click", (e) => choose(e).catch(fail));
  video.addEventListener("ended", ended);
  video.addEventListener("contextmenu", (e) => e.preventDefault());
  // The space bar plays and pauses; its default (scrolling, or pressing a focused button
  // on key-up) is suppressed so one press never counts twice.
  document.addEventListener("keydown", (e) => {
    if (e.code !== "Space" && e.key !== " ") return;
    e.preventDefault();
    if (e.repeat) return;
    if (phase === "ready") play().catch(fail);
    else if (phase === "playing") pause();
  });
  document.addEventListener("keyup", (e) => {
    if (e.code === "Space" || e.key === " ") e.preventDefault();
  });

  main().catch(fail);
})();
