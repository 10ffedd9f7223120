#!/usr/bin/env bash
# Runs the ringcal CLI on a dataset the way the README's first command does.
#   packaging/run-sample.sh RINGCAL DATASET OUTDIR
set -euo pipefail
ringcal=$1 dataset=$2 out=$3
mkdir -p "$out"
# Every file of the dataset read and reported.
"$ringcal" check "$dataset" | tee "$out/check.txt"
echo "run-sample: report in $out/check.txt"
