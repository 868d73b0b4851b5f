#!/usr/bin/env bash
# Runs count_instructions.sh on an image in both counting modes (translation
# block lengths, and -singlestep) and requires identical segment counts.
# usage: check_count_modes.sh COUNT_SCRIPT QEMU [ARGS...] IMAGE
set -euo pipefail
script=$1
shift
blocks=$(COOP_SINGLESTEP=0 "$script" - - "$@" | grep -E '^[A-Za-z_]+ [A-Za-z_]+ [0-9]+$')
single=$(COOP_SINGLESTEP=1 "$script" - - "$@" | grep -E '^[A-Za-z_]+ [A-Za-z_]+ [0-9]+$')
echo "block mode:      $blocks"
echo "singlestep mode: $single"
if [ -z "$blocks" ] || [ "$blocks" != "$single" ]; then
  echo "COUNT MODES DIFFER"
  exit 1
fi
echo "COUNT MODES AGREE"
