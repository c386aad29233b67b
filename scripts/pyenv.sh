#!/usr/bin/env bash
# Create (once) the reference-peer venv NAME under target/pyenv/NAME from scripts/requirements-NAME.txt.
# Used by tests and bench scripts only; toposafe itself never runs Python.
set -euo pipefail
name=${1:?usage: pyenv.sh NAME}
root=$(cd "$(dirname "$0")/.." && pwd)
req="$root/scripts/requirements-$name.txt"
# Bench-only peers live in scripts/bench/ (CI and the tests never create them).
[ -f "$req" ] || req="$root/scripts/bench/requirements-$name.txt"
[ -f "$req" ] || { echo "no scripts/requirements-$name.txt or $req" >&2; exit 2; }
dir="$root/target/pyenv/$name"
mkdir -p "$root/target/pyenv"
exec 9>"$root/target/pyenv/.$name.lock"
flock 9
if [ -f "$dir/.ready" ] && cmp -s "$req" "$dir/.ready"; then exit 0; fi
rm -rf "$dir"
python3 -m venv "$dir"
"$dir/bin/pip" install --quiet --disable-pip-version-check -r "$req"
cp "$req" "$dir/.ready"
