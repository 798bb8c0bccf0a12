#!/usr/bin/env bash
# Test of scripts/plot_curving.py on a synthetic result of the spatial model written with h5py
# (plot_curving_test.py): what it reads, the PNG, and the refusals (exit 2).
# Usage: plot_curving_test.sh SOURCE_DIR
set -u
source_dir=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 "$source_dir/tests/scripts/plot_curving_test.py" "$source_dir/scripts" "$work"
