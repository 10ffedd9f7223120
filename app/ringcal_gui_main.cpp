// ringcal-gui: the calibration workbench. `ringcal-gui [DATASET]`.
#include <QApplication>
#include <QCommandLineParser>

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
  parser.process(app);

  ringcal::ui::MainWindow window;
  window.show();
  if (!parser.positionalArguments().isEmpty()) window.OpenDataset(parser.positionalArguments()[0]);
  return QApplication::exec();
}
