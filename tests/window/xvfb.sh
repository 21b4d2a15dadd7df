#!/usr/bin/env bash
# Runs a command under an X server of its own (Xvfb) and exits with the command's status. The
# server picks a free display number itself (-displayfd), so runs in parallel, from this suite or
# anyone else's, never race for one; it is stopped and its folder removed afterwards.
# Usage: xvfb.sh COMMAND [ARGS...]
set -u
dir=$(mktemp -d "${TMPDIR:-/tmp}/facet-xvfb.XXXXXX") || exit 70
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$dir/display" 2>"$dir/log" &
server=$!
for _ in $(seq 1 400); do
  [ -s "$dir/display" ] && break
  kill -0 "$server" 2>/dev/null || break
  sleep 0.05
done
if [ ! -s "$dir/display" ]; then
  echo "xvfb.sh: Xvfb did not start:" >&2
  cat "$dir/log" >&2
  kill "$server" 2>/dev/null
  rm -rf "$dir"
  exit 70
fi
DISPLAY=:$(tr -d '[:space:]' <"$dir/display") "$@"
status=$?
kill "$server" 2>/dev/null
wait "$server" 2>/dev/null
rm -rf "$dir"
exit "$status"
