// The parameters a user may turn, each said once: its key, unit, range, default, whether the
// detections depend on it or only the solve, and its help. The workbench's Parameters panel is
// built from this list, `ringcal calibrate --set KEY=VALUE` reads it (`--help-parameters` prints
// it), and the session and result files store every entry under its key: a range is the same
// wherever a value comes from.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/status.h"
#include "domain/result.h"
#include "pipeline/session.h"

namespace ringcal::pipeline {

enum class ParameterType { kReal, kInteger, kBool, kChoice };

// What changing the value costs: the poses detected again, or only the solve run again.
enum class ParameterEffect { kDetection, kSolve };

struct ParameterChoice {
  std::string value;  // as in files and on the command line
  std::string label;  // as in the panel
};

struct Parameter {
  std::string key;    // in files and --set
  std::string group;  // the panel's box: "Camera", "Lidar" or "Solver"
  std::string label;  // the panel's
  std::string help;
  ParameterType type = ParameterType::kReal;
  ParameterEffect effect = ParameterEffect::kDetection;
  // Real and integer values: the unit they are stored and set in ("m", "px", "" for a share or a
  // count), and their range, both ends allowed.
  std::string unit;
  double min = 0, max = 0;
  std::string zero_means;  // what 0 means when it turns a check off ("no check"), else empty
  std::vector<ParameterChoice> choices;  // kChoice
  // How the panel shows a real value: times display_scale, in display_unit, to `decimals`
  // places, stepping by `step` (in the shown unit).
  double display_scale = 1;
  std::string display_unit;
  int decimals = 2;
  double step = 0.1;
  // Only meaningful with another parameter at a value ("principal_point" = "value"); empty: always.
  std::string applies_when_key, applies_when_value;
  // Where the value lives in SessionOptions; `put` is given values Set has checked.
  std::function<ParameterValue(const SessionOptions&)> get;
  std::function<void(const ParameterValue&, SessionOptions*)> put;

  ParameterValue Get(const SessionOptions& options) const;
  // The value checked (type, range, choice: the message names the key); options untouched when
  // it is refused.
  Status Set(const ParameterValue& value, SessionOptions* options) const;
  // The value as printed and as typed after --set KEY=: 0.02, true, joint.
  std::string Format(const ParameterValue& value) const;
  // Text as typed after --set KEY= (a number in `unit`, true/false, one of the choices).
  StatusOr<ParameterValue> Parse(const std::string& text) const;
};

// Every parameter, in the panel's order.
const std::vector<Parameter>& Parameters();
const Parameter* FindParameter(const std::string& key);

// Whether two values of a parameter are the same to far below what the panel shows.
bool SameParameterValue(const ParameterValue& a, const ParameterValue& b);

// What going from `before` to `after` takes again: none when no parameter changed (an edit undone
// before it was applied), the solve when only solve parameters did, else the detection.
std::optional<ParameterEffect> EffectOfChange(const SessionOptions& before,
                                              const SessionOptions& after);

// Every parameter's value, in the registry's order, for the session and result files.
std::vector<ParameterSetting> ParameterSettings(const SessionOptions& options);
// Settings read from a file, checked and applied: an unknown key or a value out of range is
// refused naming it, and then none is applied.
Status ApplyParameterSettings(const std::vector<ParameterSetting>& settings,
                              SessionOptions* options);
// "KEY=VALUE" as typed on the command line.
Status SetParameterFromText(const std::string& assignment, SessionOptions* options);

// The --help-parameters table: key, unit, range or choices, default, effect, help.
std::string ParametersHelp();

}  // namespace ringcal::pipeline
