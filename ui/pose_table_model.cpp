#include "pose_table_model.h"

#include <QBrush>
#include <QColor>
#include <QStringList>
#include <cmath>
#include <limits>

namespace ringcal::ui {

namespace {
// Characters of a left-out pose's reason in its Status cell: about the width of the other
// columns together.
constexpr int kShortReason = 36;
// The Status cell's tooltip: why the pose was left out, how its residual compares with what its
// detections explain, and how much the result leans on it.
QString StatusTip(const PoseRow& r) {
  QStringList lines;
  if (r.outcome && !r.outcome->reason.empty()) lines << QString::fromStdString(r.outcome->reason);
  if (!r.verdict) return lines.join("\n");
  const extrinsic::PoseVerdict& v = *r.verdict;
  if (v.chi2_dof > 0)
    lines << PoseTableModel::tr(
                 "chi-square %1 over %2 degrees of freedom (at most %3 for a pose "
                 "whose detections' uncertainty explains its residual)")
                 .arg(v.chi2, 0, 'f', 1)
                 .arg(v.chi2_dof)
                 .arg(extrinsic::ConsistencyLimit(v.chi2_dof), 0, 'f', 1);
  if (v.loo_computed)
    lines << PoseTableModel::tr("without it the result moves %1 mm and %2°")
                 .arg(1000 * v.loo_translation, 0, 'f', 2)
                 .arg(v.loo_rotation * 180 / M_PI, 0, 'f', 3);
  if (r.refused) lines << PoseTableModel::tr("the calibration was refused: no transform is shown");
  return lines.join("\n");
}

}  // namespace

PoseTableModel::PoseTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void PoseTableModel::SetDataset(const Dataset& dataset) {
  beginResetModel();
  rows_.clear();
  thumbnails_.clear();
  for (const PoseEntry& p : dataset.poses) {
    PoseRow r;
    r.id = p.id;
    r.image = p.image;
    r.scans = static_cast<int>(p.scans.size());
    rows_.push_back(r);
  }
  endResetModel();
}

void PoseTableModel::SetDetections(const std::vector<pipeline::PoseState>& poses) {
  for (size_t i = 0; i < rows_.size() && i < poses.size(); ++i) {
    const pipeline::PoseState& p = poses[i];
    rows_[i].detected = p.detected;
    if (!p.detected) continue;
    rows_[i].camera_ok = p.load_error.empty() && p.camera.code == ReasonCode::kOk;
    rows_[i].lidar_ok = p.load_error.empty() && p.lidar.code == ReasonCode::kOk;
    if (!p.load_error.empty()) {
      rows_[i].camera = rows_[i].lidar = p.load_error;
    } else {
      rows_[i].camera = p.camera.verdict;
      rows_[i].camera_waiting = p.camera.code == ReasonCode::kWaitsForIntrinsics;
      rows_[i].camera_needs_region = p.camera.needs_region;
      rows_[i].lidar = p.lidar.verdict;
      rows_[i].lidar_needs_region = p.lidar.needs_region;
      rows_[i].lidar_notes = p.lidar.notes;
    }
    rows_[i].unread_scans = p.unread_scans;
  }
  emit dataChanged(index(0, 0), index(rowCount() - 1, kColumnCount - 1));
}

PoseDoubt DoubtOf(const PoseRow& r) {
  if (!r.verdict || r.rejected) return PoseDoubt::kNone;
  if (r.verdict->inconsistent) return PoseDoubt::kSetAside;
  if (r.verdict->chi2_dof > 0 && r.verdict->chi2 > extrinsic::ConsistencyLimit(r.verdict->chi2_dof))
    return PoseDoubt::kDoubtful;
  return PoseDoubt::kNone;
}

void PoseTableModel::SetResult(const std::optional<CalibrationResult>& result,
                               const std::vector<extrinsic::PoseVerdict>& verdicts, bool refused) {
  for (PoseRow& r : rows_) {
    if (r.outcome && r.outcome->residual_rms > 0) r.last_residual = r.outcome->residual_rms;
    r.outcome.reset();
    r.verdict.reset();
    r.refused = refused;
    for (const extrinsic::PoseVerdict& v : verdicts)
      if (v.id == r.id) r.verdict = v;
    if (!result) continue;
    for (const PoseOutcome& o : result->poses)
      if (o.id == r.id) r.outcome = o;
    if (r.outcome && r.outcome->residual_rms > 0) r.last_residual = r.outcome->residual_rms;
  }
  emit dataChanged(index(0, 0), index(rowCount() - 1, kColumnCount - 1));
}

void PoseTableModel::SetRejected(const std::string& id, bool rejected) {
  for (size_t i = 0; i < rows_.size(); ++i) {
    if (rows_[i].id != id) continue;
    rows_[i].rejected = rejected;
    emit dataChanged(index(static_cast<int>(i), 0), index(static_cast<int>(i), kColumnCount - 1));
  }
}

int PoseTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int PoseTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumnCount;
}

