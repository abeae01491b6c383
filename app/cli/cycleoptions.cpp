#include "cycleoptions.h"

namespace spoonbot::cli {

namespace {

//! Options override the poses file's parameters.
VoidResult applyOptions(const QCommandLineParser &parser, CycleParameters &p)
{
    const auto text = [&](const char *name) { return parser.value(QLatin1String(name)).toStdString(); };
    if (parser.isSet(QStringLiteral("profile"))) {
        const auto profile = parseProfile(text("profile"));
        if (!profile)
            return profile.error();
        p.profile = *profile;
    }
    if (parser.isSet(QStringLiteral("preset"))) {
        const auto preset = parseSpeedPreset(text("preset"));
        if (!preset)
            return preset.error();
        p.preset = *preset;
    }
    if (parser.isSet(QStringLiteral("mode"))) {
        const auto mode = parseViaMode(text("mode"));
        if (!mode)
            return mode.error();
        p.mode = *mode;
    }
    if (parser.isSet(QStringLiteral("bowl"))) {
        bool ok = false;
        const int number = parser.value(QStringLiteral("bowl")).toInt(&ok);
        if (!ok || number < 1) {
            return Error{ErrorCode::InvalidArgument,
                         "--bowl is '" + text("bowl") + "'; must be a bowl number, 1 or more (as on the Feed screen)"};
        }
        p.bowl = number - 1; // the poses file counts from 0
    }
    return Done{};
}

} // namespace

void addCycleOptions(QCommandLineParser &parser, const QString &fileOption)
{
    parser.addOption({fileOption, QStringLiteral("Poses file (JSON, schema_version 1) of the feeding cycle."), QStringLiteral("file")});
    parser.addOption({QStringLiteral("bowl"), QStringLiteral("Bowl number, 1-based as on the Feed screen."), QStringLiteral("N")});
    parser.addOption({QStringLiteral("preset"), QStringLiteral("gentle|normal|fast"), QStringLiteral("name")});
    parser.addOption({QStringLiteral("mode"), QStringLiteral("stop|smooth joint legs"), QStringLiteral("mode")});
}

Result<PosesFile> posesFromOptions(const QCommandLineParser &parser, const QString &fileOption)
{
    if (!parser.isSet(fileOption))
        return Error{ErrorCode::InvalidArgument, "--" + fileOption.toStdString() + " is required (a poses file)"};
    Result<PosesFile> file = loadPosesFile(parser.value(fileOption));
    if (!file)
        return file.error();
    if (const VoidResult applied = applyOptions(parser, file.value().parameters); !applied)
        return applied.error();
    return file;
}

} // namespace spoonbot::cli
