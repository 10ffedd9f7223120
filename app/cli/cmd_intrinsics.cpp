// `ringcal intrinsics --chessboard COLSxROWS --square M IMAGES... -o camera.yaml`: camera
// intrinsics from chessboard photos (Zhang's method, OpenCV), written as OpenCV FileStorage YAML.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <memory>

#include "camera/chessboard.h"
#include "cli/cli_app.h"
#include "common/files.h"
#include "common/staged_outputs.h"
#include "io/intrinsics_io.h"

namespace ringcal::cli {

namespace {

struct IntrinsicsCommandOptions {
  std::string chessboard;
  double square = ChessboardOptions{}.square;  // m
  std::vector<std::string> images;
  std::string output = "camera.yaml";
  bool fix_aspect = false;
  std::string lens = "pinhole";
};

int RunIntrinsics(const IntrinsicsCommandOptions& c) {
  ChessboardOptions o;
  if (std::sscanf(c.chessboard.c_str(), "%dx%d", &o.columns, &o.rows) != 2)
    return BadInput(StatusCode::kBadValue, "--chessboard '" + c.chessboard +
                                               "' should be COLSxROWS inner corners, e.g. 9x6");
  o.square = c.square;
  o.fix_aspect_ratio = c.fix_aspect;
  o.lens = c.lens == "fisheye" ? LensModel::kFisheye : LensModel::kPinhole;
  std::vector<std::filesystem::path> images(c.images.begin(), c.images.end());
  if (const Status clash = CheckOutputs({c.output}, images); !clash.ok()) return BadInput(clash);
  if (const Status s = CheckWritable(c.output); !s.ok()) return BadInput(s);
  auto calib = CalibrateFromChessboards(images, o);
  if (!calib) return BadInput(calib);
  for (const std::string& s : calib->skipped) std::cerr << "ringcal: warning: " << s << "\n";
  const Status s = WriteIntrinsicsOpenCv(calib->intrinsics, c.output);
  if (!s.ok()) return BadInput(s);
  const Intrinsics& k = calib->intrinsics;
  std::printf(
      "%s  fx %.3f  fy %.3f  cx %.3f  cy %.3f  (%zu of %zu images, RMS %.3f px)\nwritten to %s\n",
      ToString(k.lens).c_str(), k.fx, k.fy, k.cx, k.cy, calib->used.size(), images.size(),
      calib->rms_px, c.output.c_str());
  return kExitOk;
}

}  // namespace

void AddIntrinsicsCommand(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<IntrinsicsCommandOptions>();
  CLI::App* cmd = app.add_subcommand("intrinsics", "Camera intrinsics from chessboard images");
  cmd->add_option("--chessboard", o->chessboard, "Inner corners, COLSxROWS (e.g. 9x6)")->required();
  cmd->add_option("--square", o->square, "Square size, m")->capture_default_str();
  cmd->add_option("IMAGES", o->images, "Chessboard images")->required();
  cmd->add_option("-o,--output", o->output, "Intrinsics file (OpenCV YAML)")->capture_default_str();
  cmd->add_flag("--fix-aspect-ratio", o->fix_aspect, "Constrain fx = fy (pinhole only)");
  cmd->add_option("--lens", o->lens, "pinhole (OpenCV's 5 coefficients) or fisheye (cv::fisheye)")
      ->check(CLI::IsMember({"pinhole", "fisheye"}))
      ->capture_default_str();
  cmd->callback([o, exit_code] { *exit_code = RunIntrinsics(*o); });
}

}  // namespace ringcal::cli
