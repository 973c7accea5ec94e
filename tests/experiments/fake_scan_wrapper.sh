#!/bin/sh
# The runner calls "PROGRAM scan ARGS..." when --scan-program is given; drop the "scan" word.
[ "$1" = scan ] && shift
exec "$(dirname "$0")/fake_scan" "$@"
