# The benchmark scripts' process handling, sourced after WORK is set:
#   run_logged NAME COMMAND...   runs COMMAND in the background, output in $WORK/NAME.log;
#                                its pid in PID_NAME and PIDS (stopped by stop_all on exit)
#   wait_for_log NAME TEXT [S]   until $WORK/NAME.log holds TEXT; exit 1 after S seconds (default 30)
PIDS=()
run_logged() {
  local name=$1
  shift
  "$@" > "$WORK/$name.log" 2>&1 &
  PIDS+=("$!")
  printf -v "PID_$name" '%s' "$!"
}
wait_for_log() {
  local deadline=$((SECONDS + ${3:-30}))
  until grep -q -- "$2" "$WORK/$1.log" 2> /dev/null; do
    [[ $SECONDS -lt $deadline ]] || { echo "run.sh: $1 did not log '$2'" >&2; tail -n 5 "$WORK/$1.log" >&2; exit 1; }
    sleep 0.1
  done
}
stop_all() {
  for pid in "${PIDS[@]}"; do kill -TERM "$pid" 2> /dev/null || true; done
  wait 2> /dev/null || true
}
