#!/usr/bin/env bash
# Reading navground's data.h5: toposafe's pure-Rust reader (hdf5-pure) against h5py (the C
# libhdf5), same file, same invocation, each the median of REPEAT runs (warm page cache), and the
# ratio. The measurement behind the HDF5 library choice (docs/navground-import.md).
#   bash scripts/bench_h5_read.sh DATA.h5 [REPEAT]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
file=${1:?usage: bench_h5_read.sh DATA.h5 [REPEAT]}
repeat=${2:-5}
bash "$root/scripts/pyenv.sh" peers
cargo build --release --quiet --manifest-path "$root/Cargo.toml" -p pipeline --example bench_h5_read
rust=() py=()
for _ in $(seq "$repeat"); do
  r=$("$root/target/release/examples/bench_h5_read" "$file"); rust+=("$(echo "$r" | awk '{print $(NF-1)}')")
  p=$("$root/target/pyenv/peers/bin/python" "$root/scripts/bench_h5_read.py" "$file"); py+=("$(echo "$p" | awk '{print $(NF-1)}')")
done
echo "$r"; echo "$p"
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
mr=$(median "${rust[@]}"); mp=$(median "${py[@]}")
echo "median of $repeat: hdf5-pure $mr s, h5py $mp s, ratio h5py/hdf5-pure $(echo "scale=2; $mp / $mr" | bc)"
