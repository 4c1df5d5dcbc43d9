// FrameSpinBox on a real document: counts frames from 1, follows the document's frame and moves it.
#include "WidgetTestData.h"
#include "hv/widgets/FrameSpinBox.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/VtkViewWidget.h"

#include <QApplication>
#include <QSignalSpy>
#include <QTest>

using hv::widgets::StudioDocument;
namespace t = hv::widgets::test;

class FrameSpinBoxTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("HandViewTests");
    QVERIFY(dir_.isValid());
    t::isolateSettings(dir_);
  }

  void followsAndMovesTheDocumentsFrame() {
    StudioDocument document;
    hv::widgets::FrameSpinBox box(&document);
    QCOMPARE(box.maximum(), 1);
    QVERIFY(t::openOnTinyModel(document, dir_, t::synthRecording(dir_, "spin", 5)));
    QCOMPARE(box.minimum(), 1);
    QCOMPARE(box.maximum(), 5);
    QCOMPARE(box.value(), 1);
    QVERIFY(box.text().startsWith("frame "));
    document.goToFrame(3);
    QCOMPARE(box.value(), 4);  // people count from 1
    QSignalSpy frames(&document, &StudioDocument::frameChanged);
    box.setValue(2);
    QCOMPARE(document.frameIndex(), 1);
    QCOMPARE(frames.count(), 1);  // following the document does not move it back
    box.show();
    QVERIFY(QTest::qWaitForWindowExposed(&box));
    box.setFocus();
    QTest::keyClick(&box, Qt::Key_Up);
    QCOMPARE(document.frameIndex(), 2);
    QCOMPARE(frames.count(), 2);
  }

  // Opening a shorter recording while a later frame is shown: the recording opens at its first frame.
  void aShorterRecordingOpensAtItsFirstFrame() {
    StudioDocument document;
    hv::widgets::FrameSpinBox box(&document);
    QVERIFY(t::openOnTinyModel(document, dir_, t::synthRecording(dir_, "spin-long", 6)));
    document.goToFrame(4);
    QCOMPARE(box.value(), 5);
    document.open(t::synthRecording(dir_, "spin-short", 2, 8));
    QCOMPARE(box.maximum(), 2);
    // The new range clamps the box's value (5 -> 2); that must not move the document off its first frame.
    QCOMPARE(document.frameIndex(), 0);
    QCOMPARE(box.value(), document.frameIndex() + 1);  // whichever frame it is, the box shows it
  }
};

int main(int argc, char** argv) {
  hv::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  FrameSpinBoxTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "FrameSpinBoxTest.moc"
