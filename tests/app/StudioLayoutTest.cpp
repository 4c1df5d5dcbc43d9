// The studio's layout read as a user reads it: at 1024×640, 1280×800 and 2560×1440, in English and
// Chinese, with N = 1 and N = 25, with and without teaching mode, every visible piece of text in the
// window (labels, buttons, check boxes, combo boxes, group box titles, tabs, dock titles) must fit its
// widget, lie inside the part of its parents that is shown, and not overlap a sibling's text; the docks
// whose every line matters (the selection: its fused error, teacher against student) show all of it
// without scrolling, the frame dock (from 700 pixels of height) at least which frame it is and what placed
// the crop; and the window must be the size asked for (its minimum never larger).
#include "MainWindow.h"
#include "StudioTranslator.h"
#include "hv/core/VirtualCameraRig.h"
#include "hv/widgets/CameraRigLayer.h"
#include "hv/widgets/FrameInfoPanel.h"
#include "hv/widgets/PipelineStrip.h"
#include "hv/widgets/SceneView.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/VtkViewWidget.h"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <QAbstractButton>
#include <QAbstractScrollArea>
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QEvent>
#include <QGroupBox>
#include <QImage>
#include <QLabel>
#include <QMainWindow>
#include <QPushButton>
#include <QRadioButton>
#include <QRegularExpression>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QStatusBar>
#include <QStyle>
#include <QStyleOption>
#include <QTabBar>
#include <QTest>
#include <QTextDocument>
#include <QToolButton>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <vector>

namespace {

QString plainText(QString text) {
  if (Qt::mightBeRichText(text)) {
    QTextDocument doc;
    doc.setHtml(text);
    text = doc.toPlainText();
  }
  text.remove(QRegularExpression("&(?!&)"));
  return text;
}

// The widget's name for failure messages: its class, object name and text.
QString describe(const QWidget* w, const QString& text) {
  return QString("%1 '%2' \"%3\"")
      .arg(w->metaObject()->className(), w->objectName(), text.left(60).replace('\n', " / "));
}

// Docks read whole: what they say must not need scrolling to be seen.
const QStringList kWholeDocks{"selectionDock"};

// Whether `w` lies in one of kWholeDocks.
bool inWholeDock(const QWidget* w) {
  for (const QWidget* p = w; p; p = p->parentWidget()) {
    if (qobject_cast<const QDockWidget*>(p) && kWholeDocks.contains(p->objectName())) return true;
  }
  return false;
}

// Whether `w` and all its ancestors are shown.
bool shown(const QWidget* w) { return w->isVisible() && !w->visibleRegion().isEmpty(); }

// The width each line of `text` needs in `w`'s font: the widest line.
int textWidth(const QWidget* w, const QString& text) {
  int widest = 0;
  for (const QString& line : text.split('\n')) widest = std::max(widest, w->fontMetrics().horizontalAdvance(line));
  return widest;
}

}  // namespace

class StudioLayoutTest : public QObject {
  Q_OBJECT

  QStringList problems_;

  void problem(const QString& where, const QString& what) { problems_ << where + ": " + what; }

  // The rectangle in which `w`'s text is drawn, in window coordinates, and whether it fits in `w`.
  struct TextBox {
    QRect rect;  // in the window
    QString text;
  };

