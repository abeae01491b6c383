#include "robot/robotconfig.h"

#include "robot/robotvalidation.h"

#include "storage/atomicfile.h"

#include <QFile>
#include <QtGlobal>

// The resource lives in a static library: register it explicitly (outside any namespace).
static void initRobotResources()
{
    Q_INIT_RESOURCE(robots);
}

namespace spoonbot {

namespace {

Error ioError(const QString &path, const char *what, const QString &reason)
{
    return Error{ErrorCode::Io, std::string(what) + " robot file '" + path.toStdString() + "': "
                                    + reason.toStdString()};
}

} // namespace

RobotModel defaultRobotModel()
{
    initRobotResources();
    Result<RobotModel> model = loadRobotModel(QString::fromLatin1(kDefaultRobotResource));
    if (!model)
        qFatal("built-in robot model is broken: %s", model.error().toString().c_str());
    return std::move(model).value();
}

Result<RobotModel> loadRobotModel(const QString &path)
{
    if (!path.startsWith(QLatin1Char(':')))
        removeStaleSaveFiles(path);
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return ioError(path, "cannot read", file.errorString());
    if (file.size() > kMaxRobotFileBytes)
        return Error{ErrorCode::ConfigInvalid, path.toStdString() + ": file is " + std::to_string(file.size())
                                                   + " bytes; a robot file must be at most "
                                                   + std::to_string(kMaxRobotFileBytes) + " bytes"};
    const QByteArray json = file.readAll();
    if (file.error() != QFileDevice::NoError)
        return ioError(path, "cannot read", file.errorString());

    Result<RobotModel> model = parseRobotModel(json);
    if (!model) {
        Error error = model.error();
        error.message = path.toStdString() + ": " + error.message;
        return error;
    }
    return model;
}

VoidResult saveRobotModel(const RobotModel &model, const QString &path)
{
    if (auto s = validateRobotModel(model); !s)
        return s;
    return writeFileAtomically(path, robotModelToJson(model), QStringLiteral("the robot file"));
}

} // namespace spoonbot
