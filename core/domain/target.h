// The calibration target: what the board looks like, so that each sensor knows what to find.
// `type` says which board it is (docs/formats.md, `target:`): the paper's ring with a hole, or a
// chessboard printed on a plain board. Every detector and the solver's pairing of features read
// it; adding a board (say N circular holes at known places) adds a type here, its keys, a
// detector per sensor and the feature ids it reports (docs/architecture.md, "Targets").
#pragma once

#include <array>
#include <optional>
#include <string>

namespace ringcal {

// The paper's ring target (section V.A): a black ring 0.33 m outside, 0.23 m inside, whose inside
// is a hole through the board. The default of every radius ringcal takes (m).
inline constexpr double kDefaultRingOuterRadius = 0.33;
inline constexpr double kDefaultRingInnerRadius = 0.23;

// "the ring radii 0.33 m and 0.23 m": what a dataset without a target is taken to hold.
std::string DefaultRingRadiiText();

enum class TargetType { kRing, kChessboard };  // "ring", "chessboard"
std::string ToString(TargetType type);
std::optional<TargetType> TargetTypeFromString(const std::string& name);

// No chessboard anyone prints has more inner corners along a side; it also bounds the corner
// finder's work. The manifest's target, `ringcal simulate` and `ringcal intrinsics` share it.
constexpr int kMaxInnerCorners = 100;

// A chessboard pattern printed on a rectangular board. The pattern's corners count along the
// board's width first: inner_corners = [5, 7] has 5 corners a row along board_width.
struct ChessboardSpec {
  std::array<int, 2> inner_corners{0, 0};  // along board_width, along board_height
  double square = 0;                       // m, side of one square
  std::array<double, 2> pattern_offset{};  // m, pattern centre minus board centre, in the plane
  // The pattern's extent from its first to its last inner corner, and the squares' whole extent.
  double CornerSpan(int axis) const { return (inner_corners[axis] - 1) * square; }
  double PatternSize(int axis) const { return (inner_corners[axis] + 1) * square; }
};

struct TargetSpec {
  TargetType type = TargetType::kRing;
  // The ring: a printed black ring whose inner circle is a hole through the board.
  double outer_radius = kDefaultRingOuterRadius;  // m, outer edge of the printed black ring
  double inner_radius = kDefaultRingInnerRadius;  // m, inner edge of the ring = border of the hole
  std::optional<double> board_width;   // m; the ring's optional, the chessboard's required
  std::optional<double> board_height;  // m
  ChessboardSpec chessboard;           // type chessboard
  bool IsRing() const { return type == TargetType::kRing; }
  // Whether the keys make a board that can exist; sets *why naming the key (target.<key>).
  bool Check(std::string* why) const;
};

}  // namespace ringcal