  // Checks one text widget; returns its text box when it has text to check against its siblings.
  std::optional<TextBox> checkText(QWidget* w, const QString& where) {
    const QRect inWindow(w->mapTo(w->window(), QPoint(0, 0)), w->size());
    auto fits = [&](const QString& text, int needW, int needH, int haveW, int haveH) {
      if (needW > haveW + 1 || needH > haveH + 1) {
        problem(
            where,
            QString("%1 needs %2×%3 px, has %4×%5").arg(describe(w, text)).arg(needW).arg(needH).arg(haveW).arg(haveH));
      }
    };
    const int lineH = w->fontMetrics().height();
    if (auto* label = qobject_cast<QLabel*>(w)) {
      if (!label->pixmap().isNull() || label->text().isEmpty()) return std::nullopt;
      const QString text = plainText(label->text());
      if (text.trimmed().isEmpty()) return std::nullopt;
      const QRect c =
          label->contentsRect().adjusted(label->margin(), label->margin(), -label->margin(), -label->margin());
      if (label->wordWrap()) {
        // A wrapped label needs the height its text takes at its width, and no word wider than it.
        fits(text, 0,
             label->heightForWidth(label->width()) - 2 * label->margin() -
                 (label->height() - label->contentsRect().height()),
             c.width(), c.height());
        int widestWord = 0;
        for (const QString& word : text.split(QRegularExpression("\\s+"), Qt::SkipEmptyParts))
          widestWord = std::max(widestWord, w->fontMetrics().horizontalAdvance(word));
        // CJK text breaks between characters; a long Latin word cannot.
        if (!text.contains(QRegularExpression("[\\x{3000}-\\x{9fff}]")))
          fits(text, widestWord, 0, c.width(), c.height());
      } else {
        const QSize need = label->minimumSizeHint() - QSize(label->width() - c.width(), label->height() - c.height());
        fits(text, std::max(need.width(), textWidth(w, text)), std::min(need.height(), lineH), c.width(), c.height());
      }
      return TextBox{inWindow, text};
    }
    if (auto* combo = qobject_cast<QComboBox*>(w)) {
      if (combo->currentText().isEmpty()) return std::nullopt;
      QStyleOptionComboBox option;
      option.initFrom(combo);
      option.editable = combo->isEditable();
      const QRect field =
          combo->style()->subControlRect(QStyle::CC_ComboBox, &option, QStyle::SC_ComboBoxEditField, combo);
      // The current entry fits; a height below the combo's minimum squashes its text.
      fits(combo->currentText(), textWidth(w, combo->currentText()), lineH, field.width(), field.height());
      return TextBox{inWindow, combo->currentText()};
    }
    if (auto* group = qobject_cast<QGroupBox*>(w)) {
      if (group->title().isEmpty()) return std::nullopt;
      QStyleOptionGroupBox option;
      option.initFrom(group);
      option.text = group->title();
      option.subControls =
          QStyle::SC_GroupBoxLabel | (group->isCheckable() ? QStyle::SC_GroupBoxCheckBox : QStyle::SC_None);
      const QRect title = group->style()->subControlRect(QStyle::CC_GroupBox, &option, QStyle::SC_GroupBoxLabel, group);
      fits(group->title(), textWidth(w, plainText(group->title())), lineH, std::min(title.width(), group->width()),
           title.height());
      return std::nullopt;  // its children sit inside it
    }
    if (auto* button = qobject_cast<QAbstractButton*>(w)) {
      const QString text = plainText(button->text());
      if (text.isEmpty()) return std::nullopt;
      if (qobject_cast<QTabBar*>(button->parentWidget())) return std::nullopt;  // a tab bar's scroll button
      int frame = 0;
      if (qobject_cast<QCheckBox*>(button) || qobject_cast<QRadioButton*>(button)) {
        frame = button->style()->pixelMetric(QStyle::PM_IndicatorWidth, nullptr, button) +
                button->style()->pixelMetric(QStyle::PM_CheckBoxLabelSpacing, nullptr, button);
      } else {
        frame = 2 * button->style()->pixelMetric(QStyle::PM_ButtonMargin, nullptr, button) / 2;
        if (auto* tool = qobject_cast<QToolButton*>(button); tool && tool->menu()) frame += 12;
      }
      fits(text, textWidth(w, text) + frame, lineH, button->width(), button->height());
      return TextBox{inWindow, text};
    }
    if (auto* tabs = qobject_cast<QTabBar*>(w)) {
      for (int i = 0; i < tabs->count(); ++i) {
        const QString text = plainText(tabs->tabText(i));
        const QRect r = tabs->tabRect(i);
        fits(text, textWidth(w, text), lineH, r.width() - 8, r.height());
        if (!tabs->rect().contains(r)) problem(where, QString("tab \"%1\" lies outside its tab bar").arg(text));
      }
      return std::nullopt;
    }
    if (auto* dock = qobject_cast<QDockWidget*>(w)) {
      if (dock->isFloating() || dock->titleBarWidget()) return std::nullopt;
      // The title shares the bar with the float and close buttons.
      const int buttons = 2 * (dock->style()->pixelMetric(QStyle::PM_TitleBarButtonIconSize, nullptr, dock) + 6);
      fits(dock->windowTitle(), textWidth(w, dock->windowTitle()) + buttons, 0, dock->width(), 0);
      return std::nullopt;
    }
    return std::nullopt;
  }

