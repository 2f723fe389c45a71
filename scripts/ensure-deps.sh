#!/usr/bin/env bash
# Installs what building sadr needs and a fresh machine lacks.
# GMP (built from source by the rug crate) needs m4. With --cgal, also
# Debian's header-only CGAL and the GMP/MPFR headers, for the live
# differential tests against CGAL. With --browser, also Debian's Chromium
# and ChromeDriver (installed together so that their versions match), for
# the explorer's browser tests. With --meshio, also meshio from PyPI (with
# pip), the independent reader of the .vtu and .msh files in the tests.
# With --triangle, also Shewchuk's Triangle from PyPI (`triangle`, with
# numpy), a peer of the benchmarks and of `sadr study refinement`.
# Options combine: --cgal --browser --meshio --triangle.
set -euo pipefail
want=(m4)
meshio=0
triangle=0
for arg in "$@"; do
  case "$arg" in
    --meshio) meshio=1 ;;
    --triangle) triangle=1 ;;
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
if [ "$triangle" = 1 ] && ! python3 -c "import triangle, numpy" >/dev/null 2>&1; then
  echo "installing: triangle (PyPI)" >&2
  python3 -m pip install -q --disable-pip-version-check triangle numpy >/dev/null 2>&1 ||
    { echo "the benchmarks' Triangle peer needs it. Run:  python3 -m pip install triangle numpy" >&2; exit 1; }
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
