// study.png: for each test, the translation and the rotation error of T_camera_lidar against the
// image noise, one box per method (refine, ICP and, with --intrinsics joint, the refinement
// with the intrinsics refined on the lidar's circles; quartiles, the median as a line, whiskers
// from the 10th to the 90th percentile), as the paper's figures 5 and 6 show them. Drawn with
// OpenCV's primitives: the figure is simple and a plotting library would be a new dependency for
// one picture.
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/axis_ticks.h"
#include "io/image_io.h"
#include "sim/study_report.h"

namespace ringcal::sim {

namespace {

constexpr int kPanelWidth = 560, kPanelHeight = 380;
constexpr int kLeft = 70, kRight = 20, kTop = 56, kBottom = 52;
const cv::Scalar kInk(40, 40, 40), kGrid(225, 225, 225);
// The methods a study has rows for, in the order drawn, with their colour (BGR) and legend.
struct Series {
  const char* method;
  cv::Scalar colour;
  const char* legend;
};
const Series kSeries[] = {
    {"refine", cv::Scalar(180, 110, 30), "robust refinement"},  // blue
    {"icp", cv::Scalar(40, 140, 235), "ICP"},                   // orange
    {"joint", cv::Scalar(60, 160, 60), "refinement, intrinsics with the lidar"}};
constexpr int kSeriesCount = static_cast<int>(std::size(kSeries));

// Ticks on the error axis: at most this many steps.
constexpr int kTicks = 5;

std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

void Text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.45,
          const cv::Scalar& colour = kInk) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

// cells[series][noise]: the cell drawn for each series present at each noise level (or null).
void DrawPanel(cv::Mat& img, cv::Point origin, const std::string& title, const std::string& unit,
               const std::vector<double>& noise,
               const std::vector<std::vector<const StudyCell*>>& cells,
               const std::vector<int>& series, Spread StudyCell::*quantity, double largest) {
  const int w = kPanelWidth - kLeft - kRight, h = kPanelHeight - kTop - kBottom;
  const cv::Point o(origin.x + kLeft, origin.y + kTop);
  const double step = AxisTickStep(largest > 0 ? largest : 1, kTicks);
  const double top = step * std::ceil((largest > 0 ? largest : 1) / step);
  auto y_of = [&](double v) { return o.y + h - static_cast<int>(std::lround(v / top * h)); };
  for (double v = 0; v <= top + 1e-9; v += step) {
    cv::line(img, {o.x, y_of(v)}, {o.x + w, y_of(v)}, kGrid, 1);
    Text(img, Number(v), {o.x - 8 - 8 * static_cast<int>(Number(v).size()), y_of(v) + 5}, 0.42);
  }
  cv::rectangle(img, {o.x, o.y}, {o.x + w, o.y + h}, kInk, 1);
  Text(img, title, {origin.x + kLeft, origin.y + kTop - 26}, 0.55);
  Text(img, unit, {origin.x + 6, origin.y + kTop - 8}, 0.42);
  const int n = static_cast<int>(noise.size());
  const int count = static_cast<int>(series.size()), gap = 44, half = count > 2 ? 12 : 14;
  for (int i = 0; i < n; ++i) {
    const int cx = o.x + (2 * i + 1) * w / (2 * n);
    Text(img, Number(noise[static_cast<size_t>(i)]) + " px", {cx - 16, o.y + h + 20}, 0.45);
    for (int m = 0; m < count; ++m) {
      const StudyCell* c = cells[static_cast<size_t>(m)][static_cast<size_t>(i)];
      if (!c || c->solved == 0) continue;
      const Spread& b = c->*quantity;
      const int x = cx + (2 * m - (count - 1)) * gap / 2;
      const cv::Scalar& colour = kSeries[series[static_cast<size_t>(m)]].colour;
      cv::line(img, {x, y_of(b.p10)}, {x, y_of(b.p90)}, colour, 1, cv::LINE_AA);
      cv::line(img, {x - 6, y_of(b.p10)}, {x + 6, y_of(b.p10)}, colour, 1);
      cv::line(img, {x - 6, y_of(b.p90)}, {x + 6, y_of(b.p90)}, colour, 1);
      cv::rectangle(img, {x - half, y_of(b.p75)}, {x + half, y_of(b.p25)},
                    cv::Scalar(255, 255, 255), cv::FILLED);
      cv::rectangle(img, {x - half, y_of(b.p75)}, {x + half, y_of(b.p25)}, colour, 2);
      cv::line(img, {x - half, y_of(b.median)}, {x + half, y_of(b.median)}, colour, 3);
    }
  }
  Text(img, "image noise sigma_b", {o.x + w / 2 - 70, o.y + h + 42}, 0.45);
}

}  // namespace

