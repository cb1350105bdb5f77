#!/usr/bin/env bash
# Set up legible-il on a fresh machine (Debian 12, Python 3.12 through pyenv): the system
# libraries for offscreen rendering, uv, and the locked virtual environment in .venv.
# Safe to run again: each step is skipped when already done. One line per step; what the
# steps print (apt, dpkg, pip, uv) goes to .setup.log, whose end is shown when a step fails.
set -euo pipefail
cd "$(dirname "$0")/.."

LOG="$PWD/.setup.log"
echo "legible-il setup, $(date -u '+%Y-%m-%d %H:%M:%S UTC')" >"$LOG"

say() { printf 'setup: %s\n' "$*" >&2; }

# step NAME CMD...: run CMD with its output in the log and one line for it here; on failure
# show the end of the log and exit with CMD's status.
step() {
  local name=$1 rc=0
  shift
  printf 'setup: %s ... ' "$name" >&2
  echo "=== $name: $*" >>"$LOG"
  set +e
  (set -e; "$@") >>"$LOG" 2>&1 </dev/null  # a subshell, so errexit holds inside CMD
  rc=$?
  set -e
  if ((rc != 0)); then
    echo "FAILED (exit $rc)" >&2
    say "the last lines of $LOG:"
    tail -n 25 "$LOG" | sed 's/^/  | /' >&2
    exit "$rc"
  fi
  echo ok >&2
}

need_apt=()
# EGL through Mesa renders MuJoCo offscreen on a CPU; FFmpeg's shared libraries let LeRobot
# decode dataset videos with torchcodec (without them it logs a traceback and falls back);
# Debian's chromium is the browser the teleop panel's tests drive (Playwright downloads none);
# postgresql is the database the study tests start a throw-away cluster of (they start and
# stop it themselves; the package's own cluster service is not needed).
for pkg in libegl1 libegl-mesa0 libgl1-mesa-dri libglvnd0 \
           libavutil57 libavcodec59 libavformat59 libavdevice59 libavfilter8 libswscale6 \
           libswresample4 chromium postgresql; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "ok installed" || need_apt+=("$pkg")
done
install_apt() {
  echo "missing: ${need_apt[*]}"
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${need_apt[@]}"
}
if ((${#need_apt[@]})); then
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then
    SUDO="sudo"
    sudo -n true 2>/dev/null || sudo -v  # ask for a password here, not inside the logged step
  fi
  step "system packages (apt: ${#need_apt[@]} to install)" install_apt
else
  say "system packages ... already installed"
fi

# uv, installed into the Python that .python-version selects (3.12).
install_uv() {
  python3 -m pip install --disable-pip-version-check uv
  if command -v pyenv >/dev/null 2>&1; then pyenv rehash; fi
  command -v uv || { echo "pip installed uv, but no uv is on PATH ($PATH)"; return 1; }
}
if command -v uv >/dev/null 2>&1; then
  say "uv ... already installed ($(uv --version | cut -d" " -f1-2))"
else
  step "uv (pip install uv)" install_uv
fi

# The locked environment; bytecode is compiled (see pyproject's [tool.uv]), since this
# environment may set PYTHONDONTWRITEBYTECODE and imports are 3x slower without it. uv
# checks what is there, so a second run installs nothing. The `cluster` extra is Ray, which
# `legible-il rl sweep` runs on (the tests need it).
step "Python environment (uv sync --locked --extra cluster into .venv; about 40 s on a fresh machine, 30 s more for Ray and JAX)" \
  uv sync --locked --extra cluster
say "done (details in .setup.log)"
