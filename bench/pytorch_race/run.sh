#!/usr/bin/env bash
# Trains the paper's estimator on the same 400 000 samples with the same batch
# size, initialisation and optimiser in gaitdds and in PyTorch (Debian's
# python3-torch on OpenBLAS, CPU, both cores), in one run, and prints the
# ratios of epoch time, training time to an equal validation loss,
# batch-inference throughput and single-sample latency of both networks, and
# both frameworks' epoch-mean training and validation losses per epoch.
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
[ -s "$data/validation_targets.f32" ] || build/release/bench/train_race write "$data" 400000

gaitdds_json=$(build/release/bench/train_race run "$data" "$epochs" "$threads")
# OPENBLAS_CORETYPE / OPENBLAS_L2_SIZE are unset for this one process only, so
# that OpenBLAS picks its own kernel for this CPU (recorded as openblas_core).
pytorch_json=$(env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE /usr/bin/python3 bench/pytorch_race/race.py "$data" "$epochs" "$threads")
echo "$gaitdds_json"
echo "$pytorch_json"
/usr/bin/python3 - "$gaitdds_json" "$pytorch_json" <<'PY'
import itertools, json, sys
g, p = json.loads(sys.argv[1]), json.loads(sys.argv[2])


def seconds_to(result, target):
    """Training time until the validation loss first reaches `target`."""
    elapsed = itertools.accumulate(result["epoch_seconds"])
    return next((s for s, v in zip(elapsed, result["validation_loss"]) if v <= target), None)


print(f"\n{'epoch':>5} {'train loss (epoch mean)':>27} {'validation loss':>23}")
print(f"{'':5} {'gaitdds':>13} {'pytorch':>13} {'gaitdds':>11} {'pytorch':>11}")
for e, (gt, pt, gv, pv) in enumerate(zip(g["epoch_mean_train_loss"], p["epoch_mean_train_loss"],
                                         g["validation_loss"], p["validation_loss"]), start=1):
    print(f"{e:5} {gt:13.5f} {pt:13.5f} {gv:11.5f} {pv:11.5f}")

# The loss both reached: the larger of the two best validation losses.
target = max(min(g["validation_loss"]), min(p["validation_loss"]))
g_to, p_to = seconds_to(g, target), seconds_to(p, target)
print(f"\n{'measure':50} {'gaitdds':>12} {'pytorch':>12} {'ratio':>8}  target")
rows = [
    ("training: s per epoch (400k samples, batch 2048)", g["epoch_s"], p["epoch_s"], p["epoch_s"] / g["epoch_s"],
     ">= 1 (no slower)"),
    (f"training: s to validation loss {target:.5f}", round(g_to, 2), round(p_to, 2), p_to / g_to,
     ">= 1 (no slower)"),
    ("batched inference, both networks: samples/s", g["batch_samples_per_s"], p["batch_samples_per_s"],
     g["batch_samples_per_s"] / p["batch_samples_per_s"], ">= 2"),
    ("single sample, both networks: median us", g["single_sample_us"], p["single_sample_us"],
     p["single_sample_us"] / g["single_sample_us"], ">= 10"),
]
for name, gv, pv, ratio, goal in rows:
    print(f"{name:50} {gv:>12} {pv:>12} {ratio:>7.2f}x  {goal}")
print("ratio = how many times gaitdds is faster")
PY
