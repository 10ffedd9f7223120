// Why an image holds no ring the search could take, for the camera verdict: the ring's edges are
// there in part (something in front of it, or the image's border through it), or a ring of
// another ratio is there, or nothing like a ring at all. Run only when the search found none.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "camera/ring_segmentation.h"

namespace ringcal {

// `gray` the part of the image searched (the region of interest's, if any).
Verdict WhyNoRing(const cv::Mat& gray, double radius_ratio, const RingSegmentationOptions& o);

}  // namespace ringcal
