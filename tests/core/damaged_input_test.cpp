// Every reader, given hundreds of randomly damaged copies of a good file (bytes changed, the file
// cut short, pieces dropped, inserted or repeated, numbers swapped for extreme ones), returns
// either a value or an error that names the file: no crash, no exception escaping. The hand-made
// cases of bad_input_test.cpp say what the messages must be; this is the net beneath them, for the
// damage nobody thought of (a scan copied off a full disk, a manifest edited by hand).
#include <gtest/gtest.h>

#include <cstdlib>
#include <functional>
#include <random>
#include <regex>

#include "io/dataset.h"
#include "io/image_io.h"
#include "io/intrinsics_io.h"
#include "io/result.h"
#include "io/scan_io.h"
#include "pipeline/session_file.h"
#include "test_util.h"

namespace ringcal {
namespace {

namespace fs = std::filesystem;

const fs::path kSample = test::DataDir() / "../../resources/sample";
// Copies per file; RINGCAL_DAMAGED_COPIES=20000 makes a longer soak of the same test.
const int kDamagedCopies = [] {
  const char* n = std::getenv("RINGCAL_DAMAGED_COPIES");
  return n ? std::max(20, std::atoi(n)) : 250;
}();

// One random damage to `bytes`; `text` files also get numbers swapped for awkward ones.
std::string Damage(std::string bytes, bool text, std::mt19937& rng) {
  auto pick = [&rng](size_t n) { return std::uniform_int_distribution<size_t>(0, n)(rng); };
  const size_t n = bytes.size();
  switch (std::uniform_int_distribution<int>(0, text ? 5 : 4)(rng)) {
    case 0:  // a few bytes changed
      for (int k = 0, m = 1 + static_cast<int>(pick(7)); k < m && n > 0; ++k)
        bytes[pick(n - 1)] = static_cast<char>(pick(255));
      return bytes;
    case 1:  // cut short
      return bytes.substr(0, pick(n));
    case 2: {  // a piece dropped
      const size_t at = pick(n), len = std::min(pick(64), n - at);
      return bytes.erase(at, len);
    }
    case 3: {  // random bytes inserted
      std::string junk(1 + pick(31), '\0');
      for (char& c : junk) c = static_cast<char>(pick(255));
      return bytes.insert(pick(n), junk);
    }
    case 4: {  // a piece repeated
      const size_t at = pick(n), len = std::min(pick(200), n - at);
      return bytes.insert(pick(n), bytes.substr(at, len));
    }
    default: {  // one number swapped for an extreme or malformed one
      static const std::regex number(R"(-?[0-9]+(\.[0-9]+)?(e-?[0-9]+)?)");
      static const char* awkward[] = {"1e308",
                                      "-1e308",
                                      "1e999",
                                      "nan",
                                      ".nan",
                                      "inf",
                                      "-0",
                                      "-7",
                                      "0",
                                      "1e-320",
                                      "99999999999999999999",
                                      "",
                                      "[",
                                      "{",
                                      "\"x\"",
                                      "0x1p3"};
      std::vector<std::pair<size_t, size_t>> spans;
      for (auto it = std::sregex_iterator(bytes.begin(), bytes.end(), number);
           it != std::sregex_iterator(); ++it)
        spans.emplace_back(static_cast<size_t>(it->position()), static_cast<size_t>(it->length()));
      if (spans.empty()) return bytes;
      const auto [at, len] = spans[pick(spans.size() - 1)];
      return bytes.replace(at, len, awkward[pick(std::size(awkward) - 1)]);
    }
  }
}

// Writes damaged copies of `good` to `path` and reads each back with `read`, which returns the
// error message ("" when the copy was accepted). Returns how many copies were refused.
int ReadDamagedCopies(const std::string& good, bool text, const fs::path& path, unsigned seed,
                      const std::function<std::string(const fs::path&)>& read) {
  std::mt19937 rng(seed);
  int refused = 0;
  for (int copy = 0; copy < kDamagedCopies; ++copy) {
    std::string damaged = good;  // one to three damages, one on top of the other
    for (int k = std::uniform_int_distribution<int>(1, 3)(rng); k > 0; --k)
      damaged = Damage(damaged, text, rng);
    test::WriteText(path, damaged);
    std::string message;
    EXPECT_NO_THROW(message = read(path)) << "copy " << copy << " of " << path.filename();
    if (message.empty()) continue;
    ++refused;
    EXPECT_NE(message.find(path.filename().string()), std::string::npos)
        << "copy " << copy << ": the message does not name the file: " << message;
  }
  return refused;
}

std::string ScanMessage(const fs::path& p) {
  return ReadScan(p).message();
}

// At least some copies must be refused, or the damage did not reach the reader.
void ExpectSomeRefused(int refused, const char* what) {
  EXPECT_GT(refused, kDamagedCopies / 20) << what << ": " << refused << " of " << kDamagedCopies;
  std::printf("%s: %d of %d damaged copies refused, the rest read\n", what, refused,
              kDamagedCopies);
}

TEST(DamagedInput, DatasetManifest) {
  test::TempDir dir;
  fs::copy(kSample, dir.path(), fs::copy_options::recursive);
  {  // the sample's manifest with regions of interest too, so that damage reaches their keys
    auto d = ReadDatasetManifest(dir / "dataset.yaml");
    ASSERT_TRUE(d.ok());
    d->lidar.roi = LidarBox{{-1, -20, -3}, {40, 20, 5}};
    d->poses[0].image_roi = ImageRoi{10, 20, 300, 200};
    d->poses[1].lidar_roi = LidarBox{{0, -5, -2}, {20, 5, 2}};
    ASSERT_TRUE(WriteDatasetManifest(*d, dir / "dataset.yaml").ok());
  }
  const std::string good = test::ReadText(dir / "dataset.yaml");
  ASSERT_TRUE(ReadDatasetManifest(dir / "dataset.yaml").ok());
  ExpectSomeRefused(ReadDamagedCopies(good, true, dir / "dataset.yaml", 1,
                                      [](const fs::path& p) {
                                        std::vector<std::string> warnings;
                                        return ReadDatasetManifest(p, &warnings).message();
                                      }),
                    "dataset.yaml");
}

TEST(DamagedInput, ScansInEveryEncoding) {
  test::TempDir dir;
  const auto scan = ReadScan(kSample / "p01/scan_000.pcd");
  ASSERT_TRUE(scan.ok()) << scan.message();
  Scan small = *scan;
  small.points.resize(200);  // ASCII copies stay small enough to damage quickly
  const std::pair<const char*, PcdEncoding> encodings[] = {
      {"binary.pcd", PcdEncoding::kBinary},
      {"compressed.pcd", PcdEncoding::kBinaryCompressed},
      {"ascii.pcd", PcdEncoding::kAscii}};
  unsigned seed = 10;
  for (const auto& [name, encoding] : encodings) {
    ASSERT_TRUE(
        WriteScanPcd(encoding == PcdEncoding::kAscii ? small : *scan, dir / name, encoding).ok());
    const std::string good = test::ReadText(dir / name);
    ExpectSomeRefused(
        ReadDamagedCopies(good, encoding == PcdEncoding::kAscii,
                          dir / (std::string("damaged_") + name), seed++, ScanMessage),
        name);
  }
  // KITTI: x, y, z, intensity as float32, 16 bytes a point.
  std::string kitti;
  for (const auto& p : scan->points) {
    const float v[4] = {p.x, p.y, p.z, p.intensity};
    kitti.append(reinterpret_cast<const char*>(v), sizeof v);
  }
  ExpectSomeRefused(ReadDamagedCopies(kitti, false, dir / "damaged.bin", seed++, ScanMessage),
                    "kitti.bin");
  // PLY, ASCII.
  std::string ply = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(small.points.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\n"
                    "property float intensity\nproperty ushort ring\nend_header\n";
  for (const auto& p : small.points)
    ply += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + " " +
           std::to_string(p.intensity) + " " + std::to_string(p.layer) + "\n";
  test::WriteText(dir / "good.ply", ply);
  ASSERT_TRUE(ReadScan(dir / "good.ply").ok()) << ReadScan(dir / "good.ply").message();
  ExpectSomeRefused(ReadDamagedCopies(ply, true, dir / "damaged.ply", seed++, ScanMessage),
                    "ascii.ply");
}

TEST(DamagedInput, Image) {
  test::TempDir dir;
  const std::string good = test::ReadText(kSample / "p01/image.png");
  ExpectSomeRefused(ReadDamagedCopies(good, false, dir / "image.png", 20,
                                      [](const fs::path& p) { return ReadImage(p).message(); }),
                    "image.png");
}

TEST(DamagedInput, IntrinsicsOpenCvAndRos) {
  test::TempDir dir;
  const std::string opencv = test::ReadText(kSample / "camera.yaml");
  const std::string ros = test::kRosCameraInfo;
  test::WriteText(dir / "ros_good.yaml", ros);
  ASSERT_TRUE(ReadIntrinsics(kSample / "camera.yaml").ok());
  ASSERT_TRUE(ReadIntrinsics(dir / "ros_good.yaml").ok());
  auto read = [](const fs::path& p) { return ReadIntrinsics(p).message(); };
  ExpectSomeRefused(ReadDamagedCopies(opencv, true, dir / "opencv.yaml", 30, read),
                    "camera.yaml (OpenCV)");
  ExpectSomeRefused(ReadDamagedCopies(ros, true, dir / "ros.yaml", 31, read), "ros.yaml");
}

TEST(DamagedInput, ResultsInJsonAndYaml) {
  test::TempDir dir;
  auto read = [](const fs::path& p) { return ReadResult(p).message(); };
  ExpectSomeRefused(
      ReadDamagedCopies(ResultToJson(test::SampleResult()), true, dir / "result.json", 40, read),
      "result.json");
  ExpectSomeRefused(
      ReadDamagedCopies(ResultToYaml(test::SampleResult()), true, dir / "result.yaml", 41, read),
      "result.yaml");
}

TEST(DamagedInput, SessionFile) {
  test::TempDir dir;
  pipeline::SessionFile session;
  session.dataset = fs::canonical(kSample);
  session.rejected = {{"p03", "board half out of view"}};
  session.result = test::SampleResult();
  ASSERT_TRUE(pipeline::WriteSessionFile(session, dir / "good.ringcal").ok());
  ExpectSomeRefused(
      ReadDamagedCopies(test::ReadText(dir / "good.ringcal"), true, dir / "damaged.ringcal", 50,
                        [](const fs::path& p) { return pipeline::ReadSessionFile(p).message(); }),
      "session.ringcal");
}

}  // namespace
}  // namespace ringcal
