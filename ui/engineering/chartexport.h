#pragma once
// Pictures of the charts for reports: PNG (pixels) and SVG (vectors, QSvgGenerator).

#include "common/error.h"

#include <QString>

class QWidget;

namespace spoonbot {

//! Renders `widget` into a PNG file; Io naming the path if it cannot be written.
Status saveWidgetPng(QWidget &widget, const QString &path);
//! Renders `widget` into an SVG file titled `title`; Io naming the path on failure.
Status saveWidgetSvg(QWidget &widget, const QString &path, const QString &title);

} // namespace spoonbot
