// Every options struct checks itself: its defaults pass, a value out of range is refused naming
// the field and the value, and the solver and the session refuse options that fail.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <variant>

#include "camera/camera_detector.h"
#include "camera/chessboard_pose.h"
#include "camera/ellipse_fit.h"
#include "common/status.h"
#include "extrinsic/calibrate.h"
#include "pipeline/parameters.h"
#include "pipeline/session.h"
#include "test_util.h"

namespace ringcal {
namespace {

// The check of `T` with `damage` done to its defaults: refused, the message naming `field` and
// `shown` (the bad value as printed).
template <typename T>
void ExpectRefused(const std::function<void(T*)>& damage, const std::string& field,
                   const std::string& shown) {
  T options;
  std::string why;
  ASSERT_TRUE(options.Check(&why)) << why;  // the defaults pass
  damage(&options);
  EXPECT_FALSE(options.Check(&why)) << field;
  EXPECT_EQ(why.rfind(field + " is " + shown + ":", 0), 0u) << why;
}

TEST(OptionsCheck, EachStructNamesItsBadFieldAndValue) {
  using extrinsic::CalibrateOptions;
  ExpectRefused<CalibrateOptions>([](auto* o) { o->min_poses = 0; }, "min_poses", "0");
  ExpectRefused<CalibrateOptions>([](auto* o) { o->outlier_factor = -2; }, "outlier_factor", "-2");
  ExpectRefused<CalibrateOptions>([](auto* o) { o->outlier_floor = NAN; }, "outlier_floor", "nan");
  ExpectRefused<CalibrateOptions>([](auto* o) { o->recommended_poses = 2; }, "recommended_poses",
                                  "2");
  ExpectRefused<CalibrateOptions>([](auto* o) { o->arun.normal_weight = -1; }, "normal_weight",
                                  "-1");
  ExpectRefused<CalibrateOptions>([](auto* o) { o->consensus.centre_m = 0; }, "consensus centre_m",
                                  "0");
  ExpectRefused<extrinsic::ConsensusOptions>([](auto* o) { o->max_triples = 0; },
                                             "consensus max_triples", "0");
  ExpectRefused<CalibrateOptions>([](auto* o) { o->max_translation_sigma = -0.01; },
                                  "max_translation_sigma", "-0.01");
  ExpectRefused<CameraDetectionOptions>([](auto* o) { o->min_edge_coverage = 1.5; },
                                        "min_edge_coverage", "1.5");
  ExpectRefused<CameraDetectionOptions>([](auto* o) { o->segmentation.edge_samples = 4; },
                                        "edge_samples", "4");
  ExpectRefused<RingSegmentationOptions>([](auto* o) { o->edge_search_px = 0; }, "edge_search_px",
                                         "0");
  ExpectRefused<RingSegmentationOptions>([](auto* o) { o->roi = cv::Rect(0, 0, 0, 10); },
                                         "roi width and height", "0");
  ExpectRefused<EllipseFitOptions>([](auto* o) { o->max_iterations = 0; }, "max_iterations", "0");
  ExpectRefused<EllipseFitOptions>([](auto* o) { o->huber_px = -1; }, "huber_px", "-1");
  ExpectRefused<ChessboardPoseOptions>([](auto* o) { o->max_rms_px = 0; }, "max_rms_px", "0");
  ExpectRefused<pipeline::SessionOptions>([](auto* o) { o->solver.min_poses = 1; }, "min_poses",
                                          "1");
  ExpectRefused<pipeline::SessionOptions>([](auto* o) { o->camera.max_edge_rms_px = 0; },
                                          "max_edge_rms_px", "0");
}

TEST(OptionsCheck, TheSolverAndTheSessionRefuseOptionsOutOfRange) {
  extrinsic::CalibrateOptions o;
  o.min_poses = 0;
  const extrinsic::CalibrateSummary s = extrinsic::Calibrate({}, o);
  EXPECT_EQ(s.outcome, extrinsic::CalibrateSummary::Outcome::kNotPossible);
  EXPECT_NE(s.message.find("min_poses is 0"), std::string::npos) << s.message;

  pipeline::SessionOptions session;
  session.solver.outlier_factor = -1;
  std::vector<std::string> warnings;
  auto opened =
      pipeline::Session::Open(test::DataDir() / "../../resources/sample", {}, session, &warnings);
  ASSERT_FALSE(opened.ok());
  EXPECT_EQ(opened.code(), StatusCode::kBadValue) << opened.message();
  EXPECT_NE(opened.message().find("outlier_factor is -1"), std::string::npos) << opened.message();
}

// The registry's range of each number is the engine's: both ends pass the options' own Check (as
// the session, the solver and the detectors run it for callers of the library), and a step past
// either end is refused there too, not only by the registry's Set.
TEST(OptionsCheck, EachParametersRangeIsTheOneTheOptionsCheckHolds) {
  int numbers = 0;
  for (const pipeline::Parameter& p : pipeline::Parameters()) {
    if (p.type != pipeline::ParameterType::kReal && p.type != pipeline::ParameterType::kInteger)
      continue;
    ++numbers;
    const bool integer = p.type == pipeline::ParameterType::kInteger;
    auto value = [](double v) { return ParameterValue(v); };  // integers too, whole
    const double step = integer ? 1 : 1e-6 * std::max(1.0, std::max(std::abs(p.min), p.max));
    for (double end : {p.min, p.max}) {
      pipeline::SessionOptions o;
      ASSERT_TRUE(p.Set(value(end), &o).ok()) << p.key << " = " << end;
      std::string why;
      EXPECT_TRUE(o.Check(&why)) << p.key << " = " << end << ": " << why;
    }
    for (double past : {p.min - step, p.max + step}) {
      pipeline::SessionOptions o;
      EXPECT_FALSE(p.Set(value(past), &o).ok()) << p.key << " = " << past;
      p.put(value(past), &o);  // as a library caller may set the field
      std::string why;
      EXPECT_FALSE(o.Check(&why)) << p.key << " = " << past << " passes the options' Check";
    }
  }
  EXPECT_GE(numbers, 10);
}

}  // namespace
}  // namespace ringcal
