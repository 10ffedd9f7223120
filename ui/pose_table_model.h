// The pose list of the workbench: one row per pose, from value snapshots of the session (never
// the session itself, which a worker thread may be using).
#pragma once

#include <QAbstractTableModel>
#include <QImage>
#include <optional>
#include <vector>

#include "domain/dataset.h"
#include "domain/result.h"
#include "pipeline/session.h"

namespace ringcal::ui {

struct PoseRow {
  std::string id, image;
  int scans = 0;
  bool detected = false;
  std::string camera, lidar;                 // verdicts ("ok" or the reason)
  bool camera_ok = false, lidar_ok = false;  // whether each side is usable (their codes say)
  bool camera_waiting = false;               // its ring measured, its pose waiting for intrinsics
  // Refused as more than one target is in view: the tooltip says how to draw a region here.
  bool camera_needs_region = false, lidar_needs_region = false;
  std::vector<std::string> lidar_notes;   // what else the lidar detector saw (candidates, layers)
  std::vector<std::string> unread_scans;  // the scans left out, with why
  bool rejected = false;                  // by the operator
  std::optional<PoseOutcome> outcome;     // after a calibration
  // A pose rejected by the operator: its residual in the last solve that used it, shown greyed
  // so that re-accepting it can be judged (0: none yet).
  double last_residual = 0;
  // The solver's word on the pose in the last solve, kept or refused: its chi-square, whether the
  // consistency gate set it aside, its leave-one-out shift.
  std::optional<extrinsic::PoseVerdict> verdict;
  bool refused = false;  // the last solve was refused
};

// How far the solver doubts a pose: set aside by the consistency gate, or its residual beyond
// what its detections explain (its chi-square above the quantile at kConsistencyLevel) though it
// stayed in the set, or in the set that was refused.
enum class PoseDoubt { kNone, kDoubtful, kSetAside };
PoseDoubt DoubtOf(const PoseRow& row);

class PoseTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { kUse, kId, kCamera, kLidar, kResidual, kStatus, kColumnCount };
  // What the pose table sorts by: the residual as a number (poses without one last), else the
  // text shown.
  static constexpr int kSortRole = Qt::UserRole;

  explicit PoseTableModel(QObject* parent = nullptr);

  void SetDataset(const Dataset& dataset);
  void SetDetections(const std::vector<pipeline::PoseState>& poses);
  // The last solve's result (none when it failed or was refused), the solver's verdicts and
  // whether it refused.
  void SetResult(const std::optional<CalibrationResult>& result,
                 const std::vector<extrinsic::PoseVerdict>& verdicts = {}, bool refused = false);
  void SetRejected(const std::string& id, bool rejected);
  // Small pictures of the poses' images, shown beside their ids (in the dataset's order).
  void SetThumbnails(const std::vector<QImage>& thumbnails);
  size_t thumbnail_count() const { return thumbnails_.size(); }
  const std::vector<PoseRow>& rows() const { return rows_; }
  // Detected on both sides and not rejected, yet not used: the solver's own verdict (the rows
  // the table tints).
  static bool LeftOutBySolver(const PoseRow& r);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role) override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 signals:
  // The operator ticked or unticked a pose's "use" box.
  void useToggled(const QString& id, bool use);

 private:
  std::vector<PoseRow> rows_;
  std::vector<QImage> thumbnails_;
};

}  // namespace ringcal::ui
