#pragma once
// The four savers of spoonbot as one table, shared by tst_safesaves and its helper process:
// each saves one of two distinct valid contents (variant 0 or 1, both > 1 KiB) into a
// directory, knows the exact bytes that puts on disk, and reopens the file the way the
// application does (which also removes the temps that a killed save left).

#include "../session/sessionposes.h"
#include "export/samplesexport.h"
#include "cycle/posesfile.h"
#include "robot/robotconfig.h"
#include "session/profilejson.h"
#include "session/profilestore.h"

#include <QDir>

#include <functional>
#include <vector>

namespace spoonbot::test {

struct Saver
{
    QString name;                                               //!< table row, helper argument
    QString fileName;                                           //!< the saved file in the directory
    std::function<VoidResult(const QString &dir, int variant)> save;
    std::function<QByteArray(int variant)> bytes;               //!< exactly what save() writes
    std::function<VoidResult(const QString &dir)> reopen;           //!< the next open, as the app does it
};

inline session::UserProfile profileVariant(int variant)
{
    session::UserProfile p = taughtProfile();
    p.bowls[0].dipDepthMm = 10.0 + variant;
    p.parameters.dwellS = 1.0 + variant;
    return p;
}

inline PosesFile posesVariant(int variant)
{
    const session::UserProfile p = profileVariant(variant);
    PosesFile file;
    file.poses.home.jointsDeg = p.homeDeg;
    file.poses.mouth.jointsDeg = p.mouthDeg;
    for (const BowlPose &bowl : p.bowls)
        file.poses.bowls.push_back(BowlPose{TaughtPose{bowl.above.jointsDeg.value_or(*p.homeDeg), {}}, 20.0 + variant, 15.0});
    file.parameters = p.parameters;
    return file;
}

inline RobotModel robotVariant(int variant)
{
    RobotModel model = defaultRobotModel();
    model.name = variant == 0 ? "arm A" : "arm B";
    model.limits[4].maxVelocityDegS -= variant;
    return model;
}

//! One curve of 40 samples; `variant` shifts every value.
inline std::vector<ComparisonCurve> curvesVariant(int variant)
{
    ComparisonCurve curve;
    curve.label = QStringLiteral("septic");
    for (auto &quantity : curve.series)
        for (std::size_t j = 0; j < quantity.size(); ++j)
            for (int i = 0; i < 40; ++i)
                quantity[j].append(QPointF(0.05 * i, variant + 0.5 * i + static_cast<double>(j)));
    return {curve};
}

inline QString in(const QString &dir, const QString &fileName) { return QDir(dir).filePath(fileName); }

inline VoidResult ok(bool loaded) { return loaded ? VoidResult(Done{}) : VoidResult(Error{ErrorCode::Io, "does not load"}); }

inline const std::vector<Saver> &savers()
{
    static const std::vector<Saver> table{
        {QStringLiteral("profile"), QStringLiteral("Anna.json"),
         [](const QString &dir, int v) { return session::ProfileStore(dir).save(profileVariant(v)); },
         [](int v) { return session::userProfileToJson(profileVariant(v)); },
         [](const QString &dir) { return ok(session::ProfileStore(dir).load(QStringLiteral("Anna")).ok()); }},
        {QStringLiteral("poses"), QStringLiteral("poses.json"),
         [](const QString &dir, int v) { return savePosesFile(posesVariant(v), in(dir, "poses.json")); },
         [](int v) { return posesFileToJson(posesVariant(v)); },
         [](const QString &dir) { return ok(loadPosesFile(in(dir, "poses.json")).ok()); }},
        {QStringLiteral("robot"), QStringLiteral("robot.json"),
         [](const QString &dir, int v) { return saveRobotModel(robotVariant(v), in(dir, "robot.json")); },
         [](int v) { return robotModelToJson(robotVariant(v)); },
         [](const QString &dir) { return ok(loadRobotModel(in(dir, "robot.json")).ok()); }},
        // An export is never read back: its next save is its next open.
        {QStringLiteral("curves"), QStringLiteral("curves.csv"),
         [](const QString &dir, int v) { return saveSamplesCsv(curvesVariant(v), in(dir, "curves.csv")); },
         [](int v) { return samplesToCsv(curvesVariant(v)); },
         [](const QString &dir) { return saveSamplesCsv(curvesVariant(0), in(dir, "curves.csv")); }},
    };
    return table;
}

inline const Saver *saverNamed(const QString &name)
{
    for (const Saver &s : savers())
        if (s.name == name)
            return &s;
    return nullptr;
}

} // namespace spoonbot::test
