// A joint's name as the studio shows it: the model's joint layout names joints in English words ("thumb
// tip", "index PIP", "wrist back"); each word is translated, so a Chinese studio names joints in Chinese
// where the anatomy has words for them (the joints' abbreviations, MCP, PIP, DIP, stay as anatomy writes
// them in either language).
#pragma once

#include <QCoreApplication>
#include <QString>

#include <string>
#include <vector>

namespace hv::widgets {

class JointNames {
  Q_DECLARE_TR_FUNCTIONS(hv::widgets::JointNames)

 public:
  static QString display(const std::string& name);
  static std::vector<std::string> display(const std::vector<std::string>& names);  // UTF-8, for VTK
};

}  // namespace hv::widgets
