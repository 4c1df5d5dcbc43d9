// StudioDocument's analyses on a real tiny model: every frame's analysis is kept for the whole recording,
// a kept frame is ready at once with views re-rendered exactly as the pipeline rendered them, and Analyse
// All keeps frames as they finish, cancels without losing them and resumes with the rest.
#include "WidgetTestData.h"
#include "hv/core/Error.h"
#include "hv/io/AnalysisFile.h"
#include "hv/io/HandViewRecording.h"
#include "hv/io/RecordingAnalyzer.h"
#include "hv/io/RecordingSource.h"
#include "hv/io/RunComparison.h"
#include "hv/widgets/AnalysisStore.h"
#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/FrameAnalysisQueue.h"
#include "hv/widgets/RecordingSweep.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/TimelineWidget.h"
#include "hv/widgets/VtkViewWidget.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>
#include <array>
#include <cmath>
#include <random>
#include <thread>

using hv::widgets::StudioDocument;
namespace t = hv::widgets::test;

class StudioDocumentTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

  static bool sweepFinishes(StudioDocument& document) {
    QSignalSpy finished(document.sweep(), &hv::widgets::RecordingSweep::finished);
    document.analyseAllFrames();
    return finished.wait(120000);
  }

  // One run of `model` over `recording` written as analyze --out x.h5 writes it (teacher, N = 3).
  static void writeRun(const std::shared_ptr<hv::ModelBundle>& model, const hv::RecordingSource& recording,
                       const QString& path) {
    const hv::Pipeline pipeline(model);
    hv::RecordingAnalyzerOptions options;
    options.fullAnalysis = true;
    options.selection.selector = hv::Selector::Teacher;
    hv::RecordingAnalyzer analyzer(pipeline, recording, options);
    const hv::FrameResults r = analyzer.header();
    hv::AnalysisFileHeader header;
    header.recording = r.recording;
    header.model = r.model;
    header.jointLayout = r.jointLayout;
    header.camera = r.camera;
    header.options = r.options;
    header.recordingFrames = recording.frameCount();
    header.joints = model->jointCount();
    hv::AnalysisFileWriter writer(path.toStdString(), header);
    for (int i = 0; i < recording.frameCount(); ++i) writer.append(analyzer.analyzeAndKeep(i));
    writer.commit();
  }

  // A plausible full analysis without a network (25 views scattered around a pose with ground truth), so
  // that a file of thousands of frames is written in seconds.
  static hv::AnalysedFrame syntheticFrame(int index, int joints, std::mt19937& rng) {
    std::normal_distribution<double> noise(0, 6);
    hv::FrameAnalysis a;
    a.crop.centreUvd = {320, 240, 500};
    a.crop.centreXyzMm = {0, 0, 500};
    a.crop.cubeMm = {250, 250, 250};
    a.crop.cropTrans.setIdentity();
    Eigen::MatrixX3d truth(joints, 3);
    for (int j = 0; j < joints; ++j) truth.row(j) << 5.0 * j + noise(rng), 3.0 * j + noise(rng), 500 + noise(rng);
    for (int v = 0; v < 25; ++v) {
      hv::ViewJoints vj;
      vj.xyzMm = truth;
      for (int j = 0; j < joints; ++j)
        for (int k = 0; k < 3; ++k) vj.xyzMm(j, k) += noise(rng) * (1 + v % 5);
      a.views.push_back(vj);
      a.teacherLogits.push_back(noise(rng) / 3);
      a.studentLogits.push_back(noise(rng) / 3);
    }
    a.uniformTeacherLogits[25] = a.teacherLogits;
    return hv::AnalysedFrame::keep(index, "frame " + std::to_string(index), a, truth);
  }

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("HandViewTests");
    QVERIFY(dir_.isValid());
    t::isolateSettings(dir_);
  }

  // A frame shown long ago comes back at once, its views drawn again equal to the pipeline's.
  void keptFrameIsReadyAtOnceWithTheSameViews() {
    StudioDocument document;
    QVERIFY(t::openOnTinyModel(document, dir_, t::synthRecording(dir_, "kept", 8)));
    QVERIFY(t::waitForAnalysis(document, 0));
    const hv::FrameAnalysis first = *document.currentAnalysis();
    QCOMPARE(first.renderedViewsMm.size(), size_t(25 * 176 * 176));
    // More frames than the queue keeps pixels for: frame 0's rendered views are dropped meanwhile.
    for (int i = 1; i <= hv::widgets::FrameAnalysisQueue::kRenderedFrames + 1; ++i) {
      document.goToFrame(i);
      QVERIFY(t::waitForAnalysis(document, i));
    }
    QVERIFY(document.store().analysis(0) != nullptr);
    QVERIFY(document.store().analysis(0)->renderedViewsMm.empty());  // numbers only in the store
    QSignalSpy ready(&document, &StudioDocument::analysisReady);
    QElapsedTimer clock;
    clock.start();
    document.goToFrame(0);
    QCOMPARE(ready.count(), 1);  // at once: no worker ran
    QVERIFY(!document.analysing());
    std::printf("kept frame shown again in %lld ms\n", static_cast<long long>(clock.elapsed()));
    const hv::FrameAnalysis& again = *document.currentAnalysis();
    QVERIFY(again.renderedViewsMm == first.renderedViewsMm);
    QVERIFY(again.crop.depthMm == first.crop.depthMm);
    QCOMPARE(again.teacherLogits, first.teacherLogits);
    for (size_t v = 0; v < first.views.size(); ++v) {
      QVERIFY(again.views[v].xyzMm == first.views[v].xyzMm);
      QVERIFY(again.views[v].uvdCrop == first.views[v].uvdCrop);
    }
  }

  // Playback prepares the next frame on a worker: shown, it is the frame and the views that reading and
  // drawing it on the spot give, at once; a preparation is for the frame asked for only, a frame not kept
  // is not prepared, and a frame re-seeded after it was prepared shows its new analysis.
  void preparedFrameIsTheFrameReadOnTheSpot() {
    StudioDocument document;
    const QString path = t::synthRecording(dir_, "prepared", 8);
    QVERIFY(t::openOnTinyModel(document, dir_, path));
    const int kept = hv::widgets::FrameAnalysisQueue::kRenderedFrames + 2;
    std::vector<hv::FrameAnalysis> first;
    for (int i = 0; i < kept; ++i) {
      document.goToFrame(i);
      QVERIFY(t::waitForAnalysis(document, i));
      first.push_back(*document.currentAnalysis());
    }
    const auto recording = hv::openRecording(path.toStdString());
    for (int i : {0, 1, 0}) {  // 0 and 1 have no views drawn any more; then 0's are drawn again
      document.prepareFrame(i);
      QTest::qWait(20);  // the worker runs meanwhile, as while playback paints
      QSignalSpy ready(&document, &StudioDocument::analysisReady);
      document.goToFrame(i);
      QCOMPARE(ready.count(), 1);  // at once: no worker ran for it
      QCOMPARE(document.frameIndex(), i);
      QVERIFY(document.frame().depthMm == recording->frame(i).depthMm);
      QVERIFY(document.currentAnalysis()->renderedViewsMm == first[static_cast<size_t>(i)].renderedViewsMm);
      QVERIFY(document.currentAnalysis()->crop.depthMm == first[static_cast<size_t>(i)].crop.depthMm);
    }
    // Prepared, then shown after another frame: the preparation is for the frame asked for only.
    document.prepareFrame(2);
    document.goToFrame(3);
    QVERIFY(document.frame().depthMm == recording->frame(3).depthMm);
    QVERIFY(document.currentAnalysis()->renderedViewsMm == first[3].renderedViewsMm);
    document.goToFrame(2);
    QVERIFY(document.frame().depthMm == recording->frame(2).depthMm);
    QVERIFY(document.currentAnalysis()->renderedViewsMm == first[2].renderedViewsMm);
    // Not kept: nothing prepared, the frame is analysed when shown.
    document.prepareFrame(kept);
    document.goToFrame(kept);
    QVERIFY(document.analysing());
    QVERIFY(t::waitForAnalysis(document, kept));
    // Prepared, then re-seeded: the frame is analysed again from the new centre, and shown again it has
    // the new analysis's views.
    document.goToFrame(0);
    document.prepareFrame(0);
    QTest::qWait(20);
    const hv::DepthFrame& frame = document.frame();
    const Eigen::Vector3d centre = first[0].crop.centreUvd;
    int seedU = -1, seedV = -1;
    for (int d = 6; d < 40 && seedU < 0; ++d) {  // a pixel on the hand beside the old centre
      const int u = int(std::lround(centre.x())) + d, v = int(std::lround(centre.y()));
      if (u < frame.width() && frame.depthMm[size_t(v) * frame.width() + u] > 0) seedU = u, seedV = v;
    }
    QVERIFY(seedU >= 0);
    QSignalSpy analysed(&document, &StudioDocument::analysisReady);
    document.reseedHand(seedU, seedV);
    QVERIFY(analysed.count() > 0 || analysed.wait(60000));
    const hv::FrameAnalysis reseeded = *document.currentAnalysis();
    QVERIFY(reseeded.crop.centreUvd != first[0].crop.centreUvd);
    document.goToFrame(0);
    QVERIFY(document.currentAnalysis()->crop.centreUvd == reseeded.crop.centreUvd);
    QVERIFY(document.currentAnalysis()->renderedViewsMm == reseeded.renderedViewsMm);
  }

  // Analyse All keeps each frame as it finishes: the errors appear before it ends, every frame is
  // kept afterwards, and the kept numbers are what RecordingAnalyzer gives for that frame.
  void analyseAllKeepsEveryFrameAsItFinishes() {
    StudioDocument document;
    QVERIFY(t::openOnTinyModel(document, dir_, t::synthRecording(dir_, "all", 8)));
    int partial = 0;
    connect(&document, &StudioDocument::sweepChanged, this, [&] {
      if (!document.sweep()->running()) return;
      int known = 0;
      for (double e : document.sweep()->frameErrors(document.selectionOptions())) known += std::isfinite(e);
      if (known > 0 && known < 8) ++partial;
    });
    QVERIFY(sweepFinishes(document));
    QCOMPARE(document.store().keptCount(), 8);
    QVERIFY2(partial > 0, "the errors showed only at the end");
    for (int i = 0; i < 8; ++i) QVERIFY(document.analysis(i) != nullptr);

    const hv::RecordingAnalyzerOptions options = document.analyzerOptions();
    hv::RecordingAnalyzer analyzer(*document.pipeline(), *document.recording(), options);
    hv::SelectionOptions teacher;
    teacher.selector = hv::Selector::Teacher;
    for (int i : {2, 5}) {
      const hv::AnalysedFrame fresh = analyzer.analyzeAndKeep(i);
      const hv::FrameResult a = fresh.result(teacher, true), b = document.store().get(i)->result(teacher, true);
      QCOMPARE(a.views, b.views);
      QVERIFY((a.xyzMm - b.xyzMm).cwiseAbs().maxCoeff() < 1e-3);
      QVERIFY(std::abs(*a.errorMm - *b.errorMm) < 1e-3);
    }
  }

  // Analyse All uses the machine without oversubscribing it: workers x LibTorch threads each fill the
  // cores but the GUI thread's, never more; on this machine the sweep runs as planned.
  void analyseAllUsesEveryCoreButTheWindowsWithoutOversubscription() {
    for (int cores = 1; cores <= 128; ++cores) {
      const hv::widgets::RecordingSweep::Plan p = hv::widgets::RecordingSweep::plan(cores);
      const int usable = std::max(1, cores - 1);
      QVERIFY2(p.workers >= 1 && p.threads >= 1, qPrintable(QString::number(cores)));
      QVERIFY2(p.workers * p.threads <= usable,
               qPrintable(QString("%1 cores: %2 x %3").arg(cores).arg(p.workers).arg(p.threads)));
      QVERIFY2(p.workers * p.threads >= usable - 1,
               qPrintable(QString("%1 cores: %2 x %3 leave cores idle").arg(cores).arg(p.workers).arg(p.threads)));
    }
    StudioDocument document;
    QVERIFY(t::openOnTinyModel(document, dir_, t::synthRecording(dir_, "plan", 2)));
    QVERIFY(sweepFinishes(document));
    const auto p = hv::widgets::RecordingSweep::plan(static_cast<int>(std::thread::hardware_concurrency()));
    QCOMPARE(document.sweep()->workers(), p.workers);
    QCOMPARE(document.sweep()->threadsPerWorker(), p.threads);
  }

  // Cancel keeps what finished; Analyse All again analyses only the rest.
  void cancelKeepsFinishedFramesAndResumeDoesTheRest() {
    StudioDocument document;
    QVERIFY(t::openOnTinyModel(document, dir_, t::synthRecording(dir_, "resume", 10)));
    QSignalSpy finished(document.sweep(), &hv::widgets::RecordingSweep::finished);
    document.analyseAllFrames();
    QVERIFY(QTest::qWaitFor([&] { return document.store().keptCount() >= 3; }, 120000));
    document.cancelAnalyseAll();
    QVERIFY(finished.wait(60000));
    const int kept = document.store().keptCount();
    QVERIFY2(kept < 10, "the sweep ended before it was cancelled");
    std::vector<std::shared_ptr<const hv::AnalysedFrame>> before;
    for (int i = 0; i < 10; ++i) before.push_back(document.store().get(i));
    QVERIFY(sweepFinishes(document));
    QCOMPARE(document.store().keptCount(), 10);
    for (int i = 0; i < 10; ++i) {
      if (before[static_cast<size_t>(i)])
        QVERIFY(document.store().get(i) == before[static_cast<size_t>(i)]);  // not redone
    }
    // A new model's numbers are another model's: nothing is kept across it.
    hv::ModelBundleInfo info;
    info.name = "widget-test-tiny-other";
    info.jointLayout = "handview21";
    info.backbone = "resnet18-tiny";
    hv::ModelBundle::createRandom(info, 9)->save(dir_.filePath("other-model").toStdString());
    document.loadModel(dir_.filePath("other-model"));
    QVERIFY(document.store().keptCount() <= 1);
  }

  // The analyses survive a restart through the cache beside the recording; a rewritten recording's or a
  // damaged cache is refused with a message (and written anew), and the annotations are untouched.
  void cacheSurvivesARestartAndRefusesWhatDoesNotMatch() {
    const QString recording = t::synthRecording(dir_, "cached", 4);
    std::vector<hv::FrameResult> before;
    hv::SelectionOptions teacher;
    teacher.selector = hv::Selector::Teacher;
    QString cache;
    {
      StudioDocument document;
      QVERIFY(t::openOnTinyModel(document, dir_, recording));
      cache = document.cachePath();
      QVERIFY2(cache.startsWith(QFileInfo(recording).absolutePath()), qPrintable(cache));
      QVERIFY(sweepFinishes(document));
      hv::FrameAnnotation note;
      note.note = "kept across the cache's troubles";
      document.annotations()->change(1, note, "note");
      QVERIFY(document.annotations()->save() == hv::widgets::AnnotationDocument::SaveResult::Saved);
      for (int i = 0; i < 4; ++i) before.push_back(document.store().get(i)->result(teacher, true));
    }
    QVERIFY(QFile::exists(cache));
    {
      StudioDocument document;
      QVERIFY(t::openOnTinyModel(document, dir_, recording));
      QCOMPARE(document.store().keptCount(), 4);  // before any analysis could have run
      QVERIFY(document.analysisSource().contains(cache));
      for (int i = 0; i < 4; ++i) {
        const hv::FrameResult again = document.store().get(i)->result(teacher, true);
        QCOMPARE(again.views, before[static_cast<size_t>(i)].views);
        QVERIFY(again.xyzMm == before[static_cast<size_t>(i)].xyzMm);  // bit for bit
        QCOMPARE(*again.errorMm, *before[static_cast<size_t>(i)].errorMm);
      }
      QVERIFY(t::waitForAnalysis(document, 0));
      QCOMPARE(document.currentAnalysis()->renderedViewsMm.size(), size_t(25 * 176 * 176));
    }
    // Damaged: refused with a message, the annotations read as saved.
    {
      QFile file(cache);
      QVERIFY(file.open(QIODevice::ReadWrite));
      const QByteArray head = file.read(4096);
      file.resize(0);
      file.write(head);
    }
    {
      StudioDocument document;
      QSignalSpy problems(&document, &StudioDocument::problem);
      QVERIFY(t::openOnTinyModel(document, dir_, recording));
      QVERIFY(document.store().keptCount() <= 1);
      QVERIFY(!problems.isEmpty());
      QVERIFY2(problems.first().first().toString().contains("could not be read"),
               qPrintable(problems.first().first().toString()));
      QCOMPARE(document.annotations()->frame(1).note, std::string("kept across the cache's troubles"));
      QVERIFY(sweepFinishes(document));  // written anew
    }
    // The recording rewritten under the same name: its old cache is not mixed in.
    const auto other = hv::openRecording("synth:99:4");
    hv::HandViewRecording::write(
        recording.toStdString(), "cached", 4, [&](int i) { return other->frame(i); }, true);
    {
      StudioDocument document;
      QSignalSpy problems(&document, &StudioDocument::problem);
      QVERIFY(t::openOnTinyModel(document, dir_, recording));
      QVERIFY(document.store().keptCount() <= 1);
      QVERIFY(!problems.isEmpty());
      QVERIFY2(problems.first().first().toString().contains("another version"),
               qPrintable(problems.first().first().toString()));
    }
  }

  // analyze --full output, JSON or .h5, fills the store: every frame known without a network, the same
  // numbers as the analysis that wrote it, under every selector (uniform subsets too); another
  // recording's, layout's or camera's file is refused.
  void openedResultsFillTheStoreAndOthersAreRefused() {
    StudioDocument document;
    QVERIFY(t::openOnTinyModel(document, dir_, t::synthRecording(dir_, "opened", 5)));
    QVERIFY(t::waitForAnalysis(document, 0));
    hv::RecordingAnalyzerOptions options;
    options.fullAnalysis = true;
    options.selection.selector = hv::Selector::Teacher;
    hv::RecordingAnalyzer analyzer(*document.pipeline(), *document.recording(), options);
    hv::FrameResults json = analyzer.header();
    hv::AnalysisFileHeader header;
    header.recording = json.recording;
    header.model = json.model;
    header.jointLayout = json.jointLayout;
    header.camera = json.camera;
    header.options = json.options;
    header.recordingFrames = 5;
    header.joints = document.bundle().jointCount();
    const QString h5 = dir_.filePath("opened.h5"), jsonPath = dir_.filePath("opened.json");
    hv::SelectionOptions uniform;
    uniform.selector = hv::Selector::Uniform;
    std::vector<std::optional<double>> uniformErrors;  // UNIFORM-3, -9 and -15 of each frame
    {
      hv::AnalysisFileWriter writer(h5.toStdString(), header);
      for (int i = 0; i < 5; ++i) {
        const hv::AnalysedFrame kept = analyzer.analyzeAndKeep(i);
        for (int n : {3, 9, 15}) {
          uniform.views = n;
          uniformErrors.push_back(kept.errorMm(uniform));
          QVERIFY(uniformErrors.back().has_value());
        }
        writer.append(kept);
        json.frames.push_back(kept.result(options.selection, true));
      }
      writer.commit();
    }
    hv::FrameResults::writeJson(jsonPath.toStdString(), json);
    const hv::FrameResults written = hv::FrameResults::readJson(jsonPath.toStdString());
    for (const QString& path : {jsonPath, h5}) {
      // Another run's frames start from nothing: no frames kept, no cache.
      document.writeCacheNow();
      QFile::remove(document.cachePath());
      document.loadModel(t::tinyModel(dir_));
      QVERIFY(t::waitForAnalysis(document, 0));
      QVERIFY(document.store().keptCount() <= 1);
      document.openResults(path);
      QCOMPARE(document.store().keptCount(), 5);
      QVERIFY(document.analysisSource().contains(path));
      for (int i = 0; i < 5; ++i) {
        const hv::FrameResult r = document.store().get(i)->result(options.selection, true);
        QCOMPARE(r.views, written.frames[static_cast<size_t>(i)].views);
        QVERIFY((r.xyzMm - written.frames[static_cast<size_t>(i)].xyzMm).cwiseAbs().maxCoeff() < 1e-9);
        QVERIFY(std::abs(*r.errorMm - *written.frames[static_cast<size_t>(i)].errorMm) < 1e-9);
        for (int k = 0; k < 3; ++k) {
          uniform.views = std::array{3, 9, 15}[k];
          const std::optional<double> e = document.store().get(i)->errorMm(uniform);
          QVERIFY2(e && std::abs(*e - *uniformErrors[size_t(3 * i + k)]) < 1e-9,
                   qPrintable(QString("%1, frame %2: UNIFORM-%3").arg(path).arg(i).arg(uniform.views)));
        }
      }
      document.goToFrame(3);
      QVERIFY(!document.analysing());  // nothing to run: the frame's numbers are known
      QVERIFY(document.currentAnalysis() && !document.currentAnalysis()->renderedViewsMm.empty());
      // The opened numbers fill the cache: the next session has them without the file.
      document.writeCacheNow();
      StudioDocument next;
      QVERIFY(t::openOnTinyModel(next, dir_, document.path()));
      QCOMPARE(next.store().keptCount(), 5);
      QVERIFY(next.store().get(4)->result(options.selection, true).xyzMm ==
              document.store().get(4)->result(options.selection, true).xyzMm);
      document.goToFrame(0);
    }
    auto refusedWith = [&](hv::FrameResults r, const char* reason) {
      const QString path = dir_.filePath("refused.json");
      hv::FrameResults::writeJson(path.toStdString(), r);
      try {
        document.openResults(path);
      } catch (const hv::Error& e) {
        return QString(e.what()).contains(reason);
      }
      return false;
    };
    hv::FrameResults other = json;
    other.recording = "another recording";
    QVERIFY(refusedWith(other, "is of recording"));
    other = json;
    other.jointLayout = "nyu14";
    QVERIFY(refusedWith(other, "joint layout"));
    other = json;
    other.camera.fx += 1;
    QVERIFY(refusedWith(other, "another camera"));
    other = json;
    for (hv::FrameResult& f : other.frames) f.viewXyzMm.clear();
    QVERIFY(refusedWith(other, "no full analysis"));
  }

  // Results of more frames than the store summarises at once: opened, they stay in the file (frames read
  // when asked for, a few hundred kept), their errors under the file's selection are known at once from
  // it, another selector selects every frame anew in the background, and the numbers are the file's.
  void largeResultsStayInTheirFileAndAreSelectedAnewInTheBackground() {
    qputenv("XDG_DATA_HOME", dir_.filePath("data").toUtf8());  // the synthetic recording's cache
    const int frames = hv::widgets::AnalysisStore::kSlowSummary + 500;
    const QString recording = QString("synth:5:%1").arg(frames);
    StudioDocument document;
    QVERIFY(t::openOnTinyModel(document, dir_, recording));
    QVERIFY(t::waitForAnalysis(document, 0));  // the network's analysis of the first frame, before the file's
    hv::AnalysisFileHeader header;
    header.recording = document.recording()->name();
    header.model = "synthetic numbers";
    header.jointLayout = "handview21";
    header.camera = document.recording()->intrinsics();
    header.options["selector"] = "student";
    header.options["views"] = 3;
    header.options["fusion"] = "confidence";
    header.recordingFrames = frames;
    header.joints = document.bundle().jointCount();
    const QString path = dir_.filePath("large.h5");
    std::mt19937 rng(3);
    std::vector<hv::AnalysedFrame> sample;  // a few frames to check the store's numbers against
    {
      hv::AnalysisFileWriter writer(path.toStdString(), header);
      for (int i = 0; i < frames; ++i) {
        hv::AnalysedFrame f = i == 17 ? hv::AnalysedFrame::failed(i, "frame 17", "no hand in view")
                                      : syntheticFrame(i, header.joints, rng);
        if (i % 997 == 0 || i == 17 || i == frames - 1) sample.push_back(f);
        writer.append(f);
      }
      writer.commit();
    }
    hv::widgets::TimelineWidget timeline(&document);
    timeline.resize(700, 36);
    timeline.show();
    QVERIFY(QTest::qWaitForWindowExposed(&timeline));
    const hv::SelectionOptions student;  // the file's selection, the studio's default
    document.openResults(path);
    QCOMPARE(document.store().keptCount(), frames);
    QCOMPARE(document.store().fileFrameCount(), frames);
    QVERIFY(document.store().summarised(student));
    QVERIFY(!document.reselection());
    const std::vector<double> errors = document.sweep()->frameErrors(student);
    for (const hv::AnalysedFrame& f : sample) {
      const std::shared_ptr<const hv::AnalysedFrame> kept = document.store().get(f.frame);
      QVERIFY(kept);
      QCOMPARE(kept->ok(), f.ok());
      QCOMPARE(QString::fromStdString(kept->error), QString::fromStdString(f.error));
      if (!f.ok()) {
        QVERIFY(std::isnan(errors[static_cast<size_t>(f.frame)]));
        continue;
      }
      QCOMPARE(errors[static_cast<size_t>(f.frame)], *f.errorMm(student));  // bit for bit
      QVERIFY(kept->result(student, true).xyzMm == f.result(student, true).xyzMm);
    }
    const int worst = timeline.nextWorst(0);
    QCOMPARE(worst,
             int(std::max_element(errors.begin(), errors.end(),
                                  [](double a, double b) { return std::isnan(a) || (!std::isnan(b) && a < b); }) -
                 errors.begin()));
    QVERIFY(document.sweep()->evaluation(student).has_value());
    QCOMPARE(document.sweep()->evaluation(student)->frames, frames - 1);
    // Another selector: not known at once; selected anew from the file on a worker, the timeline saying so.
    hv::SelectionOptions teacher;
    teacher.selector = hv::Selector::Teacher;
    teacher.views = 9;
    // White text on the strip says so (the current frame's line is white too: counted apart, far left).
    auto whiteText = [&] {
      const QImage strip = timeline.grab().toImage();
      return t::countColour(strip, Qt::white, QRect(40, 0, strip.width() - 80, strip.height()), 40);
    };
    const int before = whiteText();
    document.setSelectionOptions(teacher);
    QVERIFY(document.reselection().has_value());
    QVERIFY(std::isnan(document.sweep()->frameErrors(teacher)[0]));
    const int during = whiteText();
    QVERIFY2(during > before + 30, qPrintable(QString("%1 white pixels, %2 before").arg(during).arg(before)));
    QVERIFY(QTest::qWaitFor([&] { return !document.reselection(); }, 120000));
    QTRY_VERIFY(whiteText() <= before + 5);
    QVERIFY(document.store().summarised(teacher));
    const std::vector<double> reselected = document.sweep()->frameErrors(teacher);
    for (const hv::AnalysedFrame& f : sample) {
      if (f.ok()) QCOMPARE(reselected[static_cast<size_t>(f.frame)], *f.errorMm(teacher));
    }
    QVERIFY(timeline.nextWorst(0) >= 0);
    // Frames far apart are read again from the file; the frame shown gets its views.
    for (int i : {frames - 1, 0, frames / 2}) {
      document.goToFrame(i);
      QVERIFY(!document.analysing());
      QVERIFY(document.currentAnalysis() && !document.currentAnalysis()->renderedViewsMm.empty());
    }
    qunsetenv("XDG_DATA_HOME");
  }

  // A recording that is no file (synth:...) caches its analyses in the studio's data folder, never in the
  // working folder; a read-only recording's cache goes there too.
  void recordingsNotInAWritableFolderCacheInTheDataFolder() {
    qputenv("XDG_DATA_HOME", dir_.filePath("data").toUtf8());
    const QString dataFolder = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    QVERIFY(dataFolder.startsWith(dir_.filePath("data")));
    const QString working = QDir::currentPath();
    QVERIFY(QDir().mkpath(dir_.filePath("working")));
    QDir::setCurrent(dir_.filePath("working"));
    {
      StudioDocument document;
      QVERIFY(t::openOnTinyModel(document, dir_, "synth:1000003:3"));
      QVERIFY2(document.cachePath().startsWith(dataFolder + "/"), qPrintable(document.cachePath()));
      QVERIFY(t::waitForAnalysis(document, 0));
    }
    const QStringList left = QDir(dir_.filePath("working")).entryList(QDir::Files);
    QDir::setCurrent(working);
    QVERIFY2(left.isEmpty(), qPrintable(left.join(", ")));
    {
      StudioDocument document;  // the cache written when the first closed
      QVERIFY(t::openOnTinyModel(document, dir_, "synth:1000003:3"));
      QVERIFY(document.store().has(0));
    }
    // A recording in a folder the user may not write to.
    const QString folder = dir_.filePath("read-only");
    QVERIFY(QDir().mkpath(folder));
    const QString recording = t::synthRecording(dir_, "read-only/recording", 2);
    QFile::setPermissions(folder, QFile::ReadOwner | QFile::ExeOwner | QFile::ReadGroup | QFile::ExeGroup);
    const bool writable = QFileInfo(folder).isWritable();
    if (!writable) {
      StudioDocument document;
      QVERIFY(t::openOnTinyModel(document, dir_, recording));
      QVERIFY2(document.cachePath().startsWith(dataFolder + "/"), qPrintable(document.cachePath()));
    }
    QFile::setPermissions(folder, QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    qunsetenv("XDG_DATA_HOME");
    if (writable) QSKIP("every folder is writable to this user (root): the read-only case cannot be made here");
  }

  // A second run: the timeline shows the per-frame difference, Next Biggest Disagreement walks it from
  // the largest down, the charts get its metrics, and the numbers are handview compare's.
  void secondRunIsComparedFrameByFrame() {
    StudioDocument document;
    QVERIFY(t::openOnTinyModel(document, dir_, t::synthRecording(dir_, "compared", 5)));
    hv::ModelBundleInfo info;
    info.name = "widget-test-tiny-b";
    info.jointLayout = "handview21";
    info.backbone = "resnet18-tiny";
    const QString a = dir_.filePath("run-a.h5"), b = dir_.filePath("run-b.h5");
    writeRun(hv::ModelBundle::load(t::tinyModel(dir_).toStdString()), *document.recording(), a);
    writeRun(hv::ModelBundle::createRandom(info, 11), *document.recording(), b);
    hv::widgets::TimelineWidget timeline(&document);
    timeline.resize(500, 30);
    timeline.show();
    QVERIFY(QTest::qWaitForWindowExposed(&timeline));
    document.openResults(a);
    QSignalSpy changed(&document, &StudioDocument::secondRunChanged);
    document.openSecondRun(b);
    QCOMPARE(changed.count(), 1);
    QVERIFY(document.hasSecondRun() && timeline.showsDifferences());
    hv::SelectionOptions teacher;
    teacher.selector = hv::Selector::Teacher;
    document.setSelectionOptions(teacher);
    const std::vector<double> d = document.runDifferences(teacher);
    const hv::RunComparison c =
        hv::RunComparison::of(hv::readResultsFile(a.toStdString()), hv::readResultsFile(b.toStdString()), "a", "b");
    QCOMPARE(c.frames.size(), size_t(5));
    for (const hv::RunComparison::Frame& f : c.frames)
      QVERIFY(std::abs(d[static_cast<size_t>(f.frame)] - f.differenceMm) < 1e-9);
    const int biggest = c.frames[c.largest(1).front()].frame;
    QCOMPARE(timeline.nextBiggestDisagreement(document.frameIndex()), biggest);
    const int second = c.frames[c.largest(2).back()].frame;
    QCOMPARE(timeline.nextBiggestDisagreement(biggest), second);
    QVERIFY(document.secondRunEstimate().has_value());
    QVERIFY(!(document.secondRunEstimate()->xyzMm == document.currentEstimate()->xyzMm));
    QCOMPARE(document.comparisons().size(), size_t(1));  // the charts draw the second run beside ours
    // The strip is violet where the runs disagree most.
    const QImage strip = timeline.grab().toImage();
    const int x = static_cast<int>((biggest + 0.5) * strip.width() / 5.0);
    const QColor c0 = strip.pixelColor(x + 3 < strip.width() ? x + 3 : x - 3, strip.height() / 2);
    QVERIFY2(c0.hueF() > 0.7 && c0.hueF() < 0.86 && c0.saturationF() > 0.6, qPrintable(c0.name()));
    document.closeSecondRun();
    QVERIFY(!timeline.showsDifferences());
    QCOMPARE(document.comparisons().size(), size_t(0));
  }
};

int main(int argc, char** argv) {
  hv::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  StudioDocumentTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "StudioDocumentTest.moc"
