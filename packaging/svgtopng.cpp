// spoonbot-svgtopng: renders the scalable app icon to one PNG size at build time, so the
// hicolor theme gets pixel sizes without a dependency beyond Qt.
//   spoonbot-svgtopng INPUT.svg OUTPUT.png SIZE

#include <QDir>
#include <QFileInfo>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>
#include <QTextStream>

int main(int argc, char *argv[])
{
    // A build step never has (or needs) a display.
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    QTextStream err(stderr);
    const QStringList arguments = QGuiApplication::arguments();
    bool sizeOk = false;
    const int sizePx = arguments.size() == 4 ? arguments.at(3).toInt(&sizeOk) : 0;
    if (!sizeOk || sizePx <= 0) {
        err << "usage: spoonbot-svgtopng INPUT.svg OUTPUT.png SIZE (SIZE in pixels, > 0)" << Qt::endl;
        return 2;
    }
    QSvgRenderer renderer(arguments.at(1));
    if (!renderer.isValid()) {
        err << "spoonbot-svgtopng: " << arguments.at(1) << " is not a valid SVG file" << Qt::endl;
        return 1;
    }
    QImage image(sizePx, sizePx, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        renderer.render(&painter, QRectF(0, 0, sizePx, sizePx));
    }
    const QString output = arguments.at(2);
    QDir().mkpath(QFileInfo(output).absolutePath());
    if (!image.save(output, "PNG")) {
        err << "spoonbot-svgtopng: cannot write " << output << Qt::endl;
        return 1;
    }
    return 0;
}
