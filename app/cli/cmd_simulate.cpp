// `ringcal simulate OUTDIR`: a synthetic dataset with known ground truth (paper section V.A).
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/cli_app.h"
#include "cli/progress.h"
#include "domain/target.h"
#include "lidar/lidar_detector.h"
#include "sim/lidar_presets.h"
#include "sim/number_text.h"
#include "sim/simulator.h"

namespace ringcal::cli {

namespace {

struct SimulateCommandOptions {
  std::string out_dir;
  std::string preset = "default";
  std::string lidar = "paper";
  std::optional<double> mount_height, scan_time;
  std::optional<int> min_layers;
  bool no_ring_field = false;
  std::optional<int> poses, scans, layers;
  uint64_t seed = sim::SimulationOptions{}.seed;
  double pixel_noise = sim::SimulationOptions{}.contour_noise_px;
  std::optional<double> lidar_noise, image_noise, distance_min, distance_max;
  std::string ground_truth;
  std::string distortion;
  std::string lens = "pinhole";
  std::optional<double> focal, field_of_view;
  std::vector<std::string> faults;
  std::string image_format = "png";
  bool no_intrinsics = false;
  bool no_ground = false;
  std::string target = "ring";
  std::string inner_corners;
  std::optional<double> square, board_width, board_height;
};

// "k1,k2,p1,p2[,k3...]"
bool ParseNumbers(const std::string& text, std::vector<double>* out) {
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    try {
      size_t used = 0;
      out->push_back(std::stod(item, &used));
      if (used != item.size()) return false;
    } catch (const std::exception&) {
      return false;
    }
  }
  return !out->empty();
}

// "mismatched=2", "occluded", "second-board=1", "second-target=1", "few-layers=1"
std::string ApplyFault(const std::string& spec, sim::Faults* f) {
  const size_t eq = spec.find('=');
  const std::string name = spec.substr(0, eq);
  constexpr int kDefaultFaultCount = 1;  // a fault named without a count: one pose (or pair)
  int count = kDefaultFaultCount;
  if (eq != std::string::npos) {
    try {
      count = std::stoi(spec.substr(eq + 1));
    } catch (const std::exception&) {
      return "--fault '" + spec + "': the count is not a whole number";
    }
  }
  if (name == "mismatched")
    f->mismatched_pairs = count;
  else if (name == "occluded")
    f->occluded = count;
  else if (name == "second-board")
    f->second_board = count;
  else if (name == "second-target")
    f->second_target = count;
  else if (name == "few-layers")
    f->few_layers = count;
  else
    return "--fault '" + spec +
           "': unknown fault (mismatched, occluded, second-board, second-target, "
           "few-layers)";
  return "";
}

// The chessboard keys onto the recording's board; "" or the message naming the bad key.
std::string ApplyChessboard(const SimulateCommandOptions& c, sim::SimulationOptions* o) {
  const bool keys = !c.inner_corners.empty() || c.square || c.board_width || c.board_height;
  if (c.target != "chessboard")
    return keys ? "--inner-corners, --square, --board-width and --board-height describe a "
                  "chessboard (--target chessboard)"
                : "";
  sim::BoardShape board = sim::SimulationOptions::RecordedChessboard();
  if (!c.inner_corners.empty()) {
    std::vector<double> n;
    if (!ParseNumbers(c.inner_corners, &n) || n.size() != 2 || n[0] != std::floor(n[0]) ||
        n[1] != std::floor(n[1]) || std::abs(n[0]) > kMaxInnerCorners ||
        std::abs(n[1]) > kMaxInnerCorners)
      return "--inner-corners '" + c.inner_corners + "' should be two whole numbers up to " +
             std::to_string(kMaxInnerCorners) + ", as 5,7";
    board.chessboard->inner_corners = {static_cast<int>(n[0]), static_cast<int>(n[1])};
  }
  if (c.square) board.chessboard->square = *c.square;
  if (c.board_width) board.width = *c.board_width;
  if (c.board_height) board.height = *c.board_height;
  o->UseChessboard(board);
  return "";
}

int RunSimulate(const SimulateCommandOptions& c) {
  sim::SimulationOptions o =
      c.preset == "paper" ? sim::SimulationOptions::Paper() : sim::SimulationOptions::Default();
  o.seed = c.seed;
  if (const std::string bad = ApplyChessboard(c, &o); !bad.empty())
    return BadInput(StatusCode::kBadValue, bad);
  auto lidar = sim::LidarPreset(c.lidar);
  if (!lidar) return BadInput(lidar.status().Prefixed("--lidar: "));
  o.lidar = *lidar;
  if (c.layers && !o.lidar.elevation_table_deg.empty())
    return BadInput(StatusCode::kInconsistent,
                    "--layers sets the paper lidar's uniform fan; --lidar " + c.lidar +
                        " has its own elevation table");
  if (c.layers && o.lidar.pattern == sim::ScanPattern::kRosette)
    return BadInput(StatusCode::kInconsistent, "--layers: --lidar " + c.lidar + " has no layers");
  if (c.scan_time) {
    if (o.lidar.pattern != sim::ScanPattern::kRosette)
      return BadInput(StatusCode::kInconsistent,
                      "--scan-time is the integration time of a non-repetitive lidar (livox-*)");
    o.lidar.rosette.scan_time_s = *c.scan_time;
  }
  if (c.no_ring_field) o.lidar.ring_field = false;
  if (c.min_layers) o.min_layers_crossing = *c.min_layers;
  if (c.mount_height) o.ground_height = *c.mount_height;
  if (c.poses) o.poses = *c.poses;
  if (c.scans) o.scans_per_pose = *c.scans;
  if (c.layers) o.lidar.layers = *c.layers;
  if (c.lidar_noise) o.lidar.range_noise = *c.lidar_noise;
  if (c.image_noise) o.render.noise_levels = *c.image_noise;
  if (c.distance_min) o.distance_min = *c.distance_min;
  if (c.distance_max) o.distance_max = *c.distance_max;
  o.contour_noise_px = c.pixel_noise;
  o.image_format = c.image_format;
  o.write_intrinsics = !c.no_intrinsics;
  if (c.no_ground) o.ground_height = 0;
  if (c.lens == "fisheye") o.camera = sim::SimulationOptions::FisheyeCamera();
  if (c.field_of_view) {
    if (c.lens != "fisheye")
      return BadInput(StatusCode::kInconsistent,
                      "--field-of-view is a fisheye lens's (--lens fisheye)");
    o.render.field_of_view_deg = *c.field_of_view;
  }
  if (c.focal) {
    if (!(*c.focal > 0)) return BadInput(StatusCode::kBadValue, "--focal must be positive");
    o.camera.fy *= *c.focal / o.camera.fx;
    o.camera.fx = *c.focal;
  }
  if (!c.distortion.empty()) {
    o.camera.distortion.clear();
    if (!ParseNumbers(c.distortion, &o.camera.distortion))
      return BadInput(StatusCode::kBadValue,
                      "--distortion '" + c.distortion + "' should be numbers separated by commas");
  }
  for (const std::string& f : c.faults) {
    const std::string bad = ApplyFault(f, &o.faults);
    if (!bad.empty()) return BadInput(StatusCode::kBadValue, bad);
  }
  ProgressLine progress;
  auto summary = sim::SimulateDataset(
      o, c.out_dir, c.ground_truth,
      [&](const std::string& stage, double fraction) { progress.Update(stage, fraction); });
  progress.Done();
  if (!summary) return BadInput(summary);
  std::cout << "simulated " << summary->poses << " poses x " << o.scans_per_pose << " scans in "
            << summary->seconds << " s\n"
            << "dataset:      " << summary->dataset.string() << "\n"
            << "ground truth: " << summary->ground_truth.string() << "\n"
            << "per-pose truth: " << summary->truth_poses.string() << "\n";
  return kExitOk;
}

}  // namespace

