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
#include "common/files.h"
#include "common/staged_outputs.h"
#include "io/image_io.h"
#include "io/result.h"
#include "pipeline/overlay.h"
#include "pipeline/parameters.h"

namespace ringcal::cli {

namespace {

struct OverlayCommandOptions {
  std::string dataset, result, out_dir;
};

int RunOverlay(const OverlayCommandOptions& c) {
  auto result = ReadResult(c.result);
  if (!result) return BadInput(result);
  std::vector<std::string> warnings;
  // Detected again as they were for the result (a file from before the result kept them: the
  // defaults).
  pipeline::SessionOptions options;
  if (const Status s = pipeline::ApplyParameterSettings(result->parameters, &options); !s.ok())
    return BadInput(s.code(), FileError(c.result, "its parameters: " + s.message()));
  auto session = pipeline::Session::Open(c.dataset, {}, options, &warnings);
  if (!session) return BadInput(session);
  const Intrinsics k = result->intrinsics ? *result->intrinsics : session->intrinsics();
  const Dataset& d = session->dataset();
  // One picture per pose, none of them an input (the folder may be the dataset's own), all
  // written whole and renamed into place together at the end: a failure leaves the folder as it
  // was (and no folder, if it made it).
  const std::filesystem::path out_dir(c.out_dir);
  std::vector<std::filesystem::path> pictures, inputs = session->InputFiles();
  for (const PoseEntry& pose : d.poses) pictures.push_back(out_dir / (pose.id + ".png"));
  inputs.push_back(c.result);
  if (const Status clash = CheckOutputs(pictures, inputs); !clash.ok()) return BadInput(clash);
  StagedFiles files;
  if (const Status s = files.MakeFolder(out_dir); !s.ok()) return BadInput(s);
  for (const std::filesystem::path& p : pictures)
    if (const Status s = CheckWritable(p); !s.ok()) return BadInput(s);
  ProgressLine progress;
  session->Detect(nullptr, [&](const std::string& stage, double f) { progress.Update(stage, f); });
  // A chessboard's boards as the result saw them: under its intrinsics (the corners' refit).
  if (!d.target.IsRing() && result->intrinsics) session->FitBoardsWith(k);
  int written = 0;
  for (size_t i = 0; i < d.poses.size(); ++i) {
    const PoseEntry& pose = d.poses[i];
    WarnUnreadScans(pose.id, session->poses()[i].unread_scans);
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
    auto bytes = EncodeImage(pictures[i], picture);
    if (!bytes) return BadInput(bytes);
    if (const Status s = files.Add(pictures[i], *bytes); !s.ok()) return BadInput(s);
    ++written;
  }
  progress.Done();
  if (const Status s = files.Commit(); !s.ok()) return BadInput(s);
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
