// The annotation dock: the frame's tags (from an editable list), flag and note, and the joint-correction
// tools (start from the fused estimate, the ground truth or the previous frame; per-joint visibility;
// how a dragged joint finds its depth; placing a joint by clicking it in two views).
#pragma once

#include "hv/core/JointLayout.h"

#include <QWidget>
#include <string>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPlainTextEdit;
class QPushButton;
class QTableWidget;

namespace hv::widgets {

class AnnotationDocument;
class StudioDocument;

class AnnotationPanel : public QWidget {
  Q_OBJECT

 public:
  // The annotations of the document's current frame, joints named after the annotations' layout; the
  // status line warns of implausible bone lengths of the corrected joints.
  explicit AnnotationPanel(StudioDocument* document, QWidget* parent = nullptr);
  int frame() const { return frame_; }
  int selectedJoint() const;
  void selectJoint(int joint);
  bool snapToSurface() const;
  bool placing() const;
  void setPlacing(bool on);
  void setStatus(const QString& text);
  // A tag as the user reads it: the default vocabulary translated, the user's own tags as typed.
  static QString tagDisplayName(const std::string& tag);

 signals:
  void startRequested(const QString& source);  // "fused", "truth" or "previous"
  void placingToggled(bool on);
  void jointSelected(int joint);

 private:
  void setFrame(int frame, const JointLayout& layout);
  void followDocument();
  QString boneWarnings() const;
  void refresh();
  void refreshTags();
  void addTag();
  StudioDocument* studio_;
  AnnotationDocument* document_;
  int frame_ = -1;
  JointLayout layout_ = JointLayout::handView21();
  QListWidget* tags_;
  QLineEdit* newTag_;
  QCheckBox* flag_;
  QPlainTextEdit* note_;
  QPushButton *fromFused_, *fromTruth_, *fromPrevious_, *clear_, *place_;
  QComboBox* dragMode_;
  QTableWidget* joints_;
  QLabel* status_;
  bool updating_ = false;
};

}  // namespace hv::widgets
