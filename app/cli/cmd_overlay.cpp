// `ringcal overlay DATASET RESULT -o DIR`: one PNG per pose with the lidar impacts projected into
// the image, coloured by range, and the lidar's hole circle (magenta) over the detected ring
// (green).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>
#include <opencv2/imgproc.hpp>

#include "cli/cli_app.h"
#include "cli/progress.h"
#include "io/image_io.h"
#include "pipeline/overlay.h"

namespace ringcal::cli {

namespace {

struct OverlayCommandOptions {
  std::string dataset, result, out_dir;
};

int RunOverlay(const OverlayCommandOptions& c) {
  auto result = ReadResult(c.result);
  if (!result) return BadInput(result.message());
  std::vector<std::string> warnings;
  pipeline::SessionOptions options;
  auto session = pipeline::Session::Open(c.dataset, {}, options, &warnings);
  if (!session) return BadInput(session.message());
  const Intrinsics k = result->intrinsics ? *result->intrinsics : session->intrinsics();
  std::error_code ec;
  std::filesystem::create_directories(c.out_dir, ec);
  if (ec) return BadInput("'" + c.out_dir + "': cannot create the folder: " + ec.message());
  ProgressLine progress;
  session->Detect(nullptr, [&](const std::string& stage, double f) { progress.Update(stage, f); });
  const Dataset& d = session->dataset();
  int written = 0;
  for (size_t i = 0; i < d.poses.size(); ++i) {
    const PoseEntry& pose = d.poses[i];
    progress.Update("drawing pose " + std::to_string(i + 1) + "/" + std::to_string(d.poses.size()),
                    static_cast<double>(i) / d.poses.size());
    auto overlay = pipeline::PoseOverlay(d, pose, &session->poses()[i], result->T_camera_lidar, k);
    if (!overlay) {
      std::cerr << "ringcal: warning: pose '" << pose.id << "': " << overlay.message() << "\n";
      continue;
    }
    cv::Mat& picture = *overlay;
    cv::putText(picture, pose.id, cv::Point(8, 22), cv::FONT_HERSHEY_SIMPLEX, 0.6,
                cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
    const auto path = std::filesystem::path(c.out_dir) / (pose.id + ".png");
    const Status s = WriteImage(path, picture);
    if (!s.ok()) return BadInput(s.message());
    ++written;
  }
  progress.Done();
  std::cout << written << " overlay images written to " << c.out_dir << "\n";
  return kExitOk;
}

}  // namespace

void AddOverlayCommand(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<OverlayCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "overlay", "Draw each pose's lidar impacts, coloured by range, over its image");
  cmd->add_option("DATASET", o->dataset, "Dataset folder or its dataset.yaml")->required();
  cmd->add_option("RESULT", o->result, "Result file")->required();
  cmd->add_option("-o,--output", o->out_dir, "Folder for the PNG images")->required();
  cmd->callback([o, exit_code] { *exit_code = RunOverlay(*o); });
}

}  // namespace ringcal::cli
