#!/usr/bin/env bash
# Builds the measurement tool benches/tools/NAME.rs (a [[bench]] without a
# harness, release profile) and prints the path of its executable, so that
# scripts run it directly, each run its own process.
# Usage: bin=$(scripts/tool-path.sh peers)
set -euo pipefail
cd "$(dirname "$0")/.."
cargo bench --quiet --no-run --bench "$1" --message-format=json 2>/dev/null |
  python3 -c '
import json, sys
for line in sys.stdin:
    m = json.loads(line)
    if m.get("reason") == "compiler-artifact" and m.get("executable") and m["target"]["name"] == sys.argv[1]:
        print(m["executable"])
' "$1"
