// The timeline's frame number (from 1, as people count frames): follows the document and moves it.
#pragma once

#include <QSpinBox>

namespace hv::widgets {

class StudioDocument;

class FrameSpinBox : public QSpinBox {
  Q_OBJECT

 public:
  explicit FrameSpinBox(StudioDocument* document, QWidget* parent = nullptr);

 private:
  StudioDocument* document_;
};

}  // namespace hv::widgets
