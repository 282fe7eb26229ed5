#include "ui/Translations.h"

#include <QCoreApplication>

static void registerTranslationResources()
{
    Q_INIT_RESOURCE(translations);
}

namespace rt {

bool isUiLanguage(const QString &language)
{
    return language == QLatin1String("en") || language == QLatin1String("zh_CN");
}

QString chooseUiLanguage(const std::string &option, const QLocale &system)
{
    if (!option.empty())
        return QString::fromStdString(option);
    // Any Chinese locale gets the one Chinese translation there is.
    return system.language() == QLocale::Chinese ? QStringLiteral("zh_CN") : QStringLiteral("en");
}

std::unique_ptr<QTranslator> loadUiTranslation(const QString &language)
{
    if (!isUiLanguage(language) || language == QLatin1String("en"))
        return nullptr;
    registerTranslationResources();
    auto translator = std::make_unique<QTranslator>();
    if (!translator->load(QStringLiteral(":/translations/raytrace_%1.qm").arg(language)))
        return nullptr;
    return translator;
}

bool installUiTranslation(const QString &language)
{
    if (language == QLatin1String("en"))
        return true;
    std::unique_ptr<QTranslator> translator = loadUiTranslation(language);
    if (!translator)
        return false;
    // Parented to the application: it lives as long as the strings it translates.
    translator->setParent(QCoreApplication::instance());
    return QCoreApplication::installTranslator(translator.release());
}

} // namespace rt
