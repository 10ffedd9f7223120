// The 1-sigma of a calibration whose intrinsics come from the target carries their uncertainty:
// an error every pose shares, which the poses' residuals cannot show.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <random>

#include "camera/edge_correlation.h"
#include "common/log.h"
#include "io/result.h"
#include "pipeline/session.h"
#include "test_util.h"

namespace ringcal {
namespace {

const std::filesystem::path kSample = test::DataDir() / "../../resources/sample";

Eigen::Vector3d TranslationSigma(const CalibrationResult& r) {
  return r.covariance->diagonal().tail<3>().cwiseSqrt();
}

TEST(SessionUncertainty, EstimatedIntrinsicsWidenTheOneSigmaToCoverTheirError) {
  auto given = pipeline::Session::Open(kSample, {}, {}, nullptr);
  pipeline::SessionOptions o;
  o.camera_model = IntrinsicsSource::kTwoFocal;
  o.principal_point = pipeline::PrincipalPoint::kFree;
  o.solver.max_translation_sigma = 0;  // the 1-sigma itself is under test: no gate on it
  auto estimated = pipeline::Session::Open(kSample, {}, o, nullptr);
  ASSERT_TRUE(given.ok() && estimated.ok()) << given.message() << estimated.message();
  const auto g = given->Solve();
  std::vector<std::string> logged;  // the workbench's log dock shows the warning whole
  std::mutex m;
  const int listener = AddLogListener([&](LogLevel level, const std::string& text) {
    const std::lock_guard<std::mutex> lock(m);
    if (level == LogLevel::kWarning) logged.push_back(text);
  });
  const auto e = estimated->Solve();
  RemoveLogListener(listener);
  ASSERT_TRUE(g.result && e.result) << g.summary.message << e.summary.message;
  ASSERT_TRUE(g.result->covariance && e.result->covariance);
  const auto truth = ReadResult(kSample / "ground_truth.json");
  ASSERT_TRUE(truth.ok()) << truth.message();

  const Eigen::Vector3d sg = TranslationSigma(*g.result), se = TranslationSigma(*e.result);
  EXPECT_GT(se.norm(), 3 * sg.norm()) << se.transpose() << " vs " << sg.transpose();
  const Eigen::Vector3d error =
      e.result->T_camera_lidar.translation() - truth->T_camera_lidar.translation();
  // 56 mm off on this sample (the principal point 6 px off), against about 7 mm of 1-sigma from
  // the poses alone.
  EXPECT_LT(error.norm(), 3 * se.norm()) << error.transpose() << " vs " << se.transpose();
  EXPECT_TRUE(e.summary.Warned(ReasonCode::kIntrinsicsDominate));
  EXPECT_TRUE(std::any_of(logged.begin(), logged.end(), [](const std::string& l) {
    return l.find("dominate") != std::string::npos;
  }));
  EXPECT_FALSE(g.summary.Warned(ReasonCode::kIntrinsicsDominate));
}

TEST(EdgeCorrelation, WhiteNoiseIsNotInflatedAndAnAr1SequenceIsByItsKnownFactor) {
  std::mt19937_64 rng(4);
  std::normal_distribution<double> g(0, 1);
  std::vector<std::vector<double>> white(20), ar(20);
  const double phi = 0.8;  // AR(1): the mean's variance inflation is (1 + phi) / (1 - phi) = 9
  for (int s = 0; s < 20; ++s) {
    double x = g(rng);
    for (int i = 0; i < 500; ++i) {
      white[s].push_back(g(rng));
      x = phi * x + std::sqrt(1 - phi * phi) * g(rng);
      ar[s].push_back(x);
    }
  }
  EXPECT_LT(CorrelatedNoiseInflation(white), 1.3);
  EXPECT_GE(CorrelatedNoiseInflation(white), 1.0);
  EXPECT_NEAR(CorrelatedNoiseInflation(ar), 9.0, 1.8);
  EXPECT_EQ(CorrelatedNoiseInflation({}), 1.0);
}

// The precision gate: the rings-only intrinsics leave the sample's transform some 45 mm uncertain,
// which is refused by default (no result, the 1-sigma and the limit in the message); the same
// solve with the limit off or wide enough is presented, with that 1-sigma.
TEST(SessionUncertainty, AResultTooUncertainIsRefusedUnlessTheLimitAllowsIt) {
  pipeline::SessionOptions o;
  o.camera_model = IntrinsicsSource::kTwoFocal;
  auto strict = pipeline::Session::Open(kSample, {}, o, nullptr);
  o.solver.max_translation_sigma = 0;
  auto open = pipeline::Session::Open(kSample, {}, o, nullptr);
  ASSERT_TRUE(strict.ok() && open.ok()) << strict.message() << open.message();
  const auto refused = strict->Solve();
  const auto taken = open->Solve();
  ASSERT_TRUE(taken.result && taken.result->covariance) << taken.summary.message;
  const double sigma = TranslationSigma(*taken.result).norm();
  ASSERT_GT(sigma, extrinsic::CalibrateOptions{}.max_translation_sigma);
  EXPECT_FALSE(refused.result);
  EXPECT_EQ(refused.summary.outcome, extrinsic::CalibrateSummary::Outcome::kTooUncertain);
  EXPECT_EQ(refused.summary.code, ReasonCode::kTooUncertain);
  EXPECT_TRUE(refused.summary.Refused());
  char expected[40];
  std::snprintf(expected, sizeof expected, "%.1f mm", 1000 * sigma);
  EXPECT_NE(refused.summary.message.find(expected), std::string::npos) << refused.summary.message;
  // Just above the result's 1-sigma, it passes.
  o.solver.max_translation_sigma = 1.01 * sigma;
  auto wide = pipeline::Session::Open(kSample, {}, o, nullptr);
  ASSERT_TRUE(wide.ok());
  EXPECT_TRUE(wide->Solve().result);
}

}  // namespace
}  // namespace ringcal
