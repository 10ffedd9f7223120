// ringcal-gui: the calibration workbench. `ringcal-gui [DATASET | SESSION]`; with neither it
// shows the start page (recent sessions, the sample data), --sample opens the bundled sample.
// --calibrate, --tab and --screenshot make the pictures of docs/.
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QDockWidget>
#include <QIcon>
#include <QTimer>
#include <cstdio>

#include "cli/cli_app.h"
#include "common/quiet_libraries.h"
#include "common/version.h"
#include "lidar_view.h"
#include "main_window.h"

namespace {

// --size: from a phone's screen to a wall's (px); the window manager clips it to the screen anyway.
const QSize kMinWindow(320, 240);
constexpr int kMaxWindowSide = 16384;
// ms: --screenshot waits this long after the window is ready, for the 3D view's first frame.
constexpr int kScreenshotDelayMs = 500;
// Exit status of a --screenshot run whose picture could not be written.
constexpr int kExitScreenshotNotSaved = 1;

}  // namespace

int main(int argc, char** argv) {
  ringcal::QuietThirdPartyLogging();  // the log dock and dialogs say what went wrong
  ringcal::ui::SetDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setApplicationName("ringcal");
  QApplication::setApplicationVersion(ringcal::kVersion);
  QApplication::setDesktopFileName("ringcal");  // the launcher installed with it (Wayland's app id)
  QIcon icon;
  for (int size : {32, 64, 256}) icon.addFile(QString(":/icons/ringcal-%1.png").arg(size));
  QApplication::setWindowIcon(icon);
  QCommandLineParser parser;
  parser.setApplicationDescription("ringcal workbench: lidar-camera extrinsic calibration");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("dataset",
                               "Dataset folder, dataset.yaml or session (.ringcal) to open");
  const QCommandLineOption screenshot(
      "screenshot", "Save a picture of the window to FILE once it is shown, then quit.", "FILE");
  parser.addOption(screenshot);
  const QCommandLineOption calibrate("calibrate", "Calibrate as soon as the dataset is detected.");
  parser.addOption(calibrate);
  const QCommandLineOption sample("sample", "Open the bundled sample dataset.");
  parser.addOption(sample);
  const QCommandLineOption tab(
      "tab", "Show this view: image, overlay or 3d; or parameters, the parameters dock.", "VIEW");
  parser.addOption(tab);
  const QCommandLineOption size("size", "Open the window at this size, pixels (1024x700).", "WxH");
  parser.addOption(size);
  parser.process(app);
  QSize window_size;
  if (parser.isSet(size)) {
    const QStringList wh = parser.value(size).split('x');
    bool w_ok = false, h_ok = false;
    if (wh.size() == 2) window_size = QSize(wh[0].toInt(&w_ok), wh[1].toInt(&h_ok));
    if (!w_ok || !h_ok || window_size.width() < kMinWindow.width() ||
        window_size.height() < kMinWindow.height() || window_size.width() > kMaxWindowSide ||
        window_size.height() > kMaxWindowSide) {
      std::fprintf(stderr,
                   "ringcal-gui: --size %s: expected WIDTHxHEIGHT in pixels, from %dx%d to %dx%d\n",
                   qPrintable(parser.value(size)), kMinWindow.width(), kMinWindow.height(),
                   kMaxWindowSide, kMaxWindowSide);
      return ringcal::cli::kExitBadInput;
    }
  }
  const QString view = parser.value(tab);
  if (parser.isSet(tab) && !QStringList{"image", "overlay", "3d", "parameters"}.contains(view)) {
    std::fprintf(stderr, "ringcal-gui: --tab %s: no such view (image, overlay, 3d, parameters)\n",
                 qPrintable(view));
    return ringcal::cli::kExitBadInput;
  }

  ringcal::ui::MainWindow window;
  if (window_size.isValid()) window.resize(window_size);
  window.show();
  if (parser.isSet(calibrate))
    QObject::connect(&window, &ringcal::ui::MainWindow::detectionFinished, &window,
                     [&window] { window.Calibrate(); });
  if (view == "overlay") window.ShowView(ringcal::ui::MainWindow::kOverlayView);
  if (view == "3d") window.ShowView(ringcal::ui::MainWindow::kLidarView);
  if (view == "parameters")
    if (auto* dock = window.findChild<QDockWidget*>("parametersDock")) dock->raise();
  const QStringList args = parser.positionalArguments();
  if (!args.isEmpty() && args[0].endsWith(".ringcal"))
    window.OpenSession(args[0]);
  else if (!args.isEmpty())
    window.OpenDataset(args[0]);
  else if (parser.isSet(sample))
    window.OpenSample();
  if (parser.isSet(screenshot)) {
    const QString file = parser.value(screenshot);
    auto take = [&window, file] {
      QTimer::singleShot(kScreenshotDelayMs, &window, [&window, file] {
        const bool saved = window.grab().save(file);
        QApplication::exit(saved ? ringcal::cli::kExitOk : kExitScreenshotNotSaved);
      });
    };
    if (parser.isSet(calibrate))
      QObject::connect(&window, &ringcal::ui::MainWindow::calibrationFinished, &window, take);
    else
      take();
  }
  return QApplication::exec();
}
