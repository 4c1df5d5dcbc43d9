// FrameFilterBox on a real document's annotations: the fixed filters, one per tag of the vocabulary (the
// list following its edits), the choice kept across them, and each item's filter picking the right frames.
#include "WidgetTestData.h"
#include "hv/io/AnnotationSet.h"
#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/FrameFilterBox.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/VtkViewWidget.h"

#include <QApplication>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

using hv::widgets::StudioDocument;
namespace t = hv::widgets::test;

class FrameFilterBoxTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("HandViewTests");
    QVERIFY(dir_.isValid());
    t::isolateSettings(dir_);
  }

  void offersTheFiltersAndFollowsTheVocabulary() {
    StudioDocument document;
    hv::widgets::FrameFilterBox box(document.annotations());
    QCOMPARE(box.filter(), QString("all"));
    QVERIFY(t::openOnTinyModel(document, dir_, t::synthRecording(dir_, "filter", 3)));
    const std::vector<std::string>& tags = hv::AnnotationSet::defaultTags();
    QCOMPARE(box.count(), 4 + int(tags.size()));
    QStringList data;
    for (int i = 0; i < box.count(); ++i) data << box.itemData(i).toString();
    QCOMPARE(data.mid(0, 4), (QStringList{"all", "annotated", "flagged", "corrected"}));
    for (size_t k = 0; k < tags.size(); ++k) QCOMPARE(data[4 + int(k)], "tag:" + QString::fromStdString(tags[k]));

    QSignalSpy changed(&box, &hv::widgets::FrameFilterBox::filterChanged);
    const QString second = "tag:" + QString::fromStdString(tags.at(1));
    box.setCurrentIndex(box.findData(second));
    QCOMPARE(changed.count(), 1);
    QCOMPARE(changed.last().first().toString(), second);
    // Each item's data is a filter that FrameAnnotation::matches understands.
    hv::FrameAnnotation tagged;
    tagged.tags.insert(tags.at(1));
    QVERIFY(tagged.matches(box.filter().toStdString()));
    hv::FrameAnnotation flagged;
    flagged.flagged = true;
    QVERIFY(!flagged.matches(box.filter().toStdString()));

    // A new tag joins the list; the choice stays; undoing removes it again.
    std::vector<std::string> more = document.annotations()->set().tagList;
    more.push_back("glove");
    document.annotations()->setTagList(more);
    QCOMPARE(box.count(), 5 + int(tags.size()));
    QCOMPARE(box.itemData(box.count() - 1).toString(), QString("tag:glove"));
    QCOMPARE(box.filter(), second);
    // The chosen tag leaves the vocabulary: the box falls back to all frames.
    std::vector<std::string> fewer = more;
    fewer.erase(fewer.begin() + 1);
    document.annotations()->setTagList(fewer);
    QCOMPARE(box.filter(), QString("all"));
    QCOMPARE(changed.last().first().toString(), QString("all"));
    document.annotations()->undoStack()->undo();
    document.annotations()->undoStack()->undo();
    QCOMPARE(box.count(), 4 + int(tags.size()));
  }
};

int main(int argc, char** argv) {
  hv::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  FrameFilterBoxTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "FrameFilterBoxTest.moc"
