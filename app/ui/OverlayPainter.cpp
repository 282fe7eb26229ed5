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

namespace {

QStringList sourceLinesOf(const QVector<LaidOutLine> &lines, bool includeBottom)
{
    QStringList sources;
    int last = -1;
    for (const LaidOutLine &line : lines) {
        if (line.bottom && !includeBottom)
            continue;
        if (line.sourceLine != last)
            sources << line.source;
        last = line.sourceLine;
    }
    return sources;
}

} // namespace

QStringList OverlayLayout::sourceLines() const
{
    return sourceLinesOf(lines, true);
}

QStringList OverlayLayout::topSourceLines() const
{
    return sourceLinesOf(lines, false);
}

QStringList OverlayLayout::drawnText() const
{
    QStringList text;
    for (const LaidOutLine &line : lines)
        text << line.text;
    return text;
}

long long OverlayLayout::coveredArea() const
{
    long long area = 0;
    for (const QRect &panel : panels)
        area += static_cast<long long>(panel.width()) * panel.height();
    return area;
}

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

void OverlayPainter::addTop(const OverlayPanel &panel)
{
    if (panel.lines.isEmpty())
        return;
    const QRect drawn = drawPanel(QPoint(m_bounds.left(), m_topY), false, panel);
    m_topY = drawn.bottom() + 1 + panelGap;
}

void OverlayPainter::addBottom(const OverlayPanel &panel)
{
    if (panel.lines.isEmpty())
        return;
    const QRect drawn = drawPanel(QPoint(m_bounds.left(), m_bottomY), true, panel);
    m_bottomY = drawn.top() - 1 - panelGap;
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

QRect OverlayPainter::drawPanel(const QPoint &corner, bool fromBottom, const OverlayPanel &given)
{
    const QFontMetrics metrics = m_painter.fontMetrics();
    const int panelWidth = given.maxWidth > 0 ? std::min(given.maxWidth, m_bounds.width()) : m_bounds.width();
    // Each line's pieces, with the line they came from.
    QVector<LaidOutLine> pieces;
    for (const QString &line : given.lines) {
        const QStringList parts = isTwoColumns(line)
            ? QStringList {line}
            : wrapped(metrics, line, panelWidth - 2 * margin, given.maxLinesEach);
        for (const QString &part : parts)
            pieces.append({m_sourceLines, line, part, QRect(), fromBottom});
        ++m_sourceLines;
    }
    int firstColumn = 0;
    for (const LaidOutLine &piece : pieces)
        if (isTwoColumns(piece.text))
            firstColumn = std::max(firstColumn, metrics.horizontalAdvance(piece.text.section(QLatin1Char('\t'), 0, 0)));
    const auto advance = [&](const QString &text) {
        return isTwoColumns(text)
            ? firstColumn + columnGap + metrics.horizontalAdvance(text.section(QLatin1Char('\t'), 1))
            : metrics.horizontalAdvance(text);
    };
    int width = 0;
    for (const LaidOutLine &piece : pieces)
        width = std::max(width, advance(piece.text));
    const QSize size(width + 2 * margin, static_cast<int>(pieces.size()) * metrics.height() + 2 * margin);
    QRect panel(QPoint(0, 0), size);
    if (fromBottom)
        panel.moveBottomLeft(corner);
    else
        panel.moveTopLeft(corner);
    m_painter.fillRect(panel, panelColor);
    m_painter.setPen(given.textColor);
    const int x = panel.left() + margin;
    int top = panel.top() + margin;
    for (LaidOutLine &piece : pieces) {
        const int baseline = top + metrics.ascent();
        if (isTwoColumns(piece.text)) {
            m_painter.drawText(x, baseline, piece.text.section(QLatin1Char('\t'), 0, 0));
            m_painter.drawText(x + firstColumn + columnGap, baseline, piece.text.section(QLatin1Char('\t'), 1));
        } else {
            m_painter.drawText(x, baseline, piece.text);
        }
        piece.rect = QRect(x, top, advance(piece.text), metrics.height());
        m_layout.lines.append(piece);
        top += metrics.height();
    }
    m_layout.panels.append(panel);
    return panel;
}

} // namespace rt
