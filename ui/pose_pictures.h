// The pictures of a pose the views show: its image with the ring's detections (and, after a
// calibration, the lidar circle over them; its region of interest as a dashed frame, the image
// dimmed outside it; every ring when there are several), and its lidar overlay. Drawing only; the
// geometry comes from core.
#pragma once

#include <QImage>
#include <optional>

#include "geometry/rigid3.h"
#include "pipeline/overlay.h"
#include "pipeline/session.h"

namespace ringcal::ui {

// What the image view draws over the image; each can be switched off.
struct DetectionLayers {
  bool ellipses = true;      // the fitted outer and inner ellipses (green)
  bool edges = true;         // the sub-pixel edge points (yellow)
  bool centre = true;        // the rings' centre (green cross)
  bool lidar_circle = true;  // after a calibration, the lidar's hole circle (magenta)
};

QImage DetectionPicture(const Dataset& dataset, const PoseEntry& entry,
                        const pipeline::PoseState& pose, const Intrinsics& intrinsics,
                        const std::optional<Rigid3>& T_camera_lidar,
                        const DetectionLayers& layers = {});

QImage OverlayPicture(const Dataset& dataset, const PoseEntry& entry,
                      const pipeline::PoseState& pose, const Intrinsics& intrinsics,
                      const Rigid3& T_camera_lidar, const pipeline::OverlayOptions& options = {});

}  // namespace ringcal::ui
