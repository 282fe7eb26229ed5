// OverlayPainter: the text layout of the on-screen overlays (info, help, messages),
// drawn with a QPainter over a GL frame.
//
// Text comes in panels: translucent boxes of lines stacked in a corner of the bounds,
// top panels downwards from the top-left, bottom panels upwards from the bottom-left.
// A line "keys\taction" is set in two columns (KeyBindings::helpLines); other lines wrap
// at the width of the bounds, after a space or a slash where one fits (messages carry
// long file paths), anywhere otherwise (Chinese text has no spaces).
//
// The painter keeps a record of what it drew (layout()): every panel's rectangle and
// every line's text and rectangle, written by the code that draws them. Tests read the
// screen's text from it, not from the functions that compose the text.
#pragma once

#include <QColor>
#include <QFontMetrics>
#include <QRect>
#include <QStringList>
#include <QVector>

class QPainter;

namespace rt {

// One panel: its lines in one colour. With maxLinesEach > 0 a line wraps to at most
// that many, the last cut short with an ellipsis (a scene's long description must not
// cover the view). With maxWidth > 0 the panel is at most that wide, else as wide as
// the bounds.
struct OverlayPanel {
    QStringList lines;
    QColor textColor = Qt::white;
    int maxLinesEach = 0;
    int maxWidth = 0;
};

// One line as drawn: a wrapped piece of a line given to the painter, or a two-column
// line whole.
struct LaidOutLine {
    int sourceLine = 0; // which line given to the painter it came from, counted from 0
    QString source; // that line as given
    QString text; // what was drawn of it here (a two-column line keeps its tab)
    QRect rect; // where: the text's advance by the font's height, in logical pixels
    bool bottom = false; // in a panel stacked from the bottom (the window's messages)
};

// What an OverlayPainter drew, in the order it drew it.
struct OverlayLayout {
    QVector<QRect> panels;
    QVector<LaidOutLine> lines;

    // The lines given to the painter that were drawn, each once, in order.
    QStringList sourceLines() const;
    // The same, of the panels stacked from the top only (without the messages).
    QStringList topSourceLines() const;
    // The drawn pieces, in order.
    QStringList drawnText() const;
    // The panels' area in logical pixels (they do not overlap).
    long long coveredArea() const;
};

class OverlayPainter {
public:
    // Text size of every overlay, in logical pixels.
    static constexpr int pixelSize = 13;

    // Draws on painter (its font is set to the overlay's) within bounds.
    OverlayPainter(QPainter &painter, const QRect &bounds);

    // One more panel below the top panels drawn so far.
    void addTop(const OverlayPanel &panel);
    // One more panel above the bottom panels drawn so far.
    void addBottom(const OverlayPanel &panel);

    // Everything drawn so far.
    const OverlayLayout &layout() const { return m_layout; }

    // Breaks text into lines no wider than width (see the file comment).
    static QStringList wrapped(const QFontMetrics &metrics, const QString &text, int width);
    // wrapped(), kept to maxLines lines (maxLines > 0), the last ending in an ellipsis
    // when text was cut.
    static QStringList wrapped(const QFontMetrics &metrics, const QString &text, int width, int maxLines);

private:
    // Lays out and draws one panel with its top-left (or bottom-left) at corner.
    QRect drawPanel(const QPoint &corner, bool fromBottom, const OverlayPanel &given);

    QPainter &m_painter;
    QRect m_bounds;
    int m_topY, m_bottomY; // where the next top / bottom panel starts
    int m_sourceLines = 0; // lines given so far
    OverlayLayout m_layout;
};

} // namespace rt
