#!/usr/bin/env bash
# Set up patrol-sumo in ./.venv: Python venv, the CPU build of torch first, then the package.
#   tools/setup.sh          runtime only
#   tools/setup.sh --dev    plus the test and lint tools, and Xvfb for the sumo-gui tests (apt-get, as root)
# Environment:
#   PYTHON                    interpreter to build the venv from (default: python3)
#   VENV                      venv folder (default: .venv in the repository)
#   PATROL_SUMO_TORCH_INDEX   a pip index URL serving CPU torch wheels, if your default index would
#                             give a CUDA build (torch is pinned to 2.13.0 either way)
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON=${PYTHON:-python3}
VENV=${VENV:-.venv}
extras=""
[[ "${1:-}" == "--dev" ]] && extras="[dev]"

if [[ ! -x "$VENV/bin/python" ]]; then
  echo "setup: creating $VENV with $($PYTHON --version)" >&2
  "$PYTHON" -m venv "$VENV"
fi
pip_install() {
  # pip's own failures stop the script (pipefail); only noise about missing local index folders is dropped
  "$VENV/bin/python" -m pip --disable-pip-version-check -q install "$@" 2>&1 \
    | { grep -v "^WARNING: Location .* is ignored" || true; } >&2
}
pip_install --upgrade pip
# torch first, pinned: an unpinned torch (or one pulled in by a dependency) would be a multi-GB CUDA build.
if ! "$VENV/bin/python" -c "import torch, sys; sys.exit(torch.__version__.split('+')[0] != '2.13.0')" 2>/dev/null; then
  echo "setup: installing torch 2.13.0 (CPU)" >&2
  if [[ -n "${PATROL_SUMO_TORCH_INDEX:-}" ]]; then
    pip_install torch==2.13.0 --index-url "$PATROL_SUMO_TORCH_INDEX"
  else
    pip_install torch==2.13.0
  fi
fi
echo "setup: installing patrol-sumo${extras}" >&2
# The package folder is the import path (flat layout), so setuptools' warning about same-named folders
# is expected; the egg-info it leaves at the top is a build by-product the installed copy does not use.
PYTHONWARNINGS="ignore::UserWarning" pip_install -e ".${extras}"
rm -rf patrol_sumo.egg-info
"$VENV/bin/patrol-sumo" doctor >/dev/null || { echo "setup: patrol-sumo doctor failed" >&2; exit 1; }
# the sumo-gui tests (tests/test_gui.py) need an X display: Xvfb from the system's packages
if [[ -n "$extras" ]] && ! command -v Xvfb >/dev/null 2>&1; then
  if command -v apt-get >/dev/null 2>&1 && [[ "$(id -u)" == 0 ]]; then
    echo "setup: installing Xvfb (apt-get) for the sumo-gui tests" >&2
    apt_log=$(mktemp)
    if ! (apt-get install -y -q xvfb || (apt-get update -q && apt-get install -y -q xvfb)) >"$apt_log" 2>&1; then
      cat "$apt_log" >&2; rm -f "$apt_log"; echo "setup: installing Xvfb failed" >&2; exit 1
    fi
    rm -f "$apt_log"
  else
    echo "setup: no Xvfb (install it with your system's package manager): the sumo-gui tests will skip" >&2
  fi
fi
echo "setup: ready ($VENV/bin/patrol-sumo)" >&2
