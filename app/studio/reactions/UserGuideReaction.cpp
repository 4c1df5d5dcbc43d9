// The user guide window.
#include "reactions/UserGuideReaction.h"

#include "GuideBrowser.h"

#include <QAction>
#include <QDialog>
#include <QDialogButtonBox>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace hv::studio {

UserGuideReaction::UserGuideReaction(QAction* action, QWidget* window) : QObject(action), window_(window) {
  connect(action, &QAction::triggered, this, &UserGuideReaction::show);
}

QUrl UserGuideReaction::guideUrl() { return QUrl(QStringLiteral("qrc:/guide/user-guide.md")); }

void UserGuideReaction::show() {
  if (!dialog_) {
    dialog_ = new QDialog(window_);
    dialog_->setObjectName("userGuide");
    dialog_->setWindowTitle(tr("HandView Studio User Guide"));
    auto* layout = new QVBoxLayout(dialog_);
    browser_ = new GuideBrowser(dialog_);
    browser_->setObjectName("userGuideText");
    // Links between the guide's pages stay in it; the web opens in the browser.
    browser_->setOpenExternalLinks(true);
    browser_->setSource(guideUrl(), QTextDocument::MarkdownResource);
    layout->addWidget(browser_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog_);
    connect(buttons, &QDialogButtonBox::rejected, dialog_, &QDialog::close);
    layout->addWidget(buttons);
    const QFontMetrics fm(browser_->font());
    dialog_->resize(fm.horizontalAdvance(QLatin1Char('n')) * 110, fm.height() * 40);
  }
  dialog_->show();
  dialog_->raise();
}

}  // namespace hv::studio
