#!/usr/bin/env bash
# Installs everything the demo and the tests need on a fresh machine: Debian packages
# (libtbb12 for ecospy, valgrind, chromium for the browser tests of the 3D views), a Python
# venv in .venv with the pinned packages of packaging/requirements.txt. Idempotent: a second
# run only checks.
set -euo pipefail
cd "$(dirname "$0")/.."

need_apt=()
[ -e /usr/lib/x86_64-linux-gnu/libtbb.so.12 ] || need_apt+=(libtbb12)
command -v valgrind >/dev/null || need_apt+=(valgrind)
command -v chromium >/dev/null || need_apt+=(chromium)
if [ ${#need_apt[@]} -gt 0 ]; then
  if [ "$(id -u)" -eq 0 ]; then
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need_apt[@]}" >/dev/null
  else
    sudo apt-get update -qq && sudo DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need_apt[@]}" >/dev/null
  fi
fi

stamp=.venv/.requirements.sha
want=$(sha256sum packaging/requirements.txt | cut -d' ' -f1)
if [ ! -x .venv/bin/python ] || [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  python3 -m venv .venv
  .venv/bin/pip install -q -r packaging/requirements.txt
  echo "$want" > "$stamp"
fi
