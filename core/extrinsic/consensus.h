// The robust start of the solve: a RANSAC over triples of poses. Arun's guess on every triple
// (or a fixed sample of them) keeps the one most poses agree with, so that up to half the poses
// may be mismatched pairs, where any median over all of them breaks down.
#pragma once

#include <vector>

#include "common/status.h"
#include "extrinsic/arun.h"
#include "extrinsic/pose_pair.h"

namespace ringcal::extrinsic {

// A pose agrees with a triple's transform when each of its features' camera centre lies within
// this of the lidar's carried over (m) and their normals within kConsensusNormalDeg: far above a
// detection's error (millimetres to a centimetre), far below what a pose of another place gives.
constexpr double kConsensusCentreM = 0.15;
constexpr double kConsensusNormalDeg = 10.0;
// Triples tried at most (all of them up to 11 poses); a sample drawn with a fixed seed beyond,
// so that the same poses give the same result.
constexpr size_t kMaxConsensusTriples = 500;
constexpr unsigned kConsensusSeed = 12345;

// The indices of the poses that agree with the best triple, or none when fewer than four poses
// or no three agree.
std::vector<size_t> ConsensusSet(const std::vector<PosePair>& poses, const ArunOptions& o);

// Arun on the consensus set (on every pose when there is none): a mismatched pair among the
// poses can turn the plain guess upside down, and the refinement would not recover from that.
StatusOr<Rigid3> RobustInitialGuess(const std::vector<PosePair>& poses, const ArunOptions& o);

}  // namespace ringcal::extrinsic
