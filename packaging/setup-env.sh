#!/usr/bin/env bash
# Installs everything the demo and the tests need on a fresh machine: Debian packages
# (libtbb12 for ecospy, valgrind, libxerces-c3.2 for OMSimulator, chromium for the browser
# tests of the 3D views), a Python venv in .venv with the pinned packages of
# packaging/requirements.txt and the repo's own Python package `robofmu` (python/, editable, so
# `python -m robofmu.study` runs this checkout). Idempotent: a second
# run only checks.
set -euo pipefail
cd "$(dirname "$0")/.."

need_apt=()
[ -e /usr/lib/x86_64-linux-gnu/libtbb.so.12 ] || need_apt+=(libtbb12)
command -v valgrind >/dev/null || need_apt+=(valgrind)
# OMSimulator (the fourth master, in ../shared/tools/fmi-checkers beside the repository).
[ -e /usr/lib/x86_64-linux-gnu/libxerces-c-3.2.so ] || need_apt+=(libxerces-c3.2)
command -v chromium >/dev/null || need_apt+=(chromium)
if [ ${#need_apt[@]} -gt 0 ]; then
  if [ "$(id -u)" -eq 0 ]; then
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need_apt[@]}" >/dev/null
  else
    sudo apt-get update -qq && sudo DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need_apt[@]}" >/dev/null
  fi
fi

stamp=.venv/.requirements.sha
want=$(cat packaging/requirements.txt python/pyproject.toml | sha256sum | cut -d' ' -f1)
if [ ! -x .venv/bin/python ] || [ "$(cat "$stamp" 2>/dev/null)" != "$want" ] ||
  [ "$(.venv/bin/python -c 'import robofmu; print(robofmu.__file__)' 2>/dev/null)" != "$PWD/python/robofmu/__init__.py" ]; then
  python3 -m venv .venv
  .venv/bin/pip install -q -r packaging/requirements.txt
  .venv/bin/pip install -q --no-deps -e python
  echo "$want" > "$stamp"
fi
