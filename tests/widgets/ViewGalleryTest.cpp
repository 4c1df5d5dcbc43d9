// ViewGallery on a real document: the 25 rendered views in cells that fill the widget, labels in zones
// of their own at every size, the gold frames of the selected views, hover text, picking a view with a
// click, picking points, corrected joints drawn magenta and dragged, and the large view of a double-click.
#include "WidgetTestData.h"
#include "hv/core/HandCrop.h"
#include "hv/core/ModelBundle.h"
#include "hv/core/Pipeline.h"
#include "hv/io/FrameResultsFile.h"
#include "hv/io/RecordingAnalyzer.h"
#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/ViewGallery.h"
#include "hv/widgets/ViewInspector.h"
#include "hv/widgets/VtkViewWidget.h"

#include <QApplication>
#include <QFontInfo>
#include <QFontMetrics>
#include <QHelpEvent>
#include <QSignalSpy>
#include <QTest>
#include <QToolTip>

using hv::widgets::StudioDocument;
using hv::widgets::ViewGallery;
namespace t = hv::widgets::test;

class ViewGalleryTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  const QColor kGold = ViewGallery::selectedColour(), kMagenta = ViewGallery::correctedColour(), kNoDepth{38, 40, 44};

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
  // A second run of the open recording, as `handview analyze --full` writes it (JSON), by a model of
  // other weights than the document's.
  static QString writeSecondRun(const StudioDocument& document, const QString& path) {
    hv::ModelBundleInfo info;
    info.name = "widget-test-second";
    info.jointLayout = "handview21";
    info.backbone = "resnet18-tiny";
    const hv::Pipeline pipeline(hv::ModelBundle::createRandom(info, 11));
    hv::RecordingAnalyzerOptions options;
    options.fullAnalysis = true;
    hv::RecordingAnalyzer analyzer(pipeline, *document.recording(), options);
    hv::FrameResults results = analyzer.header();
    // It disagrees with ours by 40 mm sideways: its skeleton is drawn apart from the views' own.
    const Eigen::RowVector3d offsetMm(40, 0, 0);
    for (int i = 0; i < document.frameCount(); ++i) {
      hv::FrameResult r = analyzer.analyze(i);
      for (Eigen::MatrixX3d& view : r.viewXyzMm) view.rowwise() += offsetMm;
      r.xyzMm.rowwise() += offsetMm;
      results.frames.push_back(std::move(r));
    }
    hv::FrameResults::writeJson(path.toStdString(), results);
    return path;
  }
  // The image of `view` in widget pixels, from the public mapping of crop pixels (corners of the crop).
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

  // A kept frame's step draws its views once, when its analysis arrives at once after the frame: each
  // view's pixels are the grey of their depth across the crop's cube (near light, far dark), exactly.
  void keptFrameIsDrawnOnceInTheGreysOfItsDepth() {
    Fixture f;
    QVERIFY(setUp(f, "gallery-kept"));
    for (int i : {1, 2}) {
      f.document.goToFrame(i);
      QVERIFY(t::waitForAnalysis(f.document, i));
    }
    QSignalSpy shown(&f.gallery, &ViewGallery::shown);
    f.document.goToFrame(0);
    QCOMPARE(shown.count(), 1);
    QCoreApplication::processEvents();
    QCOMPARE(shown.count(), 1);
    const hv::FrameAnalysis& a = *f.document.currentAnalysis();
    const int size = hv::HandCrop::kSize;
    QCOMPARE(int(a.renderedViewsMm.size()), 25 * size * size);
    QCOMPARE(int(f.gallery.views().size()), 25);
    const float nearMm = float(a.crop.centreUvd.z() - a.crop.cubeMm.z() / 2);
    const float farMm = float(a.crop.centreUvd.z() + a.crop.cubeMm.z() / 2);
    int hand = 0, wrong = 0;
    for (int v = 0; v < 25; ++v) {
      const QImage& image = f.gallery.views()[size_t(v)].image;
      const std::int32_t* depth = a.renderedViewsMm.data() + size_t(v) * size * size;
      for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
          const std::int32_t d = depth[y * size + x];
          QRgb expected = kNoDepth.rgb();
          if (d > 0) {
            const float t = std::clamp((float(d) - nearMm) / (farMm - nearMm), 0.0f, 1.0f);
            const int g = int(std::lround(185 - 105 * t));
            expected = qRgb(g, g + 2, g + 6);
            ++hand;
          }
          wrong += image.pixel(x, y) != expected;
        }
      }
    }
    QVERIFY(hand > 25 * 100);
    QCOMPARE(wrong, 0);
    // A frame not kept: the views go at once, until its analysis comes.
    f.document.goToFrame(2);
    QVERIFY(t::waitForAnalysis(f.document, 2));
    QVERIFY(!f.gallery.views().empty());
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
        const int gold = t::countColour(image, kGold, f.gallery.cellLayout(v).cell);
        QVERIFY2(selected ? gold > 100 : gold == 0, qPrintable(QString("N=%1, view %2 (%3): %4 gold pixels")
                                                                   .arg(n)
                                                                   .arg(v)
                                                                   .arg(selected ? "kept" : "not kept")
                                                                   .arg(gold)));
      }
    }
  }

  // A click picks the view under it in the document (a dashed white frame on the cell's edge marks it), a
  // second click on it unpicks it, and a click on a label changes nothing.
  void clickPicksAndUnpicksAView() {
    Fixture f;
    QVERIFY(setUp(f));
    f.gallery.resize(500, 600);  // 5 x 5 cells of 100 x 120
    QSignalSpy changed(&f.document, &StudioDocument::selectionChanged);
    const QRect cell = cellOf(f.gallery, 7);
    const QRect edge = f.gallery.cellLayout(7).cell;
    const QRect dashRow(edge.left() + 8, edge.top(), edge.width() - 16, 3);
    const int whiteBefore = t::countColour(f.gallery.grab().toImage(), Qt::white, dashRow);
    QTest::mouseClick(&f.gallery, Qt::LeftButton, {}, cell.center() + QPoint(0, 10));
    QCOMPARE(f.document.pickedView(), 7);
    QCOMPARE(changed.count(), 1);
    const int whiteAfter = t::countColour(f.gallery.grab().toImage(), Qt::white, dashRow);
    QVERIFY2(whiteAfter > whiteBefore + 10,
             qPrintable(QString("white pixels on the frame's top edge: %1 -> %2").arg(whiteBefore).arg(whiteAfter)));
    QTest::mouseClick(&f.gallery, Qt::LeftButton, {}, cell.center() + QPoint(0, 10));
    QCOMPARE(f.document.pickedView(), -1);
    QTest::mouseClick(&f.gallery, Qt::LeftButton, {}, f.gallery.cellLayout(7).header.center());  // a label, no view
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

  // The cells fill the widget: the images grow with it (square), the grid reaches its bottom edge (no empty
  // band under it) and its sides, whatever the dock's shape.
  void cellSizeFollowsTheDockSize() {
    Fixture f;
    QVERIFY(setUp(f));
    int previous = 0;
    for (const QSize size : {QSize(300, 380), QSize(420, 690), QSize(640, 800), QSize(1100, 420)}) {
      f.gallery.resize(size);
      QTRY_COMPARE(f.gallery.size(), size);
      const QRect first = f.gallery.cellLayout(0).cell, last = f.gallery.cellLayout(24).cell;
      const QRect image = f.gallery.cellLayout(0).image;
      const QString where = QString("%1x%2: cells %3x%4, images %5x%6, %7 columns")
                                .arg(size.width())
                                .arg(size.height())
                                .arg(first.width())
                                .arg(first.height())
                                .arg(image.width())
                                .arg(image.height())
                                .arg(f.gallery.columns());
      QVERIFY2(image.width() == image.height(), qPrintable(where));
      const int rows = (25 + f.gallery.columns() - 1) / f.gallery.columns();
      QVERIFY2(rows * first.height() >= size.height() - rows, qPrintable(where));  // at most a pixel a row left
      QVERIFY2(f.gallery.columns() * first.width() >= size.width() - f.gallery.columns(), qPrintable(where));
      QVERIFY2(last.bottom() >= size.height() - rows - 1, qPrintable(where));
      // The image takes most of what the cell's labels leave.
      const int spare = std::min(first.width(), first.height() - (f.gallery.cellLayout(0).header.height() +
                                                                  f.gallery.cellLayout(0).footer.height()));
      QVERIFY2(image.width() >= spare - 24, qPrintable(where));
      if (size == QSize(640, 800)) QVERIFY2(image.width() > previous * 1.4, qPrintable(where));
      previous = image.width();
    }
    f.gallery.resize(420, 690);  // the studio's dock at 1280x800: the rig's 5 x 5 grid, larger than 78 pixels
    QTRY_COMPARE(f.gallery.size(), QSize(420, 690));
    QCOMPARE(f.gallery.columns(), 5);
    QVERIFY(f.gallery.cellLayout(0).image.width() >= 74);
    QVERIFY(f.gallery.cellLayout(24).cell.bottom() >= 680);
    // The rig's grid in the studio's other docks too: tall at 2560x1440, short under teaching mode's strip
    // at 1024x640 (where 3 or 4 columns, or 7, once fitted a few pixels larger and lost the rig's order).
    for (const QSize size : {QSize(840, 1330), QSize(420, 410), QSize(380, 900)}) {
      f.gallery.resize(size);
      QTRY_COMPARE(f.gallery.size(), size);
      QVERIFY2(
          f.gallery.columns() == 5,
          qPrintable(QString("%1 columns at %2x%3").arg(f.gallery.columns()).arg(size.width()).arg(size.height())));
    }
    QVERIFY2(f.gallery.cellLayout(0).image.width() >= 60, "a narrow tall dock's pictures");
  }

  // The labels grow with the widget's type (presenter mode's larger font) where the cells have the room,
  // on the font's change alone: in cells of 180 pixels, presenter mode's type gives labels half as large
  // again, drawn so (the index's ink), and still in their zones.
  void labelsFollowTheFont() {
    Fixture f;
    QVERIFY(setUp(f));
    f.gallery.resize(900, 1000);
    QTRY_COMPARE(f.gallery.size(), QSize(900, 1000));
    // The rows of the index label's zone with the white ink of the view's index, in device pixels.
    auto inkRows = [&](int view) {
      const QImage image = f.gallery.grab().toImage();
      const qreal ratio = image.devicePixelRatio();
      const QRect zone = f.gallery.cellLayout(view).indexLabel;
      const QRect device((QPointF(zone.topLeft()) * ratio).toPoint(), zone.size() * ratio);
      int rows = 0;
      for (int y = device.top(); y <= device.bottom(); ++y) {
        bool ink = false;
        // The index is drawn at the zone's left, the confidence (greyer) at its right.
        for (int x = device.left(); x < device.left() + device.width() / 3 && !ink; ++x)
          ink = qGray(image.pixel(x, y)) > 200;
        rows += ink;
      }
      return rows;
    };
    const int px = f.gallery.cellLayout(0).fontPx, ink = inkRows(0);
    QVERIFY2(ink > 0, "no index drawn in view 0's header");
    QFont larger = f.gallery.font();
    larger.setPixelSize(QFontInfo(larger).pixelSize() * 8 / 5);  // presenter mode's kFontScale
    f.gallery.setFont(larger);
    const ViewGallery::Cell c = f.gallery.cellLayout(0);
    QVERIFY2(c.fontPx >= px * 3 / 2, qPrintable(QString("labels of %1 px, were %2 px").arg(c.fontPx).arg(px)));
    QVERIFY2(inkRows(0) >= ink * 4 / 3, qPrintable(QString("the index %1 px tall, was %2").arg(inkRows(0)).arg(ink)));
    QFont bold = larger;
    bold.setPixelSize(c.fontPx);
    bold.setBold(true);
    QVERIFY(QFontMetrics(bold).height() <= c.indexLabel.height());
    QVERIFY(c.header.bottom() < c.selectionFrame.top() && c.footer.top() > c.selectionFrame.bottom());
    QVERIFY(c.cell.contains(c.header) && c.cell.contains(c.footer));
  }

  // Every label has its own zone: index and confidence above the image, error and rank badge below it, none
  // overlapping another, the image, the selection frame or the cell's edge (where the picked view's frame
  // runs), and every text fitting its zone, at three sizes (run again at QT_SCALE_FACTOR=2 by CTest).
  void labelsKeepTheirZones() {
    Fixture f;
    QVERIFY(setUp(f));
    hv::SelectionOptions options = f.document.selectionOptions();
    options.views = 9;
    f.document.setSelectionOptions(options);
    int checked = 0;
    for (const QSize size : {QSize(300, 420), QSize(420, 690), QSize(900, 1000)}) {
      f.gallery.resize(size);
      QTRY_COMPARE(f.gallery.size(), size);
      for (int v = 0; v < 25; ++v) {
        const ViewGallery::Cell c = f.gallery.cellLayout(v);
        const ViewGallery::View& view = f.gallery.views()[size_t(v)];
        const QString where = QString("%1x%2 view %3").arg(size.width()).arg(size.height()).arg(v);
        QVERIFY2(c.fontPx >= 6, qPrintable(where));
        QFont plain = f.gallery.font(), bold = plain;
        plain.setPixelSize(c.fontPx);
        bold.setPixelSize(c.fontPx);
        bold.setBold(true);
        const QFontMetrics pm(plain), bm(bold);
        const QRect inside = c.cell.adjusted(2, 2, -2, -2);  // the picked frame runs on the outer 2 pixels
        std::vector<std::pair<QString, QRect>> zones{{"index", c.indexLabel}, {"bar", c.confidenceBar}};
        QVERIFY2(bm.horizontalAdvance(QString::number(v)) + 4 +
                         pm.horizontalAdvance(QString::number(100 * view.confidence, 'f', 1) + "%") <=
                     c.indexLabel.width(),
                 qPrintable(where + ": index and confidence do not fit"));
        QVERIFY2(bm.height() <= c.indexLabel.height(), qPrintable(where));
        if (view.errorMm >= 0) {
          zones.emplace_back("error", c.errorLabel);
          QVERIFY2(pm.horizontalAdvance(QString::number(view.errorMm, 'f', view.errorMm < 100 ? 1 : 0) + " mm") <=
                       c.errorLabel.width(),
                   qPrintable(where + ": the error does not fit"));
        } else {
          QVERIFY(c.errorLabel.isEmpty());
        }
        if (view.rank >= 0) {
          zones.emplace_back("rank", c.rankBadge);
          QVERIFY2(bm.horizontalAdvance("#" + QString::number(view.rank + 1)) < c.rankBadge.width(),
                   qPrintable(where + ": the rank does not fit"));
        } else {
          QVERIFY(c.rankBadge.isEmpty());
        }
        for (size_t a = 0; a < zones.size(); ++a) {
          QVERIFY2(inside.contains(zones[a].second), qPrintable(where + ": " + zones[a].first + " on the cell's edge"));
          QVERIFY2(!zones[a].second.intersects(c.selectionFrame),
                   qPrintable(where + ": " + zones[a].first + " under the selection frame"));
          for (size_t b = a + 1; b < zones.size(); ++b)
            QVERIFY2(!zones[a].second.intersects(zones[b].second),
                     qPrintable(where + ": " + zones[a].first + " overlaps " + zones[b].first));
        }
        QVERIFY2(inside.contains(c.selectionFrame), qPrintable(where));
        QVERIFY2(c.selectionFrame.contains(c.image), qPrintable(where));
        ++checked;
      }
    }
    QCOMPARE(checked, 75);
    // The picked view's frame runs on the cell's edge: its labels look the same picked or not.
    const ViewGallery::Cell c = f.gallery.cellLayout(12);
    const QImage before = f.gallery.grab().toImage();
    f.document.setPickedView(12);
    const QImage after = f.gallery.grab().toImage();
    const qreal ratio = after.devicePixelRatio();
    auto device = [&](const QRect& r) { return QRect((QRectF(r).topLeft() * ratio).toPoint(), r.size() * ratio); };
    for (const QRect& zone : {c.indexLabel, c.errorLabel, c.rankBadge}) {
      if (!zone.isEmpty()) QCOMPARE(after.copy(device(zone)), before.copy(device(zone)));
    }
    QVERIFY(after.copy(device(c.cell)) != before.copy(device(c.cell)));
  }

  // Hovering a view says its numbers: index, confidence, rank and weight when selected, and its error.
  void hoverSaysTheNumbers() {
    Fixture f;
    QVERIFY(setUp(f));
    const hv::Estimate estimate = *f.document.currentEstimate();
    const int top = estimate.views.front();
    const ViewGallery::View& v = f.gallery.views()[size_t(top)];
    const QPoint at = f.gallery.cellLayout(top).image.center();
    QHelpEvent help(QEvent::ToolTip, at, f.gallery.mapToGlobal(at));
    QApplication::sendEvent(&f.gallery, &help);
    QTRY_VERIFY(QToolTip::isVisible());
    const QString text = QToolTip::text();
    QVERIFY2(text.contains(QString("View %1").arg(top)), qPrintable(text));
    QVERIFY2(text.contains(QString::number(100 * v.confidence, 'f', 1) + "%"), qPrintable(text));
    QVERIFY2(text.contains(QString("rank 1 of %1").arg(estimate.views.size())), qPrintable(text));
    QVERIFY2(text.contains(QString::number(estimate.weights.front(), 'f', 3)), qPrintable(text));
    QVERIFY2(v.errorMm > 0 && text.contains(QString::number(v.errorMm, 'f', 1) + " mm"), qPrintable(text));
    int other = 0;
    while (v.rank >= 0 && f.gallery.views()[size_t(other)].rank >= 0) ++other;
    QVERIFY2(f.gallery.toolTipText(other).contains("Not selected"), qPrintable(f.gallery.toolTipText(other)));
    QToolTip::hideText();
  }

  // A double-click opens the view large: its estimate (amber) and the ground truth (near-white) in its
  // pixels, the joints' names on hover; the picked view is the one shown.
  // A second run loaded: its fused joints are drawn over every view, where the view's geometry puts them,
  // in their own colour, and the large view's legend names them; closed, they are gone.
  void secondRunIsDrawnInEveryView() {
    Fixture f;
    QVERIFY(setUp(f, "gallery-second"));
    const QColor second = ViewGallery::secondRunColour();
    auto cellsWithSecondRun = [&] {
      const QImage image = f.gallery.grab().toImage();
      const qreal ratio = image.devicePixelRatio();
      int cells = 0;
      for (int v = 0; v < 25; ++v) {
        const QRect r = cellOf(f.gallery, v);
        // (the tiny random model's joints huddle together: a few pixels of the colour in a cell)
        cells +=
            t::countColour(image, second, QRect((QPointF(r.topLeft()) * ratio).toPoint(), r.size() * ratio), 30) >= 1;
      }
      return cells;
    };
    QCOMPARE(cellsWithSecondRun(), 0);
    f.document.openSecondRun(writeSecondRun(f.document, dir_.filePath("gallery-second-run.json")));
    QVERIFY(f.document.secondRunEstimate().has_value());
    QTRY_VERIFY(!f.gallery.views().empty() && !f.gallery.views()[12].secondRun.empty());
    const hv::Estimate estimate = *f.document.secondRunEstimate();
    for (int v : {0, 12, 24}) {
      const Eigen::Vector3d p = f.gallery.geometry()->originalXyzToCrop(v, estimate.xyzMm.row(3).transpose());
      QVERIFY(QLineF(f.gallery.views()[size_t(v)].secondRun[3], QPointF(p.x(), p.y())).length() < 1e-9);
    }
    const int cells = cellsWithSecondRun();
    QVERIFY2(cells >= 15, qPrintable(QString("the second run is seen in %1 of 25 views").arg(cells)));
    f.gallery.openInspector(12);
    QVERIFY(QTest::qWaitForWindowExposed(f.gallery.inspector()));
    const QImage large = f.gallery.inspector()->grab().toImage();
    QVERIFY(t::countColour(large, second, {}, 30) > 20);
    f.document.closeSecondRun();
    QTRY_VERIFY(f.gallery.views()[12].secondRun.empty());
    QCOMPARE(cellsWithSecondRun(), 0);
  }

  void doubleClickOpensTheLargeView() {
    Fixture f;
    QVERIFY(setUp(f));
    QVERIFY(!f.gallery.inspector());
    const QPoint at = f.gallery.cellLayout(12).image.center();
    QTest::mouseDClick(&f.gallery, Qt::LeftButton, {}, at);
    QTRY_VERIFY(f.gallery.inspector() && f.gallery.inspector()->isVisible());
    hv::widgets::ViewInspector& inspector = *f.gallery.inspector();
    QVERIFY(QTest::qWaitForWindowExposed(&inspector));
    QCOMPARE(inspector.view(), 12);
    QCOMPARE(f.document.pickedView(), 12);
    QVERIFY(inspector.canvas().width() >= 300);
    const QImage image = inspector.grab().toImage();
    const qreal ratio = image.devicePixelRatio();
    const QRect canvas((QPointF(inspector.canvas().topLeft()) * ratio).toPoint(), inspector.canvas().size() * ratio);
    const int amber = t::countColour(image, ViewGallery::estimateColour(), canvas, 30);
    const int white = t::countColour(image, ViewGallery::truthColour(), canvas, 12);
    QVERIFY2(amber > 20 && white > 150, qPrintable(QString("amber %1, near-white %2 pixels").arg(amber).arg(white)));
    // The depth under them is grey: neither colour is the rendering's.
    QCOMPARE(t::countColour(f.gallery.views()[12].image, ViewGallery::estimateColour(), {}, 30), 0);
    QCOMPARE(t::countColour(f.gallery.views()[12].image, ViewGallery::truthColour(), {}, 12), 0);
    // Hover: the name of the joint under the pointer.
    // (the ground truth joint farthest from every other joint drawn, so that only it is under the pointer)
    const ViewGallery::View& shown = f.gallery.views()[12];
    auto widget = [&](const QPointF& uv) { return inspector.widgetPosition({uv.x(), uv.y()}); };
    int clearest = -1;
    double clearance = 0;
    for (size_t j = 0; j < shown.truth.size(); ++j) {
      double nearest = 1e9;
      for (size_t k = 0; k < shown.truth.size(); ++k) {
        if (k != j) nearest = std::min(nearest, QLineF(widget(shown.truth[j]), widget(shown.truth[k])).length());
      }
      for (const QPointF& e : shown.joints)
        nearest = std::min(nearest, QLineF(widget(shown.truth[j]), widget(e)).length());
      if (nearest > clearance) clearance = nearest, clearest = int(j);
    }
    QVERIFY2(clearance > 20, qPrintable(QString("joint %1 is %2 pixels clear").arg(clearest).arg(clearance)));
    QTest::mouseMove(&inspector, widget(shown.truth[size_t(clearest)]).toPoint());
    QTRY_VERIFY2(inspector.hoverText().contains(f.gallery.jointName(clearest)), qPrintable(inspector.hoverText()));
    QVERIFY(inspector.hoverText().contains("ground truth"));
    QVERIFY(!f.gallery.jointName(clearest).isEmpty());
    // A new frame: the large view follows.
    f.document.goToFrame(1);
    QVERIFY(t::waitForAnalysis(f.document, 1));
    QTRY_VERIFY(inspector.windowTitle().contains("2"));
    QVERIFY(inspector.grab().toImage() != image);
  }
};

int main(int argc, char** argv) {
  hv::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  ViewGalleryTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "ViewGalleryTest.moc"