void AddSimulateCommand(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<SimulateCommandOptions>();
  // The defaults the help states, from where they are set: the two presets, the paper lidar
  // (--lidar's default), a rosette's scan, the fisheye, and the recorded chessboard as
  // UseChessboard holds it.
  using sim::NumberText;
  const sim::SimulationOptions preset = sim::SimulationOptions::Default();
  const sim::SimulationOptions paper = sim::SimulationOptions::Paper();
  const sim::LidarModel paper_lidar{};
  const Intrinsics fisheye = sim::SimulationOptions::FisheyeCamera();
  sim::SimulationOptions held = preset;
  held.UseChessboard(sim::SimulationOptions::RecordedChessboard());
  const sim::BoardShape& board = held.target;
  const std::string corners = std::to_string(board.chessboard->inner_corners[0]) + "," +
                              std::to_string(board.chessboard->inner_corners[1]);
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Write a synthetic dataset (lidar scans, camera images) with its ground truth");
  cmd->add_option("OUTDIR", o->out_dir, "Folder to create (must not exist, or be empty)")
      ->required();
  cmd->add_option("--preset", o->preset, "default (bumper lidar, windshield camera) or paper")
      ->check(CLI::IsMember({"default", "paper"}))
      ->capture_default_str();
  cmd->add_option("--poses", o->poses,
                  "Number of target poses (default " + std::to_string(preset.poses) + "; paper " +
                      std::to_string(paper.poses) + ")");
  cmd->add_option("--scans", o->scans,
                  "Scans per pose (default " + std::to_string(preset.scans_per_pose) + "; paper " +
                      std::to_string(paper.scans_per_pose) + ")");
  cmd->add_option("--seed", o->seed, "Random seed; the same seed gives the same bytes")
      ->capture_default_str();
  cmd->add_option("--pixel-noise", o->pixel_noise,
                  "Also write ring contours with this much Gaussian noise, pixels (the paper's "
                  "sigma_b; 0 = no contour file)")
      ->capture_default_str();
  cmd->add_option(
      "--lidar-noise", o->lidar_noise,
      "Range noise along the beam, m (default " + NumberText(paper_lidar.range_noise) + ")");
  cmd->add_option("--image-noise", o->image_noise,
                  "Image intensity noise, grey levels (default " +
                      NumberText(preset.render.noise_levels) + ")");
  std::string lidars;
  for (const std::string& n : sim::LidarPresetNames()) lidars += (lidars.empty() ? "" : ", ") + n;
  cmd->add_option("--lidar", o->lidar,
                  "Lidar model: " + lidars +
                      " (docs/simulator.md lists their layers, columns and fields of view)")
      ->capture_default_str();
  cmd->add_option("--layers", o->layers,
                  "Layers of the paper lidar (default " + std::to_string(paper_lidar.layers) +
                      ", " + NumberText(paper_lidar.layer_spacing_deg) + " deg apart)");
  cmd->add_option("--min-layers", o->min_layers,
                  "Layers that must cross each pose's hole (default: every layer of the paper "
                  "lidar, " +
                      std::to_string(lidar::kFewestLayersOnHole) + " of the others)");
  cmd->add_option("--scan-time", o->scan_time,
                  "Integration time of one scan of a non-repetitive lidar, s (default " +
                      NumberText(sim::RosetteModel{}.scan_time_s) + ")");
  cmd->add_option(
      "--mount-height", o->mount_height,
      "Height of the lidar over the ground, m (default " + NumberText(preset.ground_height) + ")");
  cmd->add_flag("--no-ring-field", o->no_ring_field,
                "Write the scans without their layer (ring) field");
  cmd->add_option("--distance-min", o->distance_min,
                  "Nearest target distance, m (default " + NumberText(preset.distance_min) + ")");
  cmd->add_option("--distance-max", o->distance_max,
                  "Farthest target distance, m (default " + NumberText(preset.distance_max) + ")");
  cmd->add_option("--lens", o->lens,
                  "pinhole (" + std::to_string(preset.camera.image_width) + "x" +
                      std::to_string(preset.camera.image_height) + ") or fisheye (" +
                      std::to_string(fisheye.image_width) + "x" +
                      std::to_string(fisheye.image_height) + ", fx " + NumberText(fisheye.fx) +
                      ", the real recording's k1..k4)")
      ->check(CLI::IsMember({"pinhole", "fisheye"}))
      ->capture_default_str();
  cmd->add_option("--distortion", o->distortion,
                  "Lens distortion: k1,k2,p1,p2[,k3] (pinhole, OpenCV) or k1,k2,k3,k4 (fisheye)");
  cmd->add_option("--focal", o->focal, "Focal length fx, pixels (fy keeps its ratio to fx)");
  cmd->add_option("--field-of-view", o->field_of_view,
                  "A fisheye's field of view, deg: no light beyond half of it off the axis "
                  "(default: as far as its polynomial grows)");
  cmd->add_option("--fault", o->faults,
                  "Inject a fault: mismatched=N (pairs), occluded=N, second-board=N, "
                  "second-target=N, few-layers=N");
  cmd->add_option("--image-format", o->image_format, "png or jpg")
      ->check(CLI::IsMember({"png", "jpg"}))
      ->capture_default_str();
  cmd->add_flag("--no-intrinsics", o->no_intrinsics,
                "Leave camera.yaml out of the dataset (intrinsics to be estimated)");
  cmd->add_flag("--no-ground", o->no_ground, "No ground plane");
  cmd->add_option("--target", o->target,
                  "ring (the paper's) or chessboard (the real recording's board: " + corners +
                      " inner corners of " + NumberText(board.chessboard->square) + " m on " +
                      NumberText(board.width) + " x " + NumberText(board.height) + " m, " +
                      NumberText(held.distance_min) + " to " + NumberText(held.distance_max) +
                      " m away, turned up to " + NumberText(held.roll_max_deg) + " deg)")
      ->check(CLI::IsMember({"ring", "chessboard"}))
      ->capture_default_str();
  cmd->add_option(
      "--inner-corners", o->inner_corners,
      "Chessboard inner corners along the board's width, along its height (" + corners + ")");
  cmd->add_option("--square", o->square,
                  "Chessboard square side, m (" + NumberText(board.chessboard->square) + ")");
  cmd->add_option("--board-width", o->board_width,
                  "Chessboard board width, m (" + NumberText(board.width) + ")");
  cmd->add_option("--board-height", o->board_height,
                  "Chessboard board height, m (" + NumberText(board.height) + ")");
  cmd->add_option("--ground-truth", o->ground_truth,
                  "Where to write the ground truth (default OUTDIR/ground_truth.json)");
  cmd->callback([o, exit_code] { *exit_code = RunSimulate(*o); });
}

}  // namespace ringcal::cli
