#include "test_util.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "geometry/rotation.h"

namespace ringcal::test {

namespace fs = std::filesystem;

TempDir::TempDir() {
  std::string pattern = (fs::temp_directory_path() / "ringcal-test-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

void WriteText(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path DataDir() {
  return RINGCAL_TEST_DATA;
}
fs::path BadDir() {
  return DataDir() / "bad";
}

double Percentile(std::vector<double> values, double q) {
  if (values.empty()) return NAN;
  std::sort(values.begin(), values.end());
  return values[static_cast<size_t>(std::floor(q * (values.size() - 1) + 0.5))];
}

CalibrationResult SampleResult() {
  CalibrationResult r;
  // The paper's simulated rig (section V.A): angles 11, -1, 0.5 deg; t = [-0.2, 0.8, 1.8] m.
  const double d = M_PI / 180.0;
  r.T_camera_lidar =
      Rigid3(MatrixFromRollPitchYaw(11 * d, -1 * d, 0.5 * d), Eigen::Vector3d(-0.2, 0.8, 1.8));
  Eigen::Matrix<double, 6, 6> c = Eigen::Matrix<double, 6, 6>::Identity() * 1e-6;
  c(0, 3) = c(3, 0) = 2.5e-7;
  r.covariance = c;
  Intrinsics k;
  k.fx = 712.5;
  k.fy = 698.25;
  k.cx = 319.5;
  k.cy = 241.125;
  k.distortion = {-0.25, 0.08, 0.001, -0.0005, 0.0};
  k.image_width = 640;
  k.image_height = 480;
  r.intrinsics = k;
  r.camera_model = IntrinsicsSource::kTwoFocal;
  r.intrinsics_sigma = Eigen::Vector4d(4.75, 4.5, 0.0, 3.125);  // cx held
  r.distortion_sigma = Eigen::Vector2d(0.0125, 0.0);            // k2 held
  r.poses = {{"p01", true, 0.0042, "", ReasonCode::kOk, ""},
             {"p02", false, 0.21, "mismatched pair: residual 21 cm", ReasonCode::kDisagrees, ""}};
  r.residual_rms = 0.0051;
  r.created = "2026-12-13T11:00:00Z";
  r.software = "ringcal test";
  return r;
}

const char* const kRosCameraInfo = R"(image_width: 640
image_height: 480
camera_name: narrow_stereo
camera_matrix:
  rows: 3
  cols: 3
  data: [700.5, 0, 320.25, 0, 690.75, 240.5, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.2, 0.05, 0.001, 0.002, 0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
)";

}  // namespace ringcal::test
