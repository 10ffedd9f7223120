// Camera intrinsics from the ring target itself (paper III-B after Gurdjos, Kim and Kweon, 2005):
// the two concentric circles of each view give the image of the circle's centre and the vanishing
// line of the board, which meets either ellipse in the two imaged circular points. Every imaged
// circular point I lies on the image of the absolute conic: I^T w I = 0, two real linear equations
// in w per view. With zero skew, w = K^-T K^-1 is solved linearly over all views, under one of
// the paper's two models (one focal length or two) with the principal point free or fixed, then
// refined by minimising the pixel distance of every edge point of both circles of every view to
// the projected 3D circles, over the intrinsics and each view's circle pose together.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "camera/ellipse.h"
#include "camera/intrinsics.h"
#include "common/verdict.h"
#include "domain/target.h"

namespace ringcal {

// One view of the ring: its two fitted ellipses and the edge points they were fitted to, in pixels.
struct RingView {
  std::string id;
  Ellipse outer, inner;
  std::vector<Eigen::Vector2d> outer_edges, inner_edges;
};

struct TargetIntrinsicsOptions {
  IntrinsicsSource model = IntrinsicsSource::kTwoFocal;  // kOneFocal or kTwoFocal
  // Set: the principal point is held at this value (pixels); unset: it is estimated.
  std::optional<Eigen::Vector2d> principal_point;
  int image_width = 0, image_height = 0;  // for the numerical conditioning; 0 = from the ellipses
  bool refine = true;                     // the non-linear refinement after the linear solution
  // m; only their ratio matters for K
  double outer_radius = kDefaultRingOuterRadius, inner_radius = kDefaultRingInnerRadius;
};

struct TargetIntrinsicsResult : Verdict {
  Intrinsics linear;                                // the closed-form (IAC) solution
  Intrinsics intrinsics;                            // refined (= linear when refinement is off)
  Eigen::Vector4d sigma = Eigen::Vector4d::Zero();  // 1-sigma of fx, fy, cx, cy (0 when held)
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();  // of fx, fy, cx, cy (one-focal: fy = fx)
  double rms_px = 0;  // RMS distance of the edge points to the projected circles, refined
  std::vector<std::string> views_used;
  std::vector<std::string> warnings;  // views left out and why
};

// Needs three views or more whose circular points are found.
TargetIntrinsicsResult EstimateIntrinsicsFromRings(const std::vector<RingView>& views,
                                                   const TargetIntrinsicsOptions& options);

// The imaged circular points of a view from its two conics (any projective coordinates): the
// vanishing line of the board (the polar of the imaged centre, the centre being the eigenvector of
// the pencil's distinct eigenvalue) met with the outer and with the inner conic. One point of each
// complex-conjugate pair, from each conic in turn: two points, or none when the line does not miss
// the ellipses as it must (noise on a view seen almost head on).
std::vector<Eigen::Vector3cd> ImagedCircularPoints(const Eigen::Matrix3d& outer_conic,
                                                   const Eigen::Matrix3d& inner_conic);

}  // namespace ringcal
