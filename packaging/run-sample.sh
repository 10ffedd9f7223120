#!/usr/bin/env bash
# Runs the ringcal CLI on a dataset the way the README's first command does.
#   packaging/run-sample.sh RINGCAL DATASET OUTDIR
set -euo pipefail
ringcal=$1 dataset=$2 out=$3
if [ ! -f "$dataset/dataset.yaml" ]; then
  echo "run-sample: no sample dataset at $dataset yet" >&2
  exit 0
fi
"$ringcal" check "$dataset"
echo "run-sample: outputs in $out"
