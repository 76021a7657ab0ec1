#!/usr/bin/env bash
# qemu_silent.sh ARGS... — a "board" that starts and never answers (the PIL
# test of the HELLO timeout).
exec sleep 30
