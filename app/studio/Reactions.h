// Small reaction objects, one per menu action, so that the main window stays a layout (as in ParaView).
#pragma once

#include <QObject>

class QAction;
class QMenu;

namespace hv::studio {

class MainWindow;

// File > Open... (a depth image) and File > Open Folder... (a recording or a folder of depth PNGs).
class OpenRecordingReaction : public QObject {
  Q_OBJECT
 public:
  OpenRecordingReaction(QAction* action, MainWindow* window, bool folder);
 private:
  MainWindow* window_;
};

// File > Open Model...: a model bundle folder (model.json and its weights).
class OpenModelReaction : public QObject {
  Q_OBJECT
 public:
  OpenModelReaction(QAction* action, MainWindow* window);
 private:
  MainWindow* window_;
};

// File > Export Results...: per-frame results of the current frame or of every frame.
class ExportResultsReaction : public QObject {
  Q_OBJECT
 public:
  ExportResultsReaction(QAction* action, MainWindow* window, bool allFrames);
 private:
  MainWindow* window_;
};

// File > Save Annotations (Ctrl+S): the sidecar, asking before overwriting one changed on disk.
class SaveAnnotationsReaction : public QObject {
  Q_OBJECT
 public:
  SaveAnnotationsReaction(QAction* action, MainWindow* window);
};

// File > Export Corrected Joints...: as UVD text (.txt) or as a HandView recording (a folder).
class ExportCorrectionsReaction : public QObject {
  Q_OBJECT
 public:
  ExportCorrectionsReaction(QAction* action, MainWindow* window);
};

// File > Import Results for Comparison...: other methods' UVD files on the metrics' success curve.
class ImportComparisonReaction : public QObject {
  Q_OBJECT
 public:
  ImportComparisonReaction(QAction* action, MainWindow* window);
};

// File > Export Video...: playback of every frame of the recording as .avi or .mp4.
class ExportVideoReaction : public QObject {
  Q_OBJECT
 public:
  ExportVideoReaction(QAction* action, MainWindow* window);
};

// File > Open Recent: the recent files kept in QSettings, newest first.
class RecentFilesReaction : public QObject {
  Q_OBJECT
 public:
  RecentFilesReaction(QMenu* menu, MainWindow* window);
  static void remember(const QString& path);
 private:
  void rebuild();
  QMenu* menu_;
  MainWindow* window_;
};

// File > Export Screenshot...: the whole window or the 3D view as PNG.
class ExportScreenshotReaction : public QObject {
  Q_OBJECT
 public:
  ExportScreenshotReaction(QAction* action, MainWindow* window);
 private:
  MainWindow* window_;
};

// View > Language: the system's language, English or a shipped translation, for the next start (Qt's
// widgets cannot be re-translated in place without rebuilding every string the window made).
class LanguageMenuReaction : public QObject {
  Q_OBJECT
 public:
  LanguageMenuReaction(QMenu* menu, MainWindow* window);
};

// Help > About: versions of HandView, Qt, VTK and LibTorch.
class AboutReaction : public QObject {
  Q_OBJECT
 public:
  AboutReaction(QAction* action, MainWindow* window);
  static QString versionsText();
};

}  // namespace hv::studio
