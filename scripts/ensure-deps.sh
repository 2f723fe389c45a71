#!/usr/bin/env bash
# Installs what building sadr needs and a fresh machine lacks.
# GMP (built from source by the rug crate) needs m4. With --cgal, also
# Debian's header-only CGAL and the GMP/MPFR headers, for the live
# differential tests against CGAL. With --browser, also Debian's Chromium
# and ChromeDriver (installed together so that their versions match), for
# the explorer's browser tests. With --meshio, also meshio from PyPI (with
# pip), the independent reader of the .vtu and .msh files in the tests.
# Options combine: --cgal --browser --meshio.
set -euo pipefail
want=(m4)
meshio=0
for arg in "$@"; do
  case "$arg" in
    --meshio) meshio=1 ;;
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
if [ "$meshio" = 1 ] && ! python3 -c "import meshio" >/dev/null 2>&1; then
  echo "installing: meshio (PyPI)" >&2
  python3 -m pip install -q --disable-pip-version-check meshio >/dev/null 2>&1 ||
    { echo "sadr's tests need meshio. Run:  python3 -m pip install meshio" >&2; exit 1; }
fi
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
