#include "common/quiet_libraries.h"

#include <glog/logging.h>
#include <pcl/console/print.h>

#include <mutex>

namespace ringcal {

void QuietThirdPartyLogging() {
  static std::once_flag once;
  std::call_once(once, [] {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    FLAGS_minloglevel = google::GLOG_ERROR;
  });
}

}  // namespace ringcal
