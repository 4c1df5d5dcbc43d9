// SweepStatusLabel on a real document: empty without a sweep, progress while it runs, the count when done.
#include "WidgetTestData.h"
#include "hv/widgets/RecordingSweep.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/SweepStatusLabel.h"
#include "hv/widgets/VtkViewWidget.h"

#include <QApplication>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTest>

using hv::widgets::StudioDocument;
namespace t = hv::widgets::test;

class SweepStatusLabelTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("HandViewTests");
    QVERIFY(dir_.isValid());
    t::isolateSettings(dir_);
  }

  void saysHowFarTheSweepHasCome() {
    StudioDocument document;
    hv::widgets::SweepStatusLabel label(&document);
    QVERIFY(t::openOnTinyModel(document, dir_, t::synthRecording(dir_, "sweep", 6)));
    QVERIFY(label.text().isEmpty());
    QStringList seen;
    connect(&document, &StudioDocument::sweepChanged, this, [&] { seen << label.text(); });
    QSignalSpy finished(document.sweep(), &hv::widgets::RecordingSweep::finished);
    document.analyseAllFrames();
    QVERIFY(finished.wait(60000));
    QTRY_COMPARE(label.text(), QString("6 analysed"));
    QVERIFY2(!seen.isEmpty() &&
                 (seen.first() == QString("starting\u2026") || seen.first().contains(QRegularExpression("^\\d+/6$"))),
             qPrintable(seen.join(" | ")));
    for (const QString& s : seen) {
      QVERIFY2(s == QString("starting\u2026") || s.contains(QRegularExpression("^\\d+/6$")) || s == "6 analysed",
               qPrintable(s));
    }
    // Another model's analyses are not these: a new model clears the sweep.
    hv::ModelBundleInfo info;
    info.name = "widget-test-tiny-other";
    info.jointLayout = "handview21";
    info.backbone = "resnet18-tiny";
    hv::ModelBundle::createRandom(info, 9)->save(dir_.filePath("other-model").toStdString());
    document.loadModel(dir_.filePath("other-model"));
    QVERIFY(label.text().isEmpty());
  }
};

int main(int argc, char** argv) {
  hv::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  SweepStatusLabelTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "SweepStatusLabelTest.moc"
