// The language menu.
#include "reactions/LanguageMenuReaction.h"

#include "StatusReporter.h"
#include "StudioTranslator.h"

#include <QActionGroup>
#include <QLocale>
#include <QMenu>

namespace hv::studio {

LanguageMenuReaction::LanguageMenuReaction(QMenu* menu, StatusReporter* reporter) : QObject(menu) {
  auto* group = new QActionGroup(menu);
  const QString current = StudioTranslator::rememberedLanguage();
  auto add = [&](const QString& label, const QString& code) {
    QAction* action = menu->addAction(label);
    action->setObjectName("language_" + (code.isEmpty() ? QString("system") : code));
    action->setCheckable(true);
    action->setChecked(code == current);
    group->addAction(action);
    connect(action, &QAction::triggered, this, [reporter, code] {
      StudioTranslator::rememberLanguage(code);
      reporter->status(tr("The language changes when HandView Studio is started again."));
    });
  };
  add(tr("&System Default"), {});
  add(QStringLiteral("English"), "en");
  // Each language under its own name, so that a user who cannot read the current one still finds it.
  for (const QString& code : StudioTranslator::availableLanguages()) {
    add(QString("%1 (%2)").arg(QLocale(code).nativeLanguageName(), code), code);
  }
}

}  // namespace hv::studio
