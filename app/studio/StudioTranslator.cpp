#include "StudioTranslator.h"

#include "hv/core/InstalledData.h"

#include <QCoreApplication>
#include <QDir>
#include <QLibraryInfo>
#include <QSettings>
#include <QTranslator>

namespace hv::studio {

namespace {
const char* const kResourceDir = ":/i18n";
const char* const kTranslatorTag = "hvStudioTranslator";
const char* const kLanguageKey = "language";

// The installed .qm files (share/handview/translations) come first, so that a translation can be updated or
// added there without a rebuild; the ones embedded at build time are always there behind them.
QStringList translationDirectories() {
  QStringList directories;
  const std::string installed = InstalledData::translationsDirectory();
  if (!installed.empty() && QDir(QString::fromStdString(installed)).exists()) {
    directories << QString::fromStdString(installed);
  }
  return directories << kResourceDir;
}
}  // namespace

QLocale StudioTranslator::chosenLocale(const QString& requested) {
  const QString code = requested.isEmpty() ? rememberedLanguage() : requested;
  return code.isEmpty() ? QLocale() : QLocale(code);
}

void StudioTranslator::rememberLanguage(const QString& code) {
  if (code.isEmpty())
    QSettings().remove(kLanguageKey);
  else
    QSettings().setValue(kLanguageKey, code);
}

QString StudioTranslator::rememberedLanguage() { return QSettings().value(kLanguageKey).toString(); }

QStringList StudioTranslator::availableLanguages() {
  const QString prefix = "handview_", suffix = ".qm";
  QStringList languages;
  for (const QString& directory : translationDirectories()) {
    for (const QString& file : QDir(directory).entryList({prefix + "*" + suffix}, QDir::Files, QDir::Name)) {
      languages << file.mid(prefix.size()).chopped(suffix.size());
    }
  }
  languages.removeDuplicates();
  languages.sort();
  return languages;
}

QString StudioTranslator::install(QCoreApplication& app, const QLocale& locale) {
  uninstall(app);
  // QTranslator::load(locale, ...) walks the locale's UI languages (zh-Hans-CN, zh-CN, zh, ...) and takes
  // the first file shipped; English is the source text and needs none.
  auto* studio = new QTranslator(&app);
  studio->setObjectName(kTranslatorTag);
  bool loaded = false;
  if (locale.language() != QLocale::English) {
    for (const QString& directory : translationDirectories()) {
      if ((loaded = studio->load(locale, "handview", "_", directory))) break;
    }
  }
  if (!loaded) {
    delete studio;
    return {};
  }
  QCoreApplication::installTranslator(studio);
  // Qt's own strings (Cancel, Open in file dialogs) come from qtbase_*.qm when the distribution has them
  // (Debian: qt6-translations-l10n); without them those few buttons stay English, which is harmless.
  auto* qt = new QTranslator(&app);
  qt->setObjectName(kTranslatorTag);
  if (qt->load(locale, "qtbase", "_", QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
    QCoreApplication::installTranslator(qt);
  } else {
    delete qt;
  }
  return studio->language();
}

void StudioTranslator::uninstall(QCoreApplication& app) {
  for (QTranslator* translator : app.findChildren<QTranslator*>(kTranslatorTag, Qt::FindDirectChildrenOnly)) {
    QCoreApplication::removeTranslator(translator);
    delete translator;
  }
}

}  // namespace hv::studio
