#include "pipeline/report_html.h"

#include <yaml-cpp/binary.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/version.h"
#include "io/png_jpeg.h"
#include "pipeline/overlay.h"
#include "pipeline/summary_text.h"

namespace ringcal::pipeline {

namespace {

// The report's inline pictures: JPEG quality 88 keeps a report of 8 poses below a megabyte with
// the rings' edges still sharp.
constexpr int kReportJpegQuality = 88;

std::string Escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string Format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// The picture as an <img> with its JPEG inline (a report of 8 poses stays below a megabyte).
std::string InlineJpeg(const cv::Mat& picture, const std::string& alt) {
  std::string jpeg, why;
  if (!EncodeJpeg(picture, kReportJpegQuality, &jpeg, &why)) return "";
  return "<img alt=\"" + Escape(alt) + "\" src=\"data:image/jpeg;base64," +
         YAML::EncodeBase64(reinterpret_cast<const unsigned char*>(jpeg.data()), jpeg.size()) +
         "\">";
}

// Horizontal bars of each pose's residual (mm), unused poses in grey, as inline SVG.
std::string ResidualChart(const CalibrationResult& r) {
  double top = 1e-9;
  for (const PoseOutcome& p : r.poses) top = std::max(top, 1000 * p.residual_rms);
  const int row = 22, label = 70, width = 520;
  std::ostringstream s;
  s << "<svg class=\"chart\" width=\"" << label + width + 60 << "\" height=\""
    << row * r.poses.size() + 10 << "\" role=\"img\" aria-label=\"residual per pose, mm\">";
  int y = 4;
  for (const PoseOutcome& p : r.poses) {
    const double mm = 1000 * p.residual_rms;
    const int w = static_cast<int>(width * mm / top);
    s << "<text x=\"0\" y=\"" << y + 14 << "\">" << Escape(p.id) << "</text><rect x=\"" << label
      << "\" y=\"" << y << "\" width=\"" << w << "\" height=\"" << row - 6 << "\" fill=\""
      << (p.used ? "#3b78b0" : "#b0b0b0") << "\"/><text x=\"" << label + w + 6 << "\" y=\""
      << y + 14 << "\">" << Format("%.2f", mm) << (p.used ? "" : " (not used)") << "</text>";
    y += row;
  }
  s << "</svg>";
  return s.str();
}

std::string IntrinsicsTable(const CalibrationResult& r, const Intrinsics& k) {
  std::ostringstream s;
  s << "<table><tr><th>source</th><td>" << Escape(ToString(r.camera_model))
    << "</td></tr><tr><th>lens</th><td>" << Escape(ToString(k.lens))
    << "</td></tr><tr><th>fx, fy [px]</th><td>" << Format("%.3f", k.fx) << ", "
    << Format("%.3f", k.fy) << "</td></tr><tr><th>cx, cy [px]</th><td>" << Format("%.3f", k.cx)
    << ", " << Format("%.3f", k.cy) << "</td></tr><tr><th>distortion</th><td>";
  if (k.distortion.empty()) s << "none";
  for (size_t i = 0; i < k.distortion.size(); ++i)
    s << (i ? ", " : "") << Format("%.6g", k.distortion[i]);
  s << "</td></tr><tr><th>image [px]</th><td>" << k.image_width << " x " << k.image_height
    << "</td></tr></table>";
  return s.str();
}

const char* kStyle = R"(<style>
body { font-family: sans-serif; margin: 2em auto; max-width: 70em; color: #222; }
h1 { font-size: 1.5em; } h2 { font-size: 1.2em; margin-top: 1.6em; }
pre { background: #f4f4f4; padding: 0.8em; overflow-x: auto; }
table { border-collapse: collapse; } th, td { padding: 0.2em 0.8em; text-align: left; }
th { color: #555; font-weight: normal; }
.chart text { font: 13px sans-serif; }
figure { display: inline-block; vertical-align: top; margin: 0 1em 1em 0; width: 32em; }
figure img { width: 100%; }
figcaption { font-size: 0.9em; } .bad { color: #b00020; }
</style>)";

}  // namespace

std::string CalibrationReportHtml(const Session& session, const CalibrationResult& result,
                                  const std::string& summary, const ProgressFn& progress) {
  const Dataset& d = session.dataset();
  const Intrinsics k = result.intrinsics ? *result.intrinsics : session.intrinsics();
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>ringcal "
       "calibration: "
    << Escape(d.root.filename().string()) << "</title>\n"
    << kStyle
    << "</head><body>\n<h1>ringcal calibration report</h1>\n<table><tr><th>dataset</th><td>"
    << Escape(std::filesystem::absolute(d.root).lexically_normal().string())
    << "</td></tr><tr><th>created</th><td>" << Escape(result.created)
    << "</td></tr><tr><th>software</th><td>" << Escape(result.software)
    << "</td></tr><tr><th>target</th><td>ring radii " << Format("%.3f", d.target.outer_radius)
    << " m and " << Format("%.3f", d.target.inner_radius) << " m (hole)</td></tr></table>\n"
    << "<h2>Transform</h2>\n<pre>" << Escape(summary) << "</pre>\n";
  if (session.IntrinsicsEstimated() && session.intrinsics_estimate())
    h << "<pre>"
      << Escape(FormatIntrinsicsEstimate(session.camera_model(), *session.intrinsics_estimate()))
      << "</pre>\n";
  h << "<h2>Camera intrinsics</h2>\n"
    << IntrinsicsTable(result, k) << "\n"
    << "<h2>Residual per pose [mm]</h2>\n"
    << ResidualChart(result) << "\n"
    << "<h2>Poses</h2>\n<p>Lidar impacts coloured by range over each image; the camera's ring "
       "ellipses in green, the lidar's hole circle in magenta, a pose's regions of interest in "
       "violet.</p>\n<div>\n";
  for (size_t i = 0; i < d.poses.size(); ++i) {
    const PoseEntry& entry = d.poses[i];
    if (progress)
      progress("report: pose " + std::to_string(i + 1) + "/" + std::to_string(d.poses.size()),
               static_cast<double>(i) / static_cast<double>(d.poses.size()));
    const PoseState& state = session.poses()[i];
    const auto outcome = std::find_if(result.poses.begin(), result.poses.end(),
                                      [&](const PoseOutcome& p) { return p.id == entry.id; });
    h << "<figure>";
    const auto overlay = PoseOverlay(d, entry, &state, result.T_camera_lidar, k);
    if (overlay)
      h << InlineJpeg(*overlay, entry.id + " overlay");
    else
      h << "<p class=\"bad\">" << Escape(overlay.message()) << "</p>";
    h << "<figcaption><b>" << Escape(entry.id) << "</b>: ";
    if (outcome == result.poses.end())
      h << "<span class=\"bad\">not in the calibration: " << Escape(state.Verdict()) << "</span>";
    else if (outcome->used)
      h << "used, residual " << Format("%.2f", 1000 * outcome->residual_rms) << " mm";
    else
      h << "<span class=\"bad\">not used: " << Escape(outcome->reason) << "</span>";
    if (!state.load_error.empty())
      h << "<br>" << Escape(state.load_error);
    else
      h << "<br>camera: " << Escape(state.camera.verdict)
        << "; lidar: " << Escape(state.lidar.verdict);
    if (const auto& r = entry.image_roi)
      h << "<br>camera region: " << r->width << " x " << r->height << " px at (" << r->x << ", "
        << r->y << ")";
    if (const auto& box = d.LidarRoiOf(entry))
      h << "<br>lidar box: (" << Format("%.2f", box->min[0]) << ", " << Format("%.2f", box->min[1])
        << ", " << Format("%.2f", box->min[2]) << ") to (" << Format("%.2f", box->max[0]) << ", "
        << Format("%.2f", box->max[1]) << ", " << Format("%.2f", box->max[2]) << ") m";
    h << "</figcaption></figure>\n";
  }
  h << "</div>\n</body></html>\n";
  return h.str();
}

}  // namespace ringcal::pipeline
