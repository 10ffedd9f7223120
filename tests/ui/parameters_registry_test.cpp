// The parameter registry walked through the four places a value is set or kept: the workbench's
// Parameters panel, `--set KEY=VALUE`, the session file and the result file. Each parameter gets
// a value other than its default in each, must come out the same from each, and has the same
// range in each.
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QSpinBox>
#include <cmath>

#include "io/dataset.h"
#include "io/result.h"
#include "parameters_panel.h"
#include "pipeline/parameters.h"
#include "pipeline/session.h"
#include "pipeline/session_file.h"
#include "test_util.h"

namespace ringcal {
namespace {

using pipeline::Parameter;
using pipeline::ParameterType;

// A value of `p` other than its default, one the panel can show exactly.
ParameterValue OtherValue(const Parameter& p, const ParameterValue& fallback) {
  switch (p.type) {
    case ParameterType::kReal: {
      const double d = std::get<double>(fallback), shown = std::pow(10.0, p.decimals);
      double v = std::round((d + p.max) / 2 * p.display_scale * shown) / shown / p.display_scale;
      if (pipeline::SameParameterValue(v, d)) v = p.min;
      return v;
    }
    case ParameterType::kInteger:
      return std::get<double>(fallback) + 1;
    case ParameterType::kBool:
      return !std::get<bool>(fallback);
    case ParameterType::kChoice:
      for (const pipeline::ParameterChoice& c : p.choices)
        if (c.value != std::get<std::string>(fallback)) return c.value;
  }
  return fallback;
}

// Shows `v` in the panel's widget for `p`, as a user would set it.
void SetInPanel(QWidget* field, const Parameter& p, const ParameterValue& v) {
  if (auto* s = qobject_cast<QDoubleSpinBox*>(field))
    s->setValue(std::get<double>(v) * p.display_scale);
  if (auto* i = qobject_cast<QSpinBox*>(field)) i->setValue(static_cast<int>(std::get<double>(v)));
  if (auto* b = qobject_cast<QCheckBox*>(field)) b->setChecked(std::get<bool>(v));
  if (auto* c = qobject_cast<QComboBox*>(field))
    c->setCurrentIndex(c->findData(QString::fromStdString(std::get<std::string>(v))));
}

TEST(ParameterRegistry, EveryParameterGoesThroughThePanelTheCommandLineAndBothFiles) {
  test::TempDir dir;
  const pipeline::SessionOptions defaults;
  ASSERT_GE(pipeline::Parameters().size(), 12u);
  for (const Parameter& p : pipeline::Parameters()) {
    SCOPED_TRACE(p.key);
    const ParameterValue fallback = p.Get(defaults);
    const ParameterValue v = OtherValue(p, fallback);
    ASSERT_FALSE(pipeline::SameParameterValue(v, fallback));

    // The panel: the widget named by the key, its range the registry's, the edit reported with
    // the registry's effect.
    ui::ParametersPanel panel;
    panel.SetDefaults(defaults);
    QWidget* field = panel.Field(p.key);
    ASSERT_NE(field, nullptr);
    EXPECT_EQ(field->objectName().toStdString(), p.key);
    if (auto* s = qobject_cast<QDoubleSpinBox*>(field)) {
      EXPECT_DOUBLE_EQ(s->minimum(), p.min * p.display_scale);
      EXPECT_DOUBLE_EQ(s->maximum(), p.max * p.display_scale);
    }
    if (auto* i = qobject_cast<QSpinBox*>(field)) {
      EXPECT_EQ(i->minimum(), p.min);
      EXPECT_EQ(i->maximum(), p.max);
    }
    if (auto* c = qobject_cast<QComboBox*>(field)) {
      EXPECT_EQ(c->count(), int(p.choices.size()));
    }
    std::vector<bool> edits;  // each edit's "the detections depend on it"
    QObject::connect(&panel, &ui::ParametersPanel::edited,
                     [&](const pipeline::SessionOptions&, const pipeline::SessionOptions&,
                         bool detection) { edits.push_back(detection); });
    SetInPanel(field, p, v);
    ASSERT_EQ(edits.size(), 1u);
    EXPECT_EQ(edits[0], p.effect == pipeline::ParameterEffect::kDetection);
    const pipeline::SessionOptions from_panel = panel.options();
    EXPECT_TRUE(pipeline::SameParameterValue(p.Get(from_panel), v));
    EXPECT_EQ(panel.NonDefault(), QStringList{QString::fromStdString(p.label)});

    // The command line: the value as typed, and a value past the range refused naming the key.
    pipeline::SessionOptions from_cli;
    ASSERT_TRUE(pipeline::SetParameterFromText(p.key + "=" + p.Format(v), &from_cli).ok());
    EXPECT_TRUE(pipeline::SameParameterValue(p.Get(from_cli), v));
    if (p.type == ParameterType::kReal || p.type == ParameterType::kInteger) {
      const Status past = pipeline::SetParameterFromText(
          p.key + "=" + p.Format(p.max + std::max(1.0, p.max)), &from_cli);
      EXPECT_FALSE(past.ok());
      EXPECT_EQ(past.message().find("'" + p.key + "'"), past.message().find('\''))
          << past.message();
      EXPECT_TRUE(pipeline::SameParameterValue(p.Get(from_cli), v));  // left as it was
      EXPECT_TRUE(pipeline::SetParameterFromText(p.key + "=" + p.Format(p.min), &from_cli).ok());
      EXPECT_TRUE(pipeline::SetParameterFromText(p.key + "=" + p.Format(p.max), &from_cli).ok());
    }

    // The session file, written and read back.
    pipeline::SessionFile session;
    session.dataset = dir / "ds";
    session.options = from_panel;
    const auto session_path = dir / "walk.ringcal";
    ASSERT_TRUE(pipeline::WriteSessionFile(session, session_path).ok());
    auto read = pipeline::ReadSessionFile(session_path);
    ASSERT_TRUE(read.ok()) << read.message();
    EXPECT_TRUE(pipeline::SameParameterValue(p.Get(read->options), v));

    // The result file, JSON and YAML.
    CalibrationResult result;
    result.parameters = pipeline::ParameterSettings(from_panel);
    for (const char* name : {"walk.json", "walk.yaml"}) {
      ASSERT_TRUE(WriteResult(result, dir / name).ok());
      auto back = ReadResult(dir / name);
      ASSERT_TRUE(back.ok()) << back.message();
      pipeline::SessionOptions from_result;
      ASSERT_TRUE(pipeline::ApplyParameterSettings(back->parameters, &from_result).ok());
      EXPECT_TRUE(pipeline::SameParameterValue(p.Get(from_result), v)) << name;
    }
  }
}

// The held principal point's fields are for the "value" choice only: greyed out until it is made.
TEST(ParameterRegistry, APanelFieldIsEnabledOnlyWhereItApplies) {
  ui::ParametersPanel panel;
  QWidget* x = panel.Field("principal_point_x");
  auto* choice = qobject_cast<QComboBox*>(panel.Field("principal_point"));
  ASSERT_TRUE(x && choice);
  EXPECT_FALSE(x->isEnabled());
  choice->setCurrentIndex(choice->findData("value"));
  EXPECT_TRUE(x->isEnabled());
  EXPECT_TRUE(panel.Field("principal_point_y")->isEnabled());
  choice->setCurrentIndex(choice->findData("free"));
  EXPECT_FALSE(x->isEnabled());
}

// A file's parameters are taken whole or not at all: one value out of range refuses them, naming
// it, and leaves the options as they were.
TEST(ParameterRegistry, AFilesSettingsAreRefusedWholeNamingTheBadOne) {
  pipeline::SessionOptions o;
  const std::vector<ParameterSetting> settings{{"max_border_rms", 0.05},
                                               {"min_layers_on_hole", 0.5}};
  const Status s = pipeline::ApplyParameterSettings(settings, &o);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("'min_layers_on_hole'"), std::string::npos) << s.message();
  EXPECT_EQ(o.lidar.max_border_rms, pipeline::SessionOptions{}.lidar.max_border_rms);
  EXPECT_FALSE(pipeline::ApplyParameterSettings({{"no_such_key", 1.0}}, &o).ok());
  EXPECT_FALSE(pipeline::ApplyParameterSettings({{"leave_one_out", 1.0}}, &o).ok());
  EXPECT_FALSE(pipeline::ApplyParameterSettings({{"method", std::string("fast")}}, &o).ok());
}

// What an edit of the panel takes again, from the registry: nothing for a value set back to what
// it was, the solve for a solver parameter, the detection as soon as one detection parameter is in.
TEST(ParameterRegistry, AChangeTakesAgainWhatItsParametersAffect) {
  const pipeline::SessionOptions before;
  EXPECT_FALSE(pipeline::EffectOfChange(before, before).has_value());
  for (const pipeline::Parameter& p : pipeline::Parameters()) {
    if (p.type != pipeline::ParameterType::kReal) continue;
    pipeline::SessionOptions after = before;
    const double v = std::get<double>(p.Get(before));
    ASSERT_TRUE(p.Set(ParameterValue(v == p.max ? p.min : p.max), &after).ok()) << p.key;
    const auto effect = pipeline::EffectOfChange(before, after);
    ASSERT_TRUE(effect.has_value()) << p.key;
    EXPECT_EQ(*effect, p.effect) << p.key;
    // With a detection parameter changed too, the detection whatever the first was.
    pipeline::SessionOptions both = after;
    both.lidar.min_layers_on_hole = before.lidar.min_layers_on_hole + 1;
    EXPECT_EQ(pipeline::EffectOfChange(before, both), pipeline::ParameterEffect::kDetection)
        << p.key;
  }
}

// Every parameter the registry says only the solve reads, changed, reaches the session through
// SetSolveOptions (the workbench's path for them), which keeps the detections.
TEST(ParameterRegistry, ASolveParameterChangedReachesTheSessionAndKeepsTheDetections) {
  auto dataset = OpenDataset(test::DataDir() / "../../resources/sample");
  ASSERT_TRUE(dataset.ok()) << dataset.message();
  auto session = pipeline::Session::FromDataset(*dataset, {}, {});
  ASSERT_TRUE(session.ok()) << session.message();
  ASSERT_TRUE(session->Detect());
  int solve_parameters = 0;
  for (const pipeline::Parameter& p : pipeline::Parameters()) {
    if (p.effect != pipeline::ParameterEffect::kSolve) continue;
    ++solve_parameters;
    pipeline::SessionOptions after = session->options();
    const ParameterValue now = p.Get(after);
    ParameterValue other = now;
    if (p.type == pipeline::ParameterType::kChoice) {
      for (const pipeline::ParameterChoice& c : p.choices)
        if (c.value != std::get<std::string>(now)) other = ParameterValue(c.value);
    } else if (p.type == pipeline::ParameterType::kBool) {
      other = ParameterValue(!std::get<bool>(now));
    } else {
      other = ParameterValue(std::get<double>(now) == p.max ? p.min : p.max);
    }
    ASSERT_TRUE(p.Set(other, &after).ok()) << p.key;
    session->SetSolveOptions(after);
    EXPECT_TRUE(pipeline::SameParameterValue(p.Get(session->options()), other)) << p.key;
    EXPECT_TRUE(session->poses().front().detected) << p.key;
  }
  EXPECT_GE(solve_parameters, 3);  // the solver's and the joint refinement's at least
}

}  // namespace
}  // namespace ringcal
