#include "pipeline/parameters.h"

#include "pipeline/parameter_list.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <type_traits>

namespace ringcal::pipeline {

namespace {

std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  return text;
}

std::string Quoted(const std::string& key) {
  return "'" + key + "'";
}

// `text` in lines of at most `width` characters, each after `indent`.
std::string Wrapped(const std::string& text, const std::string& indent, size_t width) {
  std::istringstream words(text);
  std::string out, line, word;
  while (words >> word) {
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      out += indent + line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  return line.empty() ? out : out + indent + line + "\n";
}

}  // namespace

const std::vector<Parameter>& Parameters() {
  static const std::vector<Parameter> registry = MakeParameterList();
  return registry;
}

const Parameter* FindParameter(const std::string& key) {
  for (const Parameter& p : Parameters())
    if (p.key == key) return &p;
  return nullptr;
}

ParameterValue Parameter::Get(const SessionOptions& options) const {
  return get(options);
}

Status Parameter::Set(const ParameterValue& value, SessionOptions* options) const {
  switch (type) {
    case ParameterType::kReal:
    case ParameterType::kInteger: {
      const double* v = std::get_if<double>(&value);
      const bool whole = v && (type == ParameterType::kReal || std::floor(*v) == *v);
      if (!v || !whole || !(*v >= min && *v <= max))
        return Status::Error(
            StatusCode::kBadValue,
            Quoted(key) + " should be " +
                (type == ParameterType::kInteger ? "a whole number" : std::string("a number")) +
                " from " + Number(min) + " to " + Number(max) + (unit.empty() ? "" : " " + unit) +
                (zero_means.empty() ? "" : " (0: " + zero_means + ")") +
                (v ? ", not " + Number(*v) : ""));
      break;
    }
    case ParameterType::kBool:
      if (!std::holds_alternative<bool>(value))
        return Status::Error(StatusCode::kBadValue, Quoted(key) + " should be true or false");
      break;
    case ParameterType::kChoice: {
      const std::string* v = std::get_if<std::string>(&value);
      bool known = false;
      std::string names;
      for (const ParameterChoice& c : choices) {
        known = known || (v && *v == c.value);
        names += (names.empty() ? "" : ", ") + c.value;
      }
      if (!known)
        return Status::Error(StatusCode::kBadValue, Quoted(key) + " should be one of " + names +
                                                        (v ? ", not '" + *v + "'" : ""));
      break;
    }
  }
  put(value, options);
  return Status::Ok();
}

std::string Parameter::Format(const ParameterValue& value) const {
  if (const double* v = std::get_if<double>(&value)) return Number(*v);
  if (const bool* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  return std::get<std::string>(value);
}

StatusOr<ParameterValue> Parameter::Parse(const std::string& text) const {
  switch (type) {
    case ParameterType::kReal:
    case ParameterType::kInteger: {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !std::isfinite(v))
        return Status::Error(StatusCode::kBadValue,
                             Quoted(key) + ": '" + text + "' is not a number");
      return ParameterValue(v);
    }
    case ParameterType::kBool:
      if (text == "true" || text == "on" || text == "yes") return ParameterValue(true);
      if (text == "false" || text == "off" || text == "no") return ParameterValue(false);
      return Status::Error(StatusCode::kBadValue,
                           Quoted(key) + " should be true or false, not '" + text + "'");
    case ParameterType::kChoice:
      break;
  }
  return ParameterValue(text);
}

bool SameParameterValue(const ParameterValue& a, const ParameterValue& b) {
  const double* x = std::get_if<double>(&a);
  const double* y = std::get_if<double>(&b);
  // The panel shows at most a few decimals of a value; equal is to far below the last of them.
  constexpr double kRelativeTolerance = 1e-9;
  if (x && y) return std::abs(*x - *y) <= kRelativeTolerance * (1 + std::abs(*y));
  return a == b;
}

std::optional<ParameterEffect> EffectOfChange(const SessionOptions& before,
                                              const SessionOptions& after) {
  std::optional<ParameterEffect> effect;
  for (const Parameter& p : Parameters()) {
    if (SameParameterValue(p.Get(before), p.Get(after))) continue;
    if (p.effect == ParameterEffect::kDetection) return ParameterEffect::kDetection;
    effect = ParameterEffect::kSolve;
  }
  return effect;
}

std::vector<ParameterSetting> ParameterSettings(const SessionOptions& options) {
  std::vector<ParameterSetting> settings;
  for (const Parameter& p : Parameters()) settings.push_back({p.key, p.Get(options)});
  return settings;
}

Status ApplyParameterSettings(const std::vector<ParameterSetting>& settings,
                              SessionOptions* options) {
  SessionOptions o = *options;
  for (const ParameterSetting& s : settings) {
    const Parameter* p = FindParameter(s.key);
    if (!p)
      return Status::Error(StatusCode::kBadValue, "no parameter " + Quoted(s.key) +
                                                      " (ringcal calibrate "
                                                      "--help-parameters lists them)");
    if (const Status st = p->Set(s.value, &o); !st.ok()) return st;
  }
  *options = o;
  return Status::Ok();
}

Status SetParameterFromText(const std::string& assignment, SessionOptions* options) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    return Status::Error(StatusCode::kBadValue, "--set '" + assignment + "': should be KEY=VALUE");
  const std::string key = assignment.substr(0, eq);
  const Parameter* p = FindParameter(key);
  if (!p)
    return Status::Error(
        StatusCode::kBadValue,
        "--set: no parameter " + Quoted(key) + " (ringcal calibrate --help-parameters lists them)");
  auto value = p->Parse(assignment.substr(eq + 1));
  if (!value) return value.status().Prefixed("--set: ");
  if (const Status s = p->Set(*value, options); !s.ok()) return s.Prefixed("--set: ");
  return Status::Ok();
}

std::string ParametersHelp() {
  const SessionOptions defaults;
  std::ostringstream out;
  out << "Parameters (ringcal calibrate --set KEY=VALUE; the same keys in session and result "
         "files):\n";
  for (const Parameter& p : Parameters()) {
    out << "\n  " << p.key << "  [" << p.group << ", "
        << (p.effect == ParameterEffect::kDetection ? "detection" : "solve only") << "]\n";
    std::string values;
    switch (p.type) {
      case ParameterType::kReal:
      case ParameterType::kInteger:
        values = Number(p.min) + " to " + Number(p.max) + (p.unit.empty() ? "" : " " + p.unit);
        if (p.type == ParameterType::kInteger) values = "whole number, " + values;
        break;
      case ParameterType::kBool:
        values = "true or false";
        break;
      case ParameterType::kChoice:
        for (const ParameterChoice& c : p.choices) values += (values.empty() ? "" : ", ") + c.value;
        break;
    }
    constexpr size_t kHelpWidth = 88;  // characters, for a 100-column terminal with the indent
    out << Wrapped(values + "; default " + p.Format(p.Get(defaults)), "      ", kHelpWidth)
        << Wrapped(p.help, "      ", kHelpWidth);
  }
  return out.str();
}

}  // namespace ringcal::pipeline