Status WriteStudyPlot(const StudyResult& result, const std::vector<StudyCell>& cells,
                      const std::filesystem::path& png) {
  const StudyOptions& o = result.options;
  const int rows = static_cast<int>(o.tests.size());
  cv::Mat img(rows * kPanelHeight + 66, 2 * kPanelWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  char heading[160];
  std::snprintf(heading, sizeof heading,
                "ringcal study: %d trials x %d poses, intrinsics %s, errors of T_camera_lidar",
                o.trials, o.rig.poses, ToString(o.intrinsics).c_str());
  Text(img, heading, {16, 26}, 0.6);
  Text(img, "boxes: quartiles and median; whiskers: 10th to 90th percentile",
       {16, rows * kPanelHeight + 56}, 0.45);
  // One scale per quantity over all tests, so that the tests compare at a glance.
  double largest_t = 0, largest_r = 0;
  for (const StudyCell& c : cells)
    if (c.solved > 0) {
      largest_t = std::max(largest_t, c.translation_mm.p90);
      largest_r = std::max(largest_r, c.rotation_deg.p90);
    }
  // The series with rows, and the legend beside the caption, under the panels, right-aligned.
  std::vector<int> series;
  for (int m = 0; m < kSeriesCount; ++m)
    if (std::any_of(cells.begin(), cells.end(),
                    [&](const StudyCell& c) { return c.method == kSeries[m].method; }))
      series.push_back(m);
  const int legend_y = rows * kPanelHeight + 44;
  int legend_x = 2 * kPanelWidth - 16;
  for (auto m = series.rbegin(); m != series.rend(); ++m) {
    int baseline = 0;
    const int width =
        cv::getTextSize(kSeries[*m].legend, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &baseline).width;
    legend_x -= width + 8 + 14 + 20;
    cv::rectangle(img, {legend_x, legend_y}, {legend_x + 14, legend_y + 14}, kSeries[*m].colour,
                  cv::FILLED);
    Text(img, kSeries[*m].legend, {legend_x + 22, legend_y + 13});
  }
  for (int r = 0; r < rows; ++r) {
    const int test = o.tests[static_cast<size_t>(r)];
    std::vector<std::vector<const StudyCell*>> drawn(series.size());
    for (size_t m = 0; m < series.size(); ++m)
      for (double noise : o.noise_px) {
        const StudyCell* found = nullptr;
        for (const StudyCell& c : cells)
          if (c.test == test && c.noise_px == noise && c.method == kSeries[series[m]].method)
            found = &c;
        drawn[m].push_back(found);
      }
    const std::string model =
        "Test " + std::to_string(test) + " (" + StudyCameraModel(test) + "): ";
    const cv::Point left(0, 40 + r * kPanelHeight), right(kPanelWidth, 40 + r * kPanelHeight);
    DrawPanel(img, left, model + "translation error", "mm", o.noise_px, drawn, series,
              &StudyCell::translation_mm, largest_t);
    DrawPanel(img, right, model + "rotation error", "deg", o.noise_px, drawn, series,
              &StudyCell::rotation_deg, largest_r);
  }
  return WriteImage(png, img);
}

}  // namespace ringcal::sim
