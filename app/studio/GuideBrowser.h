// The user guide's text: its pictures (screenshots as wide as the studio's window) shrink to the width the
// viewer has, so that the guide reads without scrolling sideways; a wider viewer shows them larger, up to
// their own size.
#pragma once

#include <QTextBrowser>

namespace hv::studio {

class GuideBrowser : public QTextBrowser {
  Q_OBJECT

 public:
  explicit GuideBrowser(QWidget* parent = nullptr);
  void setSource(const QUrl& name, QTextDocument::ResourceType type);

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  void fitPictures();
};

}  // namespace hv::studio
