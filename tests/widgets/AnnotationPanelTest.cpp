// AnnotationPanel on a real document: tags, flag and note as undoable edits of the current frame's
// annotation, new tags, following the document's frame, the joint table and the bone-length warnings.
#include "WidgetTestData.h"
#include "hv/core/JointLayout.h"
#include "hv/io/AnnotationSet.h"
#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/AnnotationPanel.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/VtkViewWidget.h"

#include <QApplication>
#include <QCheckBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>

using hv::widgets::AnnotationPanel;
using hv::widgets::StudioDocument;
namespace t = hv::widgets::test;

class AnnotationPanelTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  int recordings_ = 0;

  struct Fixture {
    StudioDocument document;
    AnnotationPanel panel{&document};
    hv::widgets::AnnotationDocument* annotations() { return document.annotations(); }
    template <typename T>
    T* child(const char* name) {
      return panel.findChild<T*>(name);
    }
  };
  // Every test on a recording of its own: the sidecars of earlier tests stay out of it.
  bool setUp(Fixture& f) {
    f.panel.resize(360, 700);
    f.panel.show();
    if (!QTest::qWaitForWindowExposed(&f.panel)) return false;
    return t::openOnTinyModel(f.document, dir_, t::synthRecording(dir_, QString("annotated-%1").arg(++recordings_), 3));
  }
  static void checkTag(QListWidget* tags, const QString& tag) {
    const QList<QListWidgetItem*> items = tags->findItems(tag, Qt::MatchExactly);
    QVERIFY(items.size() == 1);
    tags->setCurrentItem(items.first());
    QTest::keyClick(tags, Qt::Key_Space);
  }

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("HandViewTests");
    QVERIFY(dir_.isValid());
    t::isolateSettings(dir_);
  }

  // Nothing open: the panel is disabled; once a recording is, it shows the vocabulary, unchecked.
  void enabledOnceARecordingIsOpen() {
    Fixture f;
    QVERIFY(!f.panel.isEnabled());
    QCOMPARE(f.panel.frame(), -1);
    QVERIFY(setUp(f));
    QVERIFY(f.panel.isEnabled());
    QCOMPARE(f.panel.frame(), 0);
    auto* tags = f.child<QListWidget>("annotationTags");
    const std::vector<std::string>& vocabulary = hv::AnnotationSet::defaultTags();
    QCOMPARE(tags->count(), int(vocabulary.size()));
    for (int i = 0; i < tags->count(); ++i) {
      QCOMPARE(tags->item(i)->text().toStdString(), vocabulary[size_t(i)]);
      QCOMPARE(tags->item(i)->checkState(), Qt::Unchecked);
    }
    QCOMPARE(f.child<QTableWidget>("jointTable")->rowCount(), 21);
    QVERIFY(!f.child<QPushButton>("clearJoints")->isEnabled());  // nothing corrected yet
  }

  // A tag, the flag and a typed note are three undo steps (the typing is one); undoing them takes the
  // widgets back with the annotation.
  void tagFlagAndNoteAreUndoableEdits() {
    Fixture f;
    QVERIFY(setUp(f));
    auto* tags = f.child<QListWidget>("annotationTags");
    auto* flag = f.child<QCheckBox>("annotationFlag");
    auto* note = f.child<QPlainTextEdit>("annotationNote");
    const QString tag = QString::fromStdString(hv::AnnotationSet::defaultTags().at(1));
    checkTag(tags, tag);
    QCOMPARE(f.annotations()->frame(0).tags, std::set<std::string>{tag.toStdString()});
    QTest::mouseClick(flag, Qt::LeftButton, {}, QPoint(8, flag->height() / 2));
    QVERIFY(f.annotations()->frame(0).flagged);
    QTest::keyClicks(note, "index occluded");
    QCOMPARE(f.annotations()->frame(0).note, std::string("index occluded"));
    QUndoStack* undo = f.annotations()->undoStack();
    QCOMPARE(undo->count(), 3);
    QVERIFY(f.annotations()->isModified());
    undo->undo();
    QCOMPARE(note->toPlainText(), QString());
    QVERIFY(flag->isChecked());
    undo->undo();
    QVERIFY(!flag->isChecked());
    QVERIFY(!f.annotations()->frame(0).flagged);
    undo->undo();
    QCOMPARE(tags->findItems(tag, Qt::MatchExactly).first()->checkState(), Qt::Unchecked);
    QVERIFY(f.annotations()->frame(0).empty());
    undo->redo();
    QCOMPARE(tags->findItems(tag, Qt::MatchExactly).first()->checkState(), Qt::Checked);
  }

  // A new tag typed and entered joins the vocabulary (an undoable step) and the list; the same tag twice
  // is added once.
  void newTagsJoinTheVocabulary() {
    Fixture f;
    QVERIFY(setUp(f));
    auto* tags = f.child<QListWidget>("annotationTags");
    auto* newTag = f.child<QLineEdit>("newTag");
    const int before = tags->count();
    QTest::keyClicks(newTag, "  glove ");
    QTest::keyClick(newTag, Qt::Key_Return);
    QCOMPARE(newTag->text(), QString());
    QCOMPARE(tags->count(), before + 1);
    QCOMPARE(f.annotations()->set().tagList.back(), std::string("glove"));
    QTest::keyClicks(newTag, "glove");
    f.child<QPushButton>("addTag")->click();
    QCOMPARE(tags->count(), before + 1);
    checkTag(tags, "glove");
    QVERIFY(f.annotations()->frame(0).tags.count("glove"));
    f.annotations()->undoStack()->undo();
    f.annotations()->undoStack()->undo();
    QCOMPARE(tags->count(), before);
  }

  // The panel follows the document's frame: what it shows and edits is that frame's annotation.
  void followsTheDocumentsFrame() {
    Fixture f;
    QVERIFY(setUp(f));
    auto* flag = f.child<QCheckBox>("annotationFlag");
    auto* note = f.child<QPlainTextEdit>("annotationNote");
    QTest::mouseClick(flag, Qt::LeftButton, {}, QPoint(8, flag->height() / 2));
    QTest::keyClicks(note, "first");
    f.document.goToFrame(2);
    QCOMPARE(f.panel.frame(), 2);
    QVERIFY(!flag->isChecked());
    QCOMPARE(note->toPlainText(), QString());
    QTest::keyClicks(note, "third");
    QCOMPARE(f.annotations()->frame(2).note, std::string("third"));
    QCOMPARE(f.annotations()->frame(0).note, std::string("first"));
    f.document.goToFrame(0);
    QVERIFY(flag->isChecked());
    QCOMPARE(note->toPlainText(), QString("first"));
  }

  // Corrected joints equal to the ground truth raise no warning; a stretched fingertip bone names its two
  // joints; the visibility column edits the annotation; Clear removes the joints; the start buttons and the
  // place button only ask (signals) — JointCorrectionTool does the work.
  void jointTableAndBoneLengthWarnings() {
    Fixture f;
    QVERIFY(setUp(f));
    auto* status = f.child<QLabel>("annotationStatus");
    hv::FrameAnnotation a = f.annotations()->frame(0);
    a.jointsXyzMm = *f.document.groundTruth();
    a.visible.assign(21, true);
    f.annotations()->change(0, a, "correct");
    QVERIFY2(status->text().isEmpty(), qPrintable(status->text()));
    QVERIFY(f.child<QPushButton>("clearJoints")->isEnabled());
    // A bone whose child has no bone of its own (a fingertip): moving that tip changes this bone only.
    const hv::JointLayout& layout = hv::JointLayout::handView21();
    std::pair<int, int> tip{-1, -1};
    for (const auto& [p, c] : layout.bones) {
      const bool leaf =
          std::none_of(layout.bones.begin(), layout.bones.end(), [c = c](const auto& b) { return b.first == c; });
      if (leaf) tip = {p, c};
    }
    QVERIFY(tip.second >= 0);
    const Eigen::RowVector3d bone = a.jointsXyzMm->row(tip.second) - a.jointsXyzMm->row(tip.first);
    a.jointsXyzMm->row(tip.second) += bone;  // twice as long
    f.annotations()->change(0, a, "stretch");
    const QString warning = status->text();
    QVERIFY2(warning.contains("Bone lengths off"), qPrintable(warning));
    QVERIFY2(warning.contains(QString::fromStdString(layout.jointNames[size_t(tip.first)]) + "\u2013" +
                              QString::fromStdString(layout.jointNames[size_t(tip.second)])),
             qPrintable(warning));
    QVERIFY(warning.contains("ground truth"));  // the frame has one in this layout
    f.annotations()->undoStack()->undo();
    QVERIFY(status->text().isEmpty());

    auto* table = f.child<QTableWidget>("jointTable");
    QTableWidgetItem* visible = table->item(5, 1);
    QVERIFY(visible->flags() & Qt::ItemIsUserCheckable);
    visible->setCheckState(Qt::Unchecked);
    QCOMPARE(f.annotations()->frame(0).visible[5], false);
    QCOMPARE(f.annotations()->frame(0).visible[4], true);

    QSignalSpy start(&f.panel, &AnnotationPanel::startRequested);
    f.child<QPushButton>("startFromFused")->click();
    f.child<QPushButton>("startFromTruth")->click();
    f.child<QPushButton>("startFromPrevious")->click();
    QCOMPARE(start.count(), 3);
    QCOMPARE(start.at(0).first().toString(), QString("fused"));
    QCOMPARE(start.at(1).first().toString(), QString("truth"));
    QCOMPARE(start.at(2).first().toString(), QString("previous"));
    QSignalSpy placing(&f.panel, &AnnotationPanel::placingToggled);
    f.child<QPushButton>("placeInTwoViews")->click();
    QVERIFY(f.panel.placing());
    QCOMPARE(placing.count(), 1);
    f.panel.setPlacing(false);

    f.child<QPushButton>("clearJoints")->click();
    QVERIFY(!f.annotations()->frame(0).jointsXyzMm);
    QVERIFY(!f.child<QPushButton>("clearJoints")->isEnabled());
    QVERIFY(!(table->item(5, 1)->flags() & Qt::ItemIsUserCheckable));
  }
};

int main(int argc, char** argv) {
  hv::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  AnnotationPanelTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "AnnotationPanelTest.moc"
