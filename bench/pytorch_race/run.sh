#!/usr/bin/env bash
# Trains the paper's estimator on the same 400 000 samples with the same batch
# size in gaitdds and in PyTorch (Debian's python3-torch on OpenBLAS, CPU, both
# cores), in one run, and prints the ratios of epoch time, batch-inference
# throughput of both networks and single-sample latency of both networks.
# A benchmark, not a test: not part of scripts/test.sh.
# Usage: bench/pytorch_race/run.sh [epochs=3] [threads=2]   (after scripts/bootstrap.sh)
set -euo pipefail
cd "$(dirname "$0")/../.."
epochs=${1:-3}
threads=${2:-2}

need=()
for pkg in python3-torch libopenblas0-pthread; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || need+=("$pkg")
done
if [ ${#need[@]} -gt 0 ]; then
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${need[@]}"
fi

cmake --build build/release --target train_race > /dev/null
data=build/pytorch-race-data
[ -s "$data/targets.f32" ] || build/release/bench/train_race write "$data" 400000

gaitdds_json=$(build/release/bench/train_race run "$data" "$epochs" "$threads")
# OPENBLAS_CORETYPE / OPENBLAS_L2_SIZE are unset for this one process only, so
# that OpenBLAS picks its own kernel for this CPU (recorded as openblas_core).
pytorch_json=$(env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE /usr/bin/python3 bench/pytorch_race/race.py "$data" "$epochs" "$threads")
echo "$gaitdds_json"
echo "$pytorch_json"
/usr/bin/python3 - "$gaitdds_json" "$pytorch_json" <<'PY'
import json, sys
g, p = json.loads(sys.argv[1]), json.loads(sys.argv[2])
print(f"\n{'measure':44} {'gaitdds':>12} {'pytorch':>12} {'ratio':>8}  target")
rows = [
    ("training: s per epoch (400k samples, batch 2048)", "epoch_s", p["epoch_s"] / g["epoch_s"], ">= 1 (no slower)"),
    ("batched inference, both networks: samples/s", "batch_samples_per_s", g["batch_samples_per_s"] / p["batch_samples_per_s"], ">= 2"),
    ("single sample, both networks: median us", "single_sample_us", p["single_sample_us"] / g["single_sample_us"], ">= 10"),
]
for name, key, ratio, target in rows:
    print(f"{name:44} {g[key]:>12} {p[key]:>12} {ratio:>7.2f}x  {target}")
print("ratio = how many times gaitdds is faster")
PY
