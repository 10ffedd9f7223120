// Which pose would help a calibration most, from the poses it used: the workbench's "what next"
// line adds it after a solve.
#pragma once

#include <QString>
#include <vector>

#include "pipeline/session.h"

namespace ringcal::ui {

// A sentence asking for a pose the used ones lack (the board turned, or nearer or farther), from
// their lidar circles; "" when they vary enough.
QString PoseToAdd(const std::vector<const pipeline::PoseState*>& used);

// The solver's next-pose hint as a sentence: where to hold the board, and what it would do to the
// worst-determined axis.
QString NextPoseSentence(const extrinsic::NextPoseHint& hint);

}  // namespace ringcal::ui
