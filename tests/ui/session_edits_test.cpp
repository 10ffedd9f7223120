// The workbench's queue of edits made while a job runs: applied in order once, an edit of the same
// thing replacing the one queued, the strongest effect of what the edits changed returned (none
// for edits undone before they were applied), the value queued readable for undo and saving.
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
  auto edit = [&applied](const std::string& what, EditEffect effect) {
    return [&applied, what, effect](pipeline::Session*) {
      applied.push_back(what);
      return effect;
    };
  };
  edits.Push(UseKey("p01"), edit("reject p01", EditEffect::kSolve));
  edits.Push(ImageRoiKey("p02"), edit("region p02", EditEffect::kDetect));
  edits.Push(UseKey("p03"), edit("reject p03", EditEffect::kSolve));
  EXPECT_EQ(edits.size(), 3u);
  EXPECT_EQ(edits.ApplyAll(nullptr), EditEffect::kDetect);
  EXPECT_EQ(applied, (std::vector<std::string>{"reject p01", "region p02", "reject p03"}));
  EXPECT_TRUE(edits.empty());
  EXPECT_EQ(edits.ApplyAll(nullptr), EditEffect::kNone);  // nothing applied twice
  EXPECT_EQ(applied.size(), 3u);

  edits.Push(UseKey("p01"), edit("reject p01", EditEffect::kSolve));
  edits.Push(UseKey("p04"), edit("p04 as it was", EditEffect::kNone));
  EXPECT_EQ(edits.ApplyAll(nullptr), EditEffect::kSolve);
  edits.Push(kOptionsKey, edit("options undone", EditEffect::kNone));
  EXPECT_EQ(edits.ApplyAll(nullptr), EditEffect::kNone);
  EXPECT_EQ(applied.size(), 6u);
}

TEST(SessionEdits, AnEditOfTheSameThingReplacesTheQueuedOne) {
  SessionEdits edits;
  std::vector<int> applied;
  auto options = [&applied](int v) {
    return [&applied, v](pipeline::Session*) {
      applied.push_back(v);
      return EditEffect::kSolve;
    };
  };
  edits.Push(kOptionsKey, options(1), 1);
  edits.Push(kOptionsKey, options(2), 2);
  EXPECT_EQ(edits.size(), 1u);
  ASSERT_NE(edits.Queued<int>(kOptionsKey), nullptr);
  EXPECT_EQ(*edits.Queued<int>(kOptionsKey), 2);
  EXPECT_EQ(edits.Queued<int>(UseKey("p01")), nullptr);
  EXPECT_EQ(edits.Queued<double>(kOptionsKey), nullptr);  // not what was queued
  EXPECT_EQ(edits.ApplyAll(nullptr), EditEffect::kSolve);
  EXPECT_EQ(applied, std::vector<int>{2});
  EXPECT_EQ(edits.Queued<int>(kOptionsKey), nullptr);

  // A region set then cleared while a job runs: undo and saving see the cleared one.
  edits.Push(ImageRoiKey("p01"), options(3), std::optional<int>(7));
  edits.Push(ImageRoiKey("p01"), options(4), std::optional<int>());
  const auto* queued = edits.Queued<std::optional<int>>(ImageRoiKey("p01"));
  ASSERT_NE(queued, nullptr);
  EXPECT_FALSE(queued->has_value());
  EXPECT_NE(ImageRoiKey("p01"), LidarRoiKey("p01"));
  edits.Clear();
  EXPECT_TRUE(edits.empty());
  EXPECT_EQ(edits.ApplyAll(nullptr), EditEffect::kNone);
  EXPECT_EQ(applied, std::vector<int>{2});
}

}  // namespace
}  // namespace ringcal::ui
