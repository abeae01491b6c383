#pragma once
// The one owner of the robot model the application uses. It hands out immutable snapshots
// and says when a new one is in force. A failed load or an invalid model never replaces it:
// the last good model stays in force.

#include "common/error.h"
#include "robot/modelsnapshot.h"

#include <QObject>
#include <QString>

namespace spoonbot {

class RobotConfigStore : public QObject
{
    Q_OBJECT

public:
    //! Starts with the built-in default arm.
    explicit RobotConfigStore(QObject *parent = nullptr);

    const RobotModel &model() const { return *m_snapshot; }
    //! The model in force now; a holder keeps it unchanged however the store changes.
    ModelSnapshot snapshot() const { return m_snapshot; }
    //! A source reading snapshot() of this store (which must outlive it).
    ModelSource source() const
    {
        return [this] { return m_snapshot; };
    }
    //! File (or ":/" resource) the current model came from; empty if set in code.
    const QString &sourcePath() const { return m_sourcePath; }

    //! Loads and validates a file; on success it becomes current and modelChanged() fires.
    VoidResult load(const QString &path);
    //! Validates a model; on success it becomes current and modelChanged() fires.
    VoidResult setModel(const RobotModel &model);
    //! Saves the current model atomically; on success sourcePath() becomes path.
    VoidResult save(const QString &path);

signals:
    void modelChanged();

private:
    void replace(RobotModel model, QString sourcePath);

    ModelSnapshot m_snapshot;
    QString m_sourcePath;
};

} // namespace spoonbot
