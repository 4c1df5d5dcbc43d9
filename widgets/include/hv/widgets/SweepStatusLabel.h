// How far Analyse All has come: "12/150" while it runs, "150 analysed" when it is done.
#pragma once

#include <QLabel>

namespace hv::widgets {

class StudioDocument;

class SweepStatusLabel : public QLabel {
  Q_OBJECT

 public:
  explicit SweepStatusLabel(StudioDocument* document, QWidget* parent = nullptr);

 private:
  void refresh();
  StudioDocument* document_;
};

}  // namespace hv::widgets
