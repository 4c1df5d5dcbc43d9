// The selection dock: N (slider and spin box), selector, fusion, and what the current choice gives.
#pragma once

#include "hv/core/ViewSelection.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QSlider;
class QSpinBox;

namespace hv::widgets {

class StudioDocument;

class SelectionPanel : public QWidget {
  Q_OBJECT

 public:
  // Edits the document's selection options (remembered between sessions, and given to the document at
  // once) and says what they give for the current frame and which model runs.
  explicit SelectionPanel(StudioDocument* document, QWidget* parent = nullptr);

 private:
  SelectionOptions options() const;
  void setOptions(const SelectionOptions& options);
  void changed();
  void refreshResult();
  void refreshModel();
  StudioDocument* document_;
  QSpinBox* views_;
  QSlider* slider_;
  QComboBox* selector_;
  QComboBox* fusion_;
  QCheckBox* compare_;
  QLabel* result_;
  QLabel* model_;
  bool updating_ = false;
};

}  // namespace hv::widgets
