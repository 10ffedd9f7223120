#include "camera/camera_detector.h"

#include "camera/camera_verdicts.h"
#include "common/option_check.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "camera/ellipse_fit.h"
#include "camera/pinhole_view.h"
#include "camera/projection.h"

namespace ringcal {

bool CameraDetectionOptions::Check(std::string* why) const {
  return segmentation.Check(why) && OptionIn(why, "min_edge_coverage", min_edge_coverage, 0, 1) &&
         OptionIn(why, "max_edge_rms_px", max_edge_rms_px, kMinEdgeRmsPx, kMaxEdgeRmsPx) &&
         OptionIn(why, "max_inner_radius_misfit", max_inner_radius_misfit, 0, 1);
}

namespace {

// Edge points in ideal (undistorted) pixels; as they are without intrinsics.
std::vector<Eigen::Vector2d> Ideal(const Intrinsics* k, const std::vector<Eigen::Vector2d>& px) {
  if (!k || !k->HasDistortion()) return px;
  std::vector<Eigen::Vector2d> ideal;
  for (const Eigen::Vector2d& n : UndistortPixels(*k, px))
    ideal.emplace_back(k->fx * n.x() + k->cx, k->fy * n.y() + k->cy);
  return ideal;
}

std::vector<Eigen::Vector2d> Normalised(const Intrinsics& k,
                                        const std::vector<Eigen::Vector2d>& ideal) {
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector2d& p : ideal)
    out.emplace_back((p.x() - k.cx) / k.fx, (p.y() - k.cy) / k.fy);
  return out;
}

// Keeps the points within `limit` pixels of the ellipse.
std::vector<size_t> Inliers(const Ellipse& e, const std::vector<Eigen::Vector2d>& pts,
                            double limit) {
  std::vector<size_t> keep;
  for (size_t i = 0; i < pts.size(); ++i)
    if (e.Distance(pts[i]) < limit) keep.push_back(i);
  return keep;
}

// An edge point further than this off its ellipse (px) is not the ellipse's: sub-pixel edges lie
// within a few tenths of a pixel of it, an occluder's or a reflection's edge anywhere.
constexpr double kEdgeInlierPx = 1.5;
// The ring's measured inner radius is a misfit only beyond this many of its own sigmas too (a far
// or oblique ring measures it loosely).
constexpr double kInnerRadiusSigmas = 5.0;
// The second pass keeps the points within this many robust standard deviations of the refit, but
// never fewer than those within kTightInlierFloorPx (a sharp image's sigma can be 0.05 px) nor
// beyond kEdgeInlierPx.
constexpr double kTightInlierSigmas = 4;
constexpr double kTightInlierFloorPx = 0.25;

// Keeps the points within kTightInlierSigmas robust standard deviations of the ellipse: after a
// first pass at kEdgeInlierPx, what a straight occluder's edge left that the fit half followed.
std::vector<size_t> TightInliers(const Ellipse& e, const std::vector<Eigen::Vector2d>& pts) {
  std::vector<double> r(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) r[i] = e.Distance(pts[i]);
  std::vector<double> sorted = r;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2),
                   sorted.end());
  const double sigma = sorted.empty() ? 0 : 1.4826 * sorted[sorted.size() / 2];
  const double limit = std::clamp(kTightInlierSigmas * sigma, kTightInlierFloorPx, kEdgeInlierPx);
  std::vector<size_t> keep;
  for (size_t i = 0; i < pts.size(); ++i)
    if (r[i] < limit) keep.push_back(i);
  return keep;
}

template <typename T>
std::vector<T> Pick(const std::vector<T>& v, const std::vector<size_t>& idx) {
  std::vector<T> out;
  for (size_t i : idx) out.push_back(v[i]);
  return out;
}

std::string Percent(double f) {
  std::ostringstream s;
  s << static_cast<int>(std::round(100 * f)) << " %";
  return s.str();
}

// The ring's inner edge, on the plane its outer edge gives, is not the manifest's inner circle:
// one of the manifest's radii is not the board's (the outer one sets the scale, so which one
// the image cannot tell).
std::string RadiusMisfitVerdict(double measured, const TargetSpec& target) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << "radii misfit: the ring's inner edge measures "
    << measured << " m where the manifest says inner_radius " << target.inner_radius
    << " m (at outer_radius " << target.outer_radius << " m; radius ratio "
    << measured / target.outer_radius << " in the image, "
    << target.inner_radius / target.outer_radius << " in the manifest): check the target's radii";
  return s.str();
}

