#include "engineering/chartexport.h"

#include <QFile>
#include <QPainter>
#include <QPixmap>
#include <QSvgGenerator>
#include <QWidget>

namespace spoonbot {
namespace {

Error cannotWrite(const QString &path, const QString &what)
{
    return Error{ErrorCode::Io, (path + QStringLiteral(": cannot write the ") + what).toStdString()};
}

} // namespace

Status saveWidgetPng(QWidget &widget, const QString &path)
{
    if (!widget.grab().save(path, "PNG"))
        return cannotWrite(path, QStringLiteral("PNG image"));
    return Done{};
}

Status saveWidgetSvg(QWidget &widget, const QString &path, const QString &title)
{
    QSvgGenerator svg;
    svg.setFileName(path);
    svg.setSize(widget.size());
    svg.setViewBox(QRect(QPoint(0, 0), widget.size()));
    svg.setTitle(title);
    {
        QPainter painter;
        if (!painter.begin(&svg))
            return cannotWrite(path, QStringLiteral("SVG drawing"));
        widget.render(&painter);
    }
    // QSvgGenerator reports no write errors itself: check that the file landed.
    if (!QFile::exists(path) || QFile(path).size() == 0)
        return cannotWrite(path, QStringLiteral("SVG drawing"));
    return Done{};
}

} // namespace spoonbot
