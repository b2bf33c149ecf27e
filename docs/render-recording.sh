#!/usr/bin/env bash
# Regenerate docs/img/recording.png whenever what the recording holds, or its layout, changes:
# a fresh `fathom up cut-midway`, its recording rendered in Rerun's web viewer (served on
# 127.0.0.1) by headless Chromium with software WebGL, and the page saved as a PNG.
# Needs Chromium (Debian: apt-get install chromium); websockets, which drives it, is a dependency.
# WAIT: seconds the viewer gets to load and draw (default 120; software WebGL on a busy machine needs them).
set -euo pipefail
cd "$(dirname "$0")/.."
command -v chromium >/dev/null || command -v chromium-browser >/dev/null || {
  echo "no chromium here (Debian: apt-get install chromium)" >&2; exit 2; }
# With a run folder as argument, that run's recording is rendered instead of a fresh one.
if [ $# -ge 1 ]; then
  run=$1
else
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  fathom up cut-midway --runs "$tmp/runs" --registry-store "$tmp/registry"
  run=$(ls -d "$tmp"/runs/*/ | tail -1)
fi
fathom view "$run" --screenshot docs/img/recording.png --wait "${WAIT:-120}"
# 128 colours keep the PNG small
python3 -c "from PIL import Image; p='docs/img/recording.png'; Image.open(p).convert('RGB').quantize(colors=128).save(p, optimize=True)"
