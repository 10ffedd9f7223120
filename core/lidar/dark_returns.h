// A printed board's dark returns. A chessboard's black squares return little light, and a lidar
// measures a weak return long: on the real recording (docs/real-data) a VLP-16 put the black
// squares 8 to 19 mm behind the white ones on every pose, more the farther the board (weaker
// returns). A chessboard's plane is then taken from its bright returns alone; the ring's black
// band gets a range bias of its own in the circle fit (lidar/circle_fit.h).
#pragma once

#include <cstddef>
#include <vector>

namespace ringcal::lidar {

// Which returns are bright: the class above Otsu's threshold (OpenCV's) of the intensities'
// logarithms, when they split into a dark and a bright class (the dark one kMinDarkShare to
// kMaxDarkShare of them, the bright one's mean kMinBrightToDark times the dark one's or more).
// Otherwise, or with an intensity missing (NaN), every return: nothing says which are dark.
std::vector<size_t> BrightReturns(const std::vector<float>& intensities);

// The share of a chessboard's pattern that is black is a half; the white margin around it makes
// the board's share less. Classes far from that are no print.
constexpr double kMinDarkShare = 0.15;
constexpr double kMaxDarkShare = 0.75;
// Bright over dark mean intensity: some 20 on the recording's board; below 3 the classes are
// noise on one surface, not two surfaces.
constexpr double kMinBrightToDark = 3.0;

}  // namespace ringcal::lidar
