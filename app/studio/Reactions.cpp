// The studio's menu reactions.
#include "Reactions.h"

#include "MainWindow.h"
#include "StudioDocument.h"
#include "StudioTranslator.h"
#include "hv/core/Version.h"

#include <QAction>
#include <QActionGroup>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QtGlobal>
#include <vtkVersion.h>

namespace hv::studio {

OpenRecordingReaction::OpenRecordingReaction(QAction* action, MainWindow* window, bool folder)
    : QObject(action), window_(window) {
  connect(action, &QAction::triggered, this, [this, folder] {
    const QString path = folder ? QFileDialog::getExistingDirectory(window_, tr("Open Recording Folder"))
                                : QFileDialog::getOpenFileName(window_, tr("Open Depth Image"), QString(),
                                                               tr("Depth images (*.png);;All files (*)"));
    if (!path.isEmpty()) window_->openRecording(path);
  });
}

OpenModelReaction::OpenModelReaction(QAction* action, MainWindow* window) : QObject(action), window_(window) {
  connect(action, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getExistingDirectory(window_, tr("Open Model Bundle"));
    if (!path.isEmpty()) window_->openModel(path);
  });
}

ExportResultsReaction::ExportResultsReaction(QAction* action, MainWindow* window, bool allFrames)
    : QObject(action), window_(window) {
  connect(action, &QAction::triggered, this, [this, allFrames] {
    const QString path = QFileDialog::getSaveFileName(
        window_, allFrames ? tr("Export Results of All Frames") : tr("Export Results of This Frame"), "results.json",
        tr("HandView results (*.json);;CSV (*.csv);;UVD text (*.txt)"));
    if (!path.isEmpty()) window_->exportResults(path, allFrames);
  });
}

SaveAnnotationsReaction::SaveAnnotationsReaction(QAction* action, MainWindow* window) : QObject(action) {
  connect(action, &QAction::triggered, window, [window] { window->saveAnnotations(); });
}

ExportCorrectionsReaction::ExportCorrectionsReaction(QAction* action, MainWindow* window) : QObject(action) {
  connect(action, &QAction::triggered, window, [window] {
    QString filter;
    const QString path = QFileDialog::getSaveFileName(window, tr("Export Corrected Joints"), "corrected.txt",
                                                      tr("UVD text (*.txt);;HandView recording (folder)"), &filter);
    if (!path.isEmpty()) window->exportCorrections(path);
  });
}

ImportComparisonReaction::ImportComparisonReaction(QAction* action, MainWindow* window) : QObject(action) {
  connect(action, &QAction::triggered, window, [window] {
    const QStringList paths = QFileDialog::getOpenFileNames(window, tr("Import Results for Comparison"), QString(),
                                                            tr("UVD text (*.txt);;All files (*)"));
    for (const QString& path : paths) window->importComparison(path);
  });
}

ExportVideoReaction::ExportVideoReaction(QAction* action, MainWindow* window) : QObject(action) {
  connect(action, &QAction::triggered, window, [window] {
    const QString path = QFileDialog::getSaveFileName(window, tr("Export Video"), "playback.avi",
                                                      tr("AVI, Motion JPEG (*.avi);;MPEG-4 (*.mp4)"));
    if (!path.isEmpty()) window->exportVideo(path, 0, window->document()->frameCount());
  });
}

RecentFilesReaction::RecentFilesReaction(QMenu* menu, MainWindow* window) : QObject(menu), menu_(menu), window_(window) {
  connect(menu_, &QMenu::aboutToShow, this, &RecentFilesReaction::rebuild);
  rebuild();
}

void RecentFilesReaction::remember(const QString& path) {
  QSettings settings;
  QStringList files = settings.value("recentFiles").toStringList();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  files.removeAll(absolute);
  files.prepend(absolute);
  while (files.size() > 10) files.removeLast();
  settings.setValue("recentFiles", files);
}

void RecentFilesReaction::rebuild() {
  menu_->clear();
  const QStringList files = QSettings().value("recentFiles").toStringList();
  for (const QString& file : files) {
    QAction* action = menu_->addAction(QFileInfo(file).fileName());
    action->setToolTip(file);
    connect(action, &QAction::triggered, this, [this, file] { window_->openRecording(file); });
  }
  if (files.isEmpty()) menu_->addAction(tr("(none)"))->setEnabled(false);
}

ExportScreenshotReaction::ExportScreenshotReaction(QAction* action, MainWindow* window)
    : QObject(action), window_(window) {
  connect(action, &QAction::triggered, this, [this] {
    bool ok = false;
    const QStringList what = {tr("Whole window"), tr("3D view")};
    const QString choice = QInputDialog::getItem(window_, tr("Export Screenshot"), tr("Capture:"), what, 0, false, &ok);
    if (!ok) return;
    QString path = QFileDialog::getSaveFileName(window_, tr("Export Screenshot"), "handview.png", tr("PNG images (*.png)"));
    if (path.isEmpty()) return;
    if (!path.endsWith(".png", Qt::CaseInsensitive)) path += ".png";
    const QImage image = choice == what[0] ? window_->windowImage() : window_->sceneImage();
    if (!image.save(path, "PNG")) window_->reportError(tr("%1: cannot write the screenshot").arg(path));
  });
}

LanguageMenuReaction::LanguageMenuReaction(QMenu* menu, MainWindow* window) : QObject(menu) {
  auto* group = new QActionGroup(menu);
  const QString current = StudioTranslator::rememberedLanguage();
  auto add = [&](const QString& label, const QString& code) {
    QAction* action = menu->addAction(label);
    action->setObjectName("language_" + (code.isEmpty() ? QString("system") : code));
    action->setCheckable(true);
    action->setChecked(code == current);
    group->addAction(action);
    connect(action, &QAction::triggered, window, [window, code] {
      StudioTranslator::rememberLanguage(code);
      window->statusBar()->showMessage(tr("The language changes when HandView Studio is started again."));
    });
  };
  add(tr("&System Default"), {});
  add(QStringLiteral("English"), "en");
  // Each language under its own name, so that a user who cannot read the current one still finds it.
  for (const QString& code : StudioTranslator::availableLanguages()) {
    add(QString("%1 (%2)").arg(QLocale(code).nativeLanguageName(), code), code);
  }
}

AboutReaction::AboutReaction(QAction* action, MainWindow* window) : QObject(action) {
  connect(action, &QAction::triggered, window, [window] {
    QMessageBox::about(window, tr("About HandView Studio"), versionsText());
  });
}

QString AboutReaction::versionsText() {
  return tr("<h3>HandView Studio %1</h3>"
            "<p>3D hand pose from one depth image with virtual view selection "
            "(Cheng et al., AAAI 2022).</p>"
            "<p>Qt %2 \u00b7 VTK %3 \u00b7 LibTorch %4 \u00b7 CUDA kernels: %5</p>")
      .arg(QString::fromStdString(handViewVersion()), qVersion(), vtkVersion::GetVTKVersion(),
           QString::fromStdString(torchVersion()), builtWithCuda() ? tr("built") : tr("not built"));
}

}  // namespace hv::studio
