// The pictures of a pose the views show: its image with the ring's detections (and, after a
// calibration, the lidar circle over them), and its lidar overlay. Drawing only; the geometry
// comes from core.
#pragma once

#include <QImage>
#include <optional>

#include "geometry/rigid3.h"
#include "pipeline/session.h"

namespace ringcal::ui {

QImage DetectionPicture(const Dataset& dataset, const PoseEntry& entry,
                        const pipeline::PoseState& pose, const Intrinsics& intrinsics,
                        const std::optional<Rigid3>& T_camera_lidar);

QImage OverlayPicture(const Dataset& dataset, const PoseEntry& entry,
                      const pipeline::PoseState& pose, const Intrinsics& intrinsics,
                      const Rigid3& T_camera_lidar);

}  // namespace ringcal::ui
