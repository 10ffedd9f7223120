// The entries of the parameter registry (parameters.h), in the panel's order: where each value
// lives in SessionOptions, its range and unit, and why.
#include "pipeline/parameter_list.h"

#include <algorithm>
#include <iterator>
#include <type_traits>

#include "common/input_limits.h"
#include "common/option_check.h"

namespace ringcal::pipeline {

namespace {

// joint_distortion's values and labels, by the number of radial terms refined.
const ParameterChoice kRadialChoices[] = {{"none", "none"}, {"k1", "k1"}, {"k1-k2", "k1 and k2"}};
constexpr int kRadialChoiceCount = static_cast<int>(std::size(kRadialChoices));

// An entry with its key, the panel's box and label; the rest as each sets it.
Parameter Entry(std::string key, std::string group, std::string label) {
  Parameter p;
  p.key = std::move(key);
  p.group = std::move(group);
  p.label = std::move(label);
  return p;
}

// A real value in metres, shown in millimetres.
Parameter Metres(std::string key, std::string group, std::string label, double min, double max) {
  Parameter p = Entry(std::move(key), std::move(group), std::move(label));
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

}  // namespace

std::vector<Parameter> MakeParameterList() {
  std::vector<Parameter> r;
  using O = SessionOptions;
  {
    Parameter p = Entry("camera_model", "Camera", "Intrinsics");
    p.help =
        "Where the camera's intrinsics come from: auto (given with an intrinsics file, else "
        "joint; a chessboard's file is tested on the poses' corners and refitted on them when "
        "they refute it), given (the file's, as they are), joint (two-focal refined with the "
        "lidar's circles), two-focal or one-focal (from the target's views alone)";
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
    Parameter p = Entry("principal_point", "Camera", "Principal point");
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
  {
    Parameter p = Entry("joint_focal", "Camera", "Joint focal lengths");
    p.help =
        "The joint refinement's focal lengths: two (fx and fy free) or one (fx = fy, square "
        "pixels)";
    p.type = ParameterType::kChoice;
    p.effect = ParameterEffect::kSolve;
    p.choices = {{"two", "fx and fy"}, {"one", "one (fx = fy)"}};
    p.get = [](const O& o) {
      return ParameterValue(std::string(o.joint_one_focal ? "one" : "two"));
    };
    p.put = [](const ParameterValue& v, O* o) {
      o->joint_one_focal = std::get<std::string>(v) == "one";
    };
    r.push_back(p);
  }
  {
    Parameter p = Entry("joint_distortion", "Camera", "Joint distortion");
    p.help =
        "The radial distortion the joint refinement estimates with the intrinsics, without an "
        "intrinsics file: none, k1, or k1-k2 (OpenCV's radial terms; a lens whose straight lines "
        "bow)";
    p.type = ParameterType::kChoice;
    p.effect = ParameterEffect::kSolve;
    p.choices.assign(std::begin(kRadialChoices), std::end(kRadialChoices));
    p.get = [](const O& o) {
      return ParameterValue(
          kRadialChoices[std::clamp(o.joint_radial_terms, 0, kRadialChoiceCount - 1)].value);
    };
    p.put = [](const ParameterValue& v, O* o) {
      for (int i = 0; i < kRadialChoiceCount; ++i)
        if (std::get<std::string>(v) == kRadialChoices[i].value) o->joint_radial_terms = i;
    };
    r.push_back(p);
  }
  for (int axis = 0; axis < 2; ++axis) {
    Parameter p = Entry(axis == 0 ? "principal_point_x" : "principal_point_y", "Camera",
                        axis == 0 ? "Principal point x" : "Principal point y");
    p.help = "The principal point held with principal_point = value, px";
    p.unit = "px";
    p.min = 0;
    p.max = kMaxImageSidePx;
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
    Parameter p = Entry("min_edge_coverage", "Camera", "Min. edge coverage");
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
    Parameter p = Entry("max_edge_rms_px", "Camera", "Max. edge RMS");
    p.help = "How far the ring's edge points may lie from their fitted ellipse, RMS, px";
    p.unit = "px";
    p.min = kMinEdgeRmsPx;
    p.max = kMaxEdgeRmsPx;
    p.display_unit = "px";
    Bind(
        &p, [](auto& o) -> auto& { return o.camera.max_edge_rms_px; });
    r.push_back(p);
  }
  {
    Parameter p = Entry("max_inner_radius_misfit", "Camera", "Max. radii misfit");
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
    Parameter p = Entry("min_layers_on_hole", "Lidar", "Min. layers on the hole");
    p.help =
        "How many of the lidar's layers must cross the target's hole (one chord leaves the "
        "circle two places); scans without layers (Livox) are judged by their border points";
    p.type = ParameterType::kInteger;
    p.min = lidar::kFewestLayersOnHole;
    p.max = kMaxLidarLayers;
    p.step = 1;
    Bind(
        &p, [](auto& o) -> auto& { return o.lidar.min_layers_on_hole; });
    r.push_back(p);
  }
  {
    Parameter p =
        Metres("max_radius_misfit", "Lidar", "Max. radius misfit", kMinToleranceM, kMaxToleranceM);
    p.help =
        "How far the hole's radius fitted free from the lidar's border points may be from the "
        "manifest's before the pose is refused, m";
    Bind(
        &p, [](auto& o) -> auto& { return o.lidar.max_radius_misfit; });
    r.push_back(p);
  }
  {
    Parameter p =
        Metres("max_border_rms", "Lidar", "Max. border RMS", kMinToleranceM, kMaxToleranceM);
    p.help = "How far the hole's border points may scatter about the fitted circle, RMS, m";
    Bind(
        &p, [](auto& o) -> auto& { return o.lidar.max_border_rms; });
    r.push_back(p);
  }
  {
    Parameter p = Entry("method", "Solver", "Method");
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
    Parameter p =
        Metres("outlier_floor", "Solver", "Outlier floor", kMinToleranceM, kMaxToleranceM);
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
    Parameter p = Metres("max_translation_sigma", "Solver", "Max. translation 1-sigma", 0,
                         extrinsic::kMaxTranslationSigmaLimit);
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
    Parameter p = Entry("leave_one_out", "Solver", "leave-one-out influence");
    p.help = "Solve again without each pose to say how far it moves the result";
    p.type = ParameterType::kBool;
    p.effect = ParameterEffect::kSolve;
    p.get = [](const O& o) { return ParameterValue(o.solver.leave_one_out); };
    p.put = [](const ParameterValue& v, O* o) { o->solver.leave_one_out = std::get<bool>(v); };
    r.push_back(p);
  }
  return r;
}

}  // namespace ringcal::pipeline
