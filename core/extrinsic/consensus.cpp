#include "extrinsic/consensus.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace ringcal::extrinsic {

std::vector<size_t> ConsensusSet(const std::vector<PosePair>& poses, const ArunOptions& o) {
  const size_t n = poses.size();
  if (n < 4) return {};
  std::vector<std::array<size_t, 3>> triples;
  for (size_t a = 0; a < n; ++a)
    for (size_t b = a + 1; b < n; ++b)
      for (size_t c = b + 1; c < n; ++c) triples.push_back({a, b, c});
  if (triples.size() > kMaxConsensusTriples) {
    std::mt19937 rng(kConsensusSeed);
    std::shuffle(triples.begin(), triples.end(), rng);
    triples.resize(kMaxConsensusTriples);
  }
  std::vector<size_t> best;
  double best_cost = INFINITY;
  for (const auto& t : triples) {
    auto T = ArunInitialGuess({poses[t[0]], poses[t[1]], poses[t[2]]}, o);
    if (!T) continue;
    std::vector<size_t> agree;
    double cost = 0;
    for (size_t i = 0; i < n; ++i) {
      // A pose agrees when every one of its features does.
      bool agrees = true;
      double dc_sum = 0;
      for (const FeaturePair& f : poses[i].features) {
        const double dc = (f.camera.centre - *T * f.lidar.centre).norm();
        const double dn =
            std::acos(std::clamp(f.camera.normal.dot(T->rotation() * f.lidar.normal), -1.0, 1.0));
        agrees = agrees && dc < kConsensusCentreM && dn < kConsensusNormalDeg * M_PI / 180;
        dc_sum += dc;
      }
      if (agrees) agree.push_back(i), cost += dc_sum;
    }
    if (agree.size() > best.size() || (agree.size() == best.size() && cost < best_cost))
      best = agree, best_cost = cost;
  }
  if (best.size() < 3) return {};
  return best;
}

StatusOr<Rigid3> RobustInitialGuess(const std::vector<PosePair>& poses, const ArunOptions& o) {
  const std::vector<size_t> agree = ConsensusSet(poses, o);
  if (agree.empty()) return ArunInitialGuess(poses, o);
  std::vector<PosePair> inliers;
  for (size_t i : agree) inliers.push_back(poses[i]);
  return ArunInitialGuess(inliers, o);
}

}  // namespace ringcal::extrinsic
