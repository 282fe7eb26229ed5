#include "ui/OverlayPainter.h"

#include <QPainter>

#include <algorithm>

namespace rt {

namespace {

constexpr int margin = 6; // inside a panel
constexpr int columnGap = 16; // between the two columns of a "keys\taction" line
constexpr int panelGap = 4; // between stacked panels
const QColor panelColor(0, 0, 0, 170);

bool isTwoColumns(const QString &line)
{
    return line.contains(QLatin1Char('\t'));
}

} // namespace

OverlayPainter::OverlayPainter(QPainter &painter, const QRect &bounds)
    : m_painter(painter)
    , m_bounds(bounds)
    , m_topY(bounds.top())
    , m_bottomY(bounds.bottom())
{
    QFont font = painter.font();
    font.setPixelSize(pixelSize);
    painter.setFont(font);
}

void OverlayPainter::addTop(const QStringList &lines, const QColor &textColor, int maxLinesEach)
{
    if (lines.isEmpty())
        return;
    const QRect panel = drawPanel(QPoint(m_bounds.left(), m_topY), false, lines, textColor, maxLinesEach);
    m_topY = panel.bottom() + 1 + panelGap;
}

void OverlayPainter::addBottom(const QStringList &lines, const QColor &textColor)
{
    if (lines.isEmpty())
        return;
    const QRect panel = drawPanel(QPoint(m_bounds.left(), m_bottomY), true, lines, textColor, 0);
    m_bottomY = panel.top() - 1 - panelGap;
}

QStringList OverlayPainter::wrapped(const QFontMetrics &metrics, const QString &text, int width)
{
    QStringList lines;
    QString rest = text;
    while (metrics.horizontalAdvance(rest) > width && rest.size() > 1) {
        int fits = 1;
        while (fits < rest.size() && metrics.horizontalAdvance(rest.left(fits + 1)) <= width)
            ++fits;
        int cut = fits;
        for (int i = fits; i > fits / 2; --i)
            if (rest[i - 1] == QLatin1Char(' ') || rest[i - 1] == QLatin1Char('/')) {
                cut = i;
                break;
            }
        lines << rest.left(cut);
        rest = rest.mid(cut);
    }
    lines << rest;
    return lines;
}

QStringList OverlayPainter::wrapped(const QFontMetrics &metrics, const QString &text, int width, int maxLines)
{
    QStringList lines = wrapped(metrics, text, width);
    if (maxLines <= 0 || lines.size() <= maxLines)
        return lines;
    lines = lines.mid(0, maxLines);
    // The last line gives up characters until the ellipsis fits after it.
    const QString ellipsis(QChar(0x2026));
    QString &last = lines.last();
    while (!last.isEmpty() && metrics.horizontalAdvance(last + ellipsis) > width)
        last.chop(1);
    last = last.trimmed() + ellipsis;
    return lines;
}

QRect OverlayPainter::drawPanel(
    const QPoint &corner, bool fromBottom, const QStringList &text, const QColor &textColor, int maxLinesEach)
{
    const QFontMetrics metrics = m_painter.fontMetrics();
    QStringList lines;
    for (const QString &line : text)
        lines << (isTwoColumns(line) ? QStringList {line}
                                     : wrapped(metrics, line, m_bounds.width() - 2 * margin, maxLinesEach));
    int firstColumn = 0;
    for (const QString &line : lines)
        if (isTwoColumns(line))
            firstColumn = std::max(firstColumn, metrics.horizontalAdvance(line.section(QLatin1Char('\t'), 0, 0)));
    int width = 0;
    for (const QString &line : lines)
        width = std::max(width,
            isTwoColumns(line) ? firstColumn + columnGap + metrics.horizontalAdvance(line.section(QLatin1Char('\t'), 1))
                               : metrics.horizontalAdvance(line));
    const QSize size(width + 2 * margin, static_cast<int>(lines.size()) * metrics.height() + 2 * margin);
    QRect panel(QPoint(0, 0), size);
    if (fromBottom)
        panel.moveBottomLeft(corner);
    else
        panel.moveTopLeft(corner);
    m_painter.fillRect(panel, panelColor);
    m_painter.setPen(textColor);
    const int x = panel.left() + margin;
    int y = panel.top() + margin + metrics.ascent();
    for (const QString &line : lines) {
        if (isTwoColumns(line)) {
            m_painter.drawText(x, y, line.section(QLatin1Char('\t'), 0, 0));
            m_painter.drawText(x + firstColumn + columnGap, y, line.section(QLatin1Char('\t'), 1));
        } else {
            m_painter.drawText(x, y, line);
        }
        y += metrics.height();
    }
    return panel;
}

} // namespace rt
