#include "pipeline/parameters.h"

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

// A real value in metres, shown in millimetres.
Parameter Metres(std::string key, std::string group, std::string label, double min, double max) {
  Parameter p;
  p.key = std::move(key);
  p.group = std::move(group);
  p.label = std::move(label);
  p.unit = "m";
  p.min = min;
  p.max = max;
  p.display_scale = 1000;
  p.display_unit = "mm";
  p.decimals = 0;
  p.step = 1;
  return p;
}

// A number at `field(options)` (a reference into SessionOptions, const or not).
template <typename Field>
void Bind(Parameter* p, Field field) {
  p->get = [field](const SessionOptions& o) { return ParameterValue(double(field(o))); };
  p->put = [field](const ParameterValue& v, SessionOptions* o) {
    using T = std::remove_reference_t<decltype(field(*o))>;
    field(*o) = static_cast<T>(std::get<double>(v));
  };
}

std::vector<Parameter> MakeRegistry() {
  std::vector<Parameter> r;
  using O = SessionOptions;
  {
    Parameter p;
    p.key = "camera_model";
    p.group = "Camera";
    p.label = "Intrinsics";
    p.help =
        "Where the camera's intrinsics come from: auto (given with an intrinsics file, else "
        "joint), given (the file's, as they are), joint (two-focal refined with the lidar's "
        "circles), two-focal or one-focal (from the target's views alone)";
    p.type = ParameterType::kChoice;
    p.choices = {{"auto", "given with a file, else joint"},
                 {"given", "given (intrinsics file)"},
                 {"joint", "joint, target and lidar"},
                 {"two-focal", "two-focal, from the target"},
                 {"one-focal", "one-focal, from the target"}};
    p.get = [](const O& o) {
      return ParameterValue(o.camera_model ? ToString(*o.camera_model) : std::string("auto"));
    };
    p.put = [](const ParameterValue& v, O* o) {
      const std::string& name = std::get<std::string>(v);
      if (name == "auto")
        o->camera_model.reset();
      else
        o->camera_model = IntrinsicsSourceFromString(name);
    };
    r.push_back(p);
  }
  {
    Parameter p;
    p.key = "principal_point";
    p.group = "Camera";
    p.label = "Principal point";
    p.help =
        "With intrinsics estimated: auto (the intrinsics file's when there is one, else free), "
        "free, centre (held at the image centre), given (held at the file's) or value (held at "
        "principal_point_x, principal_point_y)";
    p.type = ParameterType::kChoice;
    for (PrincipalPoint pp : {PrincipalPoint::kAuto, PrincipalPoint::kFree, PrincipalPoint::kCentre,
                              PrincipalPoint::kGiven, PrincipalPoint::kValue})
      p.choices.push_back({ToString(pp), ""});
    p.choices[0].label = "the file's, else free";
    p.choices[1].label = "free";
    p.choices[2].label = "image centre";
    p.choices[3].label = "the file's";
    p.choices[4].label = "the value below";
    p.get = [](const O& o) { return ParameterValue(ToString(o.principal_point)); };
    p.put = [](const ParameterValue& v, O* o) {
      for (PrincipalPoint pp :
           {PrincipalPoint::kAuto, PrincipalPoint::kFree, PrincipalPoint::kCentre,
            PrincipalPoint::kGiven, PrincipalPoint::kValue})
        if (ToString(pp) == std::get<std::string>(v)) o->principal_point = pp;
    };
    r.push_back(p);
  }
  // Pixel coordinates: any image ringcal reads is narrower than this (io/image_header.h).
  constexpr double kMaxPixelCoordinate = 100000;
  for (int axis = 0; axis < 2; ++axis) {
    Parameter p;
    p.key = axis == 0 ? "principal_point_x" : "principal_point_y";
    p.group = "Camera";
    p.label = axis == 0 ? "Principal point x" : "Principal point y";
    p.help = "The principal point held with principal_point = value, px";
    p.unit = "px";
    p.min = 0;
    p.max = kMaxPixelCoordinate;
    p.display_unit = "px";
    p.decimals = 1;
    p.step = 1;
    p.applies_when_key = "principal_point";
    p.applies_when_value = "value";
    Bind(
        &p, [axis](auto& o) -> auto& { return o.principal_point_value[axis]; });
    r.push_back(p);
  }
  {
    Parameter p;
    p.key = "min_edge_coverage";
    p.group = "Camera";
    p.label = "Min. edge coverage";
    p.help =
        "The share of each of the ring's fitted edges that must be seen in the image; a pose "
        "below it is refused (occluded or cut by the image's border)";
    p.min = 0;
    p.max = 1;
    p.step = 0.05;
    Bind(
        &p, [](auto& o) -> auto& { return o.camera.min_edge_coverage; });
    r.push_back(p);
  }
  {
    Parameter p;
    p.key = "max_edge_rms_px";
    p.group = "Camera";
    p.label = "Max. edge RMS";
    p.help = "How far the ring's edge points may lie from their fitted ellipse, RMS, px";
    p.unit = "px";
    p.min = 0.1;
    p.max = 50;
    p.display_unit = "px";
    Bind(
        &p, [](auto& o) -> auto& { return o.camera.max_edge_rms_px; });
    r.push_back(p);
  }
  {
    Parameter p;
    p.key = "max_inner_radius_misfit";
    p.group = "Camera";
    p.label = "Max. radii misfit";
    p.help =
        "How far the ring's inner edge, measured on the plane its outer edge gives, may be from "
        "the manifest's inner radius, as a share of it, before the pose is refused (a wrong "
        "radius in the manifest); 0: no check";
    p.min = 0;
    p.max = 1;
    p.zero_means = "no check";
    p.display_scale = 100;
    p.display_unit = "%";
    p.decimals = 1;
    p.step = 0.5;
    Bind(
        &p, [](auto& o) -> auto& { return o.camera.max_inner_radius_misfit; });
    r.push_back(p);
  }
  {
    Parameter p;
    p.key = "min_layers_on_hole";
    p.group = "Lidar";
    p.label = "Min. layers on the hole";
    p.help =
        "How many of the lidar's layers must cross the target's hole (one chord leaves the "
        "circle two places); scans without layers (Livox) are judged by their border points";
    p.type = ParameterType::kInteger;
    p.min = 2;
    p.max = 1000;
    p.step = 1;
    Bind(
        &p, [](auto& o) -> auto& { return o.lidar.min_layers_on_hole; });
    r.push_back(p);
  }
  {
    Parameter p = Metres("max_radius_misfit", "Lidar", "Max. radius misfit", 0.001, 1);
    p.help =
        "How far the hole's radius fitted free from the lidar's border points may be from the "
        "manifest's before the pose is refused, m";
    Bind(
        &p, [](auto& o) -> auto& { return o.lidar.max_radius_misfit; });
    r.push_back(p);
  }
  {
    Parameter p = Metres("max_border_rms", "Lidar", "Max. border RMS", 0.001, 1);
    p.help = "How far the hole's border points may scatter about the fitted circle, RMS, m";
    Bind(
        &p, [](auto& o) -> auto& { return o.lidar.max_border_rms; });
    r.push_back(p);
  }
  {
    Parameter p;
    p.key = "method";
    p.group = "Solver";
    p.label = "Method";
    p.help =
        "refine (the robust refinement of every correspondence), arun (the closed-form initial "
        "guess only) or icp (PCL's ICP, a reference)";
    p.type = ParameterType::kChoice;
    p.effect = ParameterEffect::kSolve;
    p.choices = {{"refine", "robust refinement"},
                 {"arun", "Arun's closed form only"},
                 {"icp", "PCL ICP (reference)"}};
    p.get = [](const O& o) { return ParameterValue(extrinsic::ToString(o.solver.method)); };
    p.put = [](const ParameterValue& v, O* o) {
      o->solver.method = *extrinsic::MethodFromString(std::get<std::string>(v));
    };
    r.push_back(p);
  }
  {
    Parameter p = Metres("outlier_floor", "Solver", "Outlier floor", 0.001, 1);
    p.effect = ParameterEffect::kSolve;
    p.help =
        "A pose is set aside as an outlier only when its residual is above this too (besides 3 "
        "times the median and the median plus 5 robust deviations), m";
    p.step = 5;
    Bind(
        &p, [](auto& o) -> auto& { return o.solver.outlier_floor; });
    r.push_back(p);
  }
  {
    Parameter p = Metres("max_translation_sigma", "Solver", "Max. translation 1-sigma", 0, 10);
    p.effect = ParameterEffect::kSolve;
    p.zero_means = "no limit";
    p.help =
        "A result whose translation 1-sigma is above this is refused, not presented (exit 3 on "
        "the command line), m; 0: no limit";
    Bind(
        &p, [](auto& o) -> auto& { return o.solver.max_translation_sigma; });
    r.push_back(p);
  }
  {
    Parameter p;
    p.key = "leave_one_out";
    p.group = "Solver";
    p.label = "leave-one-out influence";
    p.help = "Solve again without each pose to say how far it moves the result";
    p.type = ParameterType::kBool;
    p.effect = ParameterEffect::kSolve;
    p.get = [](const O& o) { return ParameterValue(o.solver.leave_one_out); };
    p.put = [](const ParameterValue& v, O* o) { o->solver.leave_one_out = std::get<bool>(v); };
    r.push_back(p);
  }
  return r;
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
  static const std::vector<Parameter> registry = MakeRegistry();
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
            Quoted(key) + " should be " +
            (type == ParameterType::kInteger ? "a whole number" : std::string("a number")) +
            " from " + Number(min) + " to " + Number(max) + (unit.empty() ? "" : " " + unit) +
            (zero_means.empty() ? "" : " (0: " + zero_means + ")") +
            (v ? ", not " + Number(*v) : ""));
      break;
    }
    case ParameterType::kBool:
      if (!std::holds_alternative<bool>(value))
        return Status::Error(Quoted(key) + " should be true or false");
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
        return Status::Error(Quoted(key) + " should be one of " + names +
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
        return Status::Error(Quoted(key) + ": '" + text + "' is not a number");
      return ParameterValue(v);
    }
    case ParameterType::kBool:
      if (text == "true" || text == "on" || text == "yes") return ParameterValue(true);
      if (text == "false" || text == "off" || text == "no") return ParameterValue(false);
      return Status::Error(Quoted(key) + " should be true or false, not '" + text + "'");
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
      return Status::Error("no parameter " + Quoted(s.key) +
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
    return Status::Error("--set '" + assignment + "': should be KEY=VALUE");
  const std::string key = assignment.substr(0, eq);
  const Parameter* p = FindParameter(key);
  if (!p)
    return Status::Error("--set: no parameter " + Quoted(key) +
                         " (ringcal calibrate --help-parameters lists them)");
  auto value = p->Parse(assignment.substr(eq + 1));
  if (!value) return Status::Error("--set: " + value.message());
  if (const Status s = p->Set(*value, options); !s.ok())
    return Status::Error("--set: " + s.message());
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
