// PipelineStrip on a real document: each teaching-mode stage's picture and text for the current frame
// (the depth image, the crop, the confidence bars with the kept views in gold, the kept views' list).
#include "WidgetTestData.h"
#include "hv/core/HandCrop.h"
#include "hv/widgets/PipelineStrip.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/VtkViewWidget.h"

#include <QApplication>
#include <QLabel>
#include <QSignalSpy>
#include <QTest>
#include <QToolButton>

using hv::widgets::PipelineStrip;
using hv::widgets::StudioDocument;
namespace t = hv::widgets::test;

class PipelineStripTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  const QColor kNoDepth{38, 40, 44}, kGold{255, 200, 40}, kBlue{90, 200, 255};

  struct Fixture {
    StudioDocument document;
    PipelineStrip strip{&document};
    QLabel* text() { return strip.findChild<QLabel*>("stageText"); }
    QLabel* image() { return strip.findChild<QLabel*>("stagePicture"); }
  };
  bool setUp(Fixture& f, const QString& name = "pipeline") {
    f.strip.resize(900, 300);
    f.strip.show();
    if (!QTest::qWaitForWindowExposed(&f.strip)) return false;
    if (!t::openOnTinyModel(f.document, dir_, t::synthRecording(dir_, name, 2))) return false;
    hv::SelectionOptions options;
    options.selector = hv::Selector::Teacher;
    f.document.setSelectionOptions(options);
    return true;
  }
  // The confidence picture's bar of each view: the picture's 25 slots of 10 pixels from x = 7 (a view whose
  // bar is under a pixel high has none), with the colour that fills most of it and its height.
  struct Bar {
    bool gold = false;
    int height = 0;
  };
  std::vector<Bar> confidenceBars(const QImage& image) const {
    std::vector<Bar> out(25);
    for (int x = 7; x < 257; ++x) {
      Bar& bar = out[size_t((x - 7) / 10)];
      const int gold = t::countColour(image, kGold, QRect(x, 0, 1, 186)),
                blue = t::countColour(image, kBlue, QRect(x, 0, 1, 186));
      if (std::max(gold, blue) > bar.height) bar = {gold > blue, std::max(gold, blue)};
    }
    return out;
  }

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("HandViewTests");
    QVERIFY(dir_.isValid());
    t::isolateSettings(dir_);
  }

  // The depth stage shows the frame as it is, at once: its size, the no-depth colour where the sensor
  // measured nothing and depth colours elsewhere, nearer and farther pixels in different colours.
  void depthStageShowsTheFrame() {
    Fixture f;
    QVERIFY(setUp(f));
    QCOMPARE(f.strip.stage(), int(PipelineStrip::Depth));
    const hv::DepthFrame& frame = f.document.frame();
    const QImage picture = f.strip.picture();
    QCOMPARE(picture.size(), QSize(frame.width(), frame.height()));
    int empty = 0, measured = 0, wrong = 0;
    QPoint nearest, farthest;
    float nearMm = 1e9f, farMm = 0;
    for (int v = 0; v < frame.height(); v += 3) {
      for (int u = 0; u < frame.width(); u += 3) {
        const float d = frame.at(u, v);
        const bool none = t::near(picture.pixelColor(u, v), kNoDepth, 0);
        if (d <= 0)
          ++empty, wrong += !none;
        else
          ++measured, wrong += none;
        if (d > 0 && d < nearMm) nearMm = d, nearest = {u, v};
        if (d > farMm) farMm = d, farthest = {u, v};
      }
    }
    QVERIFY(empty > 0 && measured > 0);
    QCOMPARE(wrong, 0);
    QVERIFY(picture.pixelColor(nearest) != picture.pixelColor(farthest));
    QVERIFY(f.image()->isVisible());
    const QString text = f.text()->text();
    QVERIFY2(text.contains(QString("%1 \u00d7 %2 pixels").arg(frame.width()).arg(frame.height())), qPrintable(text));
    QVERIFY(text.contains(PipelineStrip::explanation(PipelineStrip::Depth)));
  }

  // Hidden (the teaching dock closed), the strip draws nothing while frames go by; shown, it has the
  // frame now current and its analysis.
  void hiddenStripCatchesUpWhenShown() {
    Fixture f;
    QVERIFY(setUp(f, "pipeline-hidden"));  // its analyses are cached: a recording of its own
    QVERIFY(t::waitForAnalysis(f.document, 0));
    f.strip.showStage(PipelineStrip::Crop);
    const QImage first = f.strip.picture();
    QVERIFY(!first.isNull());
    f.strip.hide();
    f.document.goToFrame(1);
    QVERIFY(t::waitForAnalysis(f.document, 1));
    QCOMPARE(f.strip.picture(), first);  // not drawn while hidden
    f.strip.show();
    QVERIFY(QTest::qWaitForWindowExposed(&f.strip));
    const hv::FrameAnalysis& a = *f.document.currentAnalysis();
    const QImage now = f.strip.picture();
    QCOMPARE(now.size(), QSize(hv::HandCrop::kSize, hv::HandCrop::kSize));
    QVERIFY(now != first);
    const QString text = f.text()->text();
    const QString centre =
        QString("centre at pixel (%1, %2)").arg(a.crop.centreUvd.x(), 0, 'f', 1).arg(a.crop.centreUvd.y(), 0, 'f', 1);
    QVERIFY2(text.contains(centre), qPrintable(text + " | " + centre));
  }

  // Until the frame is analysed the stages after it say so and show no picture; the crop stage then shows
  // the analysis's crop (176 x 176, no-depth where the crop is empty) and its centre and cube.
  void cropStageShowsTheAnalysisCrop() {
    Fixture f;
    QVERIFY(setUp(f));
    f.strip.showStage(PipelineStrip::Views);  // the analysis is delivered by the event loop: not yet here
    QVERIFY(f.strip.picture().isNull());
    QVERIFY(!f.image()->isVisible());
    QVERIFY2(f.text()->text().contains("not analysed yet"), qPrintable(f.text()->text()));
    QVERIFY(t::waitForAnalysis(f.document, 0));
    f.strip.showStage(PipelineStrip::Crop);
    const hv::HandCrop& crop = f.document.currentAnalysis()->crop;
    const QImage picture = f.strip.picture();
    QCOMPARE(picture.size(), QSize(hv::HandCrop::kSize, hv::HandCrop::kSize));
    int wrong = 0, hand = 0;
    for (int y = 0; y < hv::HandCrop::kSize; ++y) {
      for (int x = 0; x < hv::HandCrop::kSize; ++x) {
        const bool none = t::near(picture.pixelColor(x, y), kNoDepth, 0);
        const bool measured = crop.depthMm[size_t(y * hv::HandCrop::kSize + x)] > 0;
        hand += measured;
        wrong += none == measured;
      }
    }
    QVERIFY(hand > 100);
    QCOMPARE(wrong, 0);
    const QString text = f.text()->text();
    QVERIFY2(
        text.contains(
            QString("centre at pixel (%1, %2)").arg(crop.centreUvd.x(), 0, 'f', 1).arg(crop.centreUvd.y(), 0, 'f', 1)),
        qPrintable(text));
    QVERIFY(text.contains(QString("cube %1 mm").arg(crop.cubeMm.x(), 0, 'f', 0)));
  }

  // The confidence stage: 25 bars, the kept views' gold and the others blue, heights in the proportions of
  // the active network's softmax; with another N the gold bars follow.
  void confidenceStageShowsTheKeptViewsInGold() {
    Fixture f;
    QVERIFY(setUp(f));
    QVERIFY(t::waitForAnalysis(f.document, 0));
    f.strip.showStage(PipelineStrip::Confidences);
    for (int n : {3, 9}) {
      hv::SelectionOptions options = f.document.selectionOptions();
      options.views = n;
      f.document.setSelectionOptions(options);
      const std::vector<double> confidence = StudioDocument::confidences(*f.document.currentAnalysis(), options);
      const std::vector<int> kept = f.document.currentEstimate()->views;
      const std::vector<Bar> bars = confidenceBars(f.strip.picture());
      const double best = *std::max_element(confidence.begin(), confidence.end());
      int gold = 0;
      for (int v = 0; v < 25; ++v) {
        const bool isKept = std::count(kept.begin(), kept.end(), v) > 0;
        const double expected = 170 * confidence[size_t(v)] / best;
        gold += bars[size_t(v)].gold;
        if (expected >= 1.5)
          QVERIFY2(bars[size_t(v)].gold == isKept, qPrintable(QString("N=%1: view %2's bar").arg(n).arg(v)));
        QVERIFY2(
            std::abs(bars[size_t(v)].height - expected) <= 2 || (expected < 1 && bars[size_t(v)].height <= 2),
            qPrintable(QString("view %1: %2 pixels, %3 expected").arg(v).arg(bars[size_t(v)].height).arg(expected)));
      }
      QVERIFY(gold <= n);
      QVERIFY(gold >= 1);  // the most confident view is always kept (teacher selection)
      const int top = int(std::max_element(confidence.begin(), confidence.end()) - confidence.begin());
      QVERIFY(f.text()->text().contains(QString("highest: view %1 with").arg(top)));
    }
  }

  // Top-N and the fused pose list the kept views with their weights, in the estimate's order.
  void topNAndFusedListTheKeptViews() {
    Fixture f;
    QVERIFY(setUp(f));
    QVERIFY(t::waitForAnalysis(f.document, 0));
    const hv::Estimate estimate = *f.document.currentEstimate();
    QStringList views;
    for (size_t k = 0; k < estimate.views.size(); ++k)
      views << QString("%1 (%2%)").arg(estimate.views[k]).arg(100 * estimate.weights[k], 0, 'f', 0);
    f.strip.showStage(PipelineStrip::TopN);
    QVERIFY2(f.text()->text().contains("kept: " + views.join(", ")), qPrintable(f.text()->text()));
    f.strip.showStage(PipelineStrip::Fused);
    QVERIFY2(f.text()->text().contains(QString("21 joints from views %1").arg(views.join(", "))),
             qPrintable(f.text()->text()));
    // At N = 25 the heaviest are named and the rest counted, as in the selection dock: the list of all 25
    // ran over three lines of a strip read from the back of a room.
    hv::SelectionOptions all = f.document.selectionOptions();
    all.views = 25;
    f.document.setSelectionOptions(all);
    const hv::Estimate every = *f.document.currentEstimate();
    QStringList heaviest;
    for (size_t k = 0; k < 5; ++k)
      heaviest << QString("%1 (%2%)").arg(every.views[k]).arg(100 * every.weights[k], 0, 'f', 0);
    QVERIFY2(f.text()->text().contains(QString("from views %1 and 20 more").arg(heaviest.join(", "))),
             qPrintable(f.text()->text()));
  }

  // The stage's picture takes the height the buttons and the text leave it, keeping its aspect, and asks
  // for none: however short the dock makes the strip, the picture is never drawn past its bottom, and the
  // strip needs only its buttons' and its text's height.
  void pictureFitsTheStripsHeight() {
    Fixture f;
    QVERIFY(setUp(f));
    QVERIFY(t::waitForAnalysis(f.document, 0));
    const hv::DepthFrame& frame = f.document.frame();
    QCOMPARE(f.strip.stage(), int(PipelineStrip::Depth));
    QSize smallest, largest;
    for (const int height : {90, 140, 300, 600}) {
      f.strip.resize(900, height);
      QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
      QApplication::processEvents();
      const QSize drawn = f.image()->pixmap().deviceIndependentSize().toSize();
      const QRect label(f.image()->mapTo(&f.strip, QPoint(0, 0)), f.image()->size());
      qInfo() << "strip" << height << "px tall: picture" << drawn;
      QVERIFY2(!drawn.isEmpty(), qPrintable(QString("no picture at %1 px").arg(height)));
      QVERIFY2(label.bottom() < f.strip.height() && drawn.height() <= label.height(),
               qPrintable(QString("the picture ends at %1 px of %2").arg(label.bottom() + 1).arg(f.strip.height())));
      // The frame's aspect, to within a pixel of rounding.
      QVERIFY(std::abs(drawn.width() * frame.height() - drawn.height() * frame.width()) <= frame.width());
      QVERIFY(drawn.height() >= largest.height());
      if (smallest.isEmpty()) smallest = drawn;
      largest = drawn;
    }
    QVERIFY2(largest.height() > 2 * smallest.height(), "the picture does not grow with the room it has");
    QVERIFY2(f.strip.heightForWidth(900) < 120,
             qPrintable(QString("the strip asks for %1 px").arg(f.strip.heightForWidth(900))));
  }

  // A click on a stage's button shows that stage and asks for its product elsewhere (stageChosen).
  void clickingAStageShowsIt() {
    Fixture f;
    QVERIFY(setUp(f));
    QSignalSpy chosen(&f.strip, &PipelineStrip::stageChosen);
    auto* button = f.strip.findChild<QToolButton*>(QString("stage%1").arg(int(PipelineStrip::PointCloud)));
    QVERIFY(button);
    QTest::mouseClick(button, Qt::LeftButton);
    QCOMPARE(f.strip.stage(), int(PipelineStrip::PointCloud));
    QVERIFY(button->isChecked());
    QCOMPARE(chosen.count(), 1);
    QCOMPARE(chosen.first().first().toInt(), int(PipelineStrip::PointCloud));
    QVERIFY(f.text()->text().contains(PipelineStrip::explanation(PipelineStrip::PointCloud)));
    QVERIFY(!f.strip.findChild<QToolButton*>("stage0")->isChecked());
  }
};

int main(int argc, char** argv) {
  hv::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  PipelineStripTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "PipelineStripTest.moc"
