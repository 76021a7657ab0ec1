#!/usr/bin/env bash
# qemu_pidfile.sh ARGS... — stands in for qemu-system-arm in the PIL error-path
# tests: appends its PID (which QEMU keeps, by exec) to $PIL_PIDFILE, so a test
# can stop or kill exactly that board mid-run.
echo $$ >>"${PIL_PIDFILE:?}"
exec qemu-system-arm "$@"
