// A chessboard target's pose, for the session: the camera's board (corners, PnP), the lidar's
// board candidates among the clutter, the choice of each pose's candidate by what every pose
// agrees on, and the features the solver takes from them.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "domain/dataset.h"
#include "domain/scan.h"
#include "extrinsic/pose_pair.h"
#include "pipeline/session.h"

namespace ringcal::pipeline {

// Both detectors on one pose of a chessboard target: state->board_camera and ->board_candidates,
// and the likeliest candidate in state->lidar (ChooseBoards may pick another).
void DetectBoardPose(const cv::Mat& gray, const std::vector<Scan>& scans, const Dataset& dataset,
                     const PoseEntry& entry, const Intrinsics& intrinsics,
                     const SessionOptions& options, PoseState* state);

// deg: the camera's and the lidar's board normals, under the rotation most poses agree on, lie
// this close on the real recording (0.3 to 1.8 deg, docs/real-data); the static clutter's planes
// do not turn with the board.
constexpr double kBoardNormalAgreementDeg = 3.0;
// A lidar board whose normal is looser than that (few layers on it) is given this many of its
// 1-sigma instead: 3 sigma keeps 99.7 % of true boards.
constexpr double kBoardNormalSigmas = 3.0;

// Which lidar candidate is each pose's board: the one whose normal, under the rotation that the
// most poses' candidates agree on (from every two poses' normals), lies within
// kBoardNormalAgreementDeg (or kBoardNormalSigmas of its normal's 1-sigma) of the camera board's. A
// pose whose candidates none agree is not usable, and says so. Needs three poses with a camera
// board; with fewer the likeliest candidate stays.
void ChooseBoards(std::vector<PoseState>* poses);

// The board feature both sensors measured of a detected pose; with `camera`, the camera's board
// that one (the same corners under other intrinsics).
extrinsic::PosePair BoardPair(const PoseState& pose);
extrinsic::PosePair BoardPair(const PoseState& pose, const ChessboardCameraDetection& camera);

// The camera board's detection as the pose's camera side (what the views, verdicts and pairs read).
void TakeCameraBoard(const ChessboardCameraDetection& board, PoseState* state);

}  // namespace ringcal::pipeline