// The ellipses of a ring's edge points (in ideal pixels: the pinhole's, or a fisheye's view's),
// their outliers dropped; sets ring_measured or the verdict.
void FitRing(const RingEdges& ring, std::vector<Eigen::Vector2d> outer_ideal,
             std::vector<Eigen::Vector2d> inner_ideal, const CameraDetectionOptions& o,
             CameraDetection* det) {
  CameraDetection& d = *det;
  const EllipseFitOptions fit = RingEllipseFitOptions();
  auto outer = FitEllipseGeometric(outer_ideal, std::nullopt, fit);
  auto inner = FitEllipseGeometric(inner_ideal, std::nullopt, fit);
  if (!outer || !inner) {
    d.Refuse(ReasonCode::kPoorFit, "the ring's edges do not fit an ellipse");
    return;
  }
  // Edge points off the ellipse (an occluder, a reflection) are dropped and the fit redone,
  // twice: those beyond kEdgeInlierPx, then those beyond kTightInlierSigmas robust sigmas of the
  // refit (what a straight occluder's edge left that the first fit half followed). The coverage is
  // judged each time.
  for (int pass = 0; pass < 2; ++pass) {
    auto inliers = [pass](const Ellipse& e, const std::vector<Eigen::Vector2d>& pts) {
      return pass == 0 ? Inliers(e, pts, kEdgeInlierPx) : TightInliers(e, pts);
    };
    outer_ideal = Pick(outer_ideal, inliers(*outer, outer_ideal));
    inner_ideal = Pick(inner_ideal, inliers(*inner, inner_ideal));
    const double coverage = std::min(static_cast<double>(outer_ideal.size()) / ring.outer_samples,
                                     static_cast<double>(inner_ideal.size()) / ring.inner_samples);
    if (coverage < o.min_edge_coverage) {
      d.Refuse(ReasonCode::kOccluded,
               "the ring is partly hidden or unclear: only " + Percent(coverage) +
                   (pass == 0 ? " of its edge was found (" : " of its edge lies on one ellipse (") +
                   Percent(o.min_edge_coverage) + " needed)");
      d.outer = *outer;
      d.inner = *inner;
      return;
    }
    outer = FitEllipseGeometric(outer_ideal, outer, fit);
    inner = FitEllipseGeometric(inner_ideal, inner, fit);
    if (!outer || !inner) {
      d.Refuse(ReasonCode::kPoorFit, "the ring's edges do not fit an ellipse");
      return;
    }
  }
  d.outer = *outer;
  d.inner = *inner;
  if (outer->rms > o.max_edge_rms_px || inner->rms > o.max_edge_rms_px) {
    std::ostringstream s;
    s.precision(2);
    s << "the ring's edges scatter by " << std::max(outer->rms, inner->rms)
      << " px about their ellipses (blur, or not a ring)";
    d.Refuse(ReasonCode::kPoorFit, s.str());
    return;
  }
  d.outer_ideal = std::move(outer_ideal);
  d.inner_ideal = std::move(inner_ideal);
  d.ring_measured = true;
  d.Refuse(ReasonCode::kWaitsForIntrinsics, kRingWaitsForIntrinsics);
}

}  // namespace

CameraDetection MeasureCameraRing(const cv::Mat& gray, const Intrinsics* k,
                                  const TargetSpec& target, const CameraDetectionOptions& o) {
  CameraDetection d;
  d.image_width = gray.cols;
  d.image_height = gray.rows;
  std::string why;
  if (k && !k->Check(&why)) {
    d.Refuse(ReasonCode::kBadIntrinsics, "camera intrinsics: " + why);
    return d;
  }
  if (gray.empty() || gray.type() != CV_8UC1) {
    d.Refuse(ReasonCode::kBadImage, "the image is empty or not 8-bit grey");
    return d;
  }
  const double ratio = target.inner_radius / target.outer_radius;
  const RingSearch search = FindRings(gray, ratio, o.segmentation);
  d.rings_found = static_cast<int>(search.rings.size());
  if (search.rings.empty()) {
    d.RefuseAs(search.none);
    return d;
  }
  const RingEdges& ring = search.rings.front();
  d.outer_edges = ring.outer;
  d.inner_edges = ring.inner;
  d.outer_samples = ring.outer_samples;
  d.inner_samples = ring.inner_samples;
  if (search.rings.size() > 1) {
    for (const RingEdges& r : search.rings) d.rings_in_view.push_back(r.outer_guess);
    d.needs_region = true;
    d.Refuse(ReasonCode::kSeveralTargets,
             std::to_string(search.rings.size()) +
                 " rings in view: give a region of interest around the target (image_roi in "
                 "dataset.yaml)");
    return d;
  }
  if (!k || k->lens != LensModel::kFisheye) {
    FitRing(ring, Ideal(k, ring.outer), Ideal(k, ring.inner), o, &d);
    return d;
  }
  // Through a fisheye the ring is found again in a pinhole view turned toward it, its edges
  // measured in the image along the view's ellipses and fitted in the view.
  PinholeView view = ViewToward(*k, ring.outer_guess.centre, ring.outer_guess.a);
  RingSegmentationOptions in_view = o.segmentation;
  in_view.roi.reset();
  const RingSearch again = FindRings(ResampleView(gray, *k, view), ratio, in_view);
  if (again.rings.empty()) {
    d.Refuse(again.none.code,
             "the ring, found in the fisheye image, is not found again in a pinhole view "
             "turned toward it: " +
                 again.none.verdict);
    return d;
  }
  // The ring nearest the view's axis (another one at its edge would be a ring of its own in the
  // fisheye image, which the search above has already refused).
  const Eigen::Vector2d middle(view.pinhole.cx, view.pinhole.cy);
  const RingEdges* best = &again.rings.front();
  for (const RingEdges& r : again.rings)
    if ((r.outer_guess.centre - middle).norm() < (best->outer_guess.centre - middle).norm())
      best = &r;
  // The edges measured in the fisheye image, along the view's ellipses taken back into it.
  cv::Mat grey;
  gray.convertTo(grey, CV_32F);
  const int samples = o.segmentation.edge_samples;
  RingEdges edges;
  edges.outer = FindEdgePoints(grey, GuideInImage(*k, view, best->outer_guess, samples), true,
                               o.segmentation);
  edges.inner = FindEdgePoints(grey, GuideInImage(*k, view, best->inner_guess, samples), false,
                               o.segmentation);
  edges.outer_samples = edges.inner_samples = samples;
  d.outer_edges = edges.outer;
  d.inner_edges = edges.inner;
  d.outer_samples = d.inner_samples = samples;
  d.view = view;
  FitRing(edges, ImageToView(*k, view, edges.outer), ImageToView(*k, view, edges.inner), o, &d);
  return d;
}

