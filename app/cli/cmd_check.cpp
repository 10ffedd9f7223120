// `ringcal check DATASET`: reads every file of a dataset and says what is wrong with each (and
// with a region of interest that misses its image or scans), so a user finds a bad scan before a
// calibration run does.
#include <CLI/CLI.hpp>
#include <iomanip>
#include <iostream>
#include <memory>

#include "cli/cli_app.h"
#include "common/files.h"
#include "common/staged_outputs.h"
#include "io/dataset.h"
#include "io/image_io.h"
#include "io/intrinsics_io.h"
#include "io/scan_io.h"

namespace ringcal::cli {

namespace {

struct CheckOptions {
  std::string dataset;
  std::string write_manifest;
};

int RunCheck(const CheckOptions& o) {
  std::vector<std::string> warnings;
  auto dataset = OpenDataset(o.dataset, &warnings);
  for (const std::string& w : warnings) std::cerr << "ringcal: warning: " << w << "\n";
  if (!dataset) return BadInput(dataset);
  if (!o.write_manifest.empty()) {
    if (const Status clash = CheckOutputs({o.write_manifest}, dataset->Files()); !clash.ok())
      return BadInput(clash);
    if (const Status s = CheckWritable(o.write_manifest); !s.ok()) return BadInput(s);
  }

  int problems = 0;
  auto problem = [&](const Status& s) {
    BadInput(s);  // printed like any bad input; the exit status comes once all are listed
    ++problems;
  };
  if (!dataset->camera.intrinsics.empty()) {
    auto k = ReadIntrinsics(dataset->Resolve(dataset->camera.intrinsics));
    if (!k)
      problem(k.status());
    else
      std::cout << "intrinsics: fx " << k->fx << ", fy " << k->fy << ", cx " << k->cx << ", cy "
                << k->cy << ", " << k->distortion.size() << " distortion coefficients\n";
  }
  std::cout << "target: ring radii " << dataset->target.outer_radius << " m / "
            << dataset->target.inner_radius << " m\n";
  std::cout << std::left << std::setw(12) << "pose" << std::setw(12) << "image" << std::setw(7)
            << "scans" << std::setw(10) << "points"
            << "layers\n";
  for (const PoseEntry& pose : dataset->poses) {
    std::string size = "-";
    auto image = ReadImage(dataset->Resolve(pose.image));
    if (!image)
      problem(image.status().Prefixed("pose '" + pose.id + "': "));
    else
      size = std::to_string(image->cols) + "x" + std::to_string(image->rows);
    if (image && pose.image_roi) {
      const ImageRoi& r = *pose.image_roi;
      if (r.x >= image->cols || r.y >= image->rows)
        problem(Status::Error(StatusCode::kInconsistent,
                              "pose '" + pose.id + "': its image_roi starts at (" +
                                  std::to_string(r.x) + ", " + std::to_string(r.y) +
                                  "), outside the " + size + " image"));
    }
    const auto& box = dataset->LidarRoiOf(pose);
    const std::optional<LidarBox>& roi = box;  // none: everywhere
    size_t points = 0, inside = 0;
    bool layers = true;
    for (const std::string& s : pose.scans) {
      auto scan = ReadScan(dataset->Resolve(s));
      if (!scan) {
        problem(scan.status().Prefixed("pose '" + pose.id + "': "));
        continue;
      }
      points += scan->points.size();
      layers = layers && scan->has_layer;
      for (const ScanPoint& p : scan->points) inside += !roi || roi->Contains(p.x, p.y, p.z);
    }
    if (box && points > 0 && inside == 0)
      problem(Status::Error(StatusCode::kInconsistent,
                            "pose '" + pose.id + "': none of its " + std::to_string(points) +
                                " scan points lies inside its lidar region of interest (" +
                                (pose.lidar_roi ? "lidar_roi" : "lidar.roi") + ")"));
    std::cout << std::setw(12) << pose.id << std::setw(12) << size << std::setw(7)
              << pose.scans.size() << std::setw(10) << points
              << (layers ? "from file" : "from elevation") << "\n";
  }
  if (!o.write_manifest.empty()) {
    const Status written = WriteDatasetManifest(*dataset, o.write_manifest);
    if (!written.ok()) return BadInput(written);
    std::cout << "manifest written to " << o.write_manifest << "\n";
  }
  if (problems > 0) {
    std::cerr << "ringcal: " << problems << " problem(s) in " << o.dataset << "\n";
    return kExitBadInput;
  }
  std::cout << dataset->poses.size() << " poses, every file readable\n";
  return kExitOk;
}

}  // namespace

void AddCheckCommand(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<CheckOptions>();
  CLI::App* cmd = app.add_subcommand(
      "check", "Read every file of a dataset (manifest, images, scans, intrinsics) and report");
  cmd->add_option("DATASET", o->dataset, "Dataset folder or its dataset.yaml")->required();
  cmd->add_option("--write-manifest", o->write_manifest,
                  "Write the dataset's manifest (e.g. of a folder paired by name) to this file");
  cmd->callback([o, exit_code] { *exit_code = RunCheck(*o); });
}

}  // namespace ringcal::cli
