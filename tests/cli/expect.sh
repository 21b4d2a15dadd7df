#!/usr/bin/env bash
# usage: expect.sh EXIT_CODE PATTERN -- COMMAND...
# Runs COMMAND; passes when it exits with EXIT_CODE and its stdout+stderr matches PATTERN (grep -E).
set -u
want=$1 pattern=$2
shift 3
output=$("$@" 2>&1)
code=$?
if [[ $code -ne $want ]]; then
  echo "exit code $code, expected $want; output:"; echo "$output"; exit 1
fi
if ! grep -qE -- "$pattern" <<<"$output"; then
  echo "output does not match /$pattern/:"; echo "$output"; exit 1
fi
echo "ok: exit $code, output matches /$pattern/"
