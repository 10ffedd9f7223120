// Contour mode for Monte Carlo studies, as the paper did (section V.A): instead of rendered
// images, the projected ring contours as point sets with Gaussian noise of sigma_b pixels, and
// intrinsics perturbed before they are handed to an estimator.
#pragma once

#include <random>
#include <vector>

#include "camera/intrinsics.h"
#include "sim/scene.h"

namespace ringcal::sim {

// `count` points of the circle of `radius` on the board (radius = the ring's outer or inner
// radius), projected with the true intrinsics, each coordinate with N(0, sigma_px) noise.
std::vector<Eigen::Vector2d> RingContour(const Board& board, const Rigid3& T_camera_lidar,
                                         const Intrinsics& intrinsics, double radius, int count,
                                         double sigma_px, std::mt19937_64& rng);

// Intrinsics with relative focal noise (fx, fy each times 1 + N(0, focal_sigma)) and principal
// point noise N(0, centre_sigma_px) per coordinate.
Intrinsics PerturbIntrinsics(const Intrinsics& k, double focal_sigma, double centre_sigma_px,
                             std::mt19937_64& rng);

}  // namespace ringcal::sim
