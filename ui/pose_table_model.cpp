#include "pose_table_model.h"

namespace ringcal::ui {

PoseTableModel::PoseTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void PoseTableModel::SetDataset(const Dataset& dataset) {
  beginResetModel();
  dataset_ = dataset;
  endResetModel();
}

int PoseTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(dataset_.poses.size());
}

int PoseTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumnCount;
}

QVariant PoseTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const PoseEntry& pose = dataset_.poses[static_cast<size_t>(index.row())];
  if (role == Qt::DisplayRole) {
    switch (index.column()) {
      case kId:
        return QString::fromStdString(pose.id);
      case kImage:
        return QString::fromStdString(pose.image);
      case kScans:
        return static_cast<int>(pose.scans.size());
      default:
        return {};
    }
  }
  if (role == Qt::ToolTipRole && index.column() == kScans) {
    QStringList scans;
    for (const std::string& s : pose.scans) scans << QString::fromStdString(s);
    return scans.join('\n');
  }
  return {};
}

QVariant PoseTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case kId:
      return tr("Pose");
    case kImage:
      return tr("Image");
    case kScans:
      return tr("Scans");
    default:
      return {};
  }
}

}  // namespace ringcal::ui
