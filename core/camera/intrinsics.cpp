#include "camera/intrinsics.h"

#include <cmath>
#include <sstream>

#include "common/input_limits.h"

namespace ringcal {

std::string ToString(IntrinsicsSource model) {
  switch (model) {
    case IntrinsicsSource::kGiven:
      return "given";
    case IntrinsicsSource::kOneFocal:
      return "one-focal";
    case IntrinsicsSource::kTwoFocal:
      return "two-focal";
    case IntrinsicsSource::kJoint:
      return "joint";
    case IntrinsicsSource::kCorners:
      return "corners";
  }
  return "given";
}

std::optional<IntrinsicsSource> IntrinsicsSourceFromString(const std::string& name) {
  for (IntrinsicsSource m :
       {IntrinsicsSource::kGiven, IntrinsicsSource::kOneFocal, IntrinsicsSource::kTwoFocal,
        IntrinsicsSource::kJoint, IntrinsicsSource::kCorners})
    if (ToString(m) == name) return m;
  return std::nullopt;
}

std::string ToString(LensModel lens) {
  return lens == LensModel::kFisheye ? "fisheye" : "pinhole";
}

std::optional<LensModel> LensModelFromString(const std::string& name) {
  for (LensModel m : {LensModel::kPinhole, LensModel::kFisheye})
    if (ToString(m) == name) return m;
  return std::nullopt;
}

Eigen::Matrix3d Intrinsics::K() const {
  Eigen::Matrix3d k;
  k << fx, 0, cx, 0, fy, cy, 0, 0, 1;
  return k;
}

bool Intrinsics::HasDistortion() const {
  if (lens == LensModel::kFisheye) return true;
  for (double d : distortion)
    if (d != 0.0) return true;
  return false;
}

bool IsValidDistortionLength(LensModel lens, size_t n) {
  if (lens == LensModel::kFisheye) return n == 0 || n == 4;
  return n == 0 || n == 4 || n == 5 || n == 8 || n == 12 || n == 14;
}

bool Intrinsics::Check(std::string* why) const {
  auto fail = [&](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  for (double v : {fx, fy, cx, cy})
    if (!std::isfinite(v)) return fail("the camera matrix holds NaN or infinite values");
  if (fx <= 0 || fy <= 0) {
    std::ostringstream s;
    s << "the focal lengths must be positive (fx = " << fx << ", fy = " << fy << ")";
    return fail(s.str());
  }
  for (double d : distortion)
    if (!std::isfinite(d)) return fail("the distortion coefficients hold NaN or infinite values");
  if (!IsValidDistortionLength(lens, distortion.size()))
    return fail("there are " + std::to_string(distortion.size()) + " distortion coefficients; " +
                (lens == LensModel::kFisheye ? "a fisheye lens takes 4 (k1..k4)"
                                             : "a pinhole lens takes 4, 5, 8, 12 or 14 (OpenCV)"));
  if (image_width < 0 || image_height < 0) return fail("the image size is negative");
  if (image_width > kMaxImageSidePx || image_height > kMaxImageSidePx)
    return fail("the image size is above " + std::to_string(kMaxImageSidePx) + " px a side");
  return true;
}

}  // namespace ringcal
