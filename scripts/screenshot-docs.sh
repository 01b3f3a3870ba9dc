#!/usr/bin/env bash
# Renders every page of the generated HTML site in headless Chromium, offline, to PNG files at a
# desktop width (1200 px) and a phone width (390 px): the check that its math (MathML, no CDN) and
# its layout read well in a browser. The window is tall (HEIGHT, default 4000 px) so that most of
# each page is in the picture.
# Usage: scripts/screenshot-docs.sh [OUT_DIR]   (default: docs-screenshots)
# Set BRDFNORM_BIN to use a built binary instead of ./brdfnorm; COLOR_SCHEME=dark for the dark theme.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$(realpath -m "${1:-docs-screenshots}")"
browser="$(command -v chromium || command -v chromium-browser || true)"
if [ -z "$browser" ]; then
    echo "screenshot-docs: Chromium is needed; run: sudo apt-get install -y chromium" >&2
    exit 2
fi
bin="${BRDFNORM_BIN:-$here/brdfnorm}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$bin" doc --format html --out "$tmp/site" >/dev/null
mkdir -p "$out"
scheme=()
if [ "${COLOR_SCHEME:-}" = dark ]; then
    scheme=(--force-dark-mode --blink-settings=preferredColorScheme=0)
fi
(cd "$tmp/site" && find . -name '*.html' | sort) | while read -r page; do
    name="$(echo "${page#./}" | tr '/' '-')"
    for size in desktop:1200 phone:390; do
        # No network: every request goes to a closed local port.
        "$browser" --headless --no-sandbox --disable-gpu --disable-background-networking \
            --proxy-server=127.0.0.1:9 --window-size="${size#*:},${HEIGHT:-4000}" "${scheme[@]}" \
            --screenshot="$out/${name%.html}-${size%%:*}.png" "file://$tmp/site/${page#./}" 2>/dev/null
    done
    echo "wrote $out/${name%.html}-{desktop,phone}.png"
done
