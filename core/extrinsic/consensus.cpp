#include "extrinsic/consensus.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "common/option_check.h"

namespace ringcal::extrinsic {

bool ConsensusOptions::Check(std::string* why) const {
  return OptionAbove(why, "consensus centre_m", centre_m, 0) &&
         OptionIn(why, "consensus normal_deg", normal_deg, 0, 180) &&
         OptionAtLeast(why, "consensus max_triples", max_triples, 1);
}

std::vector<size_t> ConsensusSet(const std::vector<PosePair>& poses, const ArunOptions& arun,
                                 const ConsensusOptions& o) {
  const size_t n = poses.size();
  if (n < 4) return {};
  std::vector<std::array<size_t, 3>> triples;
  for (size_t a = 0; a < n; ++a)
    for (size_t b = a + 1; b < n; ++b)
      for (size_t c = b + 1; c < n; ++c) triples.push_back({a, b, c});
  const size_t max_triples = static_cast<size_t>(std::max(1, o.max_triples));
  if (triples.size() > max_triples) {
    std::mt19937 rng(o.seed);
    std::shuffle(triples.begin(), triples.end(), rng);
    triples.resize(max_triples);
  }
  std::vector<size_t> best;
  double best_cost = INFINITY;
  for (const auto& t : triples) {
    auto T = ArunInitialGuess({poses[t[0]], poses[t[1]], poses[t[2]]}, arun);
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
        agrees = agrees && dc < o.centre_m && dn < o.normal_deg * M_PI / 180;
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

StatusOr<Rigid3> RobustInitialGuess(const std::vector<PosePair>& poses, const ArunOptions& arun,
                                    const ConsensusOptions& o) {
  const std::vector<size_t> agree = ConsensusSet(poses, arun, o);
  if (agree.empty()) return ArunInitialGuess(poses, arun);
  std::vector<PosePair> inliers;
  for (size_t i : agree) inliers.push_back(poses[i]);
  return ArunInitialGuess(inliers, arun);
}

}  // namespace ringcal::extrinsic
