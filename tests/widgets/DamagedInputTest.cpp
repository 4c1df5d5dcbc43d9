// Nothing a user made is lost to bad input (issue 28): opening a damaged results file, analysis cache or
// annotation sidecar in a real StudioDocument leaves the annotation sidecar and its autosave byte for byte
// as they were, and says what was wrong, naming the file.
#include "WidgetTestData.h"
#include "hv/core/Error.h"
#include "hv/io/AnalysisFile.h"
#include "hv/io/FrameResultsFile.h"
#include "hv/io/RecordingAnalyzer.h"
#include "hv/widgets/AnalysisStore.h"
#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/RecordingSweep.h"
#include "hv/widgets/StudioDocument.h"

#include <QApplication>
#include <QFile>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTest>
#include <QThread>

using hv::widgets::AnnotationDocument;
using hv::widgets::StudioDocument;
namespace t = hv::widgets::test;

class DamagedInputTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

  static QByteArray bytes(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
  }
  static void writeBytes(const QString& path, const QByteArray& content) {
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    QCOMPARE(file.write(content), qint64(content.size()));
  }
  static void truncateToHalf(const QString& path) { writeBytes(path, bytes(path).left(bytes(path).size() / 2)); }

  static hv::FrameAnnotation noted(const char* text) {
    hv::FrameAnnotation a;
    a.note = text;
    return a;
  }

  // A recording with the user's work on disk: a saved note on frame 1 in the sidecar and an unsaved one on
  // frame 2 in the autosave, as a session that ended without saving leaves them; its analysis cache written.
  QString recordingWithUserWork(const QString& name) {
    const QString recording = t::synthRecording(dir_, name, 4);
    StudioDocument document;
    if (!t::openOnTinyModel(document, dir_, recording)) return {};
    AnnotationDocument& annotations = *document.annotations();
    annotations.change(1, noted("saved by the user"), "note");
    if (annotations.save() != AnnotationDocument::SaveResult::Saved) return {};
    // The autosave must be newer than the sidecar by the file system's clock.
    QThread::msleep(1100);
    annotations.change(2, noted("not saved yet"), "note");
    if (!QTest::qWaitFor([&] { return QFile::exists(annotations.autosavePath()); }, 10000)) return {};
    QSignalSpy finished(document.sweep(), &hv::widgets::RecordingSweep::finished);
    document.analyseAllFrames();
    if (!finished.wait(120000)) return {};
    document.writeCacheNow();
    return recording;
  }

  struct UserFiles {
    QString sidecar, autosave;
    QByteArray sidecarBytes, autosaveBytes;
  };
  static UserFiles userFiles(const QString& recording) {
    UserFiles f;
    f.sidecar = QString::fromStdString(hv::AnnotationSet::sidecarPath(recording.toStdString()));
    f.autosave = f.sidecar + ".autosave";
    f.sidecarBytes = bytes(f.sidecar);
    f.autosaveBytes = bytes(f.autosave);
    return f;
  }
  static bool untouched(const UserFiles& f) {
    return !f.sidecarBytes.isEmpty() && !f.autosaveBytes.isEmpty() && bytes(f.sidecar) == f.sidecarBytes &&
           bytes(f.autosave) == f.autosaveBytes;
  }

  // Long enough for any autosave or cache write the document has scheduled to have happened.
  static void letTimersRun() { QTest::qWait(2500); }

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("HandViewTests");
    QVERIFY(dir_.isValid());
    t::isolateSettings(dir_);
  }

  void damagedResultsFilesLeaveTheAnnotationsAlone() {
    const QString recording = recordingWithUserWork("results");
    QVERIFY(!recording.isEmpty());
    const UserFiles before = userFiles(recording);
    StudioDocument document;
    QVERIFY(t::openOnTinyModel(document, dir_, recording));
    QCOMPARE(document.annotations()->frame(1).note, std::string("saved by the user"));
    QVERIFY(document.annotations()->recoveryAvailable());

    // Results of this recording, as `handview analyze --full --out` writes them, then damaged.
    hv::RecordingAnalyzerOptions options;
    options.fullAnalysis = true;
    hv::RecordingAnalyzer analyzer(*document.pipeline(), *document.recording(), options);
    hv::FrameResults json = analyzer.header();
    hv::AnalysisFileHeader header;
    header.recording = json.recording;
    header.model = json.model;
    header.jointLayout = json.jointLayout;
    header.camera = json.camera;
    header.options = json.options;
    header.recordingFrames = 4;
    header.joints = document.bundle().jointCount();
    const QString h5 = dir_.filePath("results.h5"), jsonPath = dir_.filePath("results.json");
    {
      hv::AnalysisFileWriter writer(h5.toStdString(), header);
      for (int i = 0; i < 4; ++i) {
        const hv::AnalysedFrame kept = analyzer.analyzeAndKeep(i);
        writer.append(kept);
        json.frames.push_back(kept.result(options.selection, true));
      }
      writer.commit();
    }
    hv::FrameResults::writeJson(jsonPath.toStdString(), json);
    truncateToHalf(jsonPath);
    truncateToHalf(h5);
    const QString garbage = dir_.filePath("garbage.json");
    writeBytes(garbage, "{\"format\": \"handview-results\", \"frames\": [1, 2, {]}");
    const long revision = document.store().revision();
    for (const QString& path : {jsonPath, h5, garbage}) {
      QString message;
      try {
        document.openResults(path);
      } catch (const hv::Error& e) {
        message = QString::fromUtf8(e.what());
      }
      QVERIFY2(message.startsWith(path + ":"), qPrintable(path + " -> " + message));
      QVERIFY2(untouched(before), qPrintable(path));
      QCOMPARE(document.store().revision(), revision);  // nothing of it entered the store
    }
    letTimersRun();
    QVERIFY(untouched(before));
    QCOMPARE(document.annotations()->frame(1).note, std::string("saved by the user"));
    QVERIFY(document.annotations()->recoveryAvailable());  // the unsaved note is still offered back
  }

  void aDamagedAnalysisCacheLeavesTheAnnotationsAlone() {
    const QString recording = recordingWithUserWork("cache");
    QVERIFY(!recording.isEmpty());
    const UserFiles before = userFiles(recording);
    QString cache;
    {
      StudioDocument probe;
      QVERIFY(t::openOnTinyModel(probe, dir_, recording));
      cache = probe.cachePath();
      QVERIFY(QFile::exists(cache));
      QVERIFY(untouched(before));
    }
    for (const QByteArray& damage : {bytes(cache).left(bytes(cache).size() / 3), QByteArray("not an HDF5 file")}) {
      writeBytes(cache, damage);
      StudioDocument document;
      QSignalSpy problems(&document, &StudioDocument::problem);
      QVERIFY(t::openOnTinyModel(document, dir_, recording));
      QVERIFY(!problems.isEmpty());
      const QString message = problems.first().first().toString();
      QVERIFY2(message.contains("analysis cache could not be read") && message.contains(QFileInfo(cache).fileName()),
               qPrintable(message));
      QVERIFY(untouched(before));
      QCOMPARE(document.annotations()->frame(1).note, std::string("saved by the user"));
      QVERIFY(document.annotations()->recoveryAvailable());
      letTimersRun();
      QVERIFY(untouched(before));
    }
  }

  // The damaged sidecar is the user's: kept as it is, never written over unasked, and it does not hide
  // the autosave, which may now be the only good copy of their work.
  void aDamagedSidecarIsKeptAndItsAutosaveOffered() {
    const QString recording = recordingWithUserWork("sidecar");
    QVERIFY(!recording.isEmpty());
    const UserFiles saved = userFiles(recording);
    const QByteArray whole = saved.sidecarBytes;
    for (const QByteArray& damage : {whole.left(whole.size() / 2), QByteArray(whole).replace("\"note\"", "\"nose\"")}) {
      QThread::msleep(1100);  // damaged after the autosave was written: the sidecar is the newer file
      writeBytes(saved.sidecar, damage);
      const UserFiles before = userFiles(recording);
      StudioDocument document;
      QSignalSpy problems(&document, &StudioDocument::problem);
      QVERIFY(t::openOnTinyModel(document, dir_, recording));
      QVERIFY(!problems.isEmpty());
      const QString message = problems.first().first().toString();
      QVERIFY2(message.contains("annotations could not be read") && message.contains(saved.sidecar),
               qPrintable(message));
      QVERIFY(untouched(before));
      AnnotationDocument& annotations = *document.annotations();
      QVERIFY(annotations.frame(1).note.empty());                                   // they start empty...
      QVERIFY(annotations.recoveryAvailable());                                     // ...with the autosave offered back
      QCOMPARE(annotations.save(), AnnotationDocument::SaveResult::ChangedOnDisk);  // not written over unasked
      QVERIFY(untouched(before));
      letTimersRun();
      QVERIFY(untouched(before));
      annotations.recover();
      QCOMPARE(annotations.frame(2).note, std::string("not saved yet"));
    }
  }

  // The autosave a crashed session left for a recording survives opening it after another recording was
  // edited in the same document, at least until the annotator answers the offer to recover it.
  void anAutosaveSurvivesOpeningAfterAnotherRecording() {
    const QString recording = recordingWithUserWork("second");
    QVERIFY(!recording.isEmpty());
    const UserFiles before = userFiles(recording);
    StudioDocument document;
    QVERIFY(t::openOnTinyModel(document, dir_, t::synthRecording(dir_, "first", 3)));
    document.annotations()->change(0, noted("edited first"), "note");
    QCOMPARE(document.annotations()->save(), AnnotationDocument::SaveResult::Saved);
    document.open(recording);
    QVERIFY(document.annotations()->recoveryAvailable());
    letTimersRun();
    QVERIFY(untouched(before));
    QVERIFY(document.annotations()->recoveryAvailable());
  }
};

QTEST_MAIN(DamagedInputTest)
#include "DamagedInputTest.moc"
