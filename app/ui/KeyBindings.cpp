#include "ui/KeyBindings.h"

#include <QCoreApplication>

#include <algorithm>
#include <utility>

namespace rt {

KeyBindings::KeyBindings(const char *translationContext)
    : m_context(translationContext)
{
}

void KeyBindings::addPress(std::vector<int> keys, const char *controls, const char *action, Action onPress)
{
    m_rows.push_back(Row {std::move(keys), controls, action, std::move(onPress), false, false});
}

void KeyBindings::addRepeating(std::vector<int> keys, const char *controls, const char *action, Action onPress)
{
    m_rows.push_back(Row {std::move(keys), controls, action, std::move(onPress), false, true});
}

void KeyBindings::addHeld(std::vector<int> keys, const char *controls, const char *action)
{
    m_rows.push_back(Row {std::move(keys), controls, action, Action(), true, false});
}

void KeyBindings::addMouse(const char *controls, const char *action)
{
    m_rows.push_back(Row {{}, controls, action, Action(), false, false});
}

const KeyBindings::Row *KeyBindings::rowFor(int key) const
{
    for (const Row &row : m_rows)
        if (std::find(row.keys.begin(), row.keys.end(), key) != row.keys.end())
            return &row;
    return nullptr;
}

bool KeyBindings::press(int key, bool shifted, bool autoRepeat) const
{
    const Row *row = rowFor(key);
    if (!row || !row->onPress)
        return false;
    if (!autoRepeat || row->repeats)
        row->onPress(KeyPress {key, shifted});
    return true;
}

bool KeyBindings::isHeld(int key) const
{
    const Row *row = rowFor(key);
    return row && row->held;
}

QString KeyBindings::helpLine(const Row &row) const
{
    return QCoreApplication::translate(m_context, row.controls) + QLatin1Char('\t')
        + QCoreApplication::translate(m_context, row.action);
}

QStringList KeyBindings::helpLines() const
{
    QStringList lines {QCoreApplication::translate("KeyBindings", "Controls")};
    for (const Row &row : m_rows)
        lines << helpLine(row);
    return lines;
}

} // namespace rt
