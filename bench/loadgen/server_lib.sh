# shellcheck shell=bash
# Sourced by the loadgen scripts: a scratch folder and one gyrocomp-server at
# a time on a loopback port, ended when the script exits.
#   work             the scratch folder (removed at exit)
#   start_server BIN starts BIN on a fresh SQLite registry in $work; sets
#                    server_pid and target (host:port); stderr goes to
#                    $work/server.log
#   stop_server      ends it
work=$(mktemp -d)
server_pid=
cleanup() {
  if [ -n "$server_pid" ]; then kill "$server_pid" 2>/dev/null || true; fi
  rm -rf "$work"
}
trap cleanup EXIT

start_server() {
  rm -rf "$work/registry.db"* "$work/port"
  "$1" --listen 127.0.0.1:0 --registry "$work/registry.db" --port-file "$work/port" \
    --log-level warn 2>"$work/server.log" &
  server_pid=$!
  for _ in $(seq 100); do
    [ -s "$work/port" ] && break
    sleep 0.1
  done
  # shellcheck disable=SC2034  # read by the sourcing script
  target="127.0.0.1:$(cat "$work/port")"
}

stop_server() {
  kill "$server_pid"
  wait "$server_pid" 2>/dev/null || true
  server_pid=
}
