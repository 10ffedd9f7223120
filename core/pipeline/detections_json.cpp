#include "pipeline/detections_json.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "common/reason.h"
#include "common/version.h"

namespace ringcal::pipeline {

using nlohmann::ordered_json;

namespace {

ordered_json Vec(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

ordered_json Sigma(const Eigen::Matrix3d& c) {
  return {std::sqrt(std::max(0.0, c(0, 0))), std::sqrt(std::max(0.0, c(1, 1))),
          std::sqrt(std::max(0.0, c(2, 2)))};
}

ordered_json EllipseJson(const Ellipse& e) {
  ordered_json j;
  j["centre"] = {e.centre.x(), e.centre.y()};
  j["semi_axes"] = {e.a, e.b};
  j["angle"] = e.angle;
  j["rms_px"] = e.rms;
  return j;
}

}  // namespace

std::string DetectionsToJson(const Session& session) {
  ordered_json doc;
  doc["format"] = kDetectionsFormat;
  doc["software"] = kSoftware;
  doc["frames"] = "lidar: the scans' frame; camera: optical frame (x right, y down, z forward); m";
  doc["poses"] = ordered_json::array();
  for (size_t i = 0; i < session.poses().size(); ++i) {
    const PoseState& p = session.poses()[i];
    const PoseEntry& entry = session.dataset().poses[i];
    ordered_json j;
    j["id"] = p.id;
    j["usable"] = p.Usable();
    const PoseState::Reason why = p.FirstReason();
    j["verdict"] = why.words;
    j["code"] = ReasonName(why.code);
    if (p.detected && p.load_error.empty()) {
      ordered_json l;
      l["usable"] = p.lidar.usable;
      l["verdict"] = p.lidar.verdict;
      l["code"] = ReasonName(p.lidar.code);
      l["centre"] = Vec(p.lidar.centre);
      l["normal"] = Vec(p.lidar.normal);
      l["centre_sigma"] = Sigma(p.lidar.centre_covariance);
      l["layers"] = p.lidar.layers;
      l["layers_on_hole"] = p.lidar.layers_on_hole;
      l["border_points"] = p.lidar.border.size();
      l["board_points"] = p.lidar.board_points.size();
      l["border_rms"] = p.lidar.border_rms;
      l["fitted_radius"] = p.lidar.free_radius;
      l["notes"] = p.lidar.notes;
      if (const auto& box = session.dataset().LidarRoiOf(entry))
        l["roi"] = {{"min", box->min}, {"max", box->max}};
      j["lidar"] = l;
      ordered_json c;
      c["usable"] = p.camera.usable;
      c["verdict"] = p.camera.verdict;
      c["code"] = ReasonName(p.camera.code);
      c["centre"] = Vec(p.camera.centre);
      c["normal"] = Vec(p.camera.normal);
      c["centre_sigma"] = Sigma(p.camera.centre_covariance);
      c["outer_ellipse"] = EllipseJson(p.camera.outer);
      c["inner_ellipse"] = EllipseJson(p.camera.inner);
      c["edge_points"] = p.camera.outer_edges.size() + p.camera.inner_edges.size();
      c["rms_px"] = p.camera.rms_px;
      c["inner_radius_measured"] = p.camera.inner_radius_measured;
      if (entry.image_roi) {
        const ImageRoi& r = *entry.image_roi;
        c["image_roi"] = {r.x, r.y, r.width, r.height};
      }
      j["camera"] = c;
    }
    doc["poses"].push_back(j);
  }
  return doc.dump(2) + "\n";
}

}  // namespace ringcal::pipeline