  // `w` inside every ancestor up to the window, except along a scroll area's scrolling direction.
  void checkInsideParents(QWidget* w, const QString& text, const QString& where) {
    const bool whole = inWholeDock(w);
    QRect r(QPoint(0, 0), w->size());
    for (QWidget *child = w, *parent = w->parentWidget(); parent && child != w->window();
         child = parent, parent = parent->parentWidget()) {
      r.translate(child->pos());
      QRect area = parent->rect();
      bool scrolls = false;
      if (auto* scroll = qobject_cast<QAbstractScrollArea*>(parent->parentWidget());
          scroll && parent == scroll->viewport() && !whole) {
        // What is scrolled out of view is reachable; what a hidden scroll bar cannot reach is cut off.
        scrolls = true;
        if (scroll->verticalScrollBarPolicy() != Qt::ScrollBarAlwaysOff) {
          area.setTop(std::min(0, r.top()));
          area.setBottom(std::max(area.bottom(), r.bottom()));
        }
        if (scroll->horizontalScrollBarPolicy() != Qt::ScrollBarAlwaysOff) {
          area.setLeft(std::min(0, r.left()));
          area.setRight(std::max(area.right(), r.right()));
        }
      }
      if (area.adjusted(-1, -1, 1, 1).contains(r)) {
        if (scrolls) r = r.intersected(parent->rect());  // further up, only the part in view counts
      } else {
        problem(where, QString("%1 at %2,%3 %4×%5 is cut off by %6 (%7×%8)")
                           .arg(describe(w, text))
                           .arg(r.x())
                           .arg(r.y())
                           .arg(r.width())
                           .arg(r.height())
                           .arg(describe(parent, {}))
                           .arg(area.width())
                           .arg(area.height()));
        return;
      }
    }
  }

  void checkWindow(QWidget& window, const QString& where) {
    QApplication::processEvents();
    std::map<QWidget*, std::vector<std::pair<QWidget*, TextBox>>> byParent;
    const QList<QWidget*> all = window.findChildren<QWidget*>();
    for (QWidget* w : all) {
      if (!shown(w) || w->window() != &window) continue;
      const std::optional<TextBox> box = checkText(w, where);
      if (!box) continue;
      checkInsideParents(w, box->text, where);
      byParent[w->parentWidget()].push_back({w, *box});
    }
    for (const auto& [parent, boxes] : byParent) {
      for (size_t i = 0; i < boxes.size(); ++i) {
        for (size_t j = i + 1; j < boxes.size(); ++j) {
          const QRect overlap = boxes[i].second.rect.intersected(boxes[j].second.rect);
          if (overlap.width() > 1 && overlap.height() > 1) {
            problem(where, QString("%1 overlaps %2")
                               .arg(describe(boxes[i].first, boxes[i].second.text),
                                    describe(boxes[j].first, boxes[j].second.text)));
          }
        }
      }
    }
  }

  // The frame dock's first lines (the frame, the hand, what placed the crop) are in view unscrolled where
  // the window has the room, and at every size the part in view ends between two lines of text: the
  // bottom edge of what the dock shows never runs through letters (ink on both sides of it).
  void checkFrameDock(QWidget& window, const QString& where) {
    auto* info = window.findChild<hv::widgets::FrameInfoPanel*>("frameInfo");
    if (!info || !shown(info)) return;
    auto* scroll = qobject_cast<QScrollArea*>(info->parentWidget()->parentWidget());
    if (!scroll) return problem(where, "the frame panel is not in a scroll area");
    const int have = scroll->viewport()->height();
    if (scroll->verticalScrollBar()->value() != 0) problem(where, "the frame dock is scrolled");
    const QImage panel = info->grab().toImage();
    const QRgb paper = panel.pixel(panel.width() - 2, panel.height() - 1);
    // (the grab is in device pixels: twice the widget's at --scale 2)
    const double ratio = panel.devicePixelRatio();
    auto ink = [&](int y) {
      if (y < 0 || y >= panel.height()) return false;
      for (int x = 0; x < panel.width(); ++x) {
        const QRgb p = panel.pixel(x, y);
        if (std::abs(qGray(p) - qGray(paper)) > 60) return true;
      }
      return false;
    };
    const int edge = int(std::lround(have * ratio));
    if (edge < panel.height() && ink(edge - 1) && ink(edge))
      problem(where, QString("the frame dock's view ends %1 px down its panel, through a line of text").arg(have));
    if (window.height() < 700) return;  // a small screen: the column has no room for more than two lines
    const int need = info->essentialHeightForWidth(info->width());
    if (have + 1 < need)
      problem(where, QString("the frame dock shows %1 px of the first %2 px (the frame, the hand, the locator)")
                         .arg(have)
                         .arg(need));
  }

