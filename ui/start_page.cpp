#include "start_page.h"

#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

namespace ringcal::ui {

namespace {
constexpr int kMaxRecent = 10;
}

QStringList RecentPaths() {
  QSettings settings("ringcal", "workbench");
  return settings.value("recent").toStringList();
}

void AddRecentPath(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  QStringList list = RecentPaths();
  list.removeAll(absolute);
  list.prepend(absolute);
  while (list.size() > kMaxRecent) list.removeLast();
  QSettings settings("ringcal", "workbench");
  settings.setValue("recent", list);
}

StartPage::StartPage(QWidget* parent) : QWidget(parent) {
  setObjectName("startPage");
  auto* title =
      new QLabel(tr("<h2>ringcal workbench</h2>"
                    "<p>Lidar-camera extrinsic calibration with a ring target: open a "
                    "dataset folder (or drop one on this window), a saved session, or "
                    "the sample data to see how it goes.</p>"));
  title->setWordWrap(true);
  auto* dataset = new QPushButton(tr("Open a dataset..."));
  auto* session = new QPushButton(tr("Open a session..."));
  auto* sample = new QPushButton(tr("Open the sample data"));
  sample->setObjectName("openSampleButton");
  auto* buttons = new QHBoxLayout;
  for (QPushButton* b : {dataset, session, sample}) buttons->addWidget(b);
  buttons->addStretch(1);
  recent_ = new QListWidget;
  recent_->setObjectName("recentList");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(40, 30, 40, 30);
  layout->addWidget(title);
  layout->addLayout(buttons);
  layout->addSpacing(16);
  layout->addWidget(new QLabel(tr("<b>Recent</b>")));
  layout->addWidget(recent_, 1);
  connect(dataset, &QPushButton::clicked, this, &StartPage::browseDataset);
  connect(session, &QPushButton::clicked, this, &StartPage::browseSession);
  connect(sample, &QPushButton::clicked, this, &StartPage::openSample);
  connect(recent_, &QListWidget::itemActivated, this,
          [this](QListWidgetItem* item) { emit openPath(item->data(Qt::UserRole).toString()); });
  Refresh();
}

void StartPage::Refresh() {
  recent_->clear();
  for (const QString& path : RecentPaths()) {
    const QFileInfo info(path);
    const QString kind = path.endsWith(".ringcal") ? tr("session") : tr("dataset");
    auto* item = new QListWidgetItem(
        QString("%1  (%2%3)  %4")
            .arg(info.fileName(), kind, info.exists() ? "" : tr(", missing"), path));
    item->setToolTip(path);
    item->setData(Qt::UserRole, path);
    if (!info.exists()) item->setFlags(item->flags() & ~Qt::ItemIsEnabled);
    recent_->addItem(item);
  }
  if (recent_->count() == 0) {
    auto* item = new QListWidgetItem(tr("Nothing opened yet"));
    item->setFlags(Qt::NoItemFlags);
    recent_->addItem(item);
  }
}

}  // namespace ringcal::ui
