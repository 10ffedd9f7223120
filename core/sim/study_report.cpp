#include "sim/study_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/files.h"
#include "common/staged_outputs.h"
#include "common/version.h"

namespace ringcal::sim {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

// Linear interpolation between order statistics; 0 for none.
double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(at));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

std::string Csv(const StudyResult& result) {
  std::ostringstream out;
  out << "test,camera_model,noise_px,trial,method,ok,translation_mm,rotation_deg,"
         "fx_error_percent,fy_error_percent,poses_used,reason\n";
  char line[256];
  for (const StudyRow& r : result.rows) {
    std::string why = r.verdict;
    std::replace(why.begin(), why.end(), '"', '\'');
    std::snprintf(line, sizeof line, "%d,%s,%g,%d,%s,%d,%.3f,%.4f,%.4f,%.4f,%d,", r.test,
                  StudyCameraModel(r.test).c_str(), r.noise_px, r.trial + 1, r.method.c_str(),
                  r.usable ? 1 : 0, r.translation_mm, r.rotation_deg, r.fx_error_percent,
                  r.fy_error_percent, r.poses_used);
    out << line << (why.empty() ? "" : "\"" + why + "\"") << "\n";
  }
  return out.str();
}

ordered_json Json(const StudyResult& result, const std::vector<StudyCell>& cells) {
  const StudyOptions& o = result.options;
  ordered_json j;
  j["format"] = kStudyFormat;
  j["software"] = kSoftware;
  j["trials"] = o.trials;
  j["poses_per_trial"] = o.rig.poses;
  j["scans_per_pose"] = o.rig.scans_per_pose;
  j["contour_points"] = o.contour_points;
  j["seed"] = o.seed;
  j["intrinsics"] = ToString(o.intrinsics);
  if (o.intrinsics == StudyIntrinsics::kPerturbed) {
    j["focal_noise_percent"] = 100 * o.focal_noise;
    j["centre_noise_px"] = o.centre_noise_px;
  } else {
    j["principal_point"] = "held at the true value";
  }
  j["seconds"] = result.seconds;
  ordered_json list = ordered_json::array();
  for (const StudyCell& c : cells) {
    ordered_json e;
    e["test"] = c.test;
    e["camera_model"] = StudyCameraModel(c.test);
    e["noise_px"] = c.noise_px;
    e["method"] = c.method;
    e["solved"] = c.solved;
    e["failed"] = c.failed;
    for (const auto& [key, spread] : {std::pair{"translation_mm", &c.translation_mm},
                                      std::pair{"rotation_deg", &c.rotation_deg}})
      e[key] = {{"median", spread->median},
                {"mean", spread->mean},
                {"p10", spread->p10},
                {"p90", spread->p90}};
    e["fx_error_percent_median"] = c.fx_error_percent_median;
    e["fy_error_percent_median"] = c.fy_error_percent_median;
    list.push_back(e);
  }
  j["cells"] = list;
  return j;
}

}  // namespace

Spread SpreadOf(std::vector<double> v) {
  Spread s;
  if (v.empty()) return s;
  for (double x : v) s.mean += x / static_cast<double>(v.size());
  s.median = Quantile(v, 0.5);
  s.p10 = Quantile(v, 0.1);
  s.p25 = Quantile(v, 0.25);
  s.p75 = Quantile(v, 0.75);
  s.p90 = Quantile(v, 0.9);
  return s;
}

std::vector<StudyCell> SummariseStudy(const StudyResult& result) {
  std::vector<StudyCell> cells;
  for (const StudyRow& r : result.rows) {
    auto it = std::find_if(cells.begin(), cells.end(), [&](const StudyCell& c) {
      return c.test == r.test && c.noise_px == r.noise_px && c.method == r.method;
    });
    if (it == cells.end()) {
      StudyCell c;
      c.test = r.test;
      c.noise_px = r.noise_px;
      c.method = r.method;
      cells.push_back(c);
      it = cells.end() - 1;
    }
    (r.usable ? it->solved : it->failed)++;
  }
  for (StudyCell& c : cells) {
    std::vector<double> t, rot, fx, fy;
    for (const StudyRow& r : result.rows)
      if (r.usable && r.test == c.test && r.noise_px == c.noise_px && r.method == c.method) {
        t.push_back(r.translation_mm);
        rot.push_back(r.rotation_deg);
        fx.push_back(r.fx_error_percent);
        fy.push_back(r.fy_error_percent);
      }
    c.translation_mm = SpreadOf(t);
    c.rotation_deg = SpreadOf(rot);
    c.fx_error_percent_median = Quantile(fx, 0.5);
    c.fy_error_percent_median = Quantile(fy, 0.5);
  }
  return cells;
}

std::string FormatStudyTable(const std::vector<StudyCell>& cells) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "%-16s %7s %-7s %7s %12s %12s %12s %12s %8s %8s\n", "test",
                "noise", "method", "solved", "t med [mm]", "t p90 [mm]", "R med [deg]",
                "R p90 [deg]", "fx [%]", "fy [%]");
  out << line;
  for (const StudyCell& c : cells) {
    const std::string test = std::to_string(c.test) + " " + StudyCameraModel(c.test);
    std::snprintf(line, sizeof line,
                  "%-16s %5gpx %-7s %3d/%-3d %12.1f %12.1f %12.3f %12.3f %+8.2f %+8.2f\n",
                  test.c_str(), c.noise_px, c.method.c_str(), c.solved, c.solved + c.failed,
                  c.translation_mm.median, c.translation_mm.p90, c.rotation_deg.median,
                  c.rotation_deg.p90, c.fx_error_percent_median, c.fy_error_percent_median);
    out << line;
  }
  return out.str();
}

Status WriteStudy(const StudyResult& result, const fs::path& dir) {
  StagedFolder folder(dir);
  if (!folder.status()) return folder.status();
  const std::vector<StudyCell> cells = SummariseStudy(result);
  Status s = WriteFileAtomically(folder.path() / "study.csv", Csv(result));
  if (s)
    s = WriteFileAtomically(folder.path() / "summary.json", Json(result, cells).dump(2) + "\n");
  if (s) s = WriteStudyPlot(result, cells, folder.path() / "study.png");
  return s ? folder.Commit() : folder.Unstaged(s);
}

}  // namespace ringcal::sim
