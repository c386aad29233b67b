#!/usr/bin/env bash
# The Python package against its peers, from Python, each side in the same invocation (issue 14):
#   toposafe.entropy on 100,000 20-point clouds vs gudhi, ripser.py and giotto-ph (same entropy);
#   toposafe.simulate 100 runs vs navground 0.2.2's Python API (venv navground022);
#   AdjustableSVM + SafetyRegion (fit + PS + CP) vs scikit-learn's SVC on the paper's split.
# Usage: bash scripts/bench_python.sh [--clouds 100000] [--repeats 3] [--runs 100] [--threads 1]
# Builds the wheel in release mode into the bench venv target/pyenv/pybench
# (scripts/bench/requirements-pybench.txt); prints min and median of each side and the ratios.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/pyenv.sh" pybench >/dev/null
bash "$root/scripts/pyenv.sh" navground022 >/dev/null
venv="$root/target/pyenv/pybench"
wheels="$root/target/bench-wheels"
rm -rf "$wheels"
(cd "$root/crates/python" && "$venv/bin/maturin" build --release --locked --strip --quiet -o "$wheels")
"$venv/bin/pip" install --quiet --no-deps --force-reinstall --disable-pip-version-check "$wheels"/*.whl
exec "$venv/bin/python" "$root/scripts/bench_python.py" \
  --navground-python "$root/target/pyenv/navground022/bin/python" "$@"