  // The selection dock, seen whole, keeps no blank room under its panel while a dock below it in its
  // column could use it (the annotation tools scrolled at 1920x1200 beside 80 blank pixels): it is as
  // tall as its panel. (Alone in its column, as in teaching mode, it has the column's height.)
  void checkSelectionDock(QMainWindow& window, const QString& where) {
    auto* dock = window.findChild<QDockWidget*>("selectionDock");
    auto* scroll = dock ? qobject_cast<QScrollArea*>(dock->widget()) : nullptr;
    // (visible, not shown(): its viewport and scroll bar cover every pixel of it)
    if (!scroll || !scroll->isVisible() || !scroll->widget()) return;
    bool below = false;
    for (QDockWidget* d : window.findChildren<QDockWidget*>())
      below |= d != dock && d->isVisible() && !d->isFloating() &&
               window.dockWidgetArea(d) == window.dockWidgetArea(dock) &&
               d->geometry().top() > dock->geometry().bottom() && d->geometry().left() < dock->geometry().right() &&
               d->geometry().right() > dock->geometry().left();
    if (!below) return;
    QWidget* panel = scroll->widget();
    if (qEnvironmentVariableIsSet("HV_DEBUG_HUG"))
      qDebug() << where << "viewport" << scroll->viewport()->size() << "scroll" << scroll->size() << "min"
               << scroll->minimumHeight() << "panel" << panel->size() << panel->heightForWidth(329)
               << panel->heightForWidth(343) << panel->minimumSizeHint() << "bar"
               << scroll->verticalScrollBar()->isVisible() << dock->height() << dock->minimumSizeHint();
    const int need =
        panel->hasHeightForWidth() ? panel->heightForWidth(scroll->viewport()->width()) : panel->sizeHint().height();
    const int blank = scroll->viewport()->height() - need;
    if (blank > 2)
      problem(where, QString("the selection dock keeps %1 blank px under its panel above another dock").arg(blank));
  }

  // Teaching mode's strip shows every stage's buttons, text and picture whole, unscrolled: a lecturer
  // reads it to the room.
  void checkTeachingStrip(QWidget& window, const QString& where) {
    auto* strip = window.findChild<hv::widgets::PipelineStrip*>("pipelineStrip");
    if (!strip || !shown(strip)) return problem(where, "no teaching strip");
    auto* scroll = qobject_cast<QScrollArea*>(strip->parentWidget()->parentWidget());
    if (!scroll) return problem(where, "the teaching strip is not in a scroll area");
    const int stage = strip->stage();
    for (int s = 0; s < hv::widgets::PipelineStrip::StageCount; ++s) {
      strip->showStage(s);
      for (int pass = 0; pass < 3; ++pass) {
        QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
        QApplication::processEvents();
      }
      const QRect view = scroll->viewport()->rect();
      for (const char* name : {"stage0", "stage8", "stageText", "stagePicture"}) {
        auto* part = strip->findChild<QWidget*>(name);
        if (!part || part->isHidden()) continue;
        const QRect at(part->mapTo(scroll->viewport(), QPoint(0, 0)), part->size());
        // The picture is drawn at its label's centre, as large as the label lets it.
        QRect drawn = at;
        if (auto* label = qobject_cast<QLabel*>(part); label && !label->pixmap().isNull()) {
          const QSize size = label->pixmap().deviceIndependentSize().toSize();
          drawn =
              QRect(at.topLeft() + QPoint((at.width() - size.width()) / 2, (at.height() - size.height()) / 2), size);
        }
        if (!view.contains(drawn))
          problem(where, QString("stage %1: the teaching strip's %2 (%3 px tall) is cut at the dock's %4 px")
                             .arg(s)
                             .arg(name)
                             .arg(drawn.bottom() + 1)
                             .arg(view.height()));
      }
    }
    strip->showStage(stage);
  }

