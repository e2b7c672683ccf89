#pragma once

#include <QColor>
#include <QPalette>

namespace magbench {

/// Text between the palette's text and its background: read second, on light and dark alike.
inline QColor mutedColour(const QPalette& p)
{
    const QColor t = p.color(QPalette::WindowText), w = p.color(QPalette::Window);
    const auto mix = [](int a, int b) { return (a * 3 + b * 2) / 5; };
    return QColor(mix(t.red(), w.red()), mix(t.green(), w.green()), mix(t.blue(), w.blue()));
}

} // namespace magbench
