// The selection dock: N (slider and spin box), selector, fusion, and what the current choice gives.
#pragma once

#include "hv/core/ViewSelection.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QSlider;
class QSpinBox;

namespace hv::studio {

class SelectionPanel : public QWidget {
  Q_OBJECT

 public:
  explicit SelectionPanel(QWidget* parent = nullptr);
  SelectionOptions options() const;
  void setOptions(const SelectionOptions& options);
  // What the selection gave for the current frame (rich text), and the model in use.
  void setResult(const QString& text);
  void setModel(const QString& text);
  // Compare mode: the rig marks the teacher's and the student's top-N at once.
  bool compareMode() const;

 signals:
  void optionsChanged();

 private:
  void changed();
  QSpinBox* views_;
  QSlider* slider_;
  QComboBox* selector_;
  QComboBox* fusion_;
  QCheckBox* compare_;
  QLabel* result_;
  QLabel* model_;
  bool updating_ = false;
};

}  // namespace hv::studio
