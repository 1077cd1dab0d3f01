# Sourced by the script tests that kill a run midway (not a test itself: tests/cli/*.sh only).
# wait_for_checkpoint PID CKPT [TRIES] [DELAY]: returns once CKPT holds a checkpoint line
# ("<done> <total> <hash>") or the process PID has ended, or after TRIES x DELAY seconds.
wait_for_checkpoint() {
  local pid=$1 ckpt=$2 tries=${3:-1200} delay=${4:-0.05} i
  for i in $(seq 1 "$tries"); do
    grep -qs '^[0-9]* [0-9]* [0-9a-f]*$' "$ckpt" && return 0
    kill -0 "$pid" 2>/dev/null || return 0
    sleep "$delay"
  done
  return 0
}

# kill_and_resume FOG DIR NAME EVERY ARGS...: runs `FOG ARGS --threads 2` uninterrupted (the
# reference), then `FOG ARGS --threads 1 --checkpoint-every EVERY`, kills it with -9 once a
# checkpoint holds a row, resumes with --threads 2 and requires the same bytes as the reference and
# the checkpoint removed. Prints "FAIL: ..." and returns 1 on the first failure.
kill_and_resume() {
  local fog=$1 dir=$2 name=$3 every=$4 pid
  shift 4
  "$fog" "$@" --threads 2 -o "$dir/rref.csv" || { echo "FAIL: $name reference run"; return 1; }
  "$fog" "$@" --threads 1 --checkpoint-every "$every" -o "$dir/r.csv" &
  pid=$!
  wait_for_checkpoint $pid "$dir/r.csv.ckpt" 600 0.02
  kill -9 $pid 2>/dev/null
  wait $pid 2>/dev/null
  "$fog" "$@" --threads 2 -o "$dir/r.csv" || { echo "FAIL: $name resumed run"; return 1; }
  cmp -s "$dir/r.csv" "$dir/rref.csv" || { echo "FAIL: resumed $name run differs from the uninterrupted one"; return 1; }
  [ -e "$dir/r.csv.ckpt" ] && { echo "FAIL: $name checkpoint not removed after the resumed run"; return 1; }
  return 0
}
