#pragma once
// The robot model the application currently uses. A failed load or an invalid model never
// replaces it: the last good model stays in force.

#include "common/error.h"
#include "robot/robotmodel.h"

#include <QObject>
#include <QString>

namespace spoonbot {

class RobotConfigStore : public QObject
{
    Q_OBJECT

public:
    //! Starts with the built-in default arm.
    explicit RobotConfigStore(QObject *parent = nullptr);

    const RobotModel &model() const { return m_model; }
    //! File (or ":/" resource) the current model came from; empty if set in code.
    const QString &sourcePath() const { return m_sourcePath; }

    //! Loads and validates a file; on success it becomes current and modelChanged() fires.
    Status load(const QString &path);
    //! Validates a model; on success it becomes current and modelChanged() fires.
    Status setModel(const RobotModel &model);
    //! Saves the current model atomically; on success sourcePath() becomes path.
    Status save(const QString &path);

signals:
    void modelChanged();

private:
    void replace(RobotModel model, QString sourcePath);

    RobotModel m_model;
    QString m_sourcePath;
};

} // namespace spoonbot
