#include "robot/robotconfigstore.h"

#include "robot/robotconfig.h"
#include "robot/robotvalidation.h"

#include <utility>

namespace spoonbot {

RobotConfigStore::RobotConfigStore(QObject *parent)
    : QObject(parent)
    , m_snapshot(std::make_shared<const RobotModel>(defaultRobotModel()))
    , m_sourcePath(QString::fromLatin1(kDefaultRobotResource))
{
}

VoidResult RobotConfigStore::load(const QString &path)
{
    Result<RobotModel> loaded = loadRobotModel(path);
    if (!loaded)
        return loaded.error();
    replace(std::move(loaded).value(), path);
    return Done{};
}

VoidResult RobotConfigStore::setModel(const RobotModel &model)
{
    if (auto s = validateRobotModel(model); !s)
        return s;
    replace(model, QString());
    return Done{};
}

VoidResult RobotConfigStore::save(const QString &path)
{
    if (auto s = saveRobotModel(*m_snapshot, path); !s)
        return s;
    m_sourcePath = path;
    return Done{};
}

void RobotConfigStore::replace(RobotModel model, QString sourcePath)
{
    m_snapshot = std::make_shared<const RobotModel>(std::move(model));
    m_sourcePath = std::move(sourcePath);
    emit modelChanged();
}

} // namespace spoonbot
