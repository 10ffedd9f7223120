#include "domain/dataset.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "common/input_limits.h"
#include "common/text_limits.h"

namespace ringcal {

const PoseEntry* Dataset::FindPose(const std::string& id) const {
  for (const PoseEntry& p : poses)
    if (p.id == id) return &p;
  return nullptr;
}

bool IsValidPoseId(const std::string& id, std::string* why) {
  constexpr size_t kMaxPoseId = 64;  // characters
  bool ok = !id.empty() && id.size() <= kMaxPoseId && id[0] != '.';
  for (char c : id)
    ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-');
  if (!ok && why) {
    *why = "pose id '" + ShownText(id) + "' must be 1 to " + std::to_string(kMaxPoseId) +
           " characters of A-Z, a-z, 0-9, '.', '_' and '-', not starting with '.' (ids name "
           "output files)";
  }
  return ok;
}

bool ParseImageRoi(const std::vector<double>& v, ImageRoi* roi, std::string* why) {
  const char* shape = "should be [x, y, width, height] in whole pixels";
  if (v.size() != 4) {
    *why = shape;
    return false;
  }
  for (size_t i = 0; i < 4; ++i)
    if (!(v[i] >= (i < 2 ? 0 : 1)) || v[i] > kMaxImageSidePx || v[i] != std::floor(v[i])) {
      *why = std::string(shape) + ", x and y from 0, width and height from 1, at most " +
             std::to_string(kMaxImageSidePx);
      return false;
    }
  *roi = {static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2]),
          static_cast<int>(v[3])};
  return true;
}

bool ParseLidarBox(const std::vector<double>& min, const std::vector<double>& max, LidarBox* box,
                   std::string* why) {
  for (const std::vector<double>* corner : {&min, &max})
    if (corner->size() != 3 ||
        !std::all_of(corner->begin(), corner->end(), [](double v) { return std::isfinite(v); })) {
      *why = "should be {min: [x, y, z], max: [x, y, z]} in metres";
      return false;
    }
  for (size_t i = 0; i < 3; ++i) {
    if (!(min[i] < max[i])) {
      *why = "should have min below max on every axis";
      return false;
    }
    box->min[i] = min[i];
    box->max[i] = max[i];
  }
  return true;
}

}  // namespace ringcal
