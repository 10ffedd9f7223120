// The pose list of the workbench: one row per pose of the open dataset.
#pragma once

#include <QAbstractTableModel>

#include "io/dataset.h"

namespace ringcal::ui {

class PoseTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { kId, kImage, kScans, kColumnCount };

  explicit PoseTableModel(QObject* parent = nullptr);

  void SetDataset(const Dataset& dataset);
  const Dataset& dataset() const { return dataset_; }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 private:
  Dataset dataset_;
};

}  // namespace ringcal::ui
