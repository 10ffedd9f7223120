// `--camera-model joint` through the session, as the CLI and the workbench run it: the rings'
// intrinsics sharpened by the lidar's circles, an intrinsics file kept when the lidar agrees
// with it and replaced, with a warning, when it refutes it.
#include <gtest/gtest.h>

#include <cmath>

#include "common/status.h"
#include "io/dataset.h"
#include "io/intrinsics_io.h"
#include "io/result.h"
#include "pipeline/session.h"
#include "pipeline/summary_text.h"
#include "test_util.h"

namespace ringcal {
namespace {

const std::filesystem::path kSample = test::DataDir() / "../../resources/sample";

CalibrationResult Truth() {
  auto truth = ReadResult(kSample / "ground_truth.json");
  EXPECT_TRUE(truth.ok() && truth->intrinsics) << truth.message();
  return *truth;
}

// The sample without its intrinsics file, solved under `model` (nullopt: the default), with
// `radial_terms` of distortion refined by the joint refinement.
pipeline::Session::SolveOutcome SolveWithoutFile(std::optional<IntrinsicsSource> model,
                                                 std::optional<pipeline::Session>* kept = nullptr,
                                                 int radial_terms = 0) {
  auto dataset = OpenDataset(kSample);
  EXPECT_TRUE(dataset.ok()) << dataset.message();
  dataset->camera.intrinsics.clear();
  pipeline::SessionOptions o;
  o.camera_model = model;
  o.joint_radial_terms = radial_terms;
  // What these tests look at is the intrinsics and the transform, not whether the precision gate
  // would present them (the rings-only estimate's 1-sigma is some 45 mm: refused by default).
  o.solver.max_translation_sigma = 0;
  auto session = pipeline::Session::FromDataset(*dataset, {}, o);
  EXPECT_TRUE(session.ok()) << session.message();
  auto out = session->Solve();
  if (kept) kept->emplace(std::move(*session));
  return out;
}

TEST(SessionJoint, TheDefaultWithoutAFileSharpensTheRingsIntrinsicsWithTheLidar) {
  const CalibrationResult truth = Truth();
  const auto rings = SolveWithoutFile(IntrinsicsSource::kTwoFocal);
  std::optional<pipeline::Session> session;
  const auto joint = SolveWithoutFile(std::nullopt, &session);
  ASSERT_TRUE(rings.result && joint.result) << rings.summary.message << joint.summary.message;
  EXPECT_EQ(rings.result->camera_model, IntrinsicsSource::kTwoFocal);
  ASSERT_EQ(joint.result->camera_model, IntrinsicsSource::kJoint);
  ASSERT_TRUE(session->joint_estimate());
  const Intrinsics& k = *joint.result->intrinsics;
  const Intrinsics& t = *truth.intrinsics;
  // The rings alone put this sample (8 poses of 5 scans) 56 mm off, the principal point 6 px
  // off; with the lidar's circles the intrinsics come 0.24 % and 1.3 px off, the transform 16 mm
  // (2 of its 1-sigma).
  EXPECT_GT(TranslationDistance(rings.result->T_camera_lidar, truth.T_camera_lidar), 0.03);
  EXPECT_NEAR(k.fx, t.fx, 0.003 * t.fx);
  EXPECT_NEAR(k.fy, t.fy, 0.003 * t.fy);
  EXPECT_LT(std::hypot(k.cx - t.cx, k.cy - t.cy), 2.0);
  const double error = TranslationDistance(joint.result->T_camera_lidar, truth.T_camera_lidar);
  EXPECT_LT(error, 0.025);
  // Its covariance is the joint problem's (over the intrinsics and the transform together, the
  // 1-sigma JointRefine.OneSigmaMatchesTheSpreadOverTrials bounds from both sides), not the
  // fixed-intrinsics solve's with the intrinsics' share added.
  EXPECT_TRUE(joint.result->covariance->isApprox(session->joint_estimate()->covariance));
  // Its 1-sigma covers the error and is several times smaller than the rings-only one.
  const Eigen::Vector3d sj = joint.result->covariance->diagonal().tail<3>().cwiseSqrt();
  const Eigen::Vector3d sr = rings.result->covariance->diagonal().tail<3>().cwiseSqrt();
  EXPECT_LT(error, 3 * sj.norm());
  EXPECT_LT(3 * sj.norm(), sr.norm());
  // The intrinsics' 1-sigma travels in the result and its summary.
  ASSERT_TRUE(joint.result->intrinsics_sigma);
  for (int i = 0; i < 4; ++i) {
    EXPECT_GT((*joint.result->intrinsics_sigma)(i), 0.01) << i;
    EXPECT_LT((*joint.result->intrinsics_sigma)(i),
              0.5 * rings.result->intrinsics_sigma->maxCoeff())
        << i;
  }
  const std::string summary = pipeline::FormatSummary(joint.summary, *joint.result);
  EXPECT_NE(summary.find("intrinsics [px] (joint):"), std::string::npos) << summary;
  char fx[32];
  std::snprintf(fx, sizeof fx, "fx %.2f +- ", k.fx);
  EXPECT_NE(summary.find(fx), std::string::npos) << summary;
}

TEST(SessionJoint, RadialTermsAskedForAreEstimatedAndReportedWithTheirOneSigma) {
  // The sample's camera has no distortion: k1, k2 come out near 0, within 3 of their 1-sigma,
  // and the rings fitted again through them still give the transform within 25 mm.
  std::optional<pipeline::Session> session;
  const auto out = SolveWithoutFile(std::nullopt, &session, 2);
  ASSERT_TRUE(out.result) << out.summary.message;
  ASSERT_EQ(out.result->camera_model, IntrinsicsSource::kJoint);
  const Intrinsics& k = *out.result->intrinsics;
  ASSERT_EQ(k.distortion.size(), 4u);
  ASSERT_TRUE(out.result->distortion_sigma);
  for (int i = 0; i < 2; ++i) {
    EXPECT_GT((*out.result->distortion_sigma)(i), 1e-5) << i;
    EXPECT_LT(std::abs(k.distortion[i]), 3 * (*out.result->distortion_sigma)(i)) << i;
  }
  EXPECT_EQ(session->intrinsics().distortion, k.distortion);  // the rings were taken through it
  EXPECT_LT(TranslationDistance(out.result->T_camera_lidar, Truth().T_camera_lidar), 0.025);
  const std::string summary = pipeline::FormatSummary(out.summary, *out.result);
  char k1[48];
  std::snprintf(k1, sizeof k1, "k1 %.4f +- %.4f", k.distortion[0],
                (*out.result->distortion_sigma)(0));
  EXPECT_NE(summary.find(k1), std::string::npos) << summary;
  // Solved again without them, the rings are fitted again without distortion.
  pipeline::SessionOptions plain = session->options();
  plain.joint_radial_terms = 0;
  session->SetOptions(plain);
  const auto again = session->Solve();
  ASSERT_TRUE(again.result) << again.summary.message;
  EXPECT_TRUE(again.result->intrinsics->distortion.empty());
  EXPECT_FALSE(again.result->distortion_sigma);
}

TEST(SessionJoint, AFileTheLidarAgreesWithIsKept) {
  pipeline::SessionOptions given, joint;
  joint.camera_model = IntrinsicsSource::kJoint;
  auto a = pipeline::Session::Open(kSample, {}, given, nullptr);
  auto b = pipeline::Session::Open(kSample, {}, joint, nullptr);
  ASSERT_TRUE(a.ok() && b.ok());
  const auto ra = a->Solve(), rb = b->Solve();
  ASSERT_TRUE(ra.result && rb.result);
  EXPECT_EQ(rb.result->camera_model, IntrinsicsSource::kGiven);
  EXPECT_FALSE(b->joint_estimate());
  EXPECT_EQ(rb.result->intrinsics->fx, ra.result->intrinsics->fx);
  EXPECT_LT(TranslationDistance(rb.result->T_camera_lidar, ra.result->T_camera_lidar), 1e-9);
  EXPECT_FALSE(rb.summary.Warned(ReasonCode::kIntrinsicsFileRefuted));
}

TEST(SessionJoint, AFileTheLidarRefutesIsReplacedWithAWarning) {
  const CalibrationResult truth = Truth();
  test::TempDir dir;
  Intrinsics wrong = *truth.intrinsics;
  wrong.fx *= 1.02;  // a focal length 2 % long: 16 px
  wrong.fy *= 1.02;
  ASSERT_TRUE(WriteIntrinsicsOpenCv(wrong, dir / "wrong.yaml").ok());
  pipeline::SessionOptions o;
  o.camera_model = IntrinsicsSource::kJoint;
  o.solver.max_translation_sigma = 0;  // the intrinsics are under test, not the gate
  auto session = pipeline::Session::Open(kSample, dir / "wrong.yaml", o, nullptr);
  ASSERT_TRUE(session.ok()) << session.message();
  const auto out = session->Solve();
  ASSERT_TRUE(out.result) << out.summary.message;
  EXPECT_EQ(out.result->camera_model, IntrinsicsSource::kJoint);
  EXPECT_NEAR(out.result->intrinsics->fx, truth.intrinsics->fx, 0.003 * truth.intrinsics->fx);
  EXPECT_LT(TranslationDistance(out.result->T_camera_lidar, truth.T_camera_lidar), 0.025);
  ASSERT_FALSE(out.summary.warnings.empty());
  EXPECT_EQ(out.summary.warning_codes.front(), ReasonCode::kIntrinsicsFileRefuted)
      << out.summary.warnings.front();
}

TEST(SessionJoint, AFileWithDistortionIsRefusedNamingIt) {
  test::TempDir dir;
  Intrinsics distorted = *Truth().intrinsics;
  distorted.distortion = {-0.1, 0.01, 0, 0, 0};
  ASSERT_TRUE(WriteIntrinsicsOpenCv(distorted, dir / "distorted.yaml").ok());
  pipeline::SessionOptions o;
  o.camera_model = IntrinsicsSource::kJoint;
  auto session = pipeline::Session::Open(kSample, dir / "distorted.yaml", o, nullptr);
  ASSERT_FALSE(session.ok());
  EXPECT_NE(session.message().find("distorted.yaml"), std::string::npos) << session.message();
  EXPECT_EQ(session.code(), StatusCode::kUnsupported) << session.message();
}

}  // namespace
}  // namespace ringcal