QVariant PoseTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const PoseRow& r = rows_[static_cast<size_t>(index.row())];
  auto short_verdict = [&](bool ok) {
    if (!r.detected) return QString("…");
    return ok ? QString("ok") : QString("failed");
  };
  if (role == Qt::CheckStateRole && index.column() == kUse)
    return r.rejected ? Qt::Unchecked : Qt::Checked;
  if (role == Qt::DisplayRole) {
    switch (index.column()) {
      case kId:
        return QString::fromStdString(r.id);
      case kCamera:
        return r.detected && r.camera_waiting ? tr("waiting") : short_verdict(r.camera_ok);
      case kLidar:
        return short_verdict(r.lidar_ok);
      case kResidual:
        if (r.outcome && r.outcome->residual_rms > 0)
          return QString::number(1000 * r.outcome->residual_rms, 'f', 1);
        if (r.rejected && r.last_residual > 0)
          return QString::number(1000 * r.last_residual, 'f', 1);
        return {};
      case kStatus:
        if (r.rejected) return tr("rejected");
        // A word; the chi-square and what it means in the tooltip.
        if (DoubtOf(r) == PoseDoubt::kSetAside) return tr("set aside: disagrees");
        if (DoubtOf(r) == PoseDoubt::kDoubtful)
          return r.refused                       ? tr("disagrees")
                 : r.outcome && !r.outcome->used ? tr("left out: disagrees")
                                                 : tr("used, doubtful");
        if (r.refused && r.verdict && !r.outcome) return tr("in the refused set");
        if (LeftOutBySolver(r)) {
          // The reason's first clause (the table stays narrow), the whole in the tooltip.
          QString why = QString::fromStdString(r.outcome->reason);
          why = why.left(why.indexOf(" (") < 0 ? why.size() : why.indexOf(" ("));
          if (why.size() > kShortReason) why = why.left(kShortReason - 1) + "…";
          return tr("left out: %1").arg(why);
        }
        if (r.outcome) return r.outcome->used ? tr("used") : tr("not used");
        return {};
      default:
        return {};
    }
  }
  if (role == kSortRole) {
    if (index.column() == kResidual)
      return r.outcome && r.outcome->residual_rms > 0
                 ? r.outcome->residual_rms
                 : std::numeric_limits<double>::infinity();  // after every residual
    if (index.column() == kUse) return r.rejected ? 1 : 0;
    return data(index, Qt::DisplayRole);
  }
  if (role == Qt::DecorationRole && index.column() == kId &&
      static_cast<size_t>(index.row()) < thumbnails_.size())
    return thumbnails_[static_cast<size_t>(index.row())];
  if (role == Qt::ToolTipRole) {
    if (index.column() == kCamera) {
      QString tip = QString::fromStdString(r.camera);
      if (r.camera_needs_region)
        tip += "\n" + tr("Here: Draw region on the Image tab, then drag around the target.");
      return tip;
    }
    if (index.column() == kLidar) {
      // When the pose is not usable, what else the detector saw helps to see why.
      QString tip = QString::fromStdString(r.lidar);
      if (r.lidar_needs_region)
        tip += "\n" + tr("Here: Pick target in the 3D view, then click a point on the target.");
      if (!r.lidar_ok)
        for (const std::string& note : r.lidar_notes) tip += "\n- " + QString::fromStdString(note);
      for (const std::string& why : r.unread_scans)
        tip += "\n- " + tr("left out: %1").arg(QString::fromStdString(why));
      return tip;
    }
    if (index.column() == kStatus && (r.outcome || r.verdict)) return StatusTip(r);
  }
  // A pose the solver doubts stands out: red when it disagrees with the rest (set aside, or in a
  // refused set), pale amber when it stayed in.
  if (role == Qt::BackgroundRole && DoubtOf(r) != PoseDoubt::kNone)
    return QBrush(DoubtOf(r) == PoseDoubt::kDoubtful && r.outcome && r.outcome->used
                      ? QColor(255, 246, 210)
                      : QColor(255, 214, 214));
  // A pose the solver left out stands out (the operator did not ask for it); a rejected pose's
  // residual is its last, greyed.
  if (role == Qt::BackgroundRole && LeftOutBySolver(r)) return QBrush(QColor(255, 236, 200));
  if (role == Qt::ForegroundRole && index.column() == kResidual && r.rejected)
    return QBrush(QColor(140, 140, 140));
  if (role == Qt::ToolTipRole && index.column() == kResidual && r.rejected && r.last_residual > 0)
    return tr("%1 mm when it was last used; rejected since").arg(1000 * r.last_residual, 0, 'f', 2);
  if (role == Qt::ForegroundRole && (index.column() == kCamera || index.column() == kLidar)) {
    const bool ok = index.column() == kCamera ? r.camera_ok : r.lidar_ok;
    if (r.detected && index.column() == kCamera && r.camera_waiting)
      return QBrush(QColor(120, 120, 120));  // a step not taken yet, not a failure
    if (r.detected && !ok) return QBrush(QColor(190, 30, 30));
    // A lidar side found without some of its scans: amber, the tooltip says which.
    if (r.detected && index.column() == kLidar && !r.unread_scans.empty())
      return QBrush(QColor(180, 110, 0));
  }
  return {};
}