  // The rig overview (the default camera, framed again for each size) shows every camera glyph whole.
  void checkRigInView(QWidget& window, const QString& where) {
    auto* scene = window.findChild<hv::widgets::SceneView*>("sceneView");
    auto* main = qobject_cast<hv::studio::MainWindow*>(&window);
    if (!scene || !main || !main->document()->currentAnalysis()) return problem(where, "no analysed scene");
    scene->grabImage();  // the camera as drawn at this size
    const Eigen::Vector3d c = main->document()->currentAnalysis()->crop.centreXyzMm;
    const hv::VirtualCameraRig rig = hv::VirtualCameraRig::grid25();
    const int* size = scene->renderWindow()->GetSize();
    for (int v = 0; v < rig.size(); ++v) {
      for (const Eigen::Vector3d& p :
           hv::CameraRigLayer::frustumCorners(rig, v, c, hv::CameraRigLayer::glyphSizeMm(c))) {
        scene->renderer()->SetWorldPoint(p.x(), p.y(), p.z(), 1);
        scene->renderer()->WorldToDisplay();
        const double* d = scene->renderer()->GetDisplayPoint();
        if (d[0] < 0 || d[1] < 0 || d[0] >= size[0] || d[1] >= size[1])
          return problem(where, QString("camera %1's frustum leaves the 3D view").arg(v));
      }
    }
  }

  void walkLayouts(const QString& language) {
    if (!language.isEmpty()) hv::studio::StudioTranslator::install(*qApp, QLocale(language));
    struct BackToEnglish {
      ~BackToEnglish() { hv::studio::StudioTranslator::uninstall(*qApp); }
    } guard;
    hv::studio::MainWindow window;
    window.setBatchMode(true);
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openRecording(QString(HV_SOURCE_DIR) + "/resources/demo"));
    // Frame 41, whose lowest camera the overview once cut.
    window.document()->goToFrame(40);
    QTRY_VERIFY_WITH_TIMEOUT(window.document()->currentAnalysis() != nullptr, 180000);
    auto* views = window.findChild<QSpinBox*>("views");
    QVERIFY(views);
    const QString name = language.isEmpty() ? QString("en") : language;
    for (const QSize size : {QSize(1024, 640), QSize(1280, 800), QSize(2560, 1440)}) {
      for (const int n : {1, 25}) {
        for (const bool teaching : {false, true}) {
          window.findChild<QAction*>("teachingMode")->setChecked(teaching);
          views->setValue(n);
          window.resize(size);
          // Settled as a user sees it: every layout that the change asked for done, not half done.
          for (int pass = 0; pass < 3; ++pass) {
            QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
            QApplication::processEvents();
          }
          QTest::qWait(50);
          QApplication::processEvents();
          const QString where = QString("%1 %2×%3 N=%4%5")
                                    .arg(name)
                                    .arg(size.width())
                                    .arg(size.height())
                                    .arg(n)
                                    .arg(teaching ? " teaching" : "");
          if (window.size() != size) {
            problem(where, QString("the window is %1×%2 (its minimum %3×%4)")
                               .arg(window.width())
                               .arg(window.height())
                               .arg(window.minimumSizeHint().width())
                               .arg(window.minimumSizeHint().height()));
          }
          checkWindow(window, where);
          checkFrameDock(window, where);
          checkSelectionDock(window, where);
          if (!teaching) checkRigInView(window, where);
          if (teaching) checkTeachingStrip(window, where);
          if (qEnvironmentVariableIsSet("HV_LAYOUT_SHOTS")) {
            window.grab().save(QString("%1/layout-%2-%3x%4-n%5%6.png")
                                   .arg(qEnvironmentVariable("HV_LAYOUT_SHOTS"), name)
                                   .arg(size.width())
                                   .arg(size.height())
                                   .arg(n)
                                   .arg(teaching ? "-teaching" : ""));
          }
        }
      }
    }
    window.findChild<QAction*>("teachingMode")->setChecked(false);

