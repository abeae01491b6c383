#include "engineering/chartexport.h"

#include "engineering/curvecharts.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QSvgGenerator>

namespace spoonbot {
namespace {

Error cannotWrite(const QString &path, const QString &what)
{
    return Error{ErrorCode::Io, (path + QStringLiteral(": cannot write the ") + what).toStdString()};
}

VoidResult savePng(QWidget &widget, const QString &path, const PlotSize &size)
{
    QImage image(size.pixels, QImage::Format_ARGB32_Premultiplied);
    image.setDevicePixelRatio(size.scale);
    image.fill(Qt::white);
    widget.render(&image);
    if (!image.save(path, "PNG"))
        return cannotWrite(path, QStringLiteral("PNG image"));
    return Done{};
}

VoidResult saveSvg(QWidget &widget, const QString &path, const QString &title)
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

} // namespace

VoidResult plotCurves(const std::vector<ComparisonCurve> &curves, const JointMask &shown, const QString &path,
                  const PlotSize &size, const QString &title)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix != QLatin1String("png") && suffix != QLatin1String("svg")) {
        return Error{ErrorCode::InvalidArgument,
                     (path + QStringLiteral(": a plot is .png or .svg, not '.%1'").arg(suffix)).toStdString()};
    }
    const QSize logical = (QSizeF(size.pixels) / size.scale).toSize();
    if (size.pixels.isEmpty() || logical.isEmpty()) {
        return Error{ErrorCode::InvalidArgument,
                     QStringLiteral("a plot of %1x%2 px at scale %3 has no size")
                         .arg(size.pixels.width())
                         .arg(size.pixels.height())
                         .arg(size.scale)
                         .toStdString()};
    }
    CurveCharts charts;
    charts.setReadoutVisible(false);
    charts.setAttribute(Qt::WA_DontShowOnScreen);
    charts.resize(logical);
    charts.setCurves(curves, shown);
    charts.show();
    // The charts lay themselves out in posted events: let them, then draw.
    QCoreApplication::sendPostedEvents();
    QCoreApplication::processEvents();
    return suffix == QLatin1String("png") ? savePng(charts, path, size) : saveSvg(charts, path, title);
}

} // namespace spoonbot
