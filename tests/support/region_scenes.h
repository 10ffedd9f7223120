// Scenes that need a region of interest, shared by the core, command-line and workbench tests:
// the sample with a second ring pasted into an image, and simulated poses with a second target.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "io/image_io.h"
#include "pipeline/overlay.h"
#include "pipeline/session.h"
#include "sim/simulator.h"
#include "test_util.h"

namespace ringcal::test {

// The sample, copied, its first pose's image holding a copy of its ring 330 pixels to the right.
// *first and *second: rectangles around each ring.
inline void SampleWithTwoRings(const test::TempDir& dir, cv::Rect* first, cv::Rect* second) {
  std::filesystem::copy(test::DataDir() / "../../resources/sample", dir.path(),
                        std::filesystem::copy_options::recursive);
  auto session = pipeline::Session::Open(dir.path(), {}, {}, nullptr);
  ASSERT_TRUE(session.ok()) << session.message();
  session->Detect();
  const pipeline::PoseState& p01 = session->poses()[0];
  ASSERT_TRUE(p01.Usable()) << p01.Verdict();
  std::vector<cv::Point> outline;
  for (const Eigen::Vector2d& p :
       pipeline::EllipseInImage(p01.camera.outer, session->intrinsics(), p01.camera.view))
    outline.emplace_back(static_cast<int>(p.x()), static_cast<int>(p.y()));
  *first = cv::boundingRect(outline);
  *first = cv::Rect(first->x - 15, first->y - 15, first->width + 30, first->height + 30);
  *second = *first + cv::Point(330, 0);
  auto read = ReadImage(dir / "p01/image.png");
  ASSERT_TRUE(read.ok()) << read.message();
  cv::Mat image = *read;
  ASSERT_EQ((*second & cv::Rect(0, 0, image.cols, image.rows)), *second);
  image(*first).copyTo(image(*second));
  ASSERT_TRUE(WriteImage(dir / "p01/image.png", image).ok());
}

// Six simulated poses of 3 scans (seed 5), three of them with a second target (ring and hole)
// beside the first in view of both sensors.
inline sim::SimulationOptions SecondTargetOptions() {
  sim::SimulationOptions o = sim::SimulationOptions::Default();
  o.seed = 5;
  o.poses = 6;
  o.scans_per_pose = 3;
  o.faults.second_target = 3;
  return o;
}

}  // namespace ringcal::test
