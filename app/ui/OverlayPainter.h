// OverlayPainter: the text layout of the on-screen overlays (info, help, messages),
// drawn with a QPainter over a GL frame.
//
// Text comes in panels: translucent boxes of lines stacked in a corner of the bounds,
// top panels downwards from the top-left, bottom panels upwards from the bottom-left.
// A line "keys\taction" is set in two columns (KeyBindings::helpLines); other lines wrap
// at the width of the bounds, after a space or a slash where one fits (messages carry
// long file paths), anywhere otherwise (Chinese text has no spaces).
#pragma once

#include <QColor>
#include <QFontMetrics>
#include <QRect>
#include <QStringList>

class QPainter;

namespace rt {

class OverlayPainter {
public:
    // Text size of every overlay, in logical pixels.
    static constexpr int pixelSize = 13;

    // Draws on painter (its font is set to the overlay's) within bounds.
    OverlayPainter(QPainter &painter, const QRect &bounds);

    // One more panel below the top panels drawn so far. With maxLinesEach > 0 a line
    // wraps to at most that many, the last cut short with an ellipsis (a scene's long
    // description must not cover the view).
    void addTop(const QStringList &lines, const QColor &textColor = Qt::white, int maxLinesEach = 0);
    // One more panel above the bottom panels drawn so far.
    void addBottom(const QStringList &lines, const QColor &textColor = Qt::white);

    // Breaks text into lines no wider than width (see the file comment).
    static QStringList wrapped(const QFontMetrics &metrics, const QString &text, int width);
    // wrapped(), kept to maxLines lines (maxLines > 0), the last ending in an ellipsis
    // when text was cut.
    static QStringList wrapped(const QFontMetrics &metrics, const QString &text, int width, int maxLines);

private:
    // Lays out and draws one panel with its top-left (or bottom-left) at corner.
    QRect drawPanel(
        const QPoint &corner, bool fromBottom, const QStringList &text, const QColor &textColor, int maxLinesEach);

    QPainter &m_painter;
    QRect m_bounds;
    int m_topY, m_bottomY; // where the next top / bottom panel starts
};

} // namespace rt
