#!/usr/bin/env bash
# Installs what building sadr needs and a fresh machine lacks.
# GMP (built from source by the rug crate) needs m4. With --cgal, also
# Debian's header-only CGAL and the GMP/MPFR headers, for the live
# differential tests against CGAL. With --browser, also Debian's Chromium
# and ChromeDriver (installed together so that their versions match), for
# the explorer's browser tests. Options combine: --cgal --browser.
set -euo pipefail
want=(m4)
for arg in "$@"; do
  case "$arg" in
    --cgal) want+=(libcgal-dev libgmp-dev libmpfr-dev g++) ;;
    --browser) want+=(chromium chromium-driver) ;;
    *) echo "ensure-deps.sh: unknown option $arg" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${want[@]}"; do
  case "$p" in
    m4|g++) command -v "$p" >/dev/null 2>&1 || missing+=("$p") ;;
    *) dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p") ;;
  esac
done
[ ${#missing[@]} -eq 0 ] && exit 0
if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
  echo "installing: ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq >/dev/null
  apt-get install -y -qq "${missing[@]}" >/dev/null
else
  echo "sadr needs: ${missing[*]}. Run:  sudo apt-get install -y ${missing[*]}" >&2
  exit 1
fi
