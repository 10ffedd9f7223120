// PCL and Ceres (through glog) print their own warnings on stderr: a rank-deficient covariance,
// ICP without correspondences, a PCD reader's complaint. ringcal reports every outcome itself, in
// words naming the file or pose, so those lines are only noise to its users. Their verbosity is
// global in both libraries, so it is set once for the process, not around calls (poses are read
// and solved on several threads at once).
#pragma once

namespace ringcal {

// Keeps PCL's messages and glog's below ERROR off stderr. Idempotent and thread-safe.
void QuietThirdPartyLogging();

}  // namespace ringcal
