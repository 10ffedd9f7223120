#include "domain/target.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace ringcal {

std::string DefaultRingRadiiText() {
  char text[64];
  std::snprintf(text, sizeof text, "the ring radii %g m and %g m", kDefaultRingOuterRadius,
                kDefaultRingInnerRadius);
  return text;
}

std::string ToString(TargetType type) {
  return type == TargetType::kChessboard ? "chessboard" : "ring";
}

std::optional<TargetType> TargetTypeFromString(const std::string& name) {
  for (TargetType t : {TargetType::kRing, TargetType::kChessboard})
    if (ToString(t) == name) return t;
  return std::nullopt;
}

namespace {

bool CheckRing(const TargetSpec& t, std::string* why) {
  auto fail = [&](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  if (!std::isfinite(t.outer_radius) || !std::isfinite(t.inner_radius) || t.inner_radius <= 0)
    return fail("target radii must be positive numbers");
  if (t.inner_radius >= t.outer_radius) {
    std::ostringstream s;
    s << "target inner_radius (" << t.inner_radius << " m) must be smaller than outer_radius ("
      << t.outer_radius << " m)";
    return fail(s.str());
  }
  for (const auto& side : {t.board_width, t.board_height})
    if (side && (!std::isfinite(*side) || *side < 2 * t.outer_radius))
      return fail("the board must be larger than the ring (board_width and board_height >= " +
                  std::to_string(2 * t.outer_radius) + " m)");
  return true;
}

bool CheckChessboard(const TargetSpec& t, std::string* why) {
  auto fail = [&](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  const ChessboardSpec& c = t.chessboard;
  for (int n : c.inner_corners)
    if (n < 2 || n > kMaxInnerCorners)
      return fail("target.inner_corners must be two whole numbers from 2 to " +
                  std::to_string(kMaxInnerCorners) +
                  " (inner corners along the width, along "
                  "the height)");
  if (!std::isfinite(c.square) || c.square <= 0)
    return fail("target.square must be a positive number of metres (a square's side)");
  if (!t.board_width || !std::isfinite(*t.board_width) || *t.board_width <= 0)
    return fail("target.board_width must be given for a chessboard, a positive number of metres");
  if (!t.board_height || !std::isfinite(*t.board_height) || *t.board_height <= 0)
    return fail("target.board_height must be given for a chessboard, a positive number of metres");
  for (double o : c.pattern_offset)
    if (!std::isfinite(o)) return fail("target.pattern_offset must be two numbers in metres");
  // findChessboardCornersSB does not say which way round the pattern lies (turned 180 deg it
  // looks the same, and with equal counts 90 deg too): an offset pattern, or a square pattern on
  // an oblong board, would put the board's outline in the wrong place.
  if (c.pattern_offset[0] != 0 || c.pattern_offset[1] != 0)
    return fail(
        "target.pattern_offset must be [0, 0] for now: ringcal cannot yet tell which way round "
        "the pattern lies, so an offset would move the board's outline the wrong way");
  if (c.inner_corners[0] == c.inner_corners[1] && *t.board_width != *t.board_height)
    return fail(
        "target.inner_corners are equal on a board that is not square: the pattern then does "
        "not say which side is the width");
  const double side[2] = {*t.board_width, *t.board_height};
  const char* key[2] = {"board_width", "board_height"};
  for (int a = 0; a < 2; ++a) {
    // The squares' extent, moved by the offset, must stay on the board.
    const double reach = c.PatternSize(a) / 2 + std::abs(c.pattern_offset[a]);
    if (reach > side[a] / 2 + 1e-9) {
      std::ostringstream s;
      s << "target.inner_corners and target.square make a pattern " << c.PatternSize(a)
        << " m across" << (c.pattern_offset[a] != 0 ? " (moved by target.pattern_offset)" : "")
        << ", larger than target." << key[a] << " (" << side[a] << " m)";
      return fail(s.str());
    }
  }
  return true;
}

}  // namespace

bool TargetSpec::Check(std::string* why) const {
  return type == TargetType::kChessboard ? CheckChessboard(*this, why) : CheckRing(*this, why);
}

}  // namespace ringcal
