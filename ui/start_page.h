// What the workbench shows with nothing open: open a dataset or a session, the sample data, and
// the datasets and sessions opened lately (double-click or Enter to open one again).
#pragma once

#include <QStringList>
#include <QWidget>

class QListWidget;

namespace ringcal::ui {

// The recently opened datasets and sessions, newest first, kept in the workbench's settings.
QStringList RecentPaths();
void AddRecentPath(const QString& path);

class StartPage : public QWidget {
  Q_OBJECT

 public:
  explicit StartPage(QWidget* parent = nullptr);
  void Refresh();  // re-reads the recent list
  QListWidget* recent_list() const { return recent_; }

 signals:
  void openPath(const QString& path);  // a recent dataset folder, manifest or session
  void browseDataset();
  void browseSession();
  void openSample();

 private:
  QListWidget* recent_ = nullptr;
};

}  // namespace ringcal::ui
