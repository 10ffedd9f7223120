// CalibrateOptions::Check: the solver's options, each against its range.
#include "common/option_check.h"
#include "extrinsic/calibrate.h"

namespace ringcal::extrinsic {

bool CalibrateOptions::Check(std::string* why) const {
  // Arun's guess needs two poses with normals (three with centres alone).
  constexpr int kFewestPoses = 2;
  // Below 1 the median pose itself would be an outlier.
  constexpr double kFewestOutlierFactor = 1;
  return arun.Check(why) && consensus.Check(why) && refine.Check(why) &&
         OptionAtLeast(why, "outlier_factor", outlier_factor, kFewestOutlierFactor) &&
         OptionAtLeast(why, "outlier_mads", outlier_mads, 0) &&
         OptionIn(why, "outlier_floor", outlier_floor, kMinToleranceM, kMaxToleranceM) &&
         OptionAtLeast(why, "min_poses", min_poses, kFewestPoses) &&
         OptionAtLeast(why, "recommended_poses", recommended_poses, min_poses) &&
         OptionIn(why, "min_spread_ratio", min_spread_ratio, 0, 1) &&
         OptionAtLeast(why, "camera_scale_sigma", camera_scale_sigma, 0) &&
         OptionIn(why, "max_translation_sigma", max_translation_sigma, 0,
                  kMaxTranslationSigmaLimit);
}

}  // namespace ringcal::extrinsic
