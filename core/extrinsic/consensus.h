// The robust start of the solve: a RANSAC over triples of poses. Arun's guess on every triple
// (or a fixed sample of them) keeps the one most poses agree with, so that up to half the poses
// may be mismatched pairs, where any median over all of them breaks down.
#pragma once

#include <string>
#include <vector>

#include "common/status.h"
#include "extrinsic/arun.h"
#include "extrinsic/pose_pair.h"

namespace ringcal::extrinsic {

struct ConsensusOptions {
  // A pose agrees with a triple's transform when each of its features' camera centre lies within
  // centre_m of the lidar's carried over and their normals within normal_deg: far above a
  // detection's error (millimetres to a centimetre), far below what a pose of another place gives.
  double centre_m = 0.15;
  double normal_deg = 10.0;
  // Triples tried at most (all of them up to 11 poses); a sample drawn with `seed` beyond, so
  // that the same poses give the same result.
  int max_triples = 500;
  unsigned seed = 12345;
  bool Check(std::string* why) const;
};

// The indices of the poses that agree with the best triple, or none when fewer than four poses
// or no three agree.
std::vector<size_t> ConsensusSet(const std::vector<PosePair>& poses, const ArunOptions& arun,
                                 const ConsensusOptions& o = {});

// Arun on the consensus set (on every pose when there is none): a mismatched pair among the
// poses can turn the plain guess upside down, and the refinement would not recover from that.
StatusOr<Rigid3> RobustInitialGuess(const std::vector<PosePair>& poses, const ArunOptions& arun,
                                    const ConsensusOptions& o = {});

}  // namespace ringcal::extrinsic
