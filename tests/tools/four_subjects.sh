# Sourced by the cross-validation tool tests: a fresh WORK_DIR as the working
# folder, fail(), and four simulated subjects s1..s4 (s1.csv..s4.csv), each
# with level walking, a flight up and a flight down.
#   source four_subjects.sh TOOLS_DIR WORK_DIR   (sets tools, work)
tools=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
cd "$work"
fail() {
  echo "FAIL: $*" >&2
  exit 1
}
for i in 1 2 3 4; do
  "$tools/gait-sim/gait-sim" --out "s$i.csv" --seed "$i" --subject "s$i" --stride-s "1.0$i" \
    --sequence "NW:2,LW:12,SA:8,LW:6,SD:8,LW:6" > /dev/null
done
