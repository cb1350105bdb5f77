#!/usr/bin/env bash
# Set up legible-il on a fresh machine (Debian 12, Python 3.12 through pyenv): the system
# libraries for offscreen rendering, uv, and the locked virtual environment in .venv.
# Safe to run again: each step is skipped when already done.
set -euo pipefail
cd "$(dirname "$0")/.."

need_apt=()
# EGL through Mesa renders MuJoCo offscreen on a CPU; FFmpeg's shared libraries let LeRobot
# decode dataset videos with torchcodec (without them it logs a traceback and falls back);
# Debian's chromium is the browser the teleop panel's tests drive (Playwright downloads none).
for pkg in libegl1 libegl-mesa0 libgl1-mesa-dri libglvnd0 \
           libavutil57 libavcodec59 libavformat59 libavdevice59 libavfilter8 libswscale6 \
           libswresample4 chromium; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "ok installed" || need_apt+=("$pkg")
done
if ((${#need_apt[@]})); then
  echo "setup: installing ${need_apt[*]}" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${need_apt[@]}"
fi

# uv, installed into the Python that .python-version selects (3.12).
if ! command -v uv >/dev/null 2>&1; then
  echo "setup: installing uv" >&2
  python3 -m pip install --quiet --disable-pip-version-check uv
  command -v pyenv >/dev/null 2>&1 && pyenv rehash
fi

# The locked environment; bytecode is compiled (see pyproject's [tool.uv]), since this
# environment may set PYTHONDONTWRITEBYTECODE and imports are 3x slower without it.
uv sync --locked --quiet
