#!/usr/bin/env bash
# Runs the ringcal CLI on a dataset the way the README's first command does: check every file,
# calibrate, write the result, the exports and the HTML report, and compare with the ground truth
# when there is one.
#   packaging/run-sample.sh RINGCAL DATASET OUTDIR
set -euo pipefail
ringcal=$1 dataset=$2 out=$3
mkdir -p "$out"
"$ringcal" check "$dataset" > "$out/check.txt"
"$ringcal" calibrate "$dataset" -o "$out/result.json" \
  --export opencv:"$out/T_camera_lidar_opencv.yaml" --export kitti:"$out/calib_velo_to_cam.txt" \
  --export ros:"$out/static_transform_publisher.txt" --export urdf:"$out/camera_lidar_joint.urdf" \
  --export autoware:"$out/autoware_camera_extrinsic.yaml" --report "$out/report.html"
if [ -f "$dataset/ground_truth.json" ]; then
  "$ringcal" evaluate "$out/result.json" "$dataset/ground_truth.json" | tee "$out/evaluation.txt"
fi
"$ringcal" overlay "$dataset" "$out/result.json" -o "$out/overlay"
echo "run-sample: outputs in $out"
