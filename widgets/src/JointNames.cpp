// Joint names word by word in the studio's language.
#include "hv/widgets/JointNames.h"

#include <QStringList>

namespace hv::widgets {

QString JointNames::display(const std::string& name) {
  // The words of every joint layout's names (core/src/JointLayout.cpp), for lupdate to collect.
  static const char* const kWords[] = {QT_TR_NOOP("wrist"), QT_TR_NOOP("palm"),   QT_TR_NOOP("back"),
                                       QT_TR_NOOP("thumb"), QT_TR_NOOP("index"),  QT_TR_NOOP("middle"),
                                       QT_TR_NOOP("ring"),  QT_TR_NOOP("little"), QT_TR_NOOP("tip"),
                                       QT_TR_NOOP("mid"),   QT_TR_NOOP("root")};
  (void)kWords;
  QString shown;
  for (const QString& word : QString::fromStdString(name).split(' ', Qt::SkipEmptyParts)) {
    const QString translated = tr(word.toUtf8().constData());
    //: Two words of a joint's name, e.g. "thumb" and "tip"; Chinese joins them without a space.
    shown = shown.isEmpty() ? translated : tr("%1 %2").arg(shown, translated);
  }
  return shown;
}

std::vector<std::string> JointNames::display(const std::vector<std::string>& names) {
  std::vector<std::string> shown;
  shown.reserve(names.size());
  for (const std::string& n : names) shown.push_back(display(n).toStdString());
  return shown;
}

}  // namespace hv::widgets
