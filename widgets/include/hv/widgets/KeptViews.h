// The views an estimate fused, as the studio names them: "17 (40%), 22 (30%), 12 (29%)", heaviest
// first. At N = 25 the whole list runs over many lines and pushes what matters below a panel's edge, so
// where room counts the heaviest are named and the others counted (the gallery and the scene label every
// one).
#pragma once

#include "hv/core/ViewSelection.h"

#include <QCoreApplication>
#include <QString>
#include <QStringList>

namespace hv::widgets {

class KeptViews {
  Q_DECLARE_TR_FUNCTIONS(hv::widgets::KeptViews)

 public:
  static constexpr int kNamed = 6;
  static QStringList each(const Estimate& estimate);
  // At most kNamed entries: the first kNamed - 1 views named and "and N more" where there are more.
  static QString brief(const Estimate& estimate);
};

}  // namespace hv::widgets