bool PoseTableModel::LeftOutBySolver(const PoseRow& r) {
  return !r.rejected && r.outcome && !r.outcome->used && r.camera_ok && r.lidar_ok;
}

bool PoseTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (!index.isValid() || index.column() != kUse || role != Qt::CheckStateRole) return false;
  PoseRow& r = rows_[static_cast<size_t>(index.row())];
  const bool use = value.toInt() == Qt::Checked;
  if (use == !r.rejected) return false;
  r.rejected = !use;
  emit dataChanged(index, index.siblingAtColumn(kColumnCount - 1));
  emit useToggled(QString::fromStdString(r.id), use);
  return true;
}

Qt::ItemFlags PoseTableModel::flags(const QModelIndex& index) const {
  Qt::ItemFlags f = QAbstractTableModel::flags(index);
  if (index.column() == kUse) f |= Qt::ItemIsUserCheckable;
  return f;
}

QVariant PoseTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case kUse:
      return tr("Use");
    case kId:
      return tr("Pose");
    case kCamera:
      return tr("Camera");
    case kLidar:
      return tr("Lidar");
    case kResidual:
      return tr("Residual\n[mm]");  // two lines: the table fits a third of a 1280 px window
    case kStatus:
      return tr("Status");
    default:
      return {};
  }
}

void PoseTableModel::SetThumbnails(const std::vector<QImage>& thumbnails) {
  thumbnails_ = thumbnails;
  if (!rows_.empty()) emit dataChanged(index(0, kId), index(rowCount() - 1, kId));
}

}  // namespace ringcal::ui