EllipseFitOptions RingEllipseFitOptions() {
  EllipseFitOptions fit;
  fit.huber_px = 1.0;  // px: the sub-pixel edges lie within a few tenths of their ellipse
  return fit;
}

void RefitCameraRing(const Intrinsics& k, CameraDetection* det, const CameraDetectionOptions& o) {
  CameraDetection& d = *det;
  if (d.view || k.lens != LensModel::kPinhole || d.rings_found != 1 || d.outer_edges.empty() ||
      d.inner_edges.empty())
    return;
  RingEdges edges;
  edges.outer_samples = d.outer_samples;
  edges.inner_samples = d.inner_samples;
  d.usable = d.ring_measured = false;
  d.outer_ideal.clear();
  d.inner_ideal.clear();
  FitRing(edges, Ideal(&k, d.outer_edges), Ideal(&k, d.inner_edges), o, &d);
}

void EstimateCameraPose(const Intrinsics& k, const TargetSpec& target, CameraDetection* det,
                        const CameraDetectionOptions& o) {
  CameraDetection& d = *det;
  d.usable = false;
  if (!d.ring_measured) return;
  std::string why;
  if (!k.Check(&why)) {
    d.Refuse(ReasonCode::kBadIntrinsics, "camera intrinsics: " + why);
    return;
  }
  if (!d.view && k.lens == LensModel::kFisheye) {
    d.Refuse(ReasonCode::kLensMismatch,
             "the ring was measured without its fisheye lens: detect it again with the lens");
    return;
  }
  // The ellipses' pixels: the pinhole's ideal ones, or a fisheye's view's, whose frame is turned.
  const Intrinsics& pinhole = d.view ? d.view->pinhole : k;
  const Eigen::Matrix3d K = pinhole.K();
  const RingPoseResult pose =
      EstimateRingPose(Normalised(pinhole, d.outer_ideal), Normalised(pinhole, d.inner_ideal),
                       NormalisedConic(d.outer.Conic(), K), NormalisedConic(d.inner.Conic(), K),
                       target.outer_radius, target.inner_radius, pinhole.fx, pinhole.fy);
  if (!pose.usable) {
    d.RefuseAs(pose);
    return;
  }
  const Eigen::Matrix3d R =
      d.view ? Eigen::Matrix3d(d.view->R_view_camera.transpose()) : Eigen::Matrix3d::Identity();
  d.closed_form = {R * pose.closed_form.centre, R * pose.closed_form.normal};
  d.centre = R * pose.refined.centre;
  d.normal = R * pose.refined.normal;
  d.centre_covariance = R * pose.centre_covariance * R.transpose();
  d.normal_covariance = R * pose.normal_covariance * R.transpose();
  d.rms_px = pose.rms_px;
  d.inner_radius_measured = pose.inner_radius_measured;
  d.inner_radius_sigma = pose.inner_radius_sigma;
  const double misfit = std::abs(d.inner_radius_measured - target.inner_radius);
  if (o.max_inner_radius_misfit > 0 &&
      misfit > std::max(o.max_inner_radius_misfit * target.inner_radius,
                        kInnerRadiusSigmas * d.inner_radius_sigma)) {
    d.Refuse(ReasonCode::kSizeMisfit, RadiusMisfitVerdict(d.inner_radius_measured, target));
    return;
  }
  d.Accept();
}

CameraDetection DetectCameraTarget(const cv::Mat& gray, const Intrinsics& k,
                                   const TargetSpec& target, const CameraDetectionOptions& o) {
  CameraDetection d = MeasureCameraRing(gray, &k, target, o);
  EstimateCameraPose(k, target, &d, o);
  return d;
}

}  // namespace ringcal
