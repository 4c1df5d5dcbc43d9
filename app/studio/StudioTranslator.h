// Loads the studio's translation (built from translations/*.ts by Qt's LinguistTools) for a locale.
#pragma once

#include <QLocale>
#include <QString>
#include <QStringList>

class QCoreApplication;
class QTranslator;

namespace hv::studio {

class StudioTranslator {
 public:
  // The languages the studio ships besides its English source strings ("zh_CN", ...).
  static QStringList availableLanguages();
  // The locale to translate for: `requested` (a --language value such as "zh_CN" or "en") if given, else
  // the language chosen in View > Language (kept in QSettings), else the system's.
  static QLocale chosenLocale(const QString& requested = {});
  // Remembers View > Language's choice for the next start; an empty code means the system's language.
  static void rememberLanguage(const QString& code);
  static QString rememberedLanguage();
  // Installs the best translation for the locale's UI languages (English installs nothing) and, where
  // Qt's own translations are installed, the matching qtbase one for the standard dialogs. Returns the
  // language installed, or an empty string for English. The translators are children of the application.
  static QString install(QCoreApplication& app, const QLocale& locale);
  // Removes what install() put in, so that a test can switch back to English.
  static void uninstall(QCoreApplication& app);
};

}  // namespace hv::studio
