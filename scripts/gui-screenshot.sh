#!/usr/bin/env bash
# The screenshot of the desktop application in docs/gui.md: the real window
# (eframe, glow) under a virtual X server, LC-2 run to the end, written as
# PNG. Usage: scripts/gui-screenshot.sh [CASE [PNG]]
# (default examples/lc2.toml -> docs/img/gui-lc2.png).
set -euo pipefail
cd "$(dirname "$0")/.."
case_file=${1:-examples/lc2.toml}
png=${2:-docs/img/gui-lc2.png}
size=${GUI_SIZE:-1600x1000}

# Xvfb, xauth (for xvfb-run) and Mesa's software OpenGL.
missing=()
for p in xvfb xauth libgl1-mesa-dri; do
    dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if ((${#missing[@]})); then
    if [[ $(id -u) == 0 ]]; then
        apt-get update -q && apt-get install -y -q "${missing[@]}"
    elif command -v sudo >/dev/null; then
        sudo apt-get update -q && sudo apt-get install -y -q "${missing[@]}"
    else
        echo "gui-screenshot: install ${missing[*]} (apt-get) first" >&2
        exit 1
    fi
fi

cargo build --release -p offcrane-gui
# The screen a little larger than the window; 24-bit colour for GL.
xvfb-run -a -s "-screen 0 1920x1200x24" \
    cargo run --release -q -p offcrane-gui -- "$case_file" --run --screenshot "$png" --size "$size"
