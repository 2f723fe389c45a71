#!/usr/bin/env bash
# Writes the screenshots of docs/explorer.md: the browser tests' own
# (tests/explorer.rs), taken in headless Chromium, copied to docs/explorer/.
set -euo pipefail
cd "$(dirname "$0")/.."
shots=$(mktemp -d)
trap 'rm -rf "$shots"' EXIT
SADR_SCREENSHOTS="$shots" SADR_REQUIRE_BROWSER=1 cargo test --release --test explorer
mkdir -p docs/explorer
for f in node layers drag-outside player; do
  cp "$shots/$f.png" docs/explorer/
done
ls -l docs/explorer