    // Presenter mode on the screen it fills (1280×800 under CTest's Xvfb), its larger type in every dock,
    // with and without the teaching strip of a lecture.
    window.resize(1280, 800);
    window.findChild<QAction*>("presenterMode")->setChecked(true);
    for (const int n : {1, 25}) {
      for (const bool teaching : {false, true}) {
        window.findChild<QAction*>("teachingMode")->setChecked(teaching);
        views->setValue(n);
        for (int pass = 0; pass < 3; ++pass) {
          QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
          QApplication::processEvents();
        }
        QTest::qWait(50);
        QApplication::processEvents();
        const QString where = QString("%1 presenter %2×%3 N=%4%5")
                                  .arg(name)
                                  .arg(window.width())
                                  .arg(window.height())
                                  .arg(n)
                                  .arg(teaching ? " teaching" : "");
        // Full screen is the screen: a window that grew past it for its docks hides their bottom edge.
        if (window.size() != window.screen()->geometry().size())
          problem(where, QString("the full-screen window is %1×%2 on a %3×%4 screen")
                             .arg(window.width())
                             .arg(window.height())
                             .arg(window.screen()->geometry().width())
                             .arg(window.screen()->geometry().height()));
        checkWindow(window, where);
        checkSelectionDock(window, where);
        if (qEnvironmentVariableIsSet("HV_LAYOUT_SHOTS")) {
          window.grab().save(QString("%1/layout-%2-presenter-n%3%4.png")
                                 .arg(qEnvironmentVariable("HV_LAYOUT_SHOTS"), name)
                                 .arg(n)
                                 .arg(teaching ? "-teaching" : ""));
        }
      }
    }
    // However narrow the user drags the selection's column. (In English: Qt's combo boxes measure the ink
    // of their items, and the full-width brackets of Chinese ones take more room than that.)
    if (language.isEmpty()) {
      window.resizeDocks({window.findChild<QDockWidget*>("selectionDock")}, {1}, Qt::Horizontal);
      for (int pass = 0; pass < 3; ++pass) {
        QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
        QApplication::processEvents();
      }
      checkWindow(window, QString("%1 presenter, the selection's column dragged narrowest").arg(name));
    }
    window.findChild<QAction*>("teachingMode")->setChecked(false);
    window.findChild<QAction*>("presenterMode")->setChecked(false);
  }

 private slots:
  void initTestCase() { QApplication::setOrganizationName("HandViewLayoutTests"); }
  void init() { problems_.clear(); }

  // The checks themselves: a label too narrow for its text, a squashed combo box, two labels on top of
  // each other and a button pushed out of its parent are each found.
  void findsClippedSquashedOverlappingAndCutOffText() {
    QWidget window;
    window.resize(400, 300);
    auto* narrow = new QLabel("a label much wider than its widget", &window);
    narrow->setGeometry(10, 10, 60, 30);
    auto* combo = new QComboBox(&window);
    combo->addItem("Confidence-weighted");
    combo->setGeometry(10, 50, 300, 8);
    auto* first = new QLabel("one", &window);
    first->setGeometry(10, 100, 80, 30);
    auto* second = new QLabel("two", &window);
    second->setGeometry(40, 110, 80, 30);
    auto* box = new QWidget(&window);
    box->setGeometry(200, 150, 100, 40);
    auto* out = new QPushButton("Out", box);
    out->setGeometry(60, 0, 80, 30);
    auto* fine = new QLabel("fits", &window);
    fine->setGeometry(10, 250, 200, 30);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    checkWindow(window, "self-test");
    const QString all = problems_.join("\n");
    QVERIFY2(all.contains("a label much wider") && all.contains("needs"), qPrintable(all));
    QVERIFY2(all.contains("Confidence-weighted"), qPrintable(all));
    QVERIFY2(all.contains("\"one\" overlaps") || all.contains("\"two\" overlaps"), qPrintable(all));
    QVERIFY2(all.contains("\"Out\" at") && all.contains("cut off"), qPrintable(all));
    QVERIFY2(!all.contains("fits"), qPrintable(all));
  }

  void englishTextFitsAtEverySize() {
    walkLayouts({});
    for (const QString& p : problems_) std::printf("%s\n", qPrintable(p));
    QVERIFY2(problems_.isEmpty(),
             qPrintable(QString("%1 layout problems, the first: %2").arg(problems_.size()).arg(problems_.value(0))));
  }

  void chineseTextFitsAtEverySize() {
    walkLayouts("zh_CN");
    for (const QString& p : problems_) std::printf("%s\n", qPrintable(p));
    QVERIFY2(problems_.isEmpty(),
             qPrintable(QString("%1 layout problems, the first: %2").arg(problems_.size()).arg(problems_.value(0))));
  }
};

int main(int argc, char** argv) {
  hv::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  StudioLayoutTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "StudioLayoutTest.moc"
