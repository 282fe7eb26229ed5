// The UI language of both windows. The source strings are English; the Chinese ones
// (zh_CN, in the course document's terms) are app/translations/raytrace_zh_CN.ts,
// compiled by lrelease and built into the program as a resource (:/translations/).
#pragma once

#include <QLocale>
#include <QString>
#include <QTranslator>

#include <memory>
#include <string>

namespace rt {

// The languages there are: "en" (the source strings) and "zh_CN".
bool isUiLanguage(const QString &language);

// The language to show: option ("zh_CN" or "en", from --lang) when it is set, else
// zh_CN when the system locale is Chinese (QLocale::system(), i.e. LANG / LC_ALL),
// else en.
QString chooseUiLanguage(const std::string &option, const QLocale &system = QLocale::system());

// The compiled-in translation of language (not en, the source language), or null when
// there is none.
std::unique_ptr<QTranslator> loadUiTranslation(const QString &language);

// Installs the translation of language into the running QCoreApplication, for as long
// as it runs; en needs none. Returns false when there is no such translation.
bool installUiTranslation(const QString &language);

} // namespace rt
