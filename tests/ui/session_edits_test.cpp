// The workbench's queue of edits made while a job runs: applied in order once, an edit of the same
// thing replacing the one queued and keeping the stronger effect, the value queued readable for
// undo.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "session_edits.h"

namespace ringcal::ui {
namespace {

TEST(SessionEdits, AppliedInOrderOnceWithTheStrongestEffect) {
  SessionEdits edits;
  EXPECT_TRUE(edits.empty());
  EXPECT_EQ(edits.ApplyAll(nullptr), EditEffect::kNone);
  std::vector<std::string> applied;
  auto log = [&applied](const std::string& what) {
    return [&applied, what](pipeline::Session*, EditEffect) { applied.push_back(what); };
  };
  edits.Push("use/p01", EditEffect::kSolve, log("reject p01"));
  edits.Push("image_roi/p02", EditEffect::kDetect, log("region p02"));
  edits.Push("use/p03", EditEffect::kSolve, log("reject p03"));
  EXPECT_FALSE(edits.empty());
  EXPECT_EQ(edits.ApplyAll(nullptr), EditEffect::kDetect);
  EXPECT_EQ(applied, (std::vector<std::string>{"reject p01", "region p02", "reject p03"}));
  EXPECT_TRUE(edits.empty());
  EXPECT_EQ(edits.ApplyAll(nullptr), EditEffect::kNone);  // nothing applied twice
  EXPECT_EQ(applied.size(), 3u);

  edits.Push("use/p01", EditEffect::kSolve, log("reject p01"));
  edits.Push("use/p04", EditEffect::kNone, log("flag p04"));
  EXPECT_EQ(edits.ApplyAll(nullptr), EditEffect::kSolve);
}

TEST(SessionEdits, AnEditOfTheSameThingReplacesTheQueuedOneAndKeepsTheStrongerEffect) {
  SessionEdits edits;
  std::vector<EditEffect> seen;
  std::vector<int> values;
  auto options = [&](int v) {
    return [&seen, &values, v](pipeline::Session*, EditEffect e) {
      seen.push_back(e);
      values.push_back(v);
    };
  };
  // A detection parameter, then a solver one: the last set is applied, as a detection edit.
  edits.Push("options", EditEffect::kDetect, options(1), 1);
  edits.Push("options", EditEffect::kSolve, options(2), 2);
  ASSERT_NE(edits.Queued<int>("options"), nullptr);
  EXPECT_EQ(*edits.Queued<int>("options"), 2);
  EXPECT_EQ(edits.Queued<int>("use/p01"), nullptr);
  EXPECT_EQ(edits.Queued<double>("options"), nullptr);  // not what was queued
  EXPECT_EQ(edits.ApplyAll(nullptr), EditEffect::kDetect);
  EXPECT_EQ(values, std::vector<int>{2});
  EXPECT_EQ(seen, std::vector<EditEffect>{EditEffect::kDetect});
  EXPECT_EQ(edits.Queued<int>("options"), nullptr);

  // A region set then cleared while a job runs: undo goes back from the cleared one.
  edits.Push("image_roi/p01", EditEffect::kDetect, options(3), std::optional<int>(7));
  edits.Push("image_roi/p01", EditEffect::kDetect, options(4), std::optional<int>());
  const auto* queued = edits.Queued<std::optional<int>>("image_roi/p01");
  ASSERT_NE(queued, nullptr);
  EXPECT_FALSE(queued->has_value());
  edits.Clear();
  EXPECT_TRUE(edits.empty());
  EXPECT_EQ(edits.ApplyAll(nullptr), EditEffect::kNone);
  EXPECT_EQ(values, std::vector<int>{2});
}

}  // namespace
}  // namespace ringcal::ui
