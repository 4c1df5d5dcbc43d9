// ViewGallery on a real document: the 25 rendered views in their cells, the gold frames of the selected
// views, picking a view with a click, picking points, and corrected joints drawn magenta and dragged.
#include "WidgetTestData.h"
#include "hv/core/HandCrop.h"
#include "hv/widgets/VtkViewWidget.h"
#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/ViewGallery.h"

#include <QApplication>
#include <QSignalSpy>
#include <QTest>

using hv::widgets::StudioDocument;
using hv::widgets::ViewGallery;
namespace t = hv::widgets::test;

class ViewGalleryTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  const QColor kGold{255, 200, 40}, kMagenta{255, 80, 220}, kNoDepth{38, 40, 44};

  // A 500x500 gallery (cells of 100 pixels) showing frame 0 of a 3-frame recording, analysed.
  struct Fixture {
    StudioDocument document;
    ViewGallery gallery{&document};
  };
  bool setUp(Fixture& f, const QString& name = "gallery") {
    f.gallery.resize(500, 500);
    f.gallery.show();
    if (!QTest::qWaitForWindowExposed(&f.gallery)) return false;
    if (!t::openOnTinyModel(f.document, dir_, t::synthRecording(dir_, name, 3))) return false;
    return t::waitForAnalysis(f.document, 0) && QTest::qWaitFor([&] { return f.gallery.geometry().has_value(); });
  }
  // The cell of `view` in widget pixels, from the public mapping of crop pixels (corners of the crop).
  static QRect cellOf(const ViewGallery& g, int view) {
    const QPointF a = g.widgetPosition(view, {0, 0}),
                  b = g.widgetPosition(view, {hv::HandCrop::kSize, hv::HandCrop::kSize});
    return QRectF(a, b).toRect();
  }

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("HandViewTests");
    QVERIFY(dir_.isValid());
    t::isolateSettings(dir_);
  }

  // Each cell shows its own view's rendering: where that view saw no surface the cell has the no-depth
  // colour, where it saw the hand it has a depth colour (checked away from silhouette edges, where the
  // down-scaling may take either neighbour, and allowing for the joints and labels drawn over it).
  void everyCellShowsItsOwnRenderedView() {
    Fixture f;
    f.gallery.resize(500, 500);
    f.gallery.show();
    QVERIFY(QTest::qWaitForWindowExposed(&f.gallery));
    QVERIFY(!f.gallery.geometry().has_value());
    const int empty = t::distinctColours(f.gallery.grab().toImage());
    QVERIFY(t::openOnTinyModel(f.document, dir_, t::synthRecording(dir_, "gallery", 3)));
    QVERIFY(t::waitForAnalysis(f.document, 0));
    QTRY_VERIFY(f.gallery.geometry().has_value());
    const QImage image = f.gallery.grab().toImage();
    QVERIFY2(t::distinctColours(image) > empty + 50, "the gallery shows no views");
    const hv::FrameAnalysis& a = *f.document.currentAnalysis();
    const int size = hv::HandCrop::kSize;
    QCOMPARE(int(a.renderedViewsMm.size()), 25 * size * size);
    int views = 0, samples = 0;
    for (int v = 0; v < 25; ++v) {
      const std::int32_t* depth = a.renderedViewsMm.data() + size_t(v) * size * size;
      auto uniform = [&](int u, int w, bool hand) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int x = std::clamp(u + dx, 0, size - 1), y = std::clamp(w + dy, 0, size - 1);
            if ((depth[y * size + x] > 0) != hand) return false;
          }
        }
        return true;
      };
      int handAgree = 0, handTotal = 0, emptyAgree = 0, emptyTotal = 0;
      for (int w = 2; w < size; w += 4) {
        for (int u = 2; u < size; u += 4) {
          const QPoint at = f.gallery.widgetPosition(v, {u + 0.5, w + 0.5}).toPoint();
          const QColor shown = image.pixelColor(at);
          if (uniform(u, w, true))
            ++handTotal, handAgree += !t::near(shown, kNoDepth, 3);
          else if (uniform(u, w, false))
            ++emptyTotal, emptyAgree += t::near(shown, kNoDepth, 3);
        }
      }
      // A view that sees the hand edge-on has too few samples clear of its silhouette: only what it has counts.
      samples += handTotal;
      // The joints, bones and labels drawn over a cell cover part of it (more where the estimate sprawls).
      const bool ok = handAgree >= 0.8 * handTotal && emptyAgree >= 0.6 * emptyTotal;
      if (!ok)
        qWarning() << "view" << v << "hand" << handAgree << "/" << handTotal << "empty" << emptyAgree << "/"
                   << emptyTotal;
      views += ok;
    }
    QCOMPARE(views, 25);
    QVERIFY2(samples > 25 * 10, qPrintable(QString("%1 samples on the hand in all views").arg(samples)));
  }

  // The views the selection keeps wear a gold frame, the others none; a larger N frames more views.
  void selectedViewsWearGoldFrames() {
    Fixture f;
    QVERIFY(setUp(f));
    hv::SelectionOptions options;
    options.selector = hv::Selector::Teacher;
    for (int n : {3, 9}) {
      options.views = n;
      f.document.setSelectionOptions(options);
      const std::vector<int> kept = f.document.currentEstimate()->views;
      QCOMPARE(int(kept.size()), n);
      const QImage image = f.gallery.grab().toImage();
      for (int v = 0; v < 25; ++v) {
        const bool selected = std::count(kept.begin(), kept.end(), v) > 0;
        const int gold = t::countColour(image, kGold, cellOf(f.gallery, v));
        QVERIFY2(selected ? gold > 100 : gold == 0, qPrintable(QString("N=%1, view %2 (%3): %4 gold pixels")
                                                                   .arg(n)
                                                                   .arg(v)
                                                                   .arg(selected ? "kept" : "not kept")
                                                                   .arg(gold)));
      }
    }
  }

  // A click picks the view under it in the document (a dashed white frame marks it), a second click on it
  // unpicks it, and a click beside the grid changes nothing.
  void clickPicksAndUnpicksAView() {
    Fixture f;
    QVERIFY(setUp(f));
    f.gallery.resize(600, 500);  // the grid keeps to the left 500 pixels
    QSignalSpy changed(&f.document, &StudioDocument::selectionChanged);
    const QRect cell = cellOf(f.gallery, 7);
    const QRect dashRow(cell.left() + 8, cell.top() + 3, cell.width() - 16, 4);
    const int whiteBefore = t::countColour(f.gallery.grab().toImage(), Qt::white, dashRow);
    QTest::mouseClick(&f.gallery, Qt::LeftButton, {}, cell.center() + QPoint(0, 10));
    QCOMPARE(f.document.pickedView(), 7);
    QCOMPARE(changed.count(), 1);
    const int whiteAfter = t::countColour(f.gallery.grab().toImage(), Qt::white, dashRow);
    QVERIFY2(whiteAfter > whiteBefore + 10,
             qPrintable(QString("white pixels on the frame's top edge: %1 -> %2").arg(whiteBefore).arg(whiteAfter)));
    QTest::mouseClick(&f.gallery, Qt::LeftButton, {}, cell.center() + QPoint(0, 10));
    QCOMPARE(f.document.pickedView(), -1);
    QTest::mouseClick(&f.gallery, Qt::LeftButton, {}, {560, 250});
    QCOMPARE(f.document.pickedView(), -1);
    QCOMPARE(changed.count(), 2);
  }

  // In picking mode a click reports the view and the crop pixel under it and picks no view.
  void pickingModeReportsTheCropPixel() {
    Fixture f;
    QVERIFY(setUp(f));
    std::vector<std::pair<int, Eigen::Vector2d>> picked;  // a lambda, not QSignalSpy: no QVariant of an Eigen type
    connect(&f.gallery, &ViewGallery::pointPicked, this,
            [&](int view, const Eigen::Vector2d& uv) { picked.emplace_back(view, uv); });
    f.gallery.setPicking(true);
    const Eigen::Vector2d uv(60, 120);
    QTest::mouseClick(&f.gallery, Qt::LeftButton, {}, f.gallery.widgetPosition(18, uv).toPoint());
    QCOMPARE(int(picked.size()), 1);
    QCOMPARE(picked.front().first, 18);
    const Eigen::Vector2d got = picked.front().second;
    const double pixel =
        hv::HandCrop::kSize / double(cellOf(f.gallery, 18).width());  // one widget pixel in crop pixels
    QVERIFY2((got - uv).norm() <= 1.5 * pixel, qPrintable(QString("picked (%1, %2)").arg(got.x()).arg(got.y())));
    QCOMPARE(f.document.pickedView(), -1);
    f.gallery.setPicking(false);
    QTest::mouseClick(&f.gallery, Qt::LeftButton, {}, f.gallery.widgetPosition(18, uv).toPoint());
    QCOMPARE(int(picked.size()), 1);
    QCOMPARE(f.document.pickedView(), 18);
  }

  // Corrected joints (here the ground truth) are drawn magenta where they project in each view; pressing on
  // one drags it (jointDragged while moving, finished on release, no view picked), and they go when cleared.
  void correctedJointsAreMagentaAndDraggable() {
    Fixture f;
    QVERIFY(setUp(f, "gallery-corrected"));
    QCOMPARE(t::countColour(f.gallery.grab().toImage(), kMagenta), 0);
    QVERIFY(!f.gallery.annotationJointInView(3, 0).has_value());
    hv::widgets::AnnotationDocument* annotations = f.document.annotations();
    hv::FrameAnnotation a = annotations->frame(0);
    a.jointsXyzMm = *f.document.groundTruth();
    a.visible.assign(21, true);
    annotations->change(0, a, "test correction");
    const QImage image = f.gallery.grab().toImage();
    int drawn = 0, inside = 0;
    for (int v : {0, 6, 12, 18, 24}) {
      for (int j = 0; j < 21; ++j) {
        const Eigen::Vector3d expected = f.gallery.geometry()->originalXyzToCrop(v, a.jointsXyzMm->row(j).transpose());
        const Eigen::Vector2d at = *f.gallery.annotationJointInView(v, j);
        QVERIFY((at - expected.head<2>()).norm() < 1e-9);
        if (at.x() < 3 || at.y() < 3 || at.x() > hv::HandCrop::kSize - 3 || at.y() > hv::HandCrop::kSize - 3) continue;
        ++inside;
        const QPoint p = f.gallery.widgetPosition(v, at).toPoint();
        drawn += t::countColour(image, kMagenta, QRect(p - QPoint(1, 1), QSize(3, 3))) > 0;
      }
    }
    QVERIFY(inside > 50);
    QVERIFY2(drawn >= inside * 9 / 10,
             qPrintable(QString("%1 of %2 corrected joints drawn magenta").arg(drawn).arg(inside)));

    struct Drag {
      int view, joint;
      Eigen::Vector2d uv;
      bool finished;
    };
    std::vector<Drag> dragged;
    connect(&f.gallery, &ViewGallery::jointDragged, this,
            [&](int view, int joint, const Eigen::Vector2d& uv, bool finished) {
              dragged.push_back({view, joint, uv, finished});
            });
    const QPoint from = f.gallery.widgetPosition(12, *f.gallery.annotationJointInView(12, 8)).toPoint();
    const QPoint to = from + QPoint(9, -6);
    QTest::mousePress(&f.gallery, Qt::LeftButton, {}, from);
    QTest::mouseMove(&f.gallery, from + QPoint(4, -3));
    QTest::mouseMove(&f.gallery, to);
    QTest::mouseRelease(&f.gallery, Qt::LeftButton, {}, to);
    QVERIFY(dragged.size() >= 2);
    for (const Drag& d : dragged) {
      QCOMPARE(d.view, 12);
      QCOMPARE(d.joint, 8);
    }
    QVERIFY(dragged.back().finished);
    QVERIFY(!dragged.front().finished);
    const Eigen::Vector2d released = dragged.back().uv;
    QVERIFY((released - f.gallery.cropPosition(to)->second).norm() < 1e-9);
    QCOMPARE(f.document.pickedView(), -1);  // a drag is not a click on the view

    a.jointsXyzMm.reset();
    a.visible.clear();
    annotations->change(0, a, "clear");
    QCOMPARE(t::countColour(f.gallery.grab().toImage(), kMagenta), 0);
  }
};

int main(int argc, char** argv) {
  hv::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  ViewGalleryTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "ViewGalleryTest.moc"
