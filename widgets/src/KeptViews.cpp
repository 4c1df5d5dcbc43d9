// The kept views' names.
#include "hv/widgets/KeptViews.h"

namespace hv::widgets {

QStringList KeptViews::each(const Estimate& estimate) {
  QStringList views;
  for (size_t k = 0; k < estimate.views.size(); ++k)
    views << tr("%1 (%2%)").arg(estimate.views[k]).arg(100 * estimate.weights[k], 0, 'f', 0);
  return views;
}

QString KeptViews::brief(const Estimate& estimate) {
  const QStringList views = each(estimate);
  if (views.size() <= kNamed) return views.join(", ");
  return tr("%1 and %n more", nullptr, static_cast<int>(views.size()) - (kNamed - 1))
      .arg(views.mid(0, kNamed - 1).join(", "));
}

}  // namespace hv::widgets
