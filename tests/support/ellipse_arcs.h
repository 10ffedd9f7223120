// Points along a known ellipse for the ellipse-fit tests: the ellipse, and noisy arcs of it.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <random>
#include <vector>

#include "camera/ellipse.h"

namespace ringcal::test {

// 70 x 40 px semi-axes, tilted 0.3 rad, about (320, 240).
inline Ellipse ArcTestEllipse() {
  Ellipse e;
  e.centre = {320, 240};
  e.a = 70;
  e.b = 40;
  e.angle = 0.3;
  return e;
}

// 120 points over `degrees` of the ellipse from the parameter `start`, each moved by Gaussian
// noise of `noise_px` per axis.
inline std::vector<Eigen::Vector2d> ArcPoints(const Ellipse& e, double start, double degrees,
                                              double noise_px, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0, noise_px);
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 120; ++i)
    pts.push_back(e.PointAt(start + degrees * M_PI / 180 * i / 119) +
                  Eigen::Vector2d(g(rng), g(rng)));
  return pts;
}

}  // namespace ringcal::test
