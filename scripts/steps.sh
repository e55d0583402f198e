# Step timing for scripts/test and scripts/sanitize (sourced, not run).
#   step NAME CMD...  runs CMD; then prints "== step NAME: SECONDS s" (wall
#                     time; "failed" and the exit code when it fails) and
#                     returns CMD's exit code
#   steps_summary     the time of every step so far, steps of nested
#                     scripts indented under the step that ran them (only
#                     in the outermost script; call it from an EXIT trap)
# The steps of a script run by a step (scripts/test runs scripts/sanitize)
# go to the same list through STEPS_FILE and STEPS_DEPTH.

if [ -z "${STEPS_FILE:-}" ]; then
  STEPS_FILE=$(mktemp)
  STEPS_OWNER=$$
  export STEPS_FILE
fi
STEPS_DEPTH=${STEPS_DEPTH:-0}

_steps_now_us() {
  local t=${EPOCHREALTIME//[!0-9]/}
  echo "$t"
}

step() {
  local name=$1 t0 rc=0 us secs
  shift
  t0=$(_steps_now_us)
  echo "== step $name: started $(date -u +%H:%M:%S)"
  STEPS_DEPTH=$((STEPS_DEPTH + 1)) "$@" || rc=$?
  us=$(($(_steps_now_us) - t0))
  secs=$(printf '%d.%d' $((us / 1000000)) $((us % 1000000 / 100000)))
  if [ $rc -eq 0 ]; then
    echo "== step $name: $secs s"
  else
    echo "== step $name: $secs s (failed, exit $rc)"
  fi
  printf '%s %s %s %s\n' "$STEPS_DEPTH" "$name" "$secs" "$rc" >> "$STEPS_FILE"
  return $rc
}

steps_summary() {
  # Only the outermost script prints the list (and removes the file).
  [ "${STEPS_OWNER:-}" = $$ ] || return 0
  [ -s "$STEPS_FILE" ] || { rm -f "$STEPS_FILE"; return 0; }
  echo "== steps (wall seconds; nested steps indented, before the step that ran them):"
  local depth name secs rc pad
  while read -r depth name secs rc; do
    pad=$(printf '%*s' $((depth * 2)) '')
    if [ "$rc" -eq 0 ]; then
      printf '==   %s%-*s %8s s\n' "$pad" $((24 - depth * 2)) "$name" "$secs"
    else
      printf '==   %s%-*s %8s s  FAILED (exit %s)\n' "$pad" $((24 - depth * 2)) "$name" "$secs" "$rc"
    fi
  done < "$STEPS_FILE"
  rm -f "$STEPS_FILE"
}
