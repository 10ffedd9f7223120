#include "io/target_yaml.h"

#include <cmath>

#include "io/yaml_util.h"

namespace ringcal {

namespace {

// A list of exactly two numbers (whole ones when `whole`) at target.<key>.
bool GetPair(const YAML::Node& node, const std::string& key, bool whole, double out[2],
             std::string* why) {
  const std::string shape = "key 'target." + key + "' should be a list of two " +
                            (whole ? "whole numbers" : "numbers in metres");
  if (!node.IsSequence() || node.size() != 2) {
    *why = shape;
    return false;
  }
  for (size_t i = 0; i < 2; ++i) {
    std::string err;
    const auto v = yaml::Get<double>(node[i], "target." + key, "a number", &err);
    if (!v || !err.empty() || !std::isfinite(*v) || (whole && std::floor(*v) != *v)) {
      *why = shape;
      return false;
    }
    out[i] = *v;
  }
  return true;
}

}  // namespace

bool ParseTarget(const YAML::Node& node, TargetSpec* t, std::vector<std::string>* warnings,
                 std::string* why, StatusCode* code) {
  // The kind of every refusal below but a missing key's: a value of the wrong type or shape.
  *code = StatusCode::kBadValue;
  if (!node.IsMap()) {
    *why = "key 'target' should be a mapping";
    return false;
  }
  std::string err;
  if (auto type = yaml::Get<std::string>(node["type"], "target.type", "a string", &err)) {
    const auto parsed = TargetTypeFromString(*type);
    if (!parsed) {
      *why = "key 'target.type' is '" + *type + "': ringcal knows 'ring' and 'chessboard'";
      return false;
    }
    t->type = *parsed;
  }
  const char* num = "a number in metres";
  t->board_width = yaml::Get<double>(node["board_width"], "target.board_width", num, &err);
  t->board_height = yaml::Get<double>(node["board_height"], "target.board_height", num, &err);
  if (t->IsRing()) {
    yaml::WarnUnknownKeys(node,
                          {"type", "outer_radius", "inner_radius", "board_width", "board_height"},
                          "target.", warnings);
    if (auto v = yaml::Get<double>(node["outer_radius"], "target.outer_radius", num, &err))
      t->outer_radius = *v;
    if (auto v = yaml::Get<double>(node["inner_radius"], "target.inner_radius", num, &err))
      t->inner_radius = *v;
  } else {
    yaml::WarnUnknownKeys(
        node, {"type", "inner_corners", "square", "board_width", "board_height", "pattern_offset"},
        "target.", warnings);
    ChessboardSpec& c = t->chessboard;
    double pair[2];
    if (!node["inner_corners"].IsDefined()) {
      *why = "key 'target.inner_corners' is missing (inner corners along the width, the height)";
      *code = StatusCode::kNotFound;
      return false;
    }
    if (!GetPair(node["inner_corners"], "inner_corners", true, pair, why)) return false;
    // Counts beyond kMaxInnerCorners (and int's range) become -1, which TargetSpec::Check refuses
    // with its bound.
    for (int a = 0; a < 2; ++a)
      c.inner_corners[a] = std::abs(pair[a]) <= kMaxInnerCorners ? int(pair[a]) : -1;
    if (auto v = yaml::Get<double>(node["square"], "target.square", num, &err)) c.square = *v;
    if (err.empty() && !node["square"].IsDefined()) {
      *why = "key 'target.square' is missing (a square's side in metres)";
      *code = StatusCode::kNotFound;
      return false;
    }
    if (node["pattern_offset"].IsDefined() && !node["pattern_offset"].IsNull()) {
      if (!GetPair(node["pattern_offset"], "pattern_offset", false, pair, why)) return false;
      c.pattern_offset = {pair[0], pair[1]};
    }
  }
  if (!err.empty()) {
    *why = err;
    return false;
  }
  return true;
}

void EmitTarget(YAML::Emitter& out, const TargetSpec& t) {
  out << YAML::BeginMap;
  if (!t.IsRing()) out << YAML::Key << "type" << YAML::Value << ToString(t.type);
  if (t.IsRing()) {
    out << YAML::Key << "outer_radius" << YAML::Value << t.outer_radius;
    out << YAML::Key << "inner_radius" << YAML::Value << t.inner_radius;
  } else {
    const ChessboardSpec& c = t.chessboard;
    out << YAML::Key << "inner_corners" << YAML::Value << YAML::Flow
        << std::vector<int>(c.inner_corners.begin(), c.inner_corners.end());
    out << YAML::Key << "square" << YAML::Value << c.square;
  }
  if (t.board_width) out << YAML::Key << "board_width" << YAML::Value << *t.board_width;
  if (t.board_height) out << YAML::Key << "board_height" << YAML::Value << *t.board_height;
  if (!t.IsRing() && (t.chessboard.pattern_offset[0] != 0 || t.chessboard.pattern_offset[1] != 0))
    out << YAML::Key << "pattern_offset" << YAML::Value << YAML::Flow
        << std::vector<double>(t.chessboard.pattern_offset.begin(),
                               t.chessboard.pattern_offset.end());
  out << YAML::EndMap;
}

}  // namespace ringcal
