// ringcal-gui: the calibration workbench. `ringcal-gui [DATASET]`; with no dataset it opens the
// bundled sample data.
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QTimer>

#include "common/version.h"
#include "main_window.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName("ringcal");
  QApplication::setApplicationVersion(ringcal::kVersion);
  QCommandLineParser parser;
  parser.setApplicationDescription("ringcal workbench: lidar-camera extrinsic calibration");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("dataset", "Dataset folder or dataset.yaml to open");
  const QCommandLineOption screenshot(
      "screenshot", "Save a picture of the window to FILE once it is shown, then quit.", "FILE");
  parser.addOption(screenshot);
  parser.process(app);

  ringcal::ui::MainWindow window;
  window.show();
  const QStringList args = parser.positionalArguments();
  if (!args.isEmpty())
    window.OpenDataset(args[0]);
  else
    window.OpenSample();
  if (parser.isSet(screenshot)) {
    const QString file = parser.value(screenshot);
    QTimer::singleShot(800, &window, [&window, file] {
      const bool saved = window.grab().save(file);
      QApplication::exit(saved ? 0 : 1);
    });
  }
  return QApplication::exec();
}
