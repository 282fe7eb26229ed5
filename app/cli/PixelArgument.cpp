#include "cli/PixelArgument.h"

#include "cli/CommandLine.h"

#include <QRegularExpression>

namespace rt {

PickedPixel parsePixelArgument(const QString &text, const std::string &option, int width, int height)
{
    static const QRegularExpression pixelPattern(QStringLiteral("^(\\d{1,5}),(\\d{1,5})$"));
    const QRegularExpressionMatch match = pixelPattern.match(text);
    if (!match.hasMatch())
        throw UsageError("--" + option + " wants X,Y, a pixel such as 320,240, got \"" + text.toStdString() + "\"");
    const PickedPixel pixel {match.captured(1).toInt(), match.captured(2).toInt()};
    if (pixel.x >= width || pixel.y >= height)
        throw UsageError("--" + option + " " + text.toStdString() + " is outside the " + std::to_string(width) + "x"
            + std::to_string(height) + " image (x from 0 to " + std::to_string(width - 1) + ", y from 0 to "
            + std::to_string(height - 1) + ")");
    return pixel;
}

} // namespace rt
