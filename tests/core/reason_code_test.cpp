// Reasons as codes: every code has one name that reads back to it, a refused pose's code and side
// travel through the result file (an unknown or missing name reads as unspecified, never as an
// error), and the session gives the operator's and the detectors' refusals their codes. A bad
// input's StatusCode has one name the same way, and keeps it when its message is prefixed.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "common/reason.h"
#include "common/status.h"
#include "io/result.h"
#include "pipeline/session.h"
#include "test_util.h"

namespace ringcal {
namespace {

TEST(ReasonCode, EveryCodeHasOneNameThatReadsBackToIt) {
  std::set<std::string> names;
  for (int c = static_cast<int>(ReasonCode::kUnspecified);
       c <= static_cast<int>(ReasonCode::kTooUncertain); ++c) {
    const auto code = static_cast<ReasonCode>(c);
    const std::string name = ReasonName(code);
    EXPECT_TRUE(names.insert(name).second) << name << " names two codes";
    EXPECT_EQ(ReasonFromName(name), code) << name;
  }
  EXPECT_GE(names.size(), 20u);
  EXPECT_FALSE(ReasonFromName("martian").has_value());
  EXPECT_FALSE(ReasonFromName("").has_value());
}

// A bad input's kind (common/status.h): each code has one name, the CLI prints it and a script
// reads it back; kInternal is the last code.
TEST(StatusCode, EachCodeHasOneNameThatReadsBack) {
  std::set<std::string> names;
  for (int c = static_cast<int>(StatusCode::kOk); c <= static_cast<int>(StatusCode::kInternal);
       ++c) {
    const auto code = static_cast<StatusCode>(c);
    const std::string name = StatusCodeName(code);
    EXPECT_FALSE(name.empty()) << c;
    EXPECT_TRUE(names.insert(name).second) << name << " names two codes";
    EXPECT_EQ(StatusCodeFromName(name), code) << name;
  }
  EXPECT_EQ(names.size(), static_cast<size_t>(StatusCode::kInternal) + 1);
  EXPECT_EQ(std::string(StatusCodeName(StatusCode::kNotFound)), "not_found");
  EXPECT_FALSE(StatusCodeFromName("martian").has_value());
  EXPECT_FALSE(StatusCodeFromName("").has_value());
}

TEST(StatusCode, PrefixedKeepsTheCodeAndPutsTheContextFirst) {
  const Status bad = Status::Error(StatusCode::kBadValue, "'x' should be a number");
  const Status said = bad.Prefixed("--set: ");
  EXPECT_FALSE(said.ok());
  EXPECT_EQ(said.code(), StatusCode::kBadValue);
  EXPECT_EQ(said.message(), "--set: 'x' should be a number");
  EXPECT_EQ(bad.message(), "'x' should be a number");  // the original as it was
  const Status ok = Status::Ok().Prefixed("--set: ");
  EXPECT_TRUE(ok.ok());
  EXPECT_EQ(ok.code(), StatusCode::kOk);
  EXPECT_EQ(ok.message(), "");
  // A StatusOr gives its status's code, kOk with a value.
  const StatusOr<int> none = Status::Error(StatusCode::kTooFew, "2 poses; 3 needed");
  EXPECT_EQ(none.code(), StatusCode::kTooFew);
  EXPECT_EQ(StatusOr<int>(3).code(), StatusCode::kOk);
}

TEST(ReasonCode, APosesCodeAndSideGoThroughTheResultFile) {
  test::TempDir dir;
  CalibrationResult r = test::SampleResult();
  r.poses[1].Refuse(ReasonCode::kSeveralTargets, "2 rings in view", "camera");
  ASSERT_TRUE(WriteResult(r, dir / "r.json").ok());
  const auto j = nlohmann::json::parse(test::ReadText(dir / "r.json"));
  EXPECT_EQ(j["poses"][1]["reason_code"], "several_targets");
  EXPECT_EQ(j["poses"][1]["reason_side"], "camera");
  EXPECT_FALSE(j["poses"][0].contains("reason_code"));  // used: no reason
  auto back = ReadResult(dir / "r.json");
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ(back->poses[0].code, ReasonCode::kOk);
  EXPECT_EQ(back->poses[1].code, ReasonCode::kSeveralTargets);
  EXPECT_EQ(back->poses[1].side, "camera");
  // A name this version does not know, and a file from before codes, read as unspecified.
  std::string text = test::ReadText(dir / "r.json");
  const std::string known = "\"several_targets\"";
  text.replace(text.find(known), known.size(), "\"martian\"");
  test::WriteText(dir / "new.json", text);
  auto newer = ReadResult(dir / "new.json");
  ASSERT_TRUE(newer.ok()) << newer.message();
  EXPECT_EQ(newer->poses[1].code, ReasonCode::kUnspecified);
  EXPECT_EQ(newer->poses[1].reason, "2 rings in view");
}

TEST(ReasonCode, TheSessionCodesTheOperatorsAndTheDetectorsRefusals) {
  std::vector<std::string> warnings;
  auto session =
      pipeline::Session::Open(test::DataDir() / "../../resources/sample", {}, {}, &warnings);
  ASSERT_TRUE(session.ok()) << session.message();
  ASSERT_TRUE(session->Detect());
  const std::string rejected = session->poses().front().id;
  ASSERT_TRUE(session->Reject(rejected));
  const auto out = session->Solve();
  ASSERT_TRUE(out.result.has_value()) << out.summary.message;
  int used = 0;
  for (const PoseOutcome& p : out.result->poses) {
    if (p.id == rejected) {
      EXPECT_FALSE(p.used);
      EXPECT_EQ(p.code, ReasonCode::kRejectedByOperator) << p.reason;
      continue;
    }
    used += p.used;
    EXPECT_EQ(p.used, p.code == ReasonCode::kOk) << p.id << ": " << p.reason;
    if (!p.used) {
      EXPECT_NE(p.code, ReasonCode::kUnspecified) << p.id << ": " << p.reason;
    }
  }
  EXPECT_GE(used, 3);
  for (const pipeline::PoseState& p : session->poses())
    EXPECT_EQ(p.Usable(), p.Code() == ReasonCode::kOk) << p.id << ": " << p.Verdict();
}

}  // namespace
}  // namespace ringcal
