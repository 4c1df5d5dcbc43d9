// handview-studio: the inspection, teaching and demo GUI.
#include "MainWindow.h"
#include "StudioTranslator.h"
#include "hv/core/Error.h"
#include "hv/core/Version.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/VtkViewWidget.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDockWidget>
#include <QEvent>
#include <QTimer>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

int main(int argc, char** argv) {
  // --scale K (screenshots K times the resolution, everything drawn sharp, VTK included) must reach Qt
  // before the application exists, as its scale factor.
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::string(argv[i]) == "--scale" && std::atof(argv[i + 1]) > 0) qputenv("QT_SCALE_FACTOR", argv[i + 1]);
  }
  hv::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("HandView");
  QApplication::setApplicationName("HandView Studio");
  QApplication::setApplicationVersion(QString::fromStdString(hv::handViewVersion()));

  QCommandLineParser parser;
  parser.setApplicationDescription("HandView Studio: inspect hand pose estimation with virtual view selection.");
  parser.addHelpOption();
  parser.addVersionOption();
  QCommandLineOption screenshot("screenshot", "Render the window once loading is done, write it to <png> and exit.",
                                "png");
  QCommandLineOption size("size", "Window size for --screenshot, as WIDTHxHEIGHT (default 1280x800).", "size",
                          "1280x800");
  QCommandLineOption scale("scale",
                           "Draw everything <factor> times larger (a --screenshot of WIDTHxHEIGHT then has "
                           "factor times as many pixels each way).",
                           "factor", "1");
  parser.addOption(scale);
  QCommandLineOption teaching(
      "teaching", "Start in teaching mode, showing pipeline stage <stage> (0 = depth ... 8 = fused pose).", "stage");
  parser.addOption(teaching);
  QCommandLineOption frame("frame", "Open the recording at frame <number> (counted from 1, as the studio shows it).",
                           "number", "1");
  parser.addOption(screenshot);
  parser.addOption(size);
  parser.addOption(frame);
  QCommandLineOption language("language",
                              "Show the studio in <code> (en, zh_CN) instead of the language chosen in "
                              "View > Language or the system's.",
                              "code");
  parser.addOption(language);
  QCommandLineOption results("results", "Open handview analyze --full output (<file>, .h5 or .json) for the recording.",
                             "file");
  parser.addOption(results);
  QCommandLineOption locator("locator",
                             "What centres the crops, as handview analyze --locator: gt (the ground truth), auto "
                             "(depth, no labels), file:PATH (a centre per frame), or default (the ground truth "
                             "where a frame has it).",
                             "name");
  parser.addOption(locator);
  QCommandLineOption raise("raise",
                           "Bring the dock <name> to the front of its tabs: annotation or metrics (the two share "
                           "a place), or any other dock.",
                           "name");
  parser.addOption(raise);
  parser.addPositionalArgument("recording", "A depth recording or image to open.", "[recording]");
  parser.process(app);
  hv::studio::StudioTranslator::install(app, hv::studio::StudioTranslator::chosenLocale(parser.value(language)));

  hv::studio::MainWindow window;
  const bool batch = parser.isSet(screenshot);
  window.setBatchMode(batch);
  QSize requested;
  if (batch) {
    const QStringList wh = parser.value(size).split('x');
    if (wh.size() == 2 && wh[0].toInt() > 0 && wh[1].toInt() > 0) requested = QSize(wh[0].toInt(), wh[1].toInt());
    if (requested.isValid()) window.resize(requested);
  }
  window.show();
  if (parser.isSet(locator) && !window.setLocator(parser.value(locator)) && batch) return 1;
  const QStringList files = parser.positionalArguments();
  if (!files.isEmpty() && !window.openRecording(files.first()) && batch) return 1;
  hv::widgets::StudioDocument* document = window.document();
  if (!files.isEmpty() && parser.isSet(results) && document->isOpen()) {
    try {
      document->openResults(parser.value(results));
    } catch (const hv::Error& e) {
      std::fprintf(stderr, "handview-studio: %s\n", e.what());
      if (batch) return 1;
    }
  }
  if (!files.isEmpty() && parser.value(frame).toInt() > 1) document->goToFrame(parser.value(frame).toInt() - 1);
  if (parser.isSet(teaching)) window.showTeachingMode(parser.value(teaching).toInt());
  if (parser.isSet(raise)) {
    auto* dock = window.findChild<QDockWidget*>(parser.value(raise) + "Dock");
    if (!dock) {
      std::fprintf(stderr, "handview-studio: --raise %s: no such dock\n",
                   parser.value(raise).toLocal8Bit().constData());
      if (batch) return 1;
    } else {
      dock->show();
      dock->raise();
    }
  }

  if (batch) {
    // The picture shows the frame's analysis (on a CPU it takes a second or two): taken once it is there,
    // or once the frame is known to have none, and after three minutes at the latest.
    auto shoot = [&window, requested, out = parser.value(screenshot), taken = std::make_shared<bool>(false)] {
      if (*taken) return;
      *taken = true;
      // The picture is of the window as a user sees it once it settles: the size asked for (showing a
      // dock may have grown it) and every layout that new text asked for done, not half done.
      for (int pass = 0; pass < 3; ++pass) {
        if (requested.isValid() && window.size() != requested) window.resize(requested);
        QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
        QCoreApplication::processEvents();
      }
      if (requested.isValid() && window.size() != requested) {
        std::fprintf(stderr, "handview-studio: the window cannot be %dx%d: it needs at least %dx%d\n",
                     requested.width(), requested.height(), window.minimumSizeHint().width(),
                     window.minimumSizeHint().height());
      }
      const QImage image = window.grab().toImage();
      if (image.isNull() || !image.save(out, "PNG")) {
        std::fprintf(stderr, "handview-studio: %s: cannot write the screenshot\n", out.toLocal8Bit().constData());
        QApplication::exit(1);
        return;
      }
      QApplication::exit(0);
    };
    auto settled = [document] {
      return !document->isOpen() || document->currentAnalysis() ||
             !document->analysisFailure(document->frameIndex()).isEmpty();
    };
    // A zero timer after the news: the widgets take the analysis and lay themselves out first.
    auto later = [&window, shoot] { QTimer::singleShot(0, &window, shoot); };
    QObject::connect(document, &hv::widgets::StudioDocument::analysisReady, &window, [later, settled] {
      if (settled()) later();
    });
    QObject::connect(document, &hv::widgets::StudioDocument::analysisFailed, &window, [later, settled] {
      if (settled()) later();
    });
    QTimer::singleShot(std::chrono::minutes(3), &window, shoot);
    if (settled()) later();
  }
  return QApplication::exec();
}
