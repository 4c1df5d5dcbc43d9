// File › Export Video…: the window filmed frame by frame over the recording, each frame once its analysis
// is on screen, as .avi (Motion JPEG) or .mp4; driven by the document's signals, never by waiting.
#pragma once

#include <QObject>
#include <QString>
#include <memory>

class QAction;
class QProgressDialog;

namespace hv {
class VideoFile;
}

namespace hv::widgets {
class StudioDocument;
}

namespace hv::studio {

class StatusReporter;

class ExportVideoReaction : public QObject {
  Q_OBJECT

 public:
  ExportVideoReaction(QAction* action, widgets::StudioDocument* document, StatusReporter* reporter);
  ~ExportVideoReaction() override;

  // Films frames [first, last) into `path`; finished() follows. A cancelled or failed export leaves no file.
  void exportTo(const QString& path, int first, int last, double framesPerSecond = 10);
  bool running() const { return current_ >= 0; }

 signals:
  void finished(bool written);

 private:
  void show(int index);
  void film(int index);
  enum class Outcome { Written, Cancelled, Failed };
  void end(Outcome outcome, const QString& message);

  widgets::StudioDocument* document_;
  StatusReporter* reporter_;
  QString path_;
  int first_ = 0, last_ = 0, current_ = -1;
  double framesPerSecond_ = 10;
  std::unique_ptr<VideoFile> video_;
  QProgressDialog* progress_ = nullptr;
};

}  // namespace hv::studio
