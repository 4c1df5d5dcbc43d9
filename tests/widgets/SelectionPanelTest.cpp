// SelectionPanel on a real document: the saved options it starts from, its controls editing the document's
// selection options (and the settings), UNIFORM's snapping of N, and the result text of the current frame.
#include "WidgetTestData.h"
#include "hv/widgets/SelectionPanel.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/VtkViewWidget.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QTest>

using hv::widgets::SelectionPanel;
using hv::widgets::StudioDocument;
namespace t = hv::widgets::test;

class SelectionPanelTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

  struct Controls {
    QSpinBox* views;
    QSlider* slider;
    QComboBox* selector;
    QComboBox* fusion;
    QCheckBox* compare;
    QLabel* result;
    QLabel* model;
  };
  static Controls controls(SelectionPanel& panel) {
    return {panel.findChild<QSpinBox*>("views"),        panel.findChild<QSlider*>(),
            panel.findChild<QComboBox*>("selector"),    panel.findChild<QComboBox*>("fusion"),
            panel.findChild<QCheckBox*>("compareMode"), panel.findChild<QLabel*>("selectionResult"),
            panel.findChild<QLabel*>("modelLabel")};
  }

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("HandViewTests");
    QVERIFY(dir_.isValid());
    t::isolateSettings(dir_);
  }
  void init() { QSettings().clear(); }

  // The options saved by a previous session are shown and given to the document at once.
  void startsFromTheSavedOptions() {
    {
      QSettings settings;
      settings.setValue("selection/selector", "teacher");
      settings.setValue("selection/views", 9);
      settings.setValue("selection/fusion", "mean");
    }
    StudioDocument document;
    SelectionPanel panel(&document);
    const Controls c = controls(panel);
    QVERIFY(c.views && c.slider && c.selector && c.fusion && c.compare && c.result && c.model);
    QCOMPARE(document.selectionOptions().selector, hv::Selector::Teacher);
    QCOMPARE(document.selectionOptions().views, 9);
    QCOMPARE(document.selectionOptions().fusion, hv::Fusion::Mean);
    QCOMPARE(c.views->value(), 9);
    QCOMPARE(c.slider->value(), 9);
    QCOMPARE(c.selector->currentData().toString(), QString("teacher"));
    QCOMPARE(c.fusion->currentData().toString(), QString("mean"));
  }

  // The spin box, the slider and the combo boxes each edit the document's options (one selectionChanged a
  // change) and are remembered; the compare box switches the document's compare mode.
  void controlsEditTheDocumentsOptions() {
    StudioDocument document;
    SelectionPanel panel(&document);
    const Controls c = controls(panel);
    QCOMPARE(document.selectionOptions().views, 3);  // nothing saved: the defaults
    QSignalSpy changed(&document, &StudioDocument::selectionChanged);
    c.views->setValue(5);
    QCOMPARE(document.selectionOptions().views, 5);
    QCOMPARE(c.slider->value(), 5);
    QCOMPARE(changed.count(), 1);
    c.slider->setValue(12);
    QCOMPARE(c.views->value(), 12);
    QCOMPARE(document.selectionOptions().views, 12);
    c.selector->setCurrentIndex(c.selector->findData("teacher"));
    QCOMPARE(document.selectionOptions().selector, hv::Selector::Teacher);
    c.fusion->setCurrentIndex(c.fusion->findData("mean"));
    QCOMPARE(document.selectionOptions().fusion, hv::Fusion::Mean);
    QCOMPARE(changed.count(), 4);
    QSettings settings;
    QCOMPARE(settings.value("selection/views").toInt(), 12);
    QCOMPARE(settings.value("selection/selector").toString(), QString("teacher"));
    QCOMPARE(settings.value("selection/fusion").toString(), QString("mean"));
    QVERIFY(!document.compareMode());
    QTest::mouseClick(c.compare, Qt::LeftButton, {}, QPoint(8, c.compare->height() / 2));
    QVERIFY(document.compareMode());
    QCOMPARE(changed.count(), 5);
  }

  // UNIFORM has subsets of 1, 3, 9, 15 and 25 views only: N snaps to the nearest, shown in the controls.
  void uniformSnapsNToItsSubsets() {
    StudioDocument document;
    SelectionPanel panel(&document);
    const Controls c = controls(panel);
    c.views->setValue(12);
    c.selector->setCurrentIndex(c.selector->findData("uniform"));
    QCOMPARE(document.selectionOptions().selector, hv::Selector::Uniform);
    QCOMPARE(document.selectionOptions().views, 9);
    QCOMPARE(c.views->value(), 9);
    QCOMPARE(c.slider->value(), 9);
    for (const auto& [asked, used] : std::vector<std::pair<int, int>>{{2, 1}, {5, 3}, {7, 9}, {14, 15}, {21, 25}}) {
      c.views->setValue(asked);
      QCOMPARE(document.selectionOptions().views, used);
      QCOMPARE(c.views->value(), used);
    }
    QVERIFY_THROWS_NO_EXCEPTION(document.selectionOptions().validate());
  }

  // The result names the selector and N, lists the kept views with their weights in the estimate's order,
  // gives the fused error against the ground truth and the picked view; "Analysing…" until the analysis.
  void resultDescribesTheCurrentEstimate() {
    StudioDocument document;
    SelectionPanel panel(&document);
    const Controls c = controls(panel);
    QVERIFY(c.result->text().isEmpty());  // nothing open
    QVERIFY(t::openOnTinyModel(document, dir_, t::synthRecording(dir_, "selection", 2)));
    QVERIFY2(c.model->text().contains("widget-test-tiny"), qPrintable(c.model->text()));
    QVERIFY(c.model->text().contains("RANDOM"));
    QVERIFY2(c.result->text().contains("Analysing"), qPrintable(c.result->text()));
    QVERIFY(t::waitForAnalysis(document, 0));
    c.selector->setCurrentIndex(c.selector->findData("teacher"));
    c.views->setValue(4);
    const QString text = c.result->text();
    QVERIFY2(text.contains("TEACHER-4"), qPrintable(text));
    const hv::Estimate estimate = *document.currentEstimate();
    QCOMPARE(int(estimate.views.size()), 4);
    QStringList chosen;
    for (size_t k = 0; k < estimate.views.size(); ++k)
      chosen << QString("%1 (%2%)").arg(estimate.views[k]).arg(100 * estimate.weights[k], 0, 'f', 0);
    QVERIFY2(text.contains("Views " + chosen.join(", ")), qPrintable(text));
    const double errorMm = (estimate.xyzMm - *document.groundTruth()).rowwise().norm().mean();
    QVERIFY2(text.contains(QString("fused error <b>%1 mm</b>").arg(errorMm, 0, 'f', 1)), qPrintable(text));
    // The error and teacher against student come before the list of views.
    QVERIFY2(text.indexOf("fused error") < text.indexOf("Teacher vs student"), qPrintable(text));
    QVERIFY2(text.indexOf("Teacher vs student") < text.indexOf("Views "), qPrintable(text));
    QVERIFY(text.contains("rank correlation"));
    QVERIFY(!text.contains("Picked view"));
    document.setPickedView(17);
    QVERIFY2(c.result->text().contains("Picked view 17"), qPrintable(c.result->text()));
    // At N = 25 the heaviest views are named and the others counted; the tooltip lists them all.
    c.views->setValue(25);
    const hv::Estimate all = *document.currentEstimate();
    QStringList heaviest, every;
    for (size_t k = 0; k < all.views.size(); ++k) {
      const QString v = QString("%1 (%2%)").arg(all.views[k]).arg(100 * all.weights[k], 0, 'f', 0);
      every << v;
      if (k < 5) heaviest << v;
    }
    QVERIFY2(c.result->text().contains("Views " + heaviest.join(", ") + " and 20 more"), qPrintable(c.result->text()));
    QCOMPARE(c.result->toolTip(), "Views " + every.join(", "));
    c.views->setValue(4);
    document.goToFrame(1);  // not analysed yet
    QVERIFY2(c.result->text().contains("Analysing"), qPrintable(c.result->text()));
    QVERIFY(t::waitForAnalysis(document, 1));
    QTRY_VERIFY(c.result->text().contains("TEACHER-4"));
  }
};

int main(int argc, char** argv) {
  hv::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  SelectionPanelTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "SelectionPanelTest.moc"
